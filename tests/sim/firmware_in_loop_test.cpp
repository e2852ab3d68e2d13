// The real firmware ELF (build/avr/bin/linemaster.elf) on the simulated board:
// the behaviours the paper and the firmware issue specify, in simulated time.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "sim/board.h"
#include "sim/parts/ir_sensors.h"

extern "C" {
#include <avr_ioport.h>
#include <sim_avr.h>
}

namespace {

constexpr uint16_t kWhiteMv = 700;   // ~143 counts, the default calibration's white is 150
constexpr uint16_t kBlackMv = 3900;  // ~797 counts, black 800
constexpr uint16_t kEdgeMv = 1700;   // ~347 counts: a sensor over the line's edge

struct Change {
  double t_ms;
  lmsim::WheelCommand cmd;
};

class FirmwareTest : public ::testing::Test {
 protected:
  FirmwareTest() : board(LM_FIRMWARE_ELF, [this] { return echo; }) {
    board.bridge.on_change([this](uint64_t cycle, const lmsim::WheelCommand& c) {
      changes.push_back({static_cast<double>(cycle) / 16000.0, c});
    });
    board.ir.set_adc_noise(true);  // held levels read +-1 LSB, as on a real ADC: never perfectly flat
    board.boot();
  }

  void set_distance(double cm) {
    echo.kind = lmsim::Hcsr04::Response::Kind::Distance;
    echo.value = cm;
  }
  void no_echo() { echo.kind = lmsim::Hcsr04::Response::Kind::NoEcho; }
  std::string state() const { return board.last_row() ? lm::run_state_text(board.last_row()->state) : "?"; }
  double now_ms() const { return board.mcu.time_s() * 1000; }

  // Time of the first change at or after t0 matching pred.
  template <class Pred>
  double first_change(double t0, Pred pred) const {
    for (const auto& c : changes)
      if (c.t_ms >= t0 && pred(c.cmd)) return c.t_ms;
    return -1;
  }

