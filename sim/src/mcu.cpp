#include "sim/mcu.h"

#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "sim/error.h"
#include "sim/ihex.h"

extern "C" {
#include <avr_adc.h>
#include <avr_eeprom.h>
#include <avr_extint.h>
#include <avr_ioport.h>
#include <avr_timer.h>
#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_elf.h>
#include <sim_io.h>
}

namespace lmsim {
namespace {

constexpr uint16_t kMcusr = 0x54;  // data-space address of MCUSR
constexpr uint8_t kExtrf = 1 << 1;

// simavr polls a level-triggered INT0/INT1 every cycle while its pin is low.
// TRIG (PD2 = INT0's pin) is low nearly always, and INT0 is left in its reset
// mode (low level) though never enabled, so that polling would make the whole
// simulation ~10x slower. Level interrupts then behave as falling edges, which
// changes nothing for this firmware (it uses none).
void relax_level_interrupts(avr_t* avr) {
  avr_extint_set_strict_lvl_trig(avr, 0, 0);
  avr_extint_set_strict_lvl_trig(avr, 1, 0);
}

// simavr's own messages: errors and warnings go to stderr, chatter is dropped.
// A core's avr->log (LOG_WARNING here) can lower that further: lmsim board
// mutes the warnings a blank application provokes.
void quiet_logger(avr_t* avr, const int level, const char* format, va_list ap) {
  if (level > LOG_WARNING || (avr && level > avr->log)) return;
  std::fputs("simavr: ", stderr);
  std::vfprintf(stderr, format, ap);
}

}  // namespace

struct Mcu::ResetWatch {
  avr_io_t io;
  Mcu* mcu;
};

void check_avr_elf(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw SimError(path + ": firmware not found (build it with 'make avr')");
  unsigned char h[20] = {};
  f.read(reinterpret_cast<char*>(h), sizeof h);
  if (f.gcount() < 20 || h[0] != 0x7F || h[1] != 'E' || h[2] != 'L' || h[3] != 'F')
    throw SimError(path + ": not an ELF file (expected the firmware's .elf, e.g. build/avr/bin/linemaster.elf)");
  const unsigned machine = h[18] | (h[19] << 8);  // e_machine, same offset in 32- and 64-bit ELFs
  if (machine != 83 || h[4] != 1)                 // EM_AVR, ELFCLASS32
    throw SimError(path + ": ELF for machine " + std::to_string(machine) + (h[4] == 2 ? " (64-bit)" : "") +
                   ", not the AVR (83); pass the avr-gcc build (build/avr/bin/linemaster.elf)");
}

Mcu::Mcu(const std::string& elf_path) {
  check_avr_elf(elf_path);
  avr_global_logger_set(quiet_logger);
  elf_firmware_t fw;
  std::memset(&fw, 0, sizeof fw);
  if (elf_read_firmware(elf_path.c_str(), &fw) != 0) throw SimError(elf_path + ": simavr could not read this ELF");
  std::strcpy(fw.mmcu, "atmega328p");  // the firmware carries no simavr tag (see LICENSE)
  fw.frequency = kFrequencyHz;
  fw.vcc = fw.avcc = fw.aref = 5000;
  avr_ = avr_make_mcu_by_name(fw.mmcu);
  if (!avr_) throw SimError("libsimavr has no atmega328p core");
  avr_init(avr_);
  avr_->log = LOG_WARNING;
  avr_load_firmware(avr_, &fw);
  std::free(fw.flash);
  std::free(fw.eeprom);
  avr_->frequency = kFrequencyHz;
  avr_->vcc = avr_->avcc = avr_->aref = 5000;
  install_hooks();
}

Mcu::Mcu(Erased) {
  avr_global_logger_set(quiet_logger);
  avr_ = avr_make_mcu_by_name("atmega328p");
  if (!avr_) throw SimError("libsimavr has no atmega328p core");
  avr_init(avr_);  // flash 0xFF, reset vector 0, MCUSR = PORF
  avr_->log = LOG_WARNING;
  avr_->frequency = kFrequencyHz;
  avr_->vcc = avr_->avcc = avr_->aref = 5000;
  install_hooks();
}

void Mcu::install_hooks() {
  avr_->custom.data = this;
  avr_->sleep = [](avr_t* avr, avr_cycle_count_t how_long) { sleep_hook(avr, how_long); };

  reset_watch_ = new ResetWatch{};
  reset_watch_->mcu = this;
  reset_watch_->io.kind = "lmsim-reset-watch";
  reset_watch_->io.reset = [](avr_io_t* io) { reinterpret_cast<ResetWatch*>(io)->mcu->notify_reset(); };
  avr_register_io(avr_, &reset_watch_->io);
  relax_level_interrupts(avr_);
  last_reset_flags_ = avr_->data[kMcusr];
}

Mcu::~Mcu() {
  if (avr_) {
    avr_terminate(avr_);
    std::free(avr_);
  }
  delete reset_watch_;
}

void Mcu::sleep_hook(avr_t* avr, uint64_t how_long) {
  // Never wait for wall time: account the sleep and let simavr jump ahead.
  static_cast<Mcu*>(avr->custom.data)->sleep_cycles_ += how_long;
}

void Mcu::notify_reset() {
  ++resets_;
  // simavr has just cleared every cycle timer: parts re-arm theirs here. The
  // reset flags are final one cycle later (the watchdog sets WDRF after us).
  avr_cycle_timer_register(
      avr_, 1,
      [](avr_t* avr, avr_cycle_count_t, void* p) -> avr_cycle_count_t {
        static_cast<Mcu*>(p)->last_reset_flags_ = avr->data[kMcusr];
        relax_level_interrupts(avr);  // the extint module's own reset turned it back on
        return 0;
      },
      this);
  for (auto& f : reset_hooks_) f();
}

uint64_t Mcu::cycle() const { return avr_->cycle; }

namespace {

std::string pin_text(lm::pins::Pin p) { return std::string("P") + p.port + std::to_string(p.bit); }

}  // namespace

avr_irq_t* Mcu::pin_irq(lm::pins::Pin p) {
  if ((p.port != 'B' && p.port != 'C' && p.port != 'D') || p.bit > 7)
    throw SimError(pin_text(p) + ": the ATmega328P has no such pin");
  return avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(p.port), IOPORT_IRQ_PIN0 + p.bit);
}

