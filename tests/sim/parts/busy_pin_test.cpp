// sim/src/parts/busy_pin.cpp: busy pulses on its input line become cycles of
// work per tick; pulses closer than kGapUs belong to one tick.
#include "sim/parts/busy_pin.h"

#include <gtest/gtest.h>

#include "../spin_chip.h"

extern "C" {
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace {

using lmsim::BusyPin;
using lmsim::Mcu;

class BusyPinTest : public ::testing::Test {
 protected:
  BusyPinTest() : mcu(Mcu::Erased{}), busy(mcu) { lmsim::test::load_program(mcu, lmsim::test::kSpin); }
  // High for high_us, then low for low_us.
  void pulse(uint64_t high_us, uint64_t low_us) {
    avr_raise_irq(busy.irq(), 1);
    mcu.run_for_us(high_us);
    avr_raise_irq(busy.irq(), 0);
    mcu.run_for_us(low_us);
  }

  Mcu mcu;
  BusyPin busy;
};

TEST_F(BusyPinTest, PulsesCloserThanTheGapAreOneTick) {
  pulse(100, 500);                  // tick 1: 100 + 200 us of work, 500 us apart
  pulse(200, BusyPin::kGapUs + 1000);
  pulse(50, BusyPin::kGapUs + 1000);  // tick 2: 50 us
  pulse(10, 0);                     // starts tick 3, which completes tick 2
  const lmsim::WorkStats s = busy.stats();
  EXPECT_EQ(s.ticks, 2u);
  EXPECT_EQ(s.total_cycles, Mcu::us_to_cycles(350));
  EXPECT_EQ(s.max_cycles, Mcu::us_to_cycles(300));
  EXPECT_DOUBLE_EQ(s.mean_cycles(), Mcu::us_to_cycles(175));
  busy.reset_stats();
  EXPECT_EQ(busy.stats().ticks, 0u);
}

}  // namespace
