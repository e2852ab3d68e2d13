// What a twin run reports: the JSON object (`lmsim run --json`), the summary
// table, and the files `--out DIR` writes:
//   summary.json     the JSON object
//   telemetry.log    everything the firmware printed: a recorded trace that
//                    `lmsim replay` accepts
//   path.csv         camera frames (t_s, x_cm, y_cm, heading_rad, s_cm, lateral_cm, state)
//   track_line.csv, obstacles.csv   the track's geometry for the pictures
//   path.png, error.png   drawn by sim/plot/plot_run.py (python3-matplotlib)
#pragma once
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "sim/twin/twin.h"

namespace lmsim::twin {

nlohmann::json twin_json(const TwinResult& r);
void print_twin_table(std::ostream& out, const TwinResult& r);
// Writes the files; returns false (after saying why on stderr) if only the
// pictures could not be drawn.
bool write_twin_outputs(const std::string& dir, const TwinResult& r, const std::string& track);

// The Python interpreter with matplotlib (Debian's /usr/bin/python3 first).
std::string plot_python();
// Runs sim/plot/<script> with arguments; false on failure.
bool run_plot_script(const std::string& script, const std::string& args);

}  // namespace lmsim::twin
