// sim/src/parts/button.cpp: the level on its output line, and the drive again
// after a reset (the other level first, so a pin that filters repeats takes it).
#include "sim/parts/button.h"

#include <gtest/gtest.h>

#include <vector>

#include "sim/mcu.h"

extern "C" {
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace {

void record(avr_irq_t*, uint32_t value, void* levels) { static_cast<std::vector<uint32_t>*>(levels)->push_back(value); }

TEST(Button, ReleasedIsOnePressedIsZero) {
  lmsim::Mcu mcu{lmsim::Mcu::Erased{}};
  lmsim::Button button(mcu);
  EXPECT_FALSE(button.down());
  EXPECT_EQ(button.irq()->value, 1u);
  button.set_down(true);
  EXPECT_EQ(button.irq()->value, 0u);
  button.set_down(false);
  EXPECT_EQ(button.irq()->value, 1u);
}

TEST(Button, DrivesItsLevelAgainAfterAReset) {
  lmsim::Mcu mcu{lmsim::Mcu::Erased{}};
  lmsim::Button button(mcu);
  std::vector<uint32_t> levels;
  avr_irq_register_notify(button.irq(), &record, &levels);
  mcu.external_reset();
  EXPECT_EQ(levels, (std::vector<uint32_t>{0, 1}));  // released
  button.set_down(true);
  levels.clear();
  mcu.external_reset();
  EXPECT_EQ(levels, (std::vector<uint32_t>{1, 0}));  // pressed
}

}  // namespace
