// libFuzzer: the Intel hex reader (sim/ihex.h) that puts Optiboot and
// application images into simulated flash.
//
// Checked: every refusal is a SimError naming the source; an accepted image
// lies wholly below the flash size, its figures agree with its chunks, and
// writing it back out (sim/ihex_write.h) and reading that again gives the same
// flash contents.
#include <stddef.h>
#include <stdint.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "sim/error.h"
#include "sim/ihex.h"
#include "sim/ihex_write.h"

namespace {

constexpr uint32_t kFlash = 32768;

[[noreturn]] void fail(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "sim_ihex_fuzz: %s %s\n", what, detail.c_str());
  std::abort();
}

std::vector<uint8_t> flash_of(const lmsim::HexImage& img) {
  std::vector<uint8_t> flash(kFlash, 0xFF);
  for (const lmsim::HexChunk& c : img.chunks)
    for (size_t i = 0; i < c.bytes.size(); ++i) flash.at(c.address + i) = c.bytes[i];
  return flash;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lmsim::HexImage img;
  try {
    img = lmsim::parse_ihex(text, "fuzz", kFlash);
  } catch (const lmsim::SimError& e) {
    if (std::string(e.what()).rfind("fuzz:", 0) != 0) fail("message does not name the file:", e.what());
    return 0;
  }
  size_t bytes = 0;
  for (const lmsim::HexChunk& c : img.chunks) {
    if (c.address >= kFlash || c.bytes.size() > kFlash - c.address) fail("a chunk runs past the flash");
    bytes += c.bytes.size();
  }
  if (bytes != img.size()) fail("size() disagrees with the chunks");
  if (img.end() > kFlash || (!img.chunks.empty() && img.lowest() >= img.end())) fail("lowest()/end() out of range");

  const std::vector<uint8_t> flash = flash_of(img);
  std::ostringstream out;
  lmsim::write_ihex(out, flash.data(), (img.end() + 15) & ~15u);  // up to the image's end: blanks are left out anyway
  lmsim::HexImage again;
  try {
    again = lmsim::parse_ihex(out.str(), "written", kFlash);
  } catch (const lmsim::SimError& e) {
    fail("cannot read back what write_ihex wrote:", e.what());
  }
  if (flash_of(again) != flash) fail("write_ihex then parse_ihex changed the flash");
  return 0;
}
