// The push-button on D8 (App::button, docs/serial.md "Push-button"): main.cpp
// samples it after every tick, so these tests do the same.
#include "app.h"

#include <gtest/gtest.h>

#include <string>

#include "fake_board.h"
#include "record.h"

namespace {

class ButtonTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fake.reset();
    app.boot(lm::kResetPowerOn);
    fake.tx.clear();
  }

  // `ticks` control ticks on a surface reading (l, r), the button as given
  // after each; returns what the firmware wrote meanwhile.
  std::string ticks(int n, bool down, uint16_t l = 150, uint16_t r = 150) {
    fake.tx.clear();
    for (int i = 0; i < n; ++i) {
      const uint16_t ls[5] = {l, l, l, l, l};
      const uint16_t rs[5] = {r, r, r, r, r};
      now_ += 50;
      app.tick(now_, ls, rs, app.samples_per_tick(), nullptr, 0);
      app.button(down);
      app.poll();
    }
    return fake.tx;
  }

  // Down for `held` ticks, then released; returns what that wrote.
  std::string press(int held, uint16_t l = 150, uint16_t r = 150) {
    std::string out = ticks(held, true, l, r);
    return out + ticks(1, false, l, r);
  }

  // LED samples over n ticks on a white surface: how many were on.
  int led_on_ticks(int n) {
    int on = 0;
    for (int i = 0; i < n; ++i) {
      ticks(1, false);
      on += app.led_on() ? 1 : 0;
    }
    return on;
  }

  lm::App app;
  uint32_t now_ = 0;
};

TEST_F(ButtonTest, ShortPressesCalibrateWhiteThenBlackAndSave) {
  EXPECT_EQ(press(3), "# button: cal white\n");
  EXPECT_TRUE(app.led_on()) << "on while it samples";
  EXPECT_EQ(ticks(10, false, 120, 130), "OK cal white l=120 sd=0.0 r=130 sd=0.0\n");
  EXPECT_FALSE(app.led_on());

  EXPECT_EQ(press(3, 820, 790), "# button: cal black\n");
  const std::string out = ticks(10, false, 820, 790);
  EXPECT_EQ(out.rfind("OK cal verified l=120/820/470 r=130/790/460 (saving)\nOK saved 83 B crc=", 0), 0u) << out;
  EXPECT_EQ(fake.eeprom_writes, 1);
  lm::Settings saved = lm::default_settings();
  ASSERT_EQ(lm::record_decode(fake.eeprom.data() + lm::record_address(0), lm::record_size(), &saved),
            lm::LoadResult::Ok);
  EXPECT_EQ(saved.cal.left.threshold, 470);
  EXPECT_EQ(saved.cal.right.threshold, 460);
}

TEST_F(ButtonTest, VerifiedCalibrationLightsTheLedForTwoSeconds) {
  press(3);
  ticks(10, false, 120, 130);
  press(3, 820, 790);
  ticks(9, false, 820, 790);
  ASSERT_TRUE(app.led_on());
  ticks(1, false, 820, 790);  // the tenth tick finishes it
  EXPECT_EQ(led_on_ticks(45), 39) << "steady for 2 s at 50 ms per tick";
  EXPECT_FALSE(app.led_on());
}

TEST_F(ButtonTest, RefusedCalibrationBlinksAndSavesNothing) {
  const lm::Calibration before = app.settings().cal;
  press(3);
  ticks(10, false, 500, 500);
  press(3, 520, 900);
  EXPECT_EQ(ticks(10, false, 520, 900),
            "ERR cal low-contrast left white=500 black=520 (need black-white >= 100); unchanged\n");
  EXPECT_EQ(fake.eeprom_writes, 0);
  EXPECT_EQ(app.settings().cal.left.threshold, before.left.threshold);
  const int on = led_on_ticks(40);
  EXPECT_GT(on, 10);
  EXPECT_LT(on, 30) << "blinking, not steady";
  EXPECT_EQ(led_on_ticks(10), 0);
  // The next short press starts again from white.
  EXPECT_EQ(press(3), "# button: cal white\n");
}

TEST_F(ButtonTest, LongPressStartsOnRelease) {
  EXPECT_EQ(ticks(25, true), "") << "nothing while it is held";
  EXPECT_FALSE(app.pilot().running());
  EXPECT_EQ(ticks(1, false), "# button: go\n");
  EXPECT_TRUE(app.pilot().running());
}

TEST_F(ButtonTest, HeldJustUnderOneSecondIsShort) { EXPECT_EQ(press(19), "# button: cal white\n"); }

TEST_F(ButtonTest, HeldOneSecondIsLong) { EXPECT_EQ(press(20), "# button: go\n"); }

