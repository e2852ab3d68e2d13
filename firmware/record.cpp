#include "record.h"

#include <string.h>

#include "params.h"

namespace lm {

uint16_t crc16_ccitt(uint16_t crc, uint8_t byte) {
  crc ^= static_cast<uint16_t>(byte) << 8;
  for (uint8_t i = 0; i < 8; ++i) crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ 0x1021) : static_cast<uint16_t>(crc << 1);
  return crc;
}

void RecordEncoder::begin(const Settings* s, uint8_t generation) {
  s_ = s;
  generation_ = generation;
  pos_ = 0;
  crc_ = 0xFFFF;
}

uint8_t RecordEncoder::next() {
  constexpr uint8_t kEnd = kRecordHeader + kRecordPayload;
  const uint8_t pos = pos_;
  uint8_t b;
  if (pos >= kRecordHeader && pos < kEnd) b = reinterpret_cast<const uint8_t*>(s_)[pos - kRecordHeader];
  else if (pos == kEnd) b = static_cast<uint8_t>(crc_);
  else if (pos == kEnd + 1) b = static_cast<uint8_t>(crc_ >> 8);
  else if (pos > kEnd) return 0xFF;
  else {
    const uint8_t header[kRecordHeader] = {'L', 'M', kRecordVersion, kRecordPayload, generation_};
    b = header[pos];
  }
  if (pos < kEnd) crc_ = crc16_ccitt(crc_, b);
  ++pos_;
  return b;
}

LoadResult record_decode(const uint8_t* bytes, uint16_t n, Settings* out, uint8_t* generation) {
  if (n < kRecordSize) return LoadResult::BadLength;
  bool erased = true;
  for (uint8_t i = 0; i < kRecordHeader; ++i) erased = erased && bytes[i] == 0xFF;
  if (erased) return LoadResult::Empty;
  if (bytes[0] != 'L' || bytes[1] != 'M') return LoadResult::BadMagic;
  if (bytes[2] != kRecordVersion) return LoadResult::BadVersion;
  if (bytes[3] != kRecordPayload) return LoadResult::BadLength;
  constexpr uint8_t kEnd = kRecordHeader + kRecordPayload;
  uint16_t crc = 0xFFFF;
  for (uint8_t i = 0; i < kEnd; ++i) crc = crc16_ccitt(crc, bytes[i]);
  if (crc != static_cast<uint16_t>(bytes[kEnd] | (bytes[kEnd + 1] << 8))) return LoadResult::BadCrc;
  const uint8_t* image = bytes + kRecordHeader;
  for (uint8_t i = 0; i < param_count(); ++i) {
    ParamInfo info;
    param_info(i, &info);
    if (!param_in_range(info, param_raw_at(image, i))) return LoadResult::BadValue;
  }
  memcpy(out, image, sizeof(Settings));
  if (generation) *generation = bytes[4];
  return LoadResult::Ok;
}

namespace {

// True when generation a was written after b (mod 256: 0 follows 255).
bool newer(uint8_t a, uint8_t b) { return static_cast<int8_t>(static_cast<uint8_t>(a - b)) > 0; }

}  // namespace

LoadResult record_load(void (*read)(uint16_t addr, uint8_t* dst, uint16_t n), Settings* out, RecordSlot* where) {
  uint8_t bytes[kRecordSize];
  LoadResult r[kRecordCopies];
  uint8_t gen[kRecordCopies] = {0, 0};
  Settings scratch;
  for (uint8_t i = 0; i < kRecordCopies; ++i) {  // check both (into a scratch copy), then load the winner
    read(record_address(i), bytes, kRecordSize);
    r[i] = record_decode(bytes, kRecordSize, &scratch, &gen[i]);
  }
  const bool ok0 = r[0] == LoadResult::Ok, ok1 = r[1] == LoadResult::Ok;
  *where = RecordSlot{};
  if (!ok0 && !ok1) {
    where->copy = 1;
    where->other = r[1];
    return r[0] != LoadResult::Empty ? r[0] : r[1];
  }
  const uint8_t pick = ok0 && (!ok1 || !newer(gen[1], gen[0])) ? 0 : 1;
  read(record_address(pick), bytes, kRecordSize);
  record_decode(bytes, kRecordSize, out);
  where->copy = pick;
  where->generation = gen[pick];
  where->other = r[1 - pick];
  return LoadResult::Ok;
}

}  // namespace lm
