// `cal white` and `cal black` (cal_session.h): the samples of each tick, the
// verdict, the line it prints and the LED.
#include "cal_session.h"

#include <gtest/gtest.h>

#include <string>

#include "app_fixture.h"

namespace {

class CalSessionTest : public lm_test::AppFixture {};

TEST_F(CalSessionTest, VerifiedAndApplied) {
  boot();
  EXPECT_EQ(cmd("cal white"), "");  // reply when the samples are in
  EXPECT_EQ(ticks(10, 120, 130), "OK cal white l=120 sd=0.6 r=130 sd=0.6\r\n");  // the fixture's +-1 LSB
  cmd("cal black");
  EXPECT_EQ(ticks(10, 820, 790), "OK cal verified l=120/820/470 r=130/790/460 (save to keep)\r\n");
  EXPECT_EQ(lm::threshold(app.settings().cal.left), 470);
  EXPECT_EQ(cmd("cal"), "OK cal l=120/820/470 r=130/790/460 src=measured\r\n");
}

TEST_F(CalSessionTest, LowContrastChangesNothing) {
  boot();
  const lm::Calibration before = app.settings().cal;
  cmd("cal white");
  ticks(10, 500, 500);
  cmd("cal black");
  EXPECT_EQ(ticks(10, 520, 900), "ERR cal low-contrast left white=500 black=520 (need black-white >= 100); unchanged\r\n");
  EXPECT_EQ(app.settings().cal.left.white, before.left.white);
}

TEST_F(CalSessionTest, InvertedSaysWhichWayRound) {
  boot();
  cmd("cal white");
  ticks(10, 800, 800);
  cmd("cal black");
  EXPECT_EQ(ticks(10, 150, 820), "ERR cal inverted left white=800 black=150 (black must read higher); unchanged\r\n");
}

TEST_F(CalSessionTest, NoisyIsRefused) {
  boot();
  cmd("cal white");
  fake.tx.clear();
  for (int i = 0; i < 10; ++i) {
    tick_once(static_cast<uint16_t>(i % 2 ? 100 : 140), 130);
    app.poll();
  }
  cmd("cal black");
  EXPECT_EQ(ticks(10, 820, 790), "ERR cal noisy left white sd=20.0 (need < 8); unchanged\r\n");
}

// A sensor that reads the rail (unplugged, 0 V) is no white floor: refused at
// the white step, so `cal black` cannot follow.
TEST_F(CalSessionTest, ASensorAtTheRailIsRefusedAtWhite) {
  boot();
  cmd("cal white");
  EXPECT_EQ(ticks(10, 0, 143), "ERR cal no-signal left white=0 (at a rail: is the sensor connected?); unchanged\r\n");
  EXPECT_EQ(cmd("cal black"), "ERR cal: run 'cal white' first\r\n");
  cmd("cal white");
  EXPECT_EQ(ticks(10, 143, 1023),
            "ERR cal no-signal right white=1023 (at a rail: is the sensor connected?); unchanged\r\n");
}

TEST_F(CalSessionTest, VerifiedLightsTheLedForTwoSecondsRefusedBlinks) {
  boot();
  cmd("cal white");
  ticks(10, 120, 130);
  cmd("cal black");
  ticks(10, 820, 790);
  int on = 0;
  for (int i = 0; i < 110; ++i) on += (ticks(1), app.led_on()) ? 1 : 0;
  EXPECT_EQ(on, 99) << "steady for 2 s at 20 ms per tick (the tick that finished it counts)";
  cmd("cal white");
  ticks(10, 500, 500);
  cmd("cal black");
  ticks(10, 520, 900);
  on = 0;
  for (int i = 0; i < 100; ++i) on += (ticks(1), app.led_on()) ? 1 : 0;
  EXPECT_GT(on, 30);
  EXPECT_LT(on, 70) << "blinking, not steady";
}

TEST_F(CalSessionTest, LedAtASlowTickStillTellsBlinkFromSteady) {
  boot();
  cmd("set tick_ms 1000");
  cmd("cal white");
  ticks(10, 500, 500);
  cmd("cal black");
  ticks(10, 520, 900);  // refused
  std::string seen;
  for (int i = 0; i < 5; ++i) seen += (ticks(1), app.led_on()) ? '1' : '0';
  EXPECT_EQ(seen, "10100") << "3 of the 4 result ticks are left after the one that finished it";
}

}  // namespace
