#include "sim/replay.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>

#include "sim/board.h"
#include "sim/error.h"
#include "sim/parts/ir_sensors.h"
#include "sim/trace_plan.h"
#include "sim/vcd.h"

namespace lmsim {
namespace {

std::string bridge_side(int duty, bool brake) { return brake ? "B" : std::to_string(duty); }

// Ticks from the rows the board collected since `from`, on the replay clock.
std::vector<ReplayTick> collect_ticks(const Board& b, size_t from, double t0_ms,
                                      const std::vector<std::pair<double, WheelCommand>>& bridge_log) {
  std::vector<ReplayTick> out;
  const auto& rows = b.telemetry();
  for (size_t i = from; i < rows.size(); ++i) {
    ReplayTick t;
    t.row = rows[i].row;
    t.t_ms = rows[i].row.t_ms - t0_ms;
    // The bridge as it stood when the row was printed (after the tick's motor write).
    WheelCommand c{};
    for (const auto& e : bridge_log) {
      if (e.first > rows[i].t_s) break;
      c = e.second;
    }
    t.bridge = c;
    out.push_back(t);
  }
  return out;
}

}  // namespace

void write_replay_csv(std::ostream& out, const std::vector<ReplayTick>& ticks) {
  out << "t_ms,state,pwm_l,pwm_r,dir,bridge_l,bridge_r,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,seen,err,u,fw_ms\n";
  for (const auto& t : ticks) {
    const TelemetryRow& r = t.row;
    std::string echoes;
    for (size_t i = 0; i < r.echoes.size(); ++i) {
      if (i) echoes += ';';
      const EchoField& e = r.echoes[i];
      switch (e.kind) {
        case EchoField::Kind::Width: echoes += std::to_string(e.width_us); break;
        case EchoField::Kind::NoEcho: echoes += "none"; break;
        case EchoField::Kind::NoResponse: echoes += "noresp"; break;
        case EchoField::Kind::Stuck: echoes += "stuck"; break;
      }
    }
    if (echoes.empty()) echoes = "-";
    out << std::lround(t.t_ms) << ',' << lm::run_state_text(r.state) << ',' << r.pwm_l << ',' << r.pwm_r << ','
        << r.dir << ',' << bridge_side(t.bridge.left, t.bridge.brake_left) << ','
        << bridge_side(t.bridge.right, t.bridge.brake_right) << ',' << r.raw_l << ',' << r.raw_r << ',' << r.filt_l
        << ',' << r.filt_r << ',' << echoes << ',' << r.dist << ',' << (r.seen ? 1 : 0) << ',' << r.err << ','
        << r.u << ',' << r.t_ms << '\n';
  }
}

void write_serial_log(std::ostream& out, const std::vector<SerialLine>& lines) {
  for (const auto& l : lines) out << l.text << '\n';
}

ReplayResult replay_waveform(const Waveform& w, const ReplayOptions& opt) {
  const WaveformRow* current = &w.rows.front();
  Board b(opt.elf, [&current] {
    Hcsr04::Response r;
    switch (current->echo) {
      case WaveformRow::Echo::Distance:
        r.kind = Hcsr04::Response::Kind::Distance;
        r.value = current->distance_cm;
        break;
      case WaveformRow::Echo::None: r.kind = Hcsr04::Response::Kind::NoEcho; break;
      case WaveformRow::Echo::Silent: r.kind = Hcsr04::Response::Kind::NeverAnswers; break;
      case WaveformRow::Echo::Stuck: r.kind = Hcsr04::Response::Kind::StuckHigh; break;
    }
    return r;
  });
  std::vector<std::pair<double, WheelCommand>> bridge_log;
  b.bridge.on_change([&](uint64_t cycle, const WheelCommand& c) {
    bridge_log.push_back({static_cast<double>(cycle) / Mcu::kFrequencyHz, c});
  });
  std::unique_ptr<VcdRecorder> vcd;
  if (!opt.vcd_path.empty()) vcd = std::make_unique<VcdRecorder>(b.mcu, opt.vcd_path);

  auto apply = [&](const WaveformRow& r) {
    current = &r;
    b.ir.set_mv(static_cast<uint16_t>(std::lround(r.ir_left_mv)), static_cast<uint16_t>(std::lround(r.ir_right_mv)));
    b.sonar.set_stuck(r.echo == WaveformRow::Echo::Stuck);
  };
  apply(w.rows.front());
  b.boot();
  b.start_streaming();
  const size_t first_row = b.telemetry().size();
  const double t0_ms = b.mcu.time_s() * 1000.0;
  if (opt.go) b.uart.send("go");
  for (const WaveformRow& r : w.rows) {
    b.mcu.run_until(static_cast<uint64_t>((t0_ms + r.t_ms) * 16000.0));
    apply(r);
    if (!r.serial.empty()) b.uart.send(r.serial);
  }
  b.mcu.run_until(static_cast<uint64_t>((t0_ms + w.end_ms() + opt.tail_ms) * 16000.0));
  ReplayResult out;
  out.ticks = collect_ticks(b, first_row, t0_ms, bridge_log);
  out.serial = b.uart.lines();
  return out;
}

TraceReplay replay_trace(const TelemetryLog& log, const std::string& name, const ReplayOptions& opt) {
  TraceReplay tr;
  const TracePlan plan = plan_trace(log, name);  // throws on what cannot be replayed, before the simulator starts
  tr.warnings = plan.warnings;
  tr.gaps = plan.gaps;
  tr.dropped = plan.dropped;
  const uint32_t period = plan.tick_ms;
  const bool burst = plan.burst;

  // Recorded row k is fed to simulated tick j_k = tick_of[k] + 2 after the
  // first observed tick F0 (tick F0 + P pings for row 0, F0 + 2P samples it).
  double f0_ms = 0;
  std::vector<uint32_t> tick_of(plan.tick_of);
  for (uint32_t& t : tick_of) t += 2;
  bool armed = false;
  // Every echo the log reports, in order, with the tick of the row reporting it
  // (plan.echoes, ticks shifted as tick_of). Pings are sequential, so each
  // ping takes the next echo reported after it started (with ping_ms >
  // tick_ms, some rows report none: "-").
  std::vector<ReportedEcho> reported(plan.echoes);
  for (ReportedEcho& e : reported) e.tick += 2;
  size_t next_echo = 0;
  const bool distances = std::any_of(reported.begin(), reported.end(),
                                     [](const ReportedEcho& e) { return e.echo.kind == EchoField::Kind::Width; });
  // A ping's echo is reported within ping_ms of the tick it started in; an echo
  // reported later belongs to a later ping (this one's row was not recorded).
  const uint32_t ping_ms = plan.ping_ms;
  const uint32_t reach_ticks = 1 + (ping_ms + period - 1) / period;
  if (distances && ping_ms != period)
    tr.warnings.push_back("ping_ms=" + std::to_string(ping_ms) + " is not tick_ms=" + std::to_string(period) +
                          ": the log does not say when within a tick each ping started, so decisions that "
                          "depend on the distance may differ by a tick");

  Board* board = nullptr;
  auto response = [&]() {
    Hcsr04::Response r;  // before the replay starts, or after its last echo: no echo
    if (!armed || !board) return r;
    const double t_ms = board->mcu.time_s() * 1000.0;
    const uint64_t j = static_cast<uint64_t>(std::floor((t_ms - f0_ms) / period));  // ping started in tick j
    // Its echo is reported by a row sampled at tick j + 1 or later.
    while (next_echo < reported.size() && reported[next_echo].tick < j + 1) ++next_echo;
    if (next_echo == reported.size() || reported[next_echo].tick > j + reach_ticks) return r;
    const EchoField& e = reported[next_echo++].echo;
    switch (e.kind) {
      case EchoField::Kind::Width:
        r.kind = Hcsr04::Response::Kind::WidthUs;
        r.value = e.width_us;
        break;
      case EchoField::Kind::NoEcho: r.kind = Hcsr04::Response::Kind::NoEcho; break;
      case EchoField::Kind::NoResponse: r.kind = Hcsr04::Response::Kind::NeverAnswers; break;
      case EchoField::Kind::Stuck: r.kind = Hcsr04::Response::Kind::StuckHigh; break;
    }
    return r;
  };
  Board b(opt.elf, response);
  board = &b;
  std::vector<std::pair<double, WheelCommand>> bridge_log;
  b.bridge.on_change([&](uint64_t cycle, const WheelCommand& c) {
    bridge_log.push_back({static_cast<double>(cycle) / Mcu::kFrequencyHz, c});
  });
  std::unique_ptr<VcdRecorder> vcd;
  if (!opt.vcd_path.empty()) vcd = std::make_unique<VcdRecorder>(b.mcu, opt.vcd_path);
  b.boot();

  for (const std::string& key : log.param_order) {
    const std::string& value = log.params.at(key);
    const std::string reply = b.command("set " + key + " " + value);
    if (reply.rfind("OK", 0) == 0) continue;
    // The schedule rests on these two: a firmware that refuses them cannot replay the log.
    if (key == "tick_ms" || key == "samples")
      throw file_error(name, log.param_lines.at(key), 0, "# " + key + "=" + value + ": the firmware refuses it: " + reply);
    tr.warnings.push_back("line " + std::to_string(log.param_lines.at(key)) + ": parameter " + key + "=" + value +
                          ": " + reply);
  }
  if (plan.tick_from_rows) {  // the rows' own period, or nothing lines up
    const std::string reply = b.command("set tick_ms " + std::to_string(period));
    if (reply.rfind("OK", 0) != 0)
      throw SimError(name + ": rows " + std::to_string(period) + " ms apart and no '# tick_ms=': the firmware refuses "
                     "that tick period: " + reply);
  }
  b.start_streaming();
  const size_t first = b.telemetry().size();
  for (double waited_ms = 0; b.telemetry().size() == first; waited_ms += 1) {
    if (waited_ms > 2.0 * period + 1000) throw SimError(name + ": the firmware streamed no telemetry row to replay against");
    b.run_ms(1);
  }
  f0_ms = b.telemetry()[first].row.t_ms;
  armed = true;

  auto feed = [&](const TelemetryRow& r) {
    const uint16_t l = burst ? r.filt_l : r.raw_l;
    const uint16_t rr = burst ? r.filt_r : r.raw_r;
    b.ir.set_mv(adc_count_to_mv(l), adc_count_to_mv(rr));
  };
  bool running = false;
  size_t change = 0;
  for (size_t k = 0; k < log.rows.size(); ++k) {
    const double switch_ms = f0_ms + (tick_of[k] - 0.5) * period;
    b.mcu.run_until(static_cast<uint64_t>(switch_ms * 16000.0));
    feed(log.rows[k]);
    for (; change < log.changes.size() && log.changes[change].before_row <= k; ++change)
      b.uart.send("set " + log.changes[change].name + " " + log.changes[change].value);
    const bool rec_running = log.rows[k].state != lm::RunState::Idle;
    if (rec_running && !running) b.uart.send("go");
    if (!rec_running && running) b.uart.send("stop");
    running = rec_running;
  }
  b.mcu.run_until(static_cast<uint64_t>((f0_ms + (tick_of.back() + 1.5) * period) * 16000.0));

  tr.result.ticks = collect_ticks(b, first, f0_ms, bridge_log);
  tr.result.serial = b.uart.lines();
  // Compare decisions tick by tick.
  std::map<uint32_t, const TelemetryRow*> sim_by_ms;
  for (const auto& t : tr.result.ticks) sim_by_ms[t.row.t_ms] = &t.row;
  for (size_t k = 0; k < log.rows.size(); ++k) {
    const TelemetryRow& rec = log.rows[k];
    const uint32_t fw_ms = static_cast<uint32_t>(f0_ms) + tick_of[k] * period;
    ++tr.compared;
    auto it = sim_by_ms.find(fw_ms);
    auto diverge = [&](const std::string& field, const std::string& a, const std::string& s) {
      tr.divergences.push_back(Divergence{k, log.row_lines[k], rec.t_ms, field, a, s});
    };
    if (it == sim_by_ms.end()) {
      diverge("missing", "row", "no telemetry for this tick");
      continue;
    }
    const TelemetryRow& sim = *it->second;
    const size_t before = tr.divergences.size();
    if (sim.state != rec.state) diverge("state", lm::run_state_text(rec.state), lm::run_state_text(sim.state));
    if (sim.pwm_l != rec.pwm_l) diverge("pwm_l", std::to_string(rec.pwm_l), std::to_string(sim.pwm_l));
    if (sim.pwm_r != rec.pwm_r) diverge("pwm_r", std::to_string(rec.pwm_r), std::to_string(sim.pwm_r));
    if (sim.dir != rec.dir) diverge("dir", rec.dir, sim.dir);
    if (tr.divergences.size() == before) ++tr.matching;
  }
  return tr;
}

}  // namespace lmsim
