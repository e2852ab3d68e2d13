// Intel hex writer for flash images, the counterpart of sim/ihex.h: 16-byte
// data records from address 0, lines whose bytes are all 0xFF (erased flash)
// left out, an extended linear address record at each 64 KB boundary that
// data crosses, and the end-of-file record. `avr-objcopy -I ihex -O binary
// --gap-fill 0xff` turns the file back into the flash, blanks included.
//
//   std::ofstream f("flash.hex");
//   lmsim::write_ihex(f, flash, 32768);
#pragma once
#include <stdint.h>

#include <ostream>

namespace lmsim {

// Returns the number of data bytes written (blank lines not counted).
uint32_t write_ihex(std::ostream& out, const uint8_t* bytes, uint32_t size);

}  // namespace lmsim
