// Puts one fault of the matrix (cell.h) into a twin run: from the moment the
// cell names (a few seconds after `go` in FOLLOW, or when the telemetry first
// reports AVOID) every physics step and every ping goes through it.
//
//   IR        off: the rail (5000 mV); stuck: the value at injection; garbage:
//             uniform 0..5000 mV, new for every ADC conversion; intermittent: the
//             rail for 50-500 ms every 0.2-1.5 s; wrong: + half the sensor's
//             white/black contrast
//   sonar     off: never answers; stuck: ECHO held high; wrong: always 8 cm;
//             intermittent: no answer for 50-500 ms every 0.2-1.5 s; slow: each
//             ping answers with what the ping of 300 ms before saw (a late echo)
//   motor     stalled: the wheel blocked; weak: half the drive; slip: 30 % of the
//             drive reaches the floor for 50-500 ms every 0.2-1.5 s
//   battery   sag: 8.4 V falling 0.6 V/s (the drive scaled by (V - 2 V) / 6.4 V)
//             until 4.2 V, where the 5 V rail falls below the brown-out level:
//             reset (BORF), and the unloaded pack recovers to 6.5 V; brownout: a
//             brown-out reset at once
//   MCU       hang: the PC jumps into the firmware's exit loop (interrupts still
//             on; only the watchdog gets it out); reset: the reset pin (EXTRF)
//             0-1.5 s after the moment
//   serial    flood: random bytes at the line rate (115200) for 3 s
//
//   lmsim::faults::Injector inj(cell, seed, hang_address);
//   opt.hooks.step = [&](lmsim::Board& b, lmsim::twin::WorldStep& s) { inj.step(b, s); };
//   opt.hooks.drive = [&](lmsim::WheelCommand& c) { inj.drive(c); };
//   opt.hooks.ping = [&](lmsim::Hcsr04::Response& r) { inj.ping(r); };
#pragma once
#include <stdint.h>

#include <deque>
#include <optional>
#include <random>
#include <utility>

#include "sim/faults/cell.h"
#include "sim/twin/twin.h"

struct avr_irq_t;

namespace lmsim::faults {

constexpr double kFollowInjectS = 3;   // FOLLOW cells: this long after `go`
constexpr double kFloodS = 3;
constexpr double kSlowPingS = 0.3;
constexpr double kWrongSonarCm = 8;

class Injector {
 public:
  Injector(const Cell& c, uint32_t seed, uint32_t hang_byte_address);
  ~Injector();
  Injector(const Injector&) = delete;
  Injector& operator=(const Injector&) = delete;

  void step(Board& b, twin::WorldStep& s);
  void drive(WheelCommand& c);  // motor and battery faults
  void ping(Hcsr04::Response& r);
  void detach();  // before the board goes (the twin's end hook): unhooks the ADC

  std::optional<double> injected_t_s() const { return injected_; }  // simulated time
  double go_t_s() const { return go_t_s_; }
  int resets_caused() const { return resets_caused_; }

 private:
  // 50-500 ms long, 0.2-1.5 s apart: on from the injection's first gap.
  struct Bursts {
    double start_s = -1, end_s = -1;
    bool on(double t_s, std::mt19937& rng);
  };
  bool due(const twin::WorldStep& s);
  void begin(Board& b, twin::WorldStep& s);
  void apply(Board& b, twin::WorldStep& s);
  void apply_ir(twin::WorldStep& s, int side);
  void sag(Board& b, const twin::WorldStep& s);
  static void on_conversion(avr_irq_t* irq, uint32_t value, void* self);

  Cell cell_;
  std::mt19937 rng_;
  uint32_t hang_address_;
  double go_t_s_ = -1;
  double due_s_ = -1;  // the reset cell's moment, drawn once
  std::optional<double> injected_;
  double t_s_ = 0;     // the latest step's time
  uint16_t held_mv_ = 0;
  double battery_v_ = 8.4;
  bool browned_out_ = false;
  int resets_caused_ = 0;
  Bursts bursts_;
  std::deque<std::pair<double, Hcsr04::Response>> pings_;  // for slow: what each ping saw
  Board* board_ = nullptr;  // while garbage is wired to the ADC
  avr_irq_t* trigger_ = nullptr;
};

}  // namespace lmsim::faults