  lmsim::Hcsr04::Response echo;
  lmsim::Board board;
  std::vector<Change> changes;
};

TEST_F(FirmwareTest, BootsIdleWithMotorsOff) {
  EXPECT_EQ(board.uart.find("# LineMaster").size(), 1u);
  EXPECT_EQ(board.uart.find("# eeprom: empty, using built-in defaults").size(), 1u);
  board.run_ms(500);
  EXPECT_EQ(board.bridge.command(), lmsim::WheelCommand{});
}

TEST_F(FirmwareTest, SteersTowardTheSideThatSeesBlack) {
  board.start_streaming();
  board.ir.set_mv(kBlackMv, kWhiteMv);  // line under the left sensor
  EXPECT_EQ(board.command("go"), "OK go");
  board.run_ms(300);
  lmsim::WheelCommand c = board.bridge.command();
  EXPECT_GT(c.left, 0);
  EXPECT_GT(c.right, c.left) << "left black: the left wheel must slow to turn left";
  board.ir.set_mv(kWhiteMv, kBlackMv);
  board.run_ms(300);
  c = board.bridge.command();
  EXPECT_GT(c.left, c.right) << "right black: turn right";
  EXPECT_EQ(state(), "FOLLOW");
}

// Paper: 3 samples < 20 cm -> DETECT, 2 more -> AVOID: stop 1 s, reverse
// 0.5 s, turn left 1 s, forward 10 cm; each duration within one tick. The
// `paper` configuration states them as 124 mm, 90 deg and 100 mm, which the
// nominal robot's turn timing (core/config.h) makes 0.5 s, 1 s and 0.4 s.
TEST_F(FirmwareTest, PaperObstacleSequenceAndDurations) {
  EXPECT_EQ(board.command("defaults paper"), "OK defaults paper (calibration and robot kept; save to keep)");
  board.start_streaming();
  board.ir.set_mv(kBlackMv, kWhiteMv);  // binary (paper): the left sensor on the line
  board.command("go");
  board.run_ms(500);
  const double t_obstacle = now_ms();
  set_distance(15);
  board.run_ms(6000);

  // States in order, from the telemetry (rows before `go` took effect are IDLE).
  std::vector<lm::RunState> states;
  for (const auto& r : board.telemetry())
    if (r.row.state != lm::RunState::Idle && (states.empty() || states.back() != r.row.state))
      states.push_back(r.row.state);
  const std::vector<lm::RunState> expected = {lm::RunState::Follow, lm::RunState::Detect, lm::RunState::Avoid};
  ASSERT_GE(states.size(), expected.size());
  EXPECT_TRUE(std::equal(expected.begin(), expected.end(), states.begin()));

  const double tick = 50;
  const double brake = first_change(t_obstacle, [](const lmsim::WheelCommand& c) { return c.brake_left && c.brake_right; });
  const double reverse = first_change(brake, [](const lmsim::WheelCommand& c) { return c.left < 0 && c.right < 0; });
  const double turn = first_change(reverse, [](const lmsim::WheelCommand& c) { return c.left < 0 && c.right > 0; });
  const double forward = first_change(turn, [](const lmsim::WheelCommand& c) { return c.left > 0 && c.right > 0; });
  ASSERT_GT(brake, 0);
  EXPECT_LE(brake - t_obstacle, 5 * tick + tick + 5) << "5 samples at 20 Hz, plus the phase of the first ping";
  EXPECT_NEAR(reverse - brake, 1000, tick);
  EXPECT_NEAR(turn - reverse, 500, tick);
  EXPECT_NEAR(forward - turn, 1000, tick);
  // The obstacle is still there after the forward leg: AVOID starts over (brake).
  const double again = first_change(forward, [](const lmsim::WheelCommand& c) { return c.brake_left && c.brake_right; });
  EXPECT_NEAR(again - forward, 400, tick);
}

TEST_F(FirmwareTest, ObstacleGoneDuringDetectReturnsToFollow) {
  board.start_streaming();
  board.ir.set_mv(kEdgeMv, kWhiteMv);
  board.command("go");
  board.run_ms(300);
  set_distance(15);
  // Wait for DETECT, then take the obstacle away at once: the next ping
  // (30 ms after the near one) must already see it gone. (Polled by the
  // millisecond: at 10 ms steps the second near ping could slip in first,
  // depending on where the ping fell in the tick.)
  for (int i = 0; i < 400 && state() != "DETECT"; ++i) board.run_ms(1);
  ASSERT_EQ(state(), "DETECT");
  set_distance(80);
  board.run_ms(300);
  EXPECT_EQ(state(), "FOLLOW");
  bool avoided = false;
  for (const auto& r : board.telemetry()) avoided = avoided || r.row.state == lm::RunState::Avoid;
  EXPECT_FALSE(avoided);
}

TEST_F(FirmwareTest, LineLostForMoreThanTenSamplesSearchesAtPwm100) {
  board.command("defaults paper");
  board.start_streaming();
  board.ir.set_mv(kBlackMv, kWhiteMv);  // the line under the left sensor...
  board.command("go");
  board.run_ms(200);
  const size_t from = board.telemetry().size();
  board.ir.set_mv(kWhiteMv, kWhiteMv);  // ...gone: lost once the estimator stops assuming it is between
  board.run_ms(4000);
  // SEARCH comes on the 11th consecutive not-seen sample (more than 10).
  int unseen_before = 0;
  bool entered = false;
  for (size_t i = from; i < board.telemetry().size() && !entered; ++i) {
    const auto& r = board.telemetry()[i].row;
    if (r.state == lm::RunState::Search) entered = true;
    else unseen_before = r.seen ? 0 : unseen_before + 1;
  }
  EXPECT_TRUE(entered);
  EXPECT_EQ(unseen_before, 10) << "10 unseen FOLLOW rows, the 11th unseen sample enters SEARCH";
  const lmsim::WheelCommand c = board.bridge.command();
  EXPECT_EQ(std::abs(c.left), 100);
  EXPECT_EQ(c.left, -c.right);
  EXPECT_LT(c.left, 0) << "spins toward the side the line was last seen (left)";
}

TEST_F(FirmwareTest, CalibrationOverSerialSurvivesAReset) {
  board.ir.set_mv(600, 650);
  EXPECT_EQ(board.command("cal white"), "OK cal white l=122 sd=0.8 r=132 sd=1.2");  // the ADC's +-1 LSB (+2 near a count's edge)
  board.ir.set_mv(4000, 3800);
  EXPECT_EQ(board.command("cal black"), "OK cal verified l=122/818/470 r=132/777/454 (save to keep)");
  const std::string saved = board.command("save");
  EXPECT_EQ(saved.rfind("OK saved", 0), 0u) << saved;
  const size_t from = board.uart.lines().size();
  board.mcu.external_reset();
  ASSERT_TRUE(board.wait_for("# eeprom: ok, settings loaded", 500, from));
  EXPECT_EQ(board.uart.find("# LineMaster 0.2.0 reset=EXTRF", from).size(), 1u);
  EXPECT_EQ(board.command("cal"), "OK cal l=122/818/470 r=132/777/454 src=eeprom");
}

// No serial line at all: a short press on the push-button (D8) starts `cal
// auto` (the robot first spins right at cal_fast_pwm), a press while it runs stops it,
// and a long press starts. On the bench the sensors see no line, so a
// calibration left alone ends refused, with the LED blinking. (The whole
// calibration, spinning over a line and saved, is tests/sim/twin.)
TEST_F(FirmwareTest, ButtonStartsAndStopsCalAutoAndALongPressGoes) {
  auto press_ms = [this](double ms) {
    board.button.set_down(true);
    board.run_ms(ms);
    board.button.set_down(false);
    board.run_ms(60);
  };
  auto led = [this] {
    avr_ioport_state_t st{};
    avr_ioctl(board.mcu.avr(), AVR_IOCTL_IOPORT_GETSTATE('B'), &st);
    return ((st.port >> 5) & 1) != 0;
  };
  board.run_ms(500);
  EXPECT_TRUE(board.uart.find("# button").empty()) << "a released button does nothing";
  board.ir.set_mv(kWhiteMv, kWhiteMv);
  size_t from = board.uart.lines().size();
  press_ms(200);
  EXPECT_EQ(board.uart.find("# button: cal auto", from).size(), 1u);
  board.run_ms(200);
  EXPECT_GT(board.bridge.command().left, 0) << "the fast turn spins right";
  EXPECT_EQ(board.bridge.command().right, -board.bridge.command().left);
  board.button.set_down(true);
  board.run_ms(60);  // two ticks down, and the motors stop with the second
  EXPECT_EQ(board.uart.find("# button: stop", from).size(), 1u);
  EXPECT_EQ(board.bridge.command(), lmsim::WheelCommand{});
  board.button.set_down(false);
  board.run_ms(100);
  EXPECT_EQ(board.command("status").rfind("OK state=IDLE", 0), 0u);

  // Left alone over a plain floor: refused after the turn's time-out, LED blinking.
  from = board.uart.lines().size();
  press_ms(200);
  ASSERT_TRUE(board.wait_for("ERR cal auto", 14000, from));
  EXPECT_EQ(board.bridge.command(), lmsim::WheelCommand{});
  bool on = false, off = false;
  for (int i = 0; i < 40; ++i) {
    board.run_ms(25);
    (led() ? on : off) = true;
  }
  EXPECT_TRUE(on && off) << "blinking: refused";
  EXPECT_NE(board.command("cal").find("src=default"), std::string::npos) << "levels unchanged";

  board.ir.set_mv(kEdgeMv, kWhiteMv);
  from = board.uart.lines().size();
  press_ms(1200);
  EXPECT_EQ(board.uart.find("# button: go", from).size(), 1u);
  board.run_ms(200);
  EXPECT_GT(board.bridge.command().left + board.bridge.command().right, 0) << "running";
  board.button.set_down(true);
  board.run_ms(60);
  EXPECT_EQ(board.uart.find("# button: stop", from).size(), 1u);
  EXPECT_EQ(board.bridge.command(), lmsim::WheelCommand{});
}

// The deepest stack the firmware reaches (a `load` while streaming, with a
// record to read, following a line) leaves a margin; `status` reports the
// painted bytes never touched (docs/size.md).
TEST_F(FirmwareTest, StackKeepsAMarginOnTheDeepestPath) {
  board.command("save");
  board.ir.set_mv(kEdgeMv, kWhiteMv);
  board.command("go");
  board.start_streaming();
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(board.command("load").rfind("OK loaded", 0), 0u);
    board.command("params");
    board.run_ms(200);
  }
  const std::string status = board.command("status");
  const size_t at = status.find(" stack=");
  ASSERT_NE(at, std::string::npos) << status;
  const int unused = std::stoi(status.substr(at + 7));
  std::printf("stack never touched: %d B (%s)\n", unused, status.c_str());
  EXPECT_GE(unused, 400) << status;
}

