// Ziegler-Nichols' test on a trace: is the lateral error a sustained
// oscillation (neither decaying nor growing, with a regular period), and what
// are its period and amplitude? Crossings of the mean are found with a
// hysteresis band so sensor noise cannot add cycles; a cycle runs from one
// upward crossing to the next.
//
//   lmsim::experiment::Oscillation o = lmsim::experiment::analyze_oscillation(t_s, lateral_cm);
//   if (o.verdict == lmsim::experiment::Verdict::Sustained) use(o.period_s, o.amplitude_cm);
#pragma once
#include <vector>

namespace lmsim::experiment {

enum class Verdict { TooFew, Irregular, Decaying, Sustained, Growing };
const char* verdict_name(Verdict v);

struct OscillationCriteria {
  double hysteresis_cm = 0.15;    // a crossing must pass mean -+ this
  int min_cycles = 4;
  double min_amplitude_cm = 0.2;  // half peak-to-peak; smaller is noise, not oscillation
  double max_period_cv = 0.3;     // SD / mean of the periods
  double min_trend = 0.7;         // amplitude of the last third of the cycles / the first third
  double max_trend = 1.5;
};

struct Oscillation {
  Verdict verdict = Verdict::TooFew;
  int cycles = 0;
  double period_s = 0;      // mean period
  double period_cv = 0;
  double amplitude_cm = 0;  // mean half peak-to-peak per cycle
  double trend = 0;         // amplitude ratio, last third / first third
};

// t_s increasing; e_cm the same length.
Oscillation analyze_oscillation(const std::vector<double>& t_s, const std::vector<double>& e_cm,
                                const OscillationCriteria& c = {});

}  // namespace lmsim::experiment