avr_irq_t* Mcu::adc_irq(lm::pins::Pin p) {
  if (p.port != 'C' || p.bit > 7) throw SimError(pin_text(p) + ": not an analog input (A0..A7 are port C)");
  return avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + lm::pins::adc_channel(p));
}

avr_irq_t* Mcu::timer1_pwm_irq(lm::pins::Pin p) {
  if (!lm::pins::is_timer1_output(p)) throw SimError(pin_text(p) + ": not a Timer1 output (OC1A = PB1, OC1B = PB2)");
  return avr_io_getirq(avr_, AVR_IOCTL_TIMER_GETIRQ('1'), TIMER_IRQ_OUT_PWM0 + lm::pins::timer1_output(p));
}

void Mcu::run_until(uint64_t target) {
  while (avr_->cycle < target) {
    if (pending_) apply_pending();
    const int state = avr_run(avr_);
    if (state == cpu_Done || state == cpu_Crashed) break;
  }
}

bool Mcu::crashed() const { return avr_->state == cpu_Crashed || avr_->state == cpu_Done; }

void Mcu::reset_soon(uint8_t mcusr_flags) {
  pending_ = true;
  pending_reset_flags_ = mcusr_flags;
}

void Mcu::jump_soon(uint32_t byte_address) {
  pending_ = true;
  pending_jump_ = byte_address;
}

void Mcu::apply_pending() {
  pending_ = false;
  if (pending_reset_flags_) {
    avr_reset(avr_);
    avr_->data[kMcusr] |= pending_reset_flags_;
  } else if (pending_jump_ >= 0) {
    avr_->pc = static_cast<avr_flashaddr_t>(pending_jump_);
    if (avr_->state == cpu_Sleeping) avr_->state = cpu_Running;
  }
  pending_reset_flags_ = 0;
  pending_jump_ = -1;
}

void Mcu::external_reset() {
  avr_reset(avr_);
  avr_->data[kMcusr] |= kExtrf;
}

std::vector<uint8_t> Mcu::eeprom() const {
  std::vector<uint8_t> out(1024);
  avr_eeprom_desc_t d;
  d.ee = out.data();
  d.offset = 0;
  d.size = static_cast<uint16_t>(out.size());
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_GET, &d);
  return out;
}

void Mcu::set_eeprom(const std::vector<uint8_t>& bytes, uint16_t offset) {
  if (bytes.empty()) return;
  if (offset + bytes.size() > 1024) throw SimError("EEPROM image larger than the ATmega328P's 1024 bytes");
  std::vector<uint8_t> copy = bytes;
  avr_eeprom_desc_t d;
  d.ee = copy.data();
  d.offset = offset;
  d.size = static_cast<uint16_t>(copy.size());
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_SET, &d);
}

uint8_t Mcu::sram(uint16_t address) const { return avr_->data[address]; }
uint16_t Mcu::ram_end() const { return static_cast<uint16_t>(avr_->ramend); }

void Mcu::load_hex(const std::string& path) {
  const uint32_t flash_size = avr_->flashend + 1;
  const HexImage img = read_ihex(path, flash_size);
  for (const auto& c : img.chunks) std::memcpy(avr_->flash + c.address, c.bytes.data(), c.bytes.size());
  if (img.end() > avr_->codeend) avr_->codeend = img.end();
}

void Mcu::set_reset_vector(uint32_t byte_address) {
  avr_->reset_pc = byte_address;
  avr_->pc = byte_address;
}

}  // namespace lmsim
