// The settings in EEPROM: loading the newer of the two record copies at boot
// and on `load`, and `save` in the background (record.h has the format). A
// save writes the copy that was not loaded, so a reset during it loses only
// that save. The EEPROM writer pulls the record byte by byte from the store
// itself (a context pointer, no global).
//
//   lm::SettingsStore store;
//   lm::LoadResult r = store.load(&settings, true);   // at boot; Ok: settings replaced
//   store.begin_save(settings);                   // false: busy
//   if (store.finished()) say("OK saved ...");    // once, from the main loop
#pragma once
#include <stdint.h>

#include "record.h"
#include "settings.h"
#include "text.h"

namespace lm {

class SettingsStore {
 public:
  // Both copies checked, the newer valid one loaded into *s (untouched when
  // neither is valid). last_load() (`status`'s ee=) is the boot's result, or
  // Ok after a successful `load`; a failed `load` changes nothing.
  LoadResult load(Settings* s, bool at_boot);
  LoadResult last_load() const { return last_load_; }
  // "; other copy bad-crc" when the copy not loaded is damaged (neither ok
  // nor erased): what a reset during `save` leaves.
  void put_other_copy(Text& t) const;

  bool begin_save(const Settings& s);  // false if a save (or the EEPROM) is busy
  bool saving() const { return saving_ != 0; }
  // True once when the save started by begin_save() has been written.
  bool finished();
  uint16_t saved_crc() const { return encoder_.crc(); }

 private:
  static uint8_t next_byte(void* self);

  RecordSlot slot_{};        // the copy in use; a save writes the other one
  LoadResult last_load_{};
  RecordEncoder encoder_{};
  uint8_t saving_ = 0;  // 0 idle, else the copy being written + 1 (all zero: .bss)
};

}  // namespace lm
