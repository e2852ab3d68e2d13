// TrialSpec and TrialRecord to and from JSON: how trials cross the pipe from
// a worker process, and how results.json keeps them. Every field round-trips
// (doubles exactly: nlohmann::json prints the shortest exact form).
//
//   nlohmann::json j = lmsim::experiment::record_to_json(r);
//   lmsim::experiment::TrialRecord back = lmsim::experiment::record_from_json(j);
#pragma once
#include <nlohmann/json.hpp>

#include "sim/experiment/trial.h"

namespace lmsim::experiment {

nlohmann::json spec_to_json(const TrialSpec& s);
TrialSpec spec_from_json(const nlohmann::json& j);

nlohmann::json record_to_json(const TrialRecord& r);
// Throws nlohmann::json::exception on a malformed object.
TrialRecord record_from_json(const nlohmann::json& j);

// A saved calibration (the EEPROM as hex); from_json throws nlohmann::json::exception.
nlohmann::json calibrated_to_json(const twin::Calibrated& c);
twin::Calibrated calibrated_from_json(const nlohmann::json& j);

}  // namespace lmsim::experiment
