// What the firmware printed during a trial, measured: its telemetry rows with
// the simulated time each arrived (columns by name, from the header it
// printed), the parameters it dumped when streaming started, every ping it
// reported with the distance the firmware itself made of it (dist_mm), and the
// state machine's events after `go`.
//
//   FirmwareLog log = parse_firmware_log(result.serial);
//   int threshold_mm = param_int(log, "obstacle_mm", 200);
//   std::vector<PingReading> p = pings(log, go_s, go_s + 2.0);
//   PingStats s = ping_stats(p, 20.0, threshold_mm / 10.0);   // box 20 cm away
//   FsmEvents e = fsm_events(result.states, log, go_s);        // e.avoid_s ...
#pragma once
#include <map>
#include <string>
#include <vector>

#include "sim/parts/uart_link.h"
#include "sim/telemetry_csv.h"
#include "sim/twin/twin.h"

namespace lmsim::experiment {

struct LoggedRow {
  double t_s;  // simulated time the row was printed
  TelemetryRow row;
};

struct FirmwareLog {
  std::map<std::string, std::string> params;  // "# name=value" lines
  std::vector<LoggedRow> rows;
};

FirmwareLog parse_firmware_log(const std::vector<SerialLine>& lines);
// The parameter as an integer (decimals dropped), or fallback if absent.
int param_int(const FirmwareLog& log, const std::string& name, int fallback);

// One ping result as the firmware reported it.
struct PingReading {
  double t_s;          // time of the row that carried it
  bool ranged;         // a distance came back (mm, or "<20": too close)
  double distance_cm;  // 0 unless ranged; too close reads as 0
};

// The pings carried by rows printed in (from_s, to_s], each with its own
// dist_mm entry. A row from an older firmware with one distance for several
// pings gives that distance to its last ping; the others count as not ranged.
std::vector<PingReading> pings(const FirmwareLog& log, double from_s, double to_s);

// A reading is correct within 2 cm or 10 % of the truth, whichever is larger.
bool reading_correct(double measured_cm, double truth_cm);

struct PingStats {
  int pings = 0;
  int ranged = 0;
  int correct = 0;             // ranged and correct (never, when truth_cm < 0)
  int near = 0;                // closer than the threshold: what the debounce counts
  int longest_correct_run = 0;
  double first_correct_t_s = -1;
  double first_near_t_s = -1;
};
// truth_cm < 0: nothing in front of the sonar.
PingStats ping_stats(const std::vector<PingReading>& p, double truth_cm, double threshold_cm);

// The state machine's events in seconds after go; -1 = did not happen.
struct FsmEvents {
  double detect_s = -1;     // DETECT entry (the one that led to the first AVOID, if any)
  double avoid_s = -1;      // first AVOID entry: the brake command
  double reverse_s = -1;    // first row of that AVOID driving both wheels backwards
  double recover_s = -1;    // first RECOVER entry after it
  double reacquire_s = -1;  // first FOLLOW entry after that RECOVER
  bool reacquired_via_search = false;  // ...with a SEARCH between them (the spiral ran out)
  double search_s = -1;     // first SEARCH entry
  double found_s = -1;      // first FOLLOW entry after that SEARCH
  int detect_entries = 0;
  int avoid_entries = 0;    // AVOID entered more than once: the manoeuvre looped
};
FsmEvents fsm_events(const std::vector<twin::StateChange>& states, const FirmwareLog& log, double go_t_s);

}  // namespace lmsim::experiment