// The UART runs at 115 200 baud (U2X, UBRR 16: 93.5 us a byte as simavr frames
// it), so the 1 092-byte `params` listing takes ~0.1 s, not twice that.
TEST_F(FirmwareTest, SerialRunsAtTheConfiguredBaudRate) {
  board.run_ms(100);
  const size_t from = board.uart.lines().size();
  const double t0 = now_ms();
  board.uart.send("params");
  ASSERT_TRUE(board.wait_for("# black_r=", 1000, from));
  const double listing_ms = now_ms() - t0;
  std::printf("params listing: %.1f ms\n", listing_ms);
  EXPECT_GT(listing_ms, 95.0);
  EXPECT_LT(listing_ms, 130.0);
}

TEST_F(FirmwareTest, CorruptedEepromFallsBackToDefaultsWithAMessage) {
  board.command("set base_pwm 99");
  board.command("save");
  std::vector<uint8_t> ee = board.mcu.eeprom();
  ee[12] ^= 0x20;
  board.mcu.set_eeprom(ee);
  const size_t from = board.uart.lines().size();
  board.mcu.external_reset();
  ASSERT_TRUE(board.wait_for("# eeprom: bad-crc, using built-in defaults", 500, from));
  EXPECT_EQ(board.command("get base_pwm"), "OK base_pwm=150");
}

