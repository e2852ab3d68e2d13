// contract/telemetry.h: the header names one column per TelemetryColumn, in order.
#include "contract/telemetry.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> header_names() {
  std::vector<std::string> out;
  std::stringstream in(LM_TELEMETRY_HEADER);
  for (std::string name; std::getline(in, name, ',');) out.push_back(name);
  return out;
}

TEST(ContractTelemetry, OneDistinctNamePerColumn) {
  const std::vector<std::string> names = header_names();
  ASSERT_EQ(names.size(), lm::kTelemetryColumns);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
}

TEST(ContractTelemetry, ColumnsInHeaderOrder) {
  const struct {
    lm::TelemetryColumn c;
    const char* name;
  } cases[] = {{lm::TelemetryColumn::TMs, "t_ms"},       {lm::TelemetryColumn::RawL, "raw_l"},
               {lm::TelemetryColumn::FiltR, "filt_r"},   {lm::TelemetryColumn::EchoUs, "echo_us"},
               {lm::TelemetryColumn::DistMm, "dist_mm"}, {lm::TelemetryColumn::State, "state"},
               {lm::TelemetryColumn::Seen, "seen"},      {lm::TelemetryColumn::U, "u"},
               {lm::TelemetryColumn::PwmR, "pwm_r"},     {lm::TelemetryColumn::Dir, "dir"}};
  const std::vector<std::string> names = header_names();
  for (const auto& c : cases) EXPECT_EQ(names.at(static_cast<size_t>(c.c)), c.name);
}

}  // namespace
