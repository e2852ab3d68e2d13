#include "core/onoff.h"

#include <gtest/gtest.h>

namespace {

TEST(OnOff, SignTable) {
  lm::OnOff c;
  c.configure(60);
  struct Case { int16_t e, u; };
  const Case cases[] = {{500, 60}, {1, 60}, {0, 0}, {-1, -60}, {-500, -60}};
  for (const auto& k : cases) EXPECT_EQ(c.step(k.e), k.u) << k.e;
}

TEST(OnOff, ResetChangesNothing) {
  lm::OnOff c;
  c.configure(90);
  c.reset(500);
  EXPECT_EQ(c.step(500), 90);
}

}  // namespace
