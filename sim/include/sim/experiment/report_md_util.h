// Pieces of docs/results.md (report_md.h): the document being written, number
// formatting, and the sections in report_md_tables.cpp. Internal to the report.
//
//   md::Doc d("results", true);
//   d << "mean " << md::fixed(0.652, 2) << " cm\n";      // "mean 0.65 cm"
//   d << md::mean_sd(r.tracking.at("tuned").pid.error_cm);  // "0.55 +- 0.09"
//   d.figure("error_time.png", "error over time");
#pragma once
#include <sstream>
#include <string>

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
// How far a phase of `ms_name` at the dump's avoidance PWM carries the robot at that speed: "10 cm".
std::string phase_cm(const ParamDump& d, const char* ms_name);

// report_md_tables.cpp
void summary(Doc& d, const ExperimentResults& r);
void differences_table(Doc& d, const ExperimentResults& r);
void tracking_section(Doc& d, const ExperimentResults& r);
void speed_section(Doc& d, const ExperimentResults& r);
void obstacle_section(Doc& d, const ExperimentResults& r);
void fsm_section(Doc& d, const ExperimentResults& r);
void power_section(Doc& d, const ExperimentResults& r);
void tune_section(Doc& d, const ExperimentResults& r);
void ablation_section(Doc& d, const ExperimentResults& r);
void closing(Doc& d, const ExperimentResults& r);

}  // namespace lmsim::experiment::md
