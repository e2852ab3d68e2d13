// Hand-made pieces of results.json shared by the report tests: a summary as
// stats.cpp writes it, and a tuning run (lmsim tune) with or without a
// sustained oscillation.
#pragma once
#include <nlohmann/json.hpp>

namespace lmsim::experiment::test {

inline nlohmann::json summary(int n, double mean, double sd, double lo, double hi, double ci_lo, double ci_hi) {
  return {{"n", n}, {"mean", mean}, {"sd", sd}, {"min", lo}, {"max", hi}, {"ci95", {ci_lo, ci_hi}}};
}

inline nlohmann::json tune_results(bool found) {
  using nlohmann::json;
  const json course = {{"trials", 10}, {"completed", 0}, {"error_cm", summary(10, 2.186, 0.3, 1.8, 2.6, 2.0, 2.4)}};
  return {{"config", "tuned"},
          {"base_pwm", 150},
          {"straight_cm", 1000.0},
          {"seeds", 3},
          {"skip_s", 4.0},
          {"points",
           {{{"kp", 4.8}, {"seeds", 3}, {"on_line", 0}, {"verdict", "lost the line"}, {"period_s", 0.0},
             {"amplitude_cm", 0.0}, {"error_mean_cm", 0.0}},
            {{"kp", 19.03}, {"seeds", 3}, {"on_line", 3}, {"verdict", "sustained"}, {"period_s", 1.789},
             {"amplitude_cm", 1.804}, {"error_mean_cm", 1.181}}}},
          {"found", found},
          {"ku_first", 19.03},
          {"tu_first_s", 1.789},
          {"ku_edge", 215.27},
          {"tu_edge_s", 0.5712},
          {"edge_reason", "at Kp 256.0: lost the line"},
          {"gains",
           {{{"name", "zn-first"}, {"source", "ZN first"}, {"kp", 11.418}, {"ki", 12.74}, {"kd", 2.5489}, {"course", course}},
            {{"name", "zn-edge"}, {"source", "ZN edge"}, {"kp", 129.16}, {"ki", 453.3}, {"kd", 9.2041}},
            {{"name", "shipped"}, {"source", "shipped"}, {"kp", 100.0}, {"ki", 10.0}, {"kd", 10.0}}}}};
}

}  // namespace lmsim::experiment::test
