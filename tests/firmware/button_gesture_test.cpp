// The push-button's gestures (button_gesture.h): one sample per tick in, an
// event out. Table-driven: a sequence of samples and the events it gives.
#include "button_gesture.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using E = lm::ButtonGesture::Event;

// Feeds "1" (down) / "0" (up) samples; returns the events as letters:
// . none, S stop, s short, L long.
std::string run(const std::string& samples, bool running, uint8_t long_ticks = 20) {
  lm::ButtonGesture g;
  std::string out;
  for (char c : samples) {
    const E e = g.update(c == '1', running, long_ticks);
    out += e == E::None ? '.' : (e == E::Stop ? 'S' : (e == E::Short ? 's' : 'L'));
  }
  return out;
}

TEST(ButtonGesture, Table) {
  EXPECT_EQ(run("10", false), "..") << "a one-tick glitch is no press";
  EXPECT_EQ(run("110", false), "..s") << "two ticks: a short press, on release";
  EXPECT_EQ(run(std::string(19, '1') + "0", false), std::string(19, '.') + "s") << "19 ticks: short";
  EXPECT_EQ(run(std::string(20, '1') + "0", false), std::string(20, '.') + "L") << "20 ticks: long";
  EXPECT_EQ(run("11", true), ".S") << "running: stops as soon as it counts, not on release";
  EXPECT_EQ(run("1111110", true), ".S.....") << "and the release does nothing more";
}

TEST(ButtonGesture, GoWhileHeldIsStoppedByThatPress) {
  lm::ButtonGesture g;
  EXPECT_EQ(g.update(true, false, 20), E::None);
  EXPECT_EQ(g.update(true, false, 20), E::None);
  EXPECT_EQ(g.update(true, true, 20), E::Stop) << "`go` came while it was down";
  EXPECT_EQ(g.update(false, false, 20), E::None) << "the release starts nothing";
}

TEST(ButtonGesture, LongTicksFollowTheTickPeriod) {
  EXPECT_EQ(lm::ButtonGesture::long_ticks(50), 20);
  EXPECT_EQ(lm::ButtonGesture::long_ticks(20), 50);
  EXPECT_EQ(lm::ButtonGesture::long_ticks(10), 100);
  EXPECT_EQ(lm::ButtonGesture::long_ticks(1000), 3) << "at least one more than a press";
  EXPECT_EQ(lm::ButtonGesture::long_ticks(1), 254) << "capped below the stop marker";
}

TEST(ButtonGesture, HeldForAVeryLongTimeIsStillOneLongPress) {
  EXPECT_EQ(run(std::string(600, '1') + "0", false), std::string(600, '.') + "L");
}

}  // namespace
