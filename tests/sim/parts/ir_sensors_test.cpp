// sim/src/parts/ir_sensors.cpp: the two analog outputs, in millivolts, and
// the count-to-millivolt helper replays use.
#include "sim/parts/ir_sensors.h"

#include <gtest/gtest.h>

#include "sim/mcu.h"

extern "C" {
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace {

TEST(IrSensors, OutputsCarryMillivoltsClampedTo5V) {
  lmsim::Mcu mcu{lmsim::Mcu::Erased{}};
  lmsim::IrSensors ir(mcu);
  ir.set_mv(700, 3900);
  EXPECT_EQ(ir.irq(lmsim::IrSensors::Left)->value, 700u);
  EXPECT_EQ(ir.irq(lmsim::IrSensors::Right)->value, 3900u);
  ir.set_mv(6000, 0);
  EXPECT_EQ(ir.left_mv(), 5000);
  EXPECT_EQ(ir.irq(lmsim::IrSensors::Left)->value, 5000u);
  EXPECT_EQ(ir.right_mv(), 0);
}

// simavr converts count = mv * 1023 / 5000, truncated: every count comes back.
TEST(IrSensors, CountToMillivoltsRoundTripsEveryCount) {
  for (uint16_t count = 0; count <= 1023; ++count) {
    const uint16_t mv = lmsim::adc_count_to_mv(count);
    ASSERT_LE(mv, 5000);
    EXPECT_EQ(static_cast<uint32_t>(mv) * 1023 / 5000, count) << count;
  }
}

}  // namespace
