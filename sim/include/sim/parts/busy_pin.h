// A watcher of the busy LED as a simavr part: one input line, which the board
// file (sim/src/board.cpp) wires to D13. The firmware holds the LED high while
// it works on a control tick; the part turns the line's edges into cycles of
// work per tick.
// A tick's work may come in several high pulses (the firmware sleeps while the
// ADC converts); pulses closer than kGapUs belong to the same tick.
//
//   lmsim::BusyPin busy(mcu);
//   mcu.run_for_us(5000000);
//   busy.stats().mean_cycles, busy.stats().max_cycles
#pragma once
#include <stdint.h>

struct avr_irq_t;

namespace lmsim {

class Mcu;

struct WorkStats {
  uint64_t ticks = 0;
  uint64_t total_cycles = 0;
  uint64_t max_cycles = 0;
  double mean_cycles() const { return ticks ? static_cast<double>(total_cycles) / ticks : 0.0; }
};

class BusyPin {
 public:
  // The part's IRQ: "<busy.led".
  enum Irq { Led = 0, kIrqCount };
  static constexpr uint32_t kGapUs = 3000;

  explicit BusyPin(Mcu& mcu);
  ~BusyPin();
  BusyPin(const BusyPin&) = delete;
  BusyPin& operator=(const BusyPin&) = delete;

  avr_irq_t* irq(Irq which = Led) const;
  WorkStats stats() const;  // completed ticks (the one in progress is not counted)
  void reset_stats();

 private:
  static void on_pin(avr_irq_t* irq, uint32_t value, void* self);

  Mcu& mcu_;
  avr_irq_t* irq_ = nullptr;
  bool high_ = false;
  uint64_t rise_ = 0;
  uint64_t last_fall_ = 0;
  uint64_t current_ = 0;  // cycles of the tick being assembled
  bool have_current_ = false;
  WorkStats stats_;
};

}  // namespace lmsim
