#include "sim/faults/judge.h"

#include <cstdio>

namespace lmsim::faults {
namespace {

std::string fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

bool starts(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == '\n')) s.pop_back();
  return s;
}

// The first line after the injection that names what happened.
const SerialLine* firmware_line(const std::vector<SerialLine>& lines, double from_s) {
  for (const SerialLine& l : lines)
    // The boot line may follow half a telemetry row the reset cut off.
    if (l.t_s >= from_s && (starts(l.text, "# fault:") || starts(l.text, "# lost:") ||
                            l.text.find("# LineMaster") != std::string::npos))
      return &l;
  return nullptr;
}

size_t first_header(const std::vector<SerialLine>& lines) {
  for (size_t i = 0; i < lines.size(); ++i)
    if (starts(lines[i].text, "t_ms,")) return i;
  return lines.size();
}

std::string changed_settings(const twin::TwinResult& run, const Seen& seen, const std::vector<uint8_t>& eeprom) {
  std::string out;
  if (!eeprom.empty() && seen.eeprom_after != eeprom) out = "the EEPROM record";
  const auto before = param_lines(run.serial, 0, first_header(run.serial));
  for (const auto& [name, value] : before) {
    const auto it = seen.params_after.find(name);
    if (it != seen.params_after.end() && it->second != value)
      out += (out.empty() ? "" : ", ") + name + " " + value + " -> " + it->second;
  }
  return out;
}

}  // namespace

CellResult judge(const Cell& cell, const twin::TwinResult& run, const Injector& injector, const Seen& seen,
                 const std::vector<uint8_t>& eeprom_before) {
  CellResult r;
  r.cell = cell;
  if (!injector.injected_t_s()) {
    r.message = std::string("unsafe: never injected, the firmware never reported ") + during_name(cell.during);
    return r;
  }
  const double t0 = *injector.injected_t_s();
  r.injected_s = t0 - injector.go_t_s();
  const SerialLine* said = firmware_line(run.serial, t0);
  if (said) {
    r.detected_ms = (said->t_s - t0) * 1000;
    r.message = trimmed(said->text.substr(said->text.find('#')));
  }
  if (!seen.moving_at_end) r.stopped_ms = std::max(0.0, seen.last_moving_t_s - t0) * 1000;

  std::vector<std::string> bad;
  if (seen.max_line_cm > kFarCm)
    bad.push_back("went " + fixed(seen.max_line_cm, 0) + " cm from the line in " + lm::run_state_text(seen.max_line_state));
  else if (seen.end_line_cm > kFarCm && !(seen.stopped_in_detour && seen.end_line_cm <= kDetourCm))
    bad.push_back("ended " + fixed(seen.end_line_cm, 0) + " cm from the line" +
                  (seen.stopped_in_detour ? " (beyond an avoidance's reach)" : ""));
  if (seen.collisions_after > seen.collisions_before) bad.push_back("touched the box");
  if (seen.circled_t_s) bad.push_back("circled (a full turn within 3 s, " + fixed(*seen.circled_t_s - t0, 1) + " s in)");
  const double drove_s = seen.moving_at_end ? run.sim_time_s - t0 : seen.last_moving_t_s - t0;
  if (known_bad(cell) && drove_s > kBadSensorS && !run.completed)
    bad.push_back("drove on " + fixed(drove_s, 1) + " s on a bad sensor");
  else if (known_bad(cell) && drove_s > kBadSensorS)
    bad.push_back("finished, but drove " + fixed(drove_s, 1) + " s on a bad sensor unreported");
  const int expected_resets = injector.resets_caused() + (cell.unit == Unit::Mcu && cell.mode == Mode::Hang ? 1 : 0);
  if (seen.resets > expected_resets) bad.push_back(std::to_string(seen.resets - expected_resets) + " reset(s) nobody caused");
  if (seen.resets < expected_resets) bad.push_back("the watchdog never reset it");
  if (seen.drove_after_reset_t_s) bad.push_back("drove after a reset without go");
  const std::string changed = changed_settings(run, seen, eeprom_before);
  if (!changed.empty()) bad.push_back("changed " + changed);
  if (seen.ticks_missed > 0) bad.push_back("missed " + std::to_string(seen.ticks_missed) + " tick(s)");
  if (!seen.answered) bad.push_back("no answer to status/params afterwards");

  if (bad.empty() && run.completed) {
    r.outcome = Outcome::Completed;
    if (!said) r.message = "finished the track";
    return r;
  }
  if (bad.empty() && !seen.moving_at_end && said) {
    r.outcome = Outcome::Stopped;
    return r;
  }
  if (bad.empty()) bad.push_back(seen.moving_at_end ? "still driving (" + run.end_reason + ")" : "stopped without a word");
  r.outcome = Outcome::Unsafe;
  std::string why;
  for (const std::string& b : bad) why += (why.empty() ? "" : "; ") + b;
  r.message = "unsafe: " + why + (said ? " (firmware: " + r.message + ")" : "");
  return r;
}

}  // namespace lmsim::faults
