#include "record.h"

#include "params.h"

namespace lm {

uint16_t crc16_ccitt(uint16_t crc, uint8_t byte) {
  crc ^= static_cast<uint16_t>(byte) << 8;
  for (uint8_t i = 0; i < 8; ++i) crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ 0x1021) : static_cast<uint16_t>(crc << 1);
  return crc;
}

uint8_t record_payload_size() {
  uint8_t n = 0;
  ParamInfo info;
  for (uint8_t i = 0; i < param_count(); ++i) {
    param_info(i, &info);
    n = static_cast<uint8_t>(n + param_width(info.type));
  }
  return n;
}

uint16_t record_size() { return static_cast<uint16_t>(kRecordHeader + record_payload_size() + 2); }

void RecordEncoder::begin(const Settings* s, uint8_t generation) {
  s_ = s;
  generation_ = generation;
  payload_end_ = static_cast<uint16_t>(kRecordHeader + record_payload_size());
  pos_ = 0;
  param_ = 0;
  byte_ = 0;
  crc_ = 0xFFFF;
}

uint8_t RecordEncoder::next() {
  const uint16_t payload_end = payload_end_;
  uint8_t b;
  if (pos_ == 0) b = 'L';
  else if (pos_ == 1) b = 'M';
  else if (pos_ == 2) b = kRecordVersion;
  else if (pos_ == 3) b = static_cast<uint8_t>(payload_end_ - kRecordHeader);  // cached: this runs in the EEPROM ISR
  else if (pos_ == 4) b = generation_;
  else if (pos_ < payload_end) {
    ParamInfo info;
    param_info(param_, &info);
    const uint32_t raw = static_cast<uint32_t>(param_get_raw(*s_, param_));
    b = static_cast<uint8_t>(raw >> (8 * byte_));
    if (++byte_ >= param_width(info.type)) {
      byte_ = 0;
      ++param_;
    }
  } else if (pos_ == payload_end) {
    b = static_cast<uint8_t>(crc_ & 0xFF);
  } else if (pos_ == payload_end + 1) {
    b = static_cast<uint8_t>(crc_ >> 8);
  } else {
    return 0xFF;
  }
  if (pos_ < payload_end) crc_ = crc16_ccitt(crc_, b);
  ++pos_;
  return b;
}

LoadResult record_decode(const uint8_t* bytes, uint16_t n, Settings* out, uint8_t* generation) {
  if (n < kRecordHeader + 2) return LoadResult::BadLength;
  bool erased = true;
  for (uint16_t i = 0; i < kRecordHeader; ++i) erased = erased && bytes[i] == 0xFF;
  if (erased) return LoadResult::Empty;
  if (bytes[0] != 'L' || bytes[1] != 'M') return LoadResult::BadMagic;
  if (bytes[2] != kRecordVersion) return LoadResult::BadVersion;
  const uint8_t len = record_payload_size();
  if (bytes[3] != len || n < kRecordHeader + len + 2u) return LoadResult::BadLength;
  const uint16_t end = static_cast<uint16_t>(kRecordHeader + len);
  uint16_t crc = 0xFFFF;
  for (uint16_t i = 0; i < end; ++i) crc = crc16_ccitt(crc, bytes[i]);
  const uint16_t stored = static_cast<uint16_t>(bytes[end] | (bytes[end + 1] << 8));
  if (crc != stored) return LoadResult::BadCrc;

  Settings scratch = *out;
  uint16_t pos = kRecordHeader;
  ParamInfo info;
  for (uint8_t i = 0; i < param_count(); ++i) {
    param_info(i, &info);
    const uint8_t w = param_width(info.type);
    uint32_t raw = 0;
    for (uint8_t k = 0; k < w; ++k) raw |= static_cast<uint32_t>(bytes[pos + k]) << (8 * k);
    pos = static_cast<uint16_t>(pos + w);
    int32_t value = static_cast<int32_t>(raw);
    if (info.type == ParamType::Deci16) value = static_cast<int16_t>(raw);
    if (!param_set_raw(scratch, i, value)) return LoadResult::BadValue;
  }
  *out = scratch;
  if (generation) *generation = bytes[4];
  return LoadResult::Ok;
}

namespace {

// True when generation a was written after b (mod 256: 0 follows 255).
bool newer(uint8_t a, uint8_t b) { return static_cast<int8_t>(static_cast<uint8_t>(a - b)) > 0; }

}  // namespace

LoadResult record_load(void (*read)(uint16_t addr, uint8_t* dst, uint16_t n), Settings* out, RecordSlot* where) {
  const uint16_t n = record_size();
  uint8_t bytes[kRecordMaxSize];
  LoadResult r[kRecordCopies];
  uint8_t gen[kRecordCopies] = {0, 0};
  for (uint8_t i = 0; i < kRecordCopies; ++i) {  // check both (into a scratch copy), then load the winner
    Settings scratch = *out;
    read(record_address(i), bytes, n);
    r[i] = record_decode(bytes, n, &scratch, &gen[i]);
  }
  const bool ok0 = r[0] == LoadResult::Ok, ok1 = r[1] == LoadResult::Ok;
  *where = RecordSlot{};
  if (!ok0 && !ok1) {
    where->copy = 1;
    where->other = r[1];
    return r[0] != LoadResult::Empty ? r[0] : r[1];
  }
  const uint8_t pick = ok0 && (!ok1 || !newer(gen[1], gen[0])) ? 0 : 1;
  read(record_address(pick), bytes, n);
  record_decode(bytes, n, out);
  where->copy = pick;
  where->generation = gen[pick];
  where->other = r[1 - pick];
  return LoadResult::Ok;
}

}  // namespace lm