// The reset button (or a flat battery) 100 ms into a save, with ~30 of its
// 83 bytes written: the settings saved before survive.
TEST_F(FirmwareTest, AResetDuringSaveKeepsTheSettingsSavedBefore) {
  board.command("set base_pwm 111");
  ASSERT_EQ(board.command("save").rfind("OK saved", 0), 0u);
  board.command("set base_pwm 122");
  board.uart.send("save");
  board.run_ms(100);
  const size_t from = board.uart.lines().size();
  board.mcu.external_reset();
  ASSERT_TRUE(board.wait_for("# eeprom: ok, settings loaded; other copy bad-crc", 500, from));
  EXPECT_EQ(board.command("get base_pwm"), "OK base_pwm=111");
}

TEST_F(FirmwareTest, HangEndsInWatchdogResetWithMotorsOff) {
  board.ir.set_mv(kEdgeMv, kWhiteMv);
  board.command("go");
  board.run_ms(200);
  ASSERT_GT(board.bridge.command().left, 0);
  const size_t from = board.uart.lines().size();
  const double t_hang = now_ms();
  EXPECT_EQ(board.command("test hang"), "OK hang: the watchdog stops the motors in 250 ms and resets");
  ASSERT_TRUE(board.wait_for("# LineMaster 0.2.0 reset=WDRF", 1000, from));
  EXPECT_EQ(board.mcu.resets(), 1);
  EXPECT_EQ(board.bridge.command(), lmsim::WheelCommand{});
  const double t_off = first_change(t_hang, [](const lmsim::WheelCommand& c) { return c == lmsim::WheelCommand{}; });
  EXPECT_GT(t_off - t_hang, 200);
  EXPECT_LT(t_off - t_hang, 350);
  board.run_ms(500);
  EXPECT_EQ(board.bridge.command(), lmsim::WheelCommand{}) << "after a reset the motors stay off until 'go'";
}

