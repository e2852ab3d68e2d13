// sim/src/parts/l298n.cpp: the bridge on its own IRQ lines, no MCU pin
// involved. The truth table is docs/wiring.md's ("L298N, as hal/src/motors.cpp
// drives it"), per side.
#include "sim/parts/l298n.h"

#include <gtest/gtest.h>

#include <vector>

#include "sim/mcu.h"

extern "C" {
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace {

using lmsim::L298n;
using lmsim::WheelCommand;

class L298nTest : public ::testing::Test {
 protected:
  L298nTest() : mcu(lmsim::Mcu::Erased{}), bridge(mcu) {
    bridge.on_change([this](uint64_t, const WheelCommand& c) { changes.push_back(c); });
  }
  void set(L298n::Irq line, uint32_t value) { avr_raise_irq(bridge.irq(line), value); }

  lmsim::Mcu mcu;
  L298n bridge;
  std::vector<WheelCommand> changes;
};

TEST_F(L298nTest, EachSideFollowsTheTruthTable) {
  struct Case {
    int in_a, in_b, duty;
    int pwm;      // signed duty the side drives
    bool brake;
  };
  const Case cases[] = {
      {1, 0, 150, 150, false},   // forward
      {0, 1, 150, -150, false},  // reverse
      {0, 0, 0, 0, false},       // coast: enable low
      {1, 0, 0, 0, false},       // coast whatever the inputs
      {0, 0, 255, 0, true},      // brake: enable high, inputs equal
      {1, 1, 255, 0, true},
  };
  for (const Case& c : cases) {
    set(L298n::In1, c.in_a);
    set(L298n::In2, c.in_b);
    set(L298n::EnA, c.duty);
    set(L298n::In3, c.in_a);
    set(L298n::In4, c.in_b);
    set(L298n::EnB, c.duty);
    EXPECT_EQ(bridge.command(), (WheelCommand{c.pwm, c.pwm, c.brake, c.brake}))
        << c.in_a << c.in_b << " duty " << c.duty;
  }
}

TEST_F(L298nTest, SidesAreIndependentAndDutyIsClampedTo255) {
  set(L298n::In1, 1);
  set(L298n::EnA, 300);
  set(L298n::In4, 1);
  set(L298n::EnB, 40);
  EXPECT_EQ(bridge.inputs(), 0b1001);
  EXPECT_EQ(bridge.duty_left(), 255);
  EXPECT_EQ(bridge.command(), (WheelCommand{255, -40, false, false}));
}

TEST_F(L298nTest, ReportsChangesOnlyAndLetsGoAtReset) {
  set(L298n::In1, 1);
  set(L298n::EnA, 100);
  set(L298n::EnA, 100);  // the same command again: no change
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes.back(), (WheelCommand{100, 0, false, false}));
  mcu.external_reset();  // every MCU output floats low
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes.back(), WheelCommand{});
  EXPECT_EQ(bridge.inputs(), 0);
}

}  // namespace
