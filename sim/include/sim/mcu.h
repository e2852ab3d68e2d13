// A simulated ATmega328P at 16 MHz running a firmware ELF in libsimavr.
//
// Time only advances when run_until()/run_for_us() is called, as fast as the
// host allows: the sleep callback never waits for wall time (simavr's default
// would), and idle sleep jumps straight to the next timer event. Parts attach
// to avr() through IRQs; on_reset() callbacks let them re-arm their cycle
// timers, which simavr clears on every reset. pin_irq() and friends find the
// IRQ behind a pin of the map (contract/pins.h), for the board file.
//
//   lmsim::Mcu mcu("build/avr/bin/linemaster.elf");
//   lmsim::UartLink uart(mcu);
//   mcu.run_for_us(500000);
//   uart.send("status");
//   avr_irq_t* trig = mcu.pin_irq(lm::pins::kSonarTrig);   // PD2's level
#pragma once
#include <stdint.h>

#include <functional>
#include <string>
#include <vector>

#include "contract/pins.h"

struct avr_t;
struct avr_irq_t;

namespace lmsim {

class Mcu {
 public:
  static constexpr uint32_t kFrequencyHz = 16000000;

  // Throws SimError when the file is missing, not an ELF, or not for the AVR.
  explicit Mcu(const std::string& elf_path);
  // A chip with no firmware: flash erased (0xFF) as a new part; lmsim board then
  // puts a bootloader in with load_hex() and set_reset_vector().
  //   lmsim::Mcu mcu{lmsim::Mcu::Erased{}};
  struct Erased {};
  explicit Mcu(Erased);
  ~Mcu();
  Mcu(const Mcu&) = delete;
  Mcu& operator=(const Mcu&) = delete;

  avr_t* avr() { return avr_; }

  // The IRQs behind a pin of the map. Throw SimError for a pin that has no such IRQ.
  avr_irq_t* pin_irq(lm::pins::Pin p);          // the pin's level (port B, C or D)
  avr_irq_t* adc_irq(lm::pins::Pin p);          // the ADC input of an analog pin (port C), millivolts
  avr_irq_t* timer1_pwm_irq(lm::pins::Pin p);   // OC1A/OC1B's duty (OCR1x); simavr never toggles the pin
  uint64_t cycle() const;
  uint64_t time_us() const { return cycle() / (kFrequencyHz / 1000000); }
  double time_s() const { return static_cast<double>(cycle()) / kFrequencyHz; }
  static uint64_t us_to_cycles(uint64_t us) { return us * (kFrequencyHz / 1000000); }

  // Runs until the cycle counter reaches `cycle` (or the CPU crashes/stops).
  void run_until(uint64_t cycle);
  void run_for_us(uint64_t us) { run_until(cycle() + us_to_cycles(us)); }
  bool crashed() const;

  // Like the Nano's reset line (button or DTR auto-reset): MCUSR gets EXTRF.
  void external_reset();
  // From a cycle-timer callback (physics, a part), where simavr can neither
  // reset nor jump: done before the next instruction. reset_soon: MCUSR gets
  // these bits (kBrownOutFlag for a brown-out); jump_soon: the PC goes to a
  // byte address of flash (lmsim faults hangs the firmware in its exit loop).
  static constexpr uint8_t kExternalFlag = 1 << 1, kBrownOutFlag = 1 << 2;
  void reset_soon(uint8_t mcusr_flags);
  void jump_soon(uint32_t byte_address);
  int resets() const { return resets_; }
  uint8_t last_reset_flags() const { return last_reset_flags_; }
  void on_reset(std::function<void()> f) { reset_hooks_.push_back(std::move(f)); }

  uint64_t sleep_cycles() const { return sleep_cycles_; }

  std::vector<uint8_t> eeprom() const;
  void set_eeprom(const std::vector<uint8_t>& bytes, uint16_t offset = 0);
  uint8_t sram(uint16_t address) const;  // data space: 0x100..0x8FF is SRAM
  uint16_t ram_end() const;

  // Loads an Intel hex image (all records) into flash at its addresses; used by
  // lmsim board for the bootloader. Throws on bad records or data past flash.
  void load_hex(const std::string& path);
  void set_reset_vector(uint32_t byte_address);  // BOOTRST: start in the boot section

 private:
  static void sleep_hook(avr_t* avr, uint64_t how_long);
  void install_hooks();  // both constructors, once avr_ is initialised
  void notify_reset();
  void apply_pending();

  avr_t* avr_ = nullptr;
  struct ResetWatch;
  ResetWatch* reset_watch_ = nullptr;
  std::vector<std::function<void()>> reset_hooks_;
  uint64_t sleep_cycles_ = 0;
  int resets_ = 0;
  uint8_t last_reset_flags_ = 0;
  bool pending_ = false;
  uint8_t pending_reset_flags_ = 0;
  int64_t pending_jump_ = -1;
};

// Checks that `path` is a 32-bit ELF for the AVR; throws SimError otherwise.
void check_avr_elf(const std::string& path);

}  // namespace lmsim