TEST_F(ButtonTest, PressWhileRunningStopsAtOnceAndTheReleaseDoesNothingMore) {
  press(25);
  ASSERT_TRUE(app.pilot().running());
  EXPECT_EQ(ticks(1, true), "");
  EXPECT_TRUE(app.pilot().running()) << "one tick down could be a glitch";
  EXPECT_EQ(ticks(1, true), "# button: stop\n");
  EXPECT_FALSE(app.pilot().running());
  EXPECT_EQ(fake.motors, lm::kCoast) << "the motors coast now, not at the next tick";
  const std::string held = ticks(30, true);
  const std::string released = ticks(1, false);
  EXPECT_EQ(held + released, "") << "neither a calibration nor a go";
  EXPECT_FALSE(app.pilot().running());
}

// `go` over the serial line while the button is already down: the press stops
// it (and the release starts no calibration while running).
TEST_F(ButtonTest, GoWhileTheButtonIsDownIsStoppedByThatPress) {
  ticks(3, true);
  for (char c : std::string("go\n")) app.on_byte(static_cast<uint8_t>(c));
  app.poll();
  ASSERT_TRUE(app.pilot().running());
  EXPECT_EQ(ticks(1, true), "# button: stop\n");
  EXPECT_FALSE(app.pilot().running());
  EXPECT_EQ(ticks(1, false), "");
}

// The serial `stop` also lets the motors coast at once.
TEST_F(ButtonTest, SerialStopCoastsTheMotorsAtOnce) {
  press(25);
  ticks(2, false, 400, 150);
  ASSERT_FALSE(fake.motors == lm::kCoast) << "following";
  for (char c : std::string("stop\n")) app.on_byte(static_cast<uint8_t>(c));
  app.poll();
  EXPECT_EQ(fake.motors, lm::kCoast);
}

// The LED changes once per tick, so the blink is counted in ticks: at 1000 ms
// a refused result is on, off, on, off; a verified one is on for all four.
TEST_F(ButtonTest, LedAtASlowTickStillTellsBlinkFromSteady) {
  for (char c : std::string("set tick_ms 1000\n")) app.on_byte(static_cast<uint8_t>(c));
  app.poll();
  press(2);
  ticks(10, false, 500, 500);
  press(2, 520, 900);
  ticks(10, false, 520, 900);  // refused
  std::string seen;
  for (int i = 0; i < 5; ++i) {
    ticks(1, false);
    seen += app.led_on() ? '1' : '0';
  }
  EXPECT_EQ(seen, "10100") << "3 of the 4 result ticks are left after the one that finished it";
  press(2);
  ticks(10, false, 120, 130);
  press(2, 820, 790);
  ticks(10, false, 820, 790);  // verified
  seen.clear();
  for (int i = 0; i < 5; ++i) {
    ticks(1, false);
    seen += app.led_on() ? '1' : '0';
  }
  EXPECT_EQ(seen, "11100");
}

TEST_F(ButtonTest, LedShowsAtMost127TicksAtAFastTick) {
  for (char c : std::string("set tick_ms 10\n")) app.on_byte(static_cast<uint8_t>(c));
  app.poll();
  press(3);
  ticks(10, false, 120, 130);
  press(3, 820, 790);
  ticks(10, false, 820, 790);
  EXPECT_EQ(led_on_ticks(140), 126);
}

// A new calibration hides the last result: after a refused one, the LED is off
// once the next white step is done, not still blinking.
TEST_F(ButtonTest, NewCalibrationClearsTheLastResult) {
  press(3);
  ticks(10, false, 500, 500);
  press(3, 520, 900);
  ticks(10, false, 520, 900);  // refused: 40 ticks of blinking begin
  ASSERT_EQ(press(3), "# button: cal white\n");
  ticks(10, false, 120, 130);
  EXPECT_EQ(led_on_ticks(30), 0);
}

TEST_F(ButtonTest, OneTickGlitchIsNoPress) {
  EXPECT_EQ(press(1), "");
  EXPECT_FALSE(app.led_on());
  EXPECT_EQ(ticks(20, false), "");
}

TEST_F(ButtonTest, IgnoredWhileCalibratingOrSaving) {
  press(3);
  EXPECT_EQ(press(3), "# button: busy, ignored\n") << "white is still sampling";
  ticks(10, false);
  fake.eeprom_async = true;
  fake.tx.clear();
  for (char c : std::string("save\n")) app.on_byte(static_cast<uint8_t>(c));
  app.poll();
  ASSERT_TRUE(app.saving());
  EXPECT_EQ(press(25), "# button: busy, ignored\n");
  EXPECT_FALSE(app.pilot().running());
}

// With a 1000 ms tick a press is two ticks (2 s), so "long" must be longer.
TEST_F(ButtonTest, SlowTickStillTellsShortFromLong) {
  for (char c : std::string("set tick_ms 1000\n")) app.on_byte(static_cast<uint8_t>(c));
  app.poll();
  ASSERT_EQ(app.tick_ms(), 1000);
  EXPECT_EQ(press(2), "# button: cal white\n");
  ticks(10, false);
  EXPECT_EQ(press(3), "# button: go\n");
}

}  // namespace
