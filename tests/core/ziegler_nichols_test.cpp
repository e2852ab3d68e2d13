#include "core/ziegler_nichols.h"

#include <gtest/gtest.h>

namespace {

TEST(ZieglerNichols, PaperValues) {
  const lm::PidGains g = lm::ziegler_nichols_classic(lm::kPaperKuMilli, lm::kPaperTuMs);
  EXPECT_EQ(g.kp_milli, 5100);   // 0.6 * 8.5
  EXPECT_EQ(g.ki_milli, 25500);  // 1.2 * 8.5 / 0.4
  EXPECT_EQ(g.kd_milli, 255);    // 0.075 * 8.5 * 0.4
  EXPECT_EQ(g.kp_milli, lm::kPaperZnGains.kp_milli);
  EXPECT_EQ(g.ki_milli, lm::kPaperZnGains.ki_milli);
  EXPECT_EQ(g.kd_milli, lm::kPaperZnGains.kd_milli);
}

TEST(ZieglerNichols, RuleTable) {
  struct Case { int32_t ku, tu; lm::PidGains g; };
  const Case cases[] = {
      {1000, 1000, {600, 1200, 75}},
      {10000, 500, {6000, 24000, 375}},
      {400000, 600, {240000, 800000, 18000}},
      {8500, 350, {5100, 29143, 223}},
  };
  for (const auto& c : cases) {
    const lm::PidGains g = lm::ziegler_nichols_classic(c.ku, c.tu);
    EXPECT_EQ(g.kp_milli, c.g.kp_milli) << c.ku << "," << c.tu;
    EXPECT_EQ(g.ki_milli, c.g.ki_milli) << c.ku << "," << c.tu;
    EXPECT_EQ(g.kd_milli, c.g.kd_milli) << c.ku << "," << c.tu;
  }
}

TEST(ZieglerNichols, ExtremesDoNotOverflow) {
  const lm::PidGains g = lm::ziegler_nichols_classic(1000000, 10000);
  EXPECT_EQ(g.kp_milli, 600000);
  EXPECT_EQ(g.ki_milli, 120000);
  EXPECT_EQ(g.kd_milli, 750000);
  const lm::PidGains z = lm::ziegler_nichols_classic(-5, 0);  // clamped to 1, 1
  EXPECT_GE(z.kp_milli, 0);
}

TEST(ZieglerNichols, FineTunedDefaultsAreThePapers) {
  EXPECT_EQ(lm::kPaperFineTunedGains.kp_milli, 4800);
  EXPECT_EQ(lm::kPaperFineTunedGains.ki_milli, 22000);
  EXPECT_EQ(lm::kPaperFineTunedGains.kd_milli, 180);
}

}  // namespace
