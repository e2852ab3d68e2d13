#include "settings_store.h"

#include "board.h"
#include "hal/progmem.h"
#include "names.h"

namespace lm {

LoadResult SettingsStore::load(Settings* s, bool at_boot) {
  RecordSlot where;
  const LoadResult r = record_load(&board::eeprom_read, s, &where);
  if (at_boot || r == LoadResult::Ok) {  // a failed `load` keeps what boot found
    slot_ = where;
    last_load_ = r;
  }
  return r;
}

void SettingsStore::put_other_copy(Text& t) const {
  if (last_load_ != LoadResult::Ok || slot_.other == LoadResult::Ok || slot_.other == LoadResult::Empty) return;
  t.put_flash(LM_F("; other copy ")).put_flash(load_result_flash_name(slot_.other));
}

bool SettingsStore::begin_save(const Settings& s) {
  if (saving()) return false;
  const uint8_t copy = record_next_copy(slot_);
  encoder_.begin(&s, record_next_generation(slot_));
  if (!board::eeprom_write(record_address(copy), encoder_.size(), &SettingsStore::next_byte, this)) return false;
  saving_ = static_cast<uint8_t>(copy + 1);
  return true;
}

uint8_t SettingsStore::next_byte(void* self) { return static_cast<SettingsStore*>(self)->encoder_.next(); }

bool SettingsStore::finished() {
  if (!saving() || board::eeprom_busy()) return false;
  slot_.copy = static_cast<uint8_t>(saving_ - 1);
  saving_ = 0;
  slot_.generation = record_next_generation(slot_);
  slot_.other = LoadResult::Ok;
  return true;
}

}  // namespace lm
