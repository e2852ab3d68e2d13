// The HC-SR04 as a simavr part: an input line TRIG and an output line ECHO,
// wired to the MCU by the board file (sim/src/board.cpp). A TRIG pulse of at
// least 10 us starts a ping; ECHO rises after the module's burst delay
// (kEchoDelayUs) and stays high for the round trip 2 d / v(T), or for
// kNoEchoUs when nothing answers. Triggers while ECHO is high are ignored, as
// by the module.
// Fault modes: NeverAnswers (ECHO never rises), StuckHigh (ECHO rises and never
// falls, like clones that need a power cycle); false echoes at a given rate.
//
//   lmsim::Hcsr04 sonar(mcu, [&] { return std::optional<double>(35.0); });  // 35 cm
//   sonar.irq(lmsim::Hcsr04::Echo);   // the board wires it to ECHO's pin
//   sonar.set_fault(lmsim::Hcsr04::Fault::StuckHigh);
#pragma once
#include <stdint.h>

#include <functional>
#include <optional>
#include <random>

struct avr_irq_t;

namespace lmsim {

class Mcu;

class Hcsr04 {
 public:
  // The part's IRQs: "<hcsr04.trig", ">hcsr04.echo".
  enum Irq { Trig = 0, Echo, kIrqCount };
  enum class Fault { None, NeverAnswers, StuckHigh };
  using DistanceFn = std::function<std::optional<double>()>;  // cm to the target, or none

  // What one ping gets back. Distance: the part computes the width from v(T).
  struct Response {
    enum class Kind { Distance, WidthUs, NoEcho, NeverAnswers, StuckHigh } kind = Kind::NoEcho;
    double value = 0;  // cm for Distance, us for WidthUs
  };
  using ResponseFn = std::function<Response()>;

  static constexpr uint32_t kEchoDelayUs = 450;
  static constexpr uint32_t kNoEchoUs = 38000;
  static constexpr uint32_t kMinTriggerUs = 10;

  Hcsr04(Mcu& mcu, DistanceFn distance_cm);
  Hcsr04(Mcu& mcu, ResponseFn response);
  ~Hcsr04();
  Hcsr04(const Hcsr04&) = delete;
  Hcsr04& operator=(const Hcsr04&) = delete;

  avr_irq_t* irq(Irq which) const;
  void set_fault(Fault f) { fault_ = f; }
  // Holds ECHO high now (true), or releases a stuck line (false).
  void set_stuck(bool stuck);
  void set_temperature_c(double t) { temperature_c_ = t; }
  // Each ping answers with a random distance in [2, 400) cm with this probability.
  void set_false_echo_rate(double p, uint32_t seed) {
    false_rate_ = p;
    rng_.seed(seed);
  }

  uint64_t pings() const { return pings_; }
  bool echo_high() const { return echo_high_; }
  double last_distance_cm() const { return last_distance_cm_; }  // < 0: none
  uint32_t last_width_us() const { return width_us_; }
  static double speed_of_sound_m_s(double temperature_c);

 private:
  static void on_trig(avr_irq_t* irq, uint32_t value, void* self);
  void start_echo();
  void set_echo(bool high);

  Mcu& mcu_;
  ResponseFn response_;
  avr_irq_t* irq_ = nullptr;
  Fault fault_ = Fault::None;
  double temperature_c_ = 20.0;
  double false_rate_ = 0.0;
  std::mt19937 rng_{1};
  uint64_t trig_rise_cycle_ = 0;
  bool trig_high_ = false;
  bool echo_high_ = false;
  bool busy_ = false;
  uint32_t width_us_ = 0;
  uint64_t pings_ = 0;
  double last_distance_cm_ = -1;
};

}  // namespace lmsim