TEST_F(FirmwareTest, MalformedSerialInputGetsErrAndChangesNothing) {
  const size_t start = board.uart.lines().size();
  board.uart.send("params");
  board.run_ms(300);
  const auto before = board.uart.find("# ", start);
  const std::vector<std::string> bad = {"set kp banana", "set kp 99999", "set nothing 1", "fly away",
                                        std::string(120, 'z'), "set tick_ms 5", "get", "cal purple"};
  for (const auto& line : bad) {
    const std::string reply = board.command(line);
    EXPECT_EQ(reply.rfind("ERR", 0), 0u) << line << " -> " << reply;
  }
  board.uart.send_raw(std::string("\x01\x02\xff\xfe garbage\r\n", 13));
  board.run_ms(100);
  EXPECT_FALSE(board.uart.find("ERR bad byte").empty());
  const size_t from = board.uart.lines().size();
  board.uart.send("params");
  board.run_ms(300);
  EXPECT_EQ(board.uart.find("# ", from), before);
  EXPECT_EQ(board.command("status").rfind("OK state=IDLE", 0), 0u);
}

// A missing echo (nothing in range: the module's 38 ms time-out pulse) is
// normal and never stops the line following.
TEST_F(FirmwareTest, NoEchoNeverStopsLineFollowing) {
  board.start_streaming();
  board.ir.set_mv(kEdgeMv, kWhiteMv);
  board.command("go");
  no_echo();
  board.run_ms(3000);
  int rows = 0;
  for (const auto& r : board.telemetry()) {
    if (r.row.state == lm::RunState::Idle) continue;
    ++rows;
    EXPECT_EQ(r.row.state, lm::RunState::Follow);
    EXPECT_EQ(r.row.dir, "FF");
  }
  EXPECT_GT(rows, 120);
  EXPECT_GT(board.bridge.command().left, 0);
}

// A sonar that is stuck (ECHO held high) or silent (no pulse at all) is a
// fault: with it the robot would drive into a box. The tuned firmware stops
// within 10 pings (0.3 s) and says so; with `set watch 0` (the paper's
// behaviour) it follows on, reporting each ping.
TEST_F(FirmwareTest, StuckOrSilentSonarStopsTheRobotUnlessTheWatchIsOff) {
  for (const bool stuck : {true, false}) {
    board.start_streaming();
    board.ir.set_mv(kEdgeMv, kWhiteMv);
    set_distance(100);
    board.command("go");
    board.run_ms(300);
    size_t from = board.uart.lines().size();
    const double t0 = now_ms();
    if (stuck) board.sonar.set_stuck(true);
    else board.sonar.set_fault(lmsim::Hcsr04::Fault::NeverAnswers);
    ASSERT_TRUE(board.wait_for("# fault: sonar not answering, stopped", 1000, from));
    EXPECT_LT(now_ms() - t0, 450) << "10 pings at 30 ms, and the one running";
    EXPECT_EQ(board.bridge.command(), lmsim::WheelCommand{});
    board.sonar.set_stuck(false);
    board.sonar.set_fault(lmsim::Hcsr04::Fault::None);
  }
  board.command("set watch 0");
  board.command("go");
  board.sonar.set_stuck(true);
  board.run_ms(1500);
  board.sonar.set_stuck(false);
  board.sonar.set_fault(lmsim::Hcsr04::Fault::NeverAnswers);
  const size_t from = board.telemetry().size();
  board.run_ms(1500);
  bool saw_stuck = false, saw_noresp = false;
  for (size_t i = 0; i < board.telemetry().size(); ++i) {
    for (const auto& e : board.telemetry()[i].row.echoes) {
      saw_stuck = saw_stuck || e.kind == lmsim::EchoField::Kind::Stuck;
      saw_noresp = saw_noresp || (i >= from && e.kind == lmsim::EchoField::Kind::NoResponse);
    }
  }
  EXPECT_TRUE(saw_stuck) << "a stuck ECHO line is reported";
  EXPECT_TRUE(saw_noresp) << "a silent module is reported";
  EXPECT_EQ(state(), "FOLLOW");
  EXPECT_GT(board.bridge.command().left, 0);
}

}  // namespace
