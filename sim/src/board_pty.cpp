#include "sim/board_pty.h"

#include <time.h>

#include <cstdio>
#include <optional>

#include "sim/error.h"
#include "sim/ihex.h"
#include "sim/ihex_write.h"

extern "C" {
#include <sim_avr.h>
}

namespace lmsim {
namespace {

std::string hex_address(uint32_t v) {
  char s[16];
  std::snprintf(s, sizeof s, "0x%04X", v);
  return s;
}

}  // namespace

int64_t wall_clock_us() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<int64_t>(t.tv_sec) * 1000000 + t.tv_nsec / 1000;
}

void WallPacer::pace(uint64_t sim_us) {
  const int64_t now = wall_clock_us();
  if (!anchored_) {
    anchored_ = true;
    wall0_us_ = now;
    sim0_us_ = sim_us;
    return;
  }
  const int64_t due = wall0_us_ + static_cast<int64_t>(sim_us - sim0_us_);
  if (now < due) {
    const timespec until{static_cast<time_t>(due / 1000000), static_cast<long>(due % 1000000) * 1000};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr) != 0) {
    }
    slept_us_ += static_cast<uint64_t>(due - now);
  } else if (now - due > kMaxLagUs) {
    wall0_us_ = now;
    sim0_us_ = sim_us;
  }
}

PtyBoard::PtyBoard(const std::string& bootloader_hex)
    : mcu(Mcu::Erased{}),
      serial(mcu),
      ir(mcu),
      sonar(mcu,
            [this]() -> std::optional<double> {
              if (distance_cm_ < 0) return std::nullopt;
              return distance_cm_;
            }),
      button(mcu),
      wiring_(mcu) {
  const HexImage boot = read_ihex(bootloader_hex, kFlashSize);
  if (boot.size() == 0) throw SimError(bootloader_hex + ": no data records");
  for (const auto& c : boot.chunks) {
    // Checked per chunk: read_ihex's own bound (address + count) can wrap past 2^32.
    if (c.address >= kFlashSize || c.bytes.size() > kFlashSize - c.address)
      throw SimError(bootloader_hex + ": data at " + hex_address(c.address) + " lies outside the 32 KB flash");
    if (c.address < kBootStart)
      throw SimError(bootloader_hex + ": data at " + hex_address(c.address) + ", below the boot section (" +
                     hex_address(kBootStart) + "..0x7FFF); is this an application hex rather than Optiboot?");
  }
  mcu.load_hex(bootloader_hex);
  mcu.set_reset_vector(kBootStart);
  wiring_.sensors(ir, sonar, button);  // D8 released: the button's line is high
  ir.set_mv(700, 700);
  ir.set_adc_noise(true);  // a bench reads a steady input +-1 LSB, as a real ADC does
}

const avr_t* PtyBoard::core() const { return const_cast<Mcu&>(mcu).avr(); }  // Mcu has no const avr()

bool PtyBoard::in_bootloader() const { return core()->pc >= kBootStart; }

bool PtyBoard::application_blank() const {
  const uint8_t* flash = core()->flash;
  for (uint32_t a = 0; a < kBootStart; ++a)
    if (flash[a] != 0xFF) return false;
  return true;
}

void PtyBoard::write_flash_hex(std::ostream& out) const {
  write_ihex(out, core()->flash, kFlashSize);
}

void PtyBoard::event(const std::string& what) const {
  if (on_event_) on_event_(what);
}

void PtyBoard::run(const std::function<bool()>& keep_going, const PtyBoardOptions& options) {
  serial.on_open_change([this](bool open) {
    event(open ? "port opened: external reset (EXTRF), Optiboot waits ~1 s for avrdude" : "port closed");
  });
  WallPacer pacer;
  while (keep_going()) {
    if (mcu.crashed()) {
      // Stopped (simavr: crash, or sleep with interrupts off). Opening the port
      // resets it, as on the real board; until then only the pty is served.
      if (!reported_stop_) event("CPU stopped at pc " + hex_address(mcu.avr()->pc) + "; open the port to reset it");
      reported_stop_ = true;
      const timespec ms{0, 1000000};
      nanosleep(&ms, nullptr);
      serial.service();
      pacer.release();
      continue;
    }
    reported_stop_ = false;
    mcu.run_for_us(kSliceUs);
    serial.service();
    watch_progress();
    if (!options.free_run || in_bootloader()) pacer.pace(mcu.time_us());
    else pacer.release();
  }
}

void PtyBoard::watch_progress() {
  if (mcu.resets() != resets_seen_) {
    resets_seen_ = mcu.resets();
    app_started_ = false;
    blank_ = application_blank();  // flash changes only in a bootloader session, which ends in a reset
  }
  // A blank application: Optiboot 4.4 starts it with `rcall appStart`, the
  // erased flash (0xFFFF = sbrs r31,7) runs back into Optiboot, and each pass
  // leaves 2 bytes on the stack, until the stack runs down through the I/O
  // registers and the MCU resets, every ~2 s. A real blank chip does the same;
  // simavr's warnings about those stray register writes are muted meanwhile.
  mcu.avr()->log = blank_ && !serial.host_open() ? LOG_ERROR : LOG_WARNING;
  if (app_started_ || in_bootloader()) return;
  app_started_ = true;
  if (!blank_) {
    blank_reported_ = false;
    event("application started");
  } else if (!blank_reported_) {
    blank_reported_ = true;
    event("application section blank (erased): Optiboot loops through it until it is flashed");
  }
}

}  // namespace lmsim
