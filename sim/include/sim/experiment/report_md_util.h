// Pieces of docs/results.md (report_md.h): the document being written, number
// formatting, and the sections in report_md_tables.cpp. Internal to the report.
//
//   md::Doc d("results", true);
//   d << "mean " << md::fixed(0.652, 2) << " cm\n";      // "mean 0.65 cm"
//   d << md::mean_sd(r.tracking.at("tuned").pid.error_cm);  // "0.55 +- 0.09"
//   d.figure("error_time.png", "error over time");
#pragma once
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/experiment/results.h"

namespace lmsim::experiment::md {

class Doc {
 public:
  Doc(std::string figure_dir, bool figures) : dir_(std::move(figure_dir)), figures_(figures) {}
  template <class T>
  Doc& operator<<(const T& v) {
    out_ << v;
    return *this;
  }
  // A picture link (left out when the figures could not be drawn).
  void figure(const std::string& file, const std::string& caption);
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
  std::string dir_;
  bool figures_;
};

std::string fixed(double v, int decimals);
std::string num(double v);                               // as short as it reads: "0.4", "25", "0.255"
std::string words(double v);                             // a whole number up to ten in words: "five", else num(v)
std::string duration(double seconds);                    // "7 min 12 s"
std::string interval(const Interval& pair, int decimals);  // "[1.08, 1.28]"
std::string interval(double lo, double hi, int decimals);
std::string pct(double v, int decimals = 0);             // "12 %"
// From a summary: "0.65", "0.65 +- 0.09", "[0.62, 0.68]"; "-" when n = 0.
std::string mean(const Summary& s, int decimals = 2);
std::string mean_sd(const Summary& s, int decimals = 2);
std::string ci(const Summary& s, int decimals = 2);
std::string field(const Summary& s, double Summary::*member, int decimals = 2);  // field(s, &Summary::stddev)
int count(const Summary& s);      // its n
std::string p_value(double p);    // "< 1e-10", "0.003"

// A configuration's parameter dump as the firmware printed it (meta.firmware);
// throws SimError when the run recorded none for it.
const ParamDump& firmware(const ExperimentResults& r, const std::string& config);
// The paper's Table V speed at a base PWM (NaN when it has no such row).
double paper_speed_m_s(double pwm);
// How long the dump's avoidance manoeuvre takes on the robot it describes
// (stop_ms, the mm phases at avoid_pwm, the degree phases at turn_pwm, from
// its turn timing spin_ms/spin_fast_ms and track_mm as the firmware computes
// them, core/robot_model.h), in seconds.
double manoeuvre_s(const ParamDump& d);

std::string frac(const CourseGroup& g);  // "49/50": completed of the trials
std::string frac(int k, int n);

// The twin's row whose `key` is `value` (rows are matched to the paper's by value, not position), or null.
template <class Row, class Key>
const Row* row_with(const std::vector<Row>& rows, Key Row::*key, double value) {
  for (const Row& r : rows)
    if (r.*key == value) return &r;
  return nullptr;
}

// The configurations a section has, "paper" and "tuned" first.
template <class T>
std::vector<std::string> configs_of(const std::map<std::string, T>& section) {
  std::vector<std::string> out;
  for (const char* c : {"paper", "tuned"})
    if (section.count(c)) out.push_back(c);
  for (const auto& [name, v] : section)
    if (name != "paper" && name != "tuned") out.push_back(name);
  return out;
}

// A configuration's entry of a section, or null when it did not run.
template <class T>
const T* find(const std::map<std::string, T>& section, const std::string& config) {
  const auto it = section.find(config);
  return it == section.end() ? nullptr : &it->second;
}

// "a / b / c" of one column of a paper table.
template <class Rows, class Get>
std::string paper_list(const Rows& rows, Get get, int decimals) {
  std::string out;
  for (const auto& row : rows) out += (out.empty() ? "" : " / ") + fixed(get(row), decimals);
  return out;
}

// report_md_tables.cpp: the key figures, the differences, the ablations, the closing note
void summary(Doc& d, const ExperimentResults& r);
void differences_table(Doc& d, const ExperimentResults& r);
void ablation_section(Doc& d, const ExperimentResults& r);
void closing(Doc& d, const ExperimentResults& r);
// report_md_tracking.cpp: Table IV, the Fig., Table V
void tracking_section(Doc& d, const ExperimentResults& r);
void speed_section(Doc& d, const ExperimentResults& r);
// report_md_sonar.cpp: Tables VI and VII
void obstacle_section(Doc& d, const ExperimentResults& r);
void fsm_section(Doc& d, const ExperimentResults& r);
// report_md_power.cpp: Table VIII and the Ziegler-Nichols check
void power_section(Doc& d, const ExperimentResults& r);
void tune_section(Doc& d, const ExperimentResults& r);
// report_md_robustness.cpp: robots across the envelope, at every base PWM
void robustness_section(Doc& d, const ExperimentResults& r);

}  // namespace lmsim::experiment::md
