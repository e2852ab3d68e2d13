// Pieces of docs/results.md (report_md.h): the document being written, number
// formatting, and the sections in report_md_tables.cpp. Internal to the report.
//
//   md::Doc d("results", true);
//   d << "mean " << md::fixed(0.652, 2) << " cm\n";      // "mean 0.65 cm"
//   d.figure("error_time.png", "error over time");
#pragma once
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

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
std::string duration(double seconds);                    // "7 min 12 s"
std::string interval(const nlohmann::json& pair, int decimals);  // "[1.08, 1.28]"
// From a summary_json object: "0.65", "0.65 +- 0.09", "[0.62, 0.68]"; "-" when n = 0.
std::string mean(const nlohmann::json& s, int decimals = 2);
std::string mean_sd(const nlohmann::json& s, int decimals = 2);
std::string ci(const nlohmann::json& s, int decimals = 2);
std::string field(const nlohmann::json& s, const char* key, int decimals = 2);
int count(const nlohmann::json& s);  // its n, 0 when absent
std::string p_value(double p);       // "< 1e-10", "0.003"

// report_md_tables.cpp
void summary(Doc& d, const nlohmann::json& r);
void differences_table(Doc& d, const nlohmann::json& r);
void tracking_section(Doc& d, const nlohmann::json& r);
void speed_section(Doc& d, const nlohmann::json& r);
void obstacle_section(Doc& d, const nlohmann::json& r);
void fsm_section(Doc& d, const nlohmann::json& r);
void power_section(Doc& d, const nlohmann::json& r);
void tune_section(Doc& d, const nlohmann::json& r);
void ablation_section(Doc& d, const nlohmann::json& r);
void closing(Doc& d, const nlohmann::json& r);

}  // namespace lmsim::experiment::md
