// The two TCRT5000 modules as a simavr part: two analog output lines carrying
// millivolts (left, right), which the board file (sim/src/board.cpp) wires to
// the ADC inputs of A0 and A1. simavr's ADC keeps the last millivolts raised
// on each input and converts them whenever the firmware asks (vcc = avcc =
// aref = 5000 mV), so a new level holds until the next set_mv().
// With ADC noise on, every conversion sees the level moved by 0, +5 or -5 mV
// in turn (one LSB either way, as a real ATmega328P's ADC reads a steady
// input), so a held level is never perfectly flat, while the 5-sample median
// of each tick stays exactly the level's count. The twin has noise of its own
// and replays feed recorded counts: they leave it off.
//
//   lmsim::IrSensors ir(mcu);
//   ir.set_mv(700, 3900);   // left on white, right on black
//   ir.set_adc_noise(true); // for a bench: 142..144 counts at 700 mV
#pragma once
#include <stdint.h>

struct avr_irq_t;

namespace lmsim {

class Mcu;

class IrSensors {
 public:
  // The part's IRQs: "16>tcrt5000.left_mv", "16>tcrt5000.right_mv".
  enum Irq { Left = 0, Right, kIrqCount };

  explicit IrSensors(Mcu& mcu);
  ~IrSensors();
  IrSensors(const IrSensors&) = delete;
  IrSensors& operator=(const IrSensors&) = delete;

  avr_irq_t* irq(Irq which) const;
  void set_mv(uint16_t left_mv, uint16_t right_mv);  // clamped to 5000
  uint16_t left_mv() const { return mv_[Left]; }
  uint16_t right_mv() const { return mv_[Right]; }
  void set_adc_noise(bool on);

 private:
  static void on_conversion(avr_irq_t* irq, uint32_t value, void* self);
  void raise();

  Mcu& mcu_;
  avr_irq_t* irq_ = nullptr;
  uint16_t mv_[kIrqCount] = {0, 0};
  bool noise_ = false;
  bool hooked_ = false;
  uint8_t step_ = 0;
};

// Millivolts for an ADC count at 5 V that the ADC turns back into exactly that
// count (simavr: count = mv * 1023 / 5000, truncated).
uint16_t adc_count_to_mv(uint16_t count);

}  // namespace lmsim
