// The console (console.cpp): lines in, replies out, listings a few lines per
// poll, `stop` at once, damaged lines refused whole.
#include "console.h"

#include <gtest/gtest.h>

#include <string>

#include "app_fixture.h"
#include "params.h"

namespace {

class ConsoleTest : public lm_test::AppFixture {};

TEST_F(ConsoleTest, LinesThatCannotRunAreAnsweredAndDiscarded) {
  boot();
  EXPECT_EQ(cmd(std::string(300, 'k')), "ERR line too long (max 28 characters)\r\n");
  EXPECT_EQ(cmd(std::string("set kp \x07" "1")), "ERR bad byte 0x07 in line; ignored\r\n");
  EXPECT_EQ(cmd(""), "") << "an empty line gets no answer";
}

// Bytes lost in the UART's receive buffer: the line they were part of is
// refused whole, never spliced into another command.
TEST_F(ConsoleTest, ALineDuringWhichBytesWereLostIsRefused) {
  boot();
  const lm::Settings before = app.settings();
  fake.tx.clear();
  for (char c : std::string("set kp 12")) app.on_byte(static_cast<uint8_t>(c));
  app.on_byte('5', true);  // bytes were dropped before this one
  app.on_byte('\n');
  for (int i = 0; i < 10; ++i) app.poll();
  EXPECT_EQ(fake.tx, "ERR input overrun; line ignored\r\n");
  EXPECT_EQ(app.settings().config.kp_milli, before.config.kp_milli);
  EXPECT_EQ(cmd("get kp"), "OK kp=" + kp_text() + "\r\n") << "the next line is whole again";
}

TEST_F(ConsoleTest, BackspaceAndDeleteEraseTheLastCharacter) {
  boot();
  EXPECT_EQ(cmd("stx\x7f" "atus").rfind("OK state=", 0), 0u);
  EXPECT_EQ(cmd("get kpp\x08"), "OK kp=" + kp_text() + "\r\n");
  EXPECT_EQ(cmd("\x08\x08go"), "OK go\r\n") << "backspace at the start does nothing";
}

TEST_F(ConsoleTest, CarriageReturnLineFeedOrEitherEndsALine) {
  boot();
  fake.tx.clear();
  for (char c : std::string("go\rstop\r\nstatus\n")) {
    app.on_byte(static_cast<uint8_t>(c));
    for (int i = 0; i < 5; ++i) app.poll();
  }
  const auto lines = fake.lines();
  ASSERT_EQ(lines.size(), 3u) << fake.tx;
  EXPECT_EQ(lines[0], "OK go");
  EXPECT_EQ(lines[1], "OK stop");
  EXPECT_EQ(lines[2].rfind("OK state=IDLE", 0), 0u);
}

TEST_F(ConsoleTest, CommandWaitsForTxRoom) {
  boot();
  fake.room = 10;  // TX buffer nearly full
  send("get kp");
  app.poll();
  EXPECT_TRUE(fake.tx.empty());
  EXPECT_FALSE(app.accepts_input());  // the line waits; further bytes stay in the UART buffer
  fake.room = 127;
  app.poll();
  EXPECT_EQ(fake.tx, "OK kp=" + kp_text() + "\r\n");
  EXPECT_TRUE(app.accepts_input());
}

// A command that comes while the UART is still sending the `stream on` dump
// is answered after the dump and its header, not between its lines.
TEST_F(ConsoleTest, CommandDuringTheStreamDumpIsAnsweredAfterIt) {
  boot();
  fake.fill = true;
  send("stream on");
  app.poll();
  ASSERT_EQ(fake.tx.find("t_ms,"), std::string::npos) << "the dump must still be under way";
  send("get kp");
  for (int i = 0; i < 80; ++i) {
    fake.room = 127;  // the UART drains between polls
    app.poll();
  }
  const size_t header = fake.tx.find("\nt_ms,");
  const size_t answer = fake.tx.find("\nOK kp=" + kp_text() + "\r\n");
  ASSERT_NE(header, std::string::npos);
  ASSERT_NE(answer, std::string::npos) << fake.tx;
  EXPECT_GT(answer, header);
}

// `stop` acts the moment its line is in, also in the middle of a listing:
// the motors coast at once; the reply follows the listing.
TEST_F(ConsoleTest, StopActsAtOnceDuringAListing) {
  boot();
  cmd("go");
  tick_once(400, 150);
  ASSERT_FALSE(fake.motors == lm::kCoast);
  fake.fill = true;
  fake.tx.clear();
  send("params");
  app.poll();
  send("stop");
  app.poll();
  EXPECT_EQ(fake.motors, lm::kCoast) << "before the listing has ended";
  EXPECT_FALSE(app.pilot().running());
  for (int i = 0; i < 80; ++i) {
    fake.room = 127;
    app.poll();
  }
  const auto lines = fake.lines();
  ASSERT_EQ(lines.back(), "OK stop");
  EXPECT_EQ(lines.size(), 1u + lm::param_count() + 1u) << "the listing whole, then the reply";
}

}  // namespace
