// contract/params.h: one name per parameter, in Param order.
#include "contract/params.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>

namespace {

using lm::Param;

TEST(ContractParams, NamesOfSomeParameters) {
  const std::pair<Param, std::string> cases[] = {
      {Param::TickMs, "tick_ms"},         {Param::PingMs, "ping_ms"}, {Param::Kp, "kp"},
      {Param::ILimit, "i_limit"},         {Param::ObstacleMm, "obstacle_mm"}, {Param::TempC, "temp_c"},
      {Param::Spiral0Mm, "spiral0_mm"},   {Param::TrackMm, "track_mm"}, {Param::BlackR, "black_r"}};
  for (const auto& [param, name] : cases) EXPECT_EQ(lm::param_text(param), name);
}

TEST(ContractParams, FirstAndLastAndOutOfRange) {
  EXPECT_STREQ(lm::param_text(static_cast<Param>(0)), "tick_ms");
  EXPECT_STREQ(lm::param_text(static_cast<Param>(lm::kParamCount - 1)), "black_r");
  EXPECT_STREQ(lm::param_text(static_cast<Param>(lm::kParamCount)), "?");
  EXPECT_STREQ(lm::param_text(static_cast<Param>(255)), "?");
}

// What `set NAME VALUE` and the "# name=value" dump need: distinct, lower-case names.
TEST(ContractParams, EveryNameDistinctAndAWord) {
  std::set<std::string> seen;
  for (uint8_t i = 0; i < lm::kParamCount; ++i) {
    const std::string name = lm::param_text(static_cast<Param>(i));
    ASSERT_FALSE(name.empty()) << int(i);
    EXPECT_TRUE(seen.insert(name).second) << name << " twice";
    for (char c : name) EXPECT_TRUE((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_') << name;
  }
  EXPECT_EQ(seen.size(), lm::kParamCount);
}

}  // namespace
