#include "app.h"
#include "board.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fake_board.h"
#include "params.h"
#include "record.h"

namespace {

class AppTest : public ::testing::Test {
 protected:
  void SetUp() override { fake.reset(); }

  void boot(uint8_t flags = lm::kResetPowerOn) {
    app.boot(flags);
    fake.tx.clear();
  }

  // Sends a line and returns what the firmware wrote in answer (poll included).
  std::string cmd(const std::string& line) {
    fake.tx.clear();
    for (char c : line) app.on_byte(static_cast<uint8_t>(c));
    app.on_byte('\n');
    app.poll();
    for (int i = 0; i < 200; ++i) app.poll();
    return fake.tx;
  }

  lm::MotorCommand tick(uint16_t l, uint16_t r, int n = 1) {
    lm::MotorCommand c{};
    for (int i = 0; i < n; ++i) {
      const uint16_t ls[5] = {l, l, l, l, l};
      const uint16_t rs[5] = {r, r, r, r, r};
      now_ += 50;
      c = app.tick(now_, ls, rs, app.samples_per_tick(), nullptr, 0);
      app.poll();
    }
    return c;
  }

  void store(const lm::Settings& s) {
    lm::RecordEncoder enc;
    enc.begin(&s, 1);
    for (uint16_t i = 0; i < enc.size(); ++i) fake.eeprom[i] = enc.next();
  }

  // The tuned default Kp as the firmware prints it, e.g. "100.000".
  static std::string kp_text() {
    const int32_t kp = lm::tuned_config().kp_milli;
    return std::to_string(kp / 1000) + "." + std::string(3 - std::to_string(kp % 1000).size(), '0') +
           std::to_string(kp % 1000);
  }

  lm::App app;
  uint32_t now_ = 0;
};

TEST_F(AppTest, BootWithErasedEepromUsesDefaultsAndSaysSo) {
  app.boot(lm::kResetPowerOn);
  const auto lines = fake.lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "# LineMaster 0.1.0 reset=PORF ");
  EXPECT_EQ(lines[1], "# eeprom: empty, using built-in defaults");
  EXPECT_EQ(app.settings().config.kp_milli, lm::tuned_config().kp_milli);
  EXPECT_EQ(fake.tick_ms, 50);
}

TEST_F(AppTest, BootLoadsAValidRecord) {
  lm::Settings s = lm::default_settings();
  s.config.base_pwm = 111;
  s.config.tick_ms = 20;
  store(s);
  app.boot(lm::kResetWatchdog);
  const auto lines = fake.lines();
  EXPECT_EQ(lines[0], "# LineMaster 0.1.0 reset=WDRF ");
  EXPECT_EQ(lines[1], "# eeprom: ok, settings loaded");
  EXPECT_EQ(app.settings().config.base_pwm, 111);
  EXPECT_EQ(fake.tick_ms, 20);
}

TEST_F(AppTest, BootWithCorruptedRecordFallsBackWithMessage) {
  lm::Settings s = lm::default_settings();
  s.config.base_pwm = 111;
  store(s);
  fake.eeprom[7] ^= 0x10;
  app.boot(lm::kResetPowerOn);
  EXPECT_EQ(fake.lines()[1], "# eeprom: bad-crc, using built-in defaults");
  EXPECT_EQ(app.settings().config.base_pwm, lm::tuned_config().base_pwm);
}

TEST_F(AppTest, RepliesStartWithOkOrErr) {
  boot();
  const char* commands[] = {"help", "status", "get kp", "set kp 3", "get", "set kp", "nonsense", "cal",
                            "stream", "stream maybe", "defaults x", "test", "test hang now", "go", "stop",
                            "get nope", "set nope 1", "set kp x", "params extra", "load", "cal purple"};
  for (const char* c : commands) {
    const std::string out = cmd(c);
    ASSERT_FALSE(out.empty()) << c;
    EXPECT_TRUE(out.rfind("OK", 0) == 0 || out.rfind("ERR", 0) == 0) << c << " -> " << out;
  }
}

TEST_F(AppTest, GetAndSet) {
  boot();
  EXPECT_EQ(cmd("get kp"), "OK kp=" + kp_text() + "\n");
  EXPECT_EQ(cmd("set kp 4.8"), "OK kp=4.800\n");
  EXPECT_EQ(app.settings().config.kp_milli, 4800);
  EXPECT_EQ(cmd("set controller onoff"), "OK controller=onoff\n");
  EXPECT_EQ(cmd("set tick_ms 20"), "OK tick_ms=20\n");
  EXPECT_EQ(fake.tick_ms, 20);
  EXPECT_EQ(cmd("  get   kp  "), "OK kp=4.800\n");  // extra spaces are fine
}

// Bad input changes nothing and says what was wrong.
TEST_F(AppTest, MalformedInputChangesNothing) {
  boot();
  const lm::Settings before = app.settings();
  EXPECT_EQ(cmd("set kp abc"), "ERR bad value 'abc' for kp: expected 0..1000\n");
  EXPECT_EQ(cmd("set kp 5000"), "ERR out of range: kp 0..1000\n");
  EXPECT_EQ(cmd("set controller pd"), "ERR bad value 'pd' for controller: expected pid|onoff\n");
  EXPECT_EQ(cmd("set zz 1"), "ERR unknown param 'zz' (try params)\n");
  EXPECT_EQ(cmd("set kp 1 2"), "ERR usage: set NAME VALUE\n");
  EXPECT_EQ(cmd("fly"), "ERR unknown command 'fly' (try help)\n");
  EXPECT_EQ(cmd(std::string(300, 'k')), "ERR line too long (max 32 characters)\n");
  EXPECT_EQ(cmd(std::string("set kp \x07" "1")), "ERR bad byte 0x07 in line; ignored\n");
  for (uint8_t i = 0; i < lm::param_count(); ++i)
    ASSERT_EQ(lm::param_get_raw(app.settings(), i), lm::param_get_raw(before, i));
}

TEST_F(AppTest, CommandWaitsForTxRoom) {
  boot();
  fake.room = 10;  // TX buffer nearly full
  for (char c : std::string("get kp\n")) app.on_byte(static_cast<uint8_t>(c));
  app.poll();
  EXPECT_TRUE(fake.tx.empty());
  EXPECT_FALSE(app.accepts_input());  // the line waits; further bytes stay in the UART buffer
  fake.room = 127;
  app.poll();
  EXPECT_EQ(fake.tx, "OK kp=" + kp_text() + "\n");
  EXPECT_TRUE(app.accepts_input());
}

TEST_F(AppTest, GoFollowsStopCoasts) {
  boot();
  EXPECT_EQ(tick(100, 100), lm::kCoast);  // idle until go
  EXPECT_EQ(cmd("go"), "OK go\n");
  const lm::MotorCommand c = tick(400, 150);  // line under the left sensor's edge
  EXPECT_GT(c.right_pwm, c.left_pwm);
  EXPECT_EQ(cmd("stop"), "OK stop\n");
  EXPECT_EQ(tick(400, 150), lm::kCoast);
}

TEST_F(AppTest, SetWhileRunningRetunesBumplessly) {
  boot();
  cmd("set turn_slow 0");  // no slow-down in turns, so base is what the wheels average
  cmd("go");
  tick(400, 150, 3);
  cmd("set base_pwm 90");
  const lm::MotorCommand c = tick(150, 150);
  EXPECT_NEAR((c.left_pwm + c.right_pwm) / 2, 90, 2);
}

TEST_F(AppTest, CalibrationVerifiedAndApplied) {
  boot();
  EXPECT_EQ(cmd("cal black"), "ERR cal: run 'cal white' first\n");
  EXPECT_EQ(cmd("cal white"), "");  // reply when the samples are in
  fake.tx.clear();
  tick(120, 130, 10);  // 5 samples per tick
  EXPECT_EQ(fake.tx, "OK cal white l=120 sd=0.0 r=130 sd=0.0\n");
  cmd("cal black");
  fake.tx.clear();
  tick(820, 790, 10);
  EXPECT_EQ(fake.tx, "OK cal verified l=120/820/470 r=130/790/460 (save to keep)\n");
  EXPECT_EQ(app.settings().cal.left.threshold, 470);
  EXPECT_EQ(cmd("cal"), "OK cal l=120/820/470 r=130/790/460 src=measured\n");
}

TEST_F(AppTest, FailedCalibrationChangesNothing) {
  boot();
  const lm::Calibration before = app.settings().cal;
  cmd("cal white");
  tick(500, 500, 10);
  cmd("cal black");
  fake.tx.clear();
  tick(520, 900, 10);
  EXPECT_EQ(fake.tx, "ERR cal low-contrast left white=500 black=520 (need black-white >= 100); unchanged\n");
  EXPECT_EQ(app.settings().cal.left.threshold, before.left.threshold);
}

TEST_F(AppTest, NoisyCalibrationIsRefused) {
  boot();
  cmd("cal white");
  for (int i = 0; i < 10; ++i) tick(static_cast<uint16_t>(i % 2 ? 100 : 140), 130);
  cmd("cal black");
  fake.tx.clear();
  tick(820, 790, 10);
  EXPECT_EQ(fake.tx, "ERR cal noisy left white sd=20.0 (need < 8); unchanged\n");
}

TEST_F(AppTest, CalibrationRefusedWhileRunning) {
  boot();
  cmd("go");
  EXPECT_EQ(cmd("cal white"), "ERR busy: running, 'stop' first\n");
}

TEST_F(AppTest, SaveWritesARecordThatLoads) {
  boot();
  cmd("set base_pwm 123");
  EXPECT_EQ(cmd("save").rfind("OK saved ", 0), 0u);
  lm::Settings loaded = lm::default_settings();
  ASSERT_EQ(lm::record_decode(fake.eeprom.data(), lm::record_size(), &loaded), lm::LoadResult::Ok);
  EXPECT_EQ(loaded.config.base_pwm, 123);
  // After a reset the setting is back.
  lm::App fresh;
  fake.tx.clear();
  fresh.boot(lm::kResetExternal);
  EXPECT_EQ(fresh.settings().config.base_pwm, 123);
}

TEST_F(AppTest, SaveRunsInTheBackgroundAndRefusesChanges) {
  boot();
  fake.eeprom_async = true;
  EXPECT_EQ(cmd("save"), "");
  EXPECT_TRUE(app.saving());
  EXPECT_EQ(cmd("set kp 1"), "ERR busy: saving\n");
  EXPECT_EQ(cmd("save"), "ERR busy: saving\n");
  EXPECT_EQ(cmd("get kp"), "OK kp=" + kp_text() + "\n");  // reading is fine
  tick(150, 150, 3);                             // the loop keeps running
  fake.finish_eeprom();
  fake.tx.clear();
  app.poll();
  EXPECT_EQ(fake.tx.rfind("OK saved ", 0), 0u);
  EXPECT_EQ(fake.eeprom_writes, 1);
}

TEST_F(AppTest, EachSaveWritesTheOtherCopy) {
  boot();
  cmd("set base_pwm 111");
  cmd("save");
  cmd("set base_pwm 122");
  cmd("save");
  lm::Settings copy0 = lm::default_settings(), copy1 = lm::default_settings();
  ASSERT_EQ(lm::record_decode(&fake.eeprom[lm::record_address(0)], lm::record_size(), &copy0), lm::LoadResult::Ok);
  ASSERT_EQ(lm::record_decode(&fake.eeprom[lm::record_address(1)], lm::record_size(), &copy1), lm::LoadResult::Ok);
  EXPECT_EQ(copy0.config.base_pwm, 111);
  EXPECT_EQ(copy1.config.base_pwm, 122);
  cmd("set base_pwm 133");
  cmd("save");  // back to copy 0
  lm::App fresh;
  fake.tx.clear();
  fresh.boot(lm::kResetPowerOn);
  EXPECT_EQ(fresh.settings().config.base_pwm, 133);
  EXPECT_EQ(fake.lines().at(1), "# eeprom: ok, settings loaded");
}

// Power lost (or a reset) in the middle of `save`: the next boot has the
// settings saved before, and says the newer copy is damaged.
TEST_F(AppTest, AResetDuringSaveKeepsTheSettingsSavedBefore) {
  boot();
  cmd("set base_pwm 111");
  cmd("save");
  cmd("set base_pwm 122");
  fake.eeprom_async = true;
  cmd("save");
  fake.cut_eeprom(20);
  lm::App fresh;
  fake.tx.clear();
  fresh.boot(lm::kResetPowerOn);
  EXPECT_EQ(fresh.settings().config.base_pwm, 111);
  EXPECT_EQ(fake.lines().at(1), "# eeprom: ok, settings loaded; other copy bad-crc");
}

TEST_F(AppTest, LoadRejectsCorruption) {
  boot();
  cmd("save");
  cmd("set base_pwm 99");
  fake.eeprom[9] ^= 1;
  EXPECT_EQ(cmd("load"), "ERR eeprom bad-crc; settings unchanged\n");
  EXPECT_EQ(app.settings().config.base_pwm, 99);
}

TEST_F(AppTest, DefaultsPaperAndTuned) {
  boot();
  EXPECT_EQ(cmd("defaults paper"), "OK defaults paper (calibration kept; save to keep)\n");
  EXPECT_EQ(app.settings().config.kp_milli, 4800);
  EXPECT_EQ(cmd("defaults"), "OK defaults tuned (calibration kept; save to keep)\n");
  EXPECT_EQ(app.settings().config.kp_milli, lm::tuned_config().kp_milli);
}

TEST_F(AppTest, ParamsListsEverything) {
  boot();
  const std::string out = cmd("params");
  std::vector<std::string> lines;
  for (size_t p = 0, q; (q = out.find('\n', p)) != std::string::npos; p = q + 1) lines.push_back(out.substr(p, q - p));
  ASSERT_EQ(lines.size(), 1u + lm::param_count());
  EXPECT_EQ(lines[0], "OK params " + std::to_string(lm::param_count()));
  EXPECT_EQ(lines[8], "# kp=" + kp_text() + " [0..1000]");
}

TEST_F(AppTest, StreamDumpsParamsThenHeaderThenRows) {
  boot();
  const std::string out = cmd("stream on");
  EXPECT_EQ(out.rfind("OK stream on\n# tick_ms=50\n", 0), 0u);
  EXPECT_NE(out.find("\nt_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,state,seen,err,u,pwm_l,pwm_r,dir\n"),
            std::string::npos);
  fake.tx.clear();
  tick(150, 150);
  EXPECT_EQ(fake.tx, "50,150,150,150,150,-,none,IDLE,0,0,0,0,0,CC\n");
  cmd("stream off");
  fake.tx.clear();
  tick(150, 150);
  EXPECT_EQ(fake.tx, "");
}

// A command that comes while the UART is still sending the `stream on`
// dump is answered after the dump and its header, not between its lines.
TEST_F(AppTest, CommandDuringTheStreamDumpIsAnsweredAfterIt) {
  boot();
  fake.fill = true;
  for (char c : std::string("stream on\n")) app.on_byte(static_cast<uint8_t>(c));
  app.poll();  // the reply and the first few parameters fill the ring
  ASSERT_EQ(fake.tx.find("t_ms,"), std::string::npos) << "the dump must still be under way";
  for (char c : std::string("get kp\n")) app.on_byte(static_cast<uint8_t>(c));
  for (int i = 0; i < 60; ++i) {
    fake.room = 127;  // the UART drains between polls
    app.poll();
  }
  const size_t header = fake.tx.find("\nt_ms,");
  const size_t answer = fake.tx.find("\nOK kp=" + kp_text() + "\n");
  ASSERT_NE(header, std::string::npos);
  ASSERT_NE(answer, std::string::npos) << fake.tx;
  EXPECT_GT(answer, header);
  const auto lines = fake.lines();
  ASSERT_EQ(lines.size(), 1u + lm::param_count() + 1u + 1u);
  for (size_t i = 1; i <= lm::param_count(); ++i) EXPECT_EQ(lines[i].rfind("# ", 0), 0u) << lines[i];
}

TEST_F(AppTest, TelemetryDroppedNotBlockedWhenTxFull) {
  boot();
  cmd("stream on");
  fake.room = 20;
  fake.tx.clear();
  tick(150, 150, 3);
  EXPECT_EQ(fake.tx, "");
  EXPECT_EQ(app.telemetry_drops(), 3);
}

TEST_F(AppTest, RowLongerThanTheRingIsStillSent) {
  // A running robot late in a long run, steering hard, three pings in the tick:
  // every field at its widest.
  boot();
  cmd("go");
  cmd("stream on");
  fake.room = board::kSerialWriteMax;  // an empty ring
  fake.tx.clear();
  const uint16_t ls[5] = {1023, 1023, 1023, 1023, 1023};
  const uint16_t rs[5] = {100, 100, 100, 100, 100};
  const lm::EchoSample echoes[3] = {{lm::EchoStatus::Ok, 23000}, {lm::EchoStatus::Ok, 23001}, {lm::EchoStatus::Ok, 23002}};
  app.tick(4000000000u, rs, ls, app.samples_per_tick(), echoes, 3);  // line on the right
  const auto lines = fake.lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_GT(lines[0].size() + 1, board::kSerialWriteMax) << lines[0];
  EXPECT_NE(lines[0].find("23000"), std::string::npos);
  EXPECT_EQ(app.telemetry_drops(), 0);
}

// The motors get the tick's command before the tick prints anything (a row
// that has to wait for the UART would otherwise hold them back).
TEST_F(AppTest, MotorsAreWrittenBeforeTheTelemetryRow) {
  boot();
  cmd("go");
  cmd("stream on");
  fake.tx.clear();
  const int writes = fake.motor_writes;
  const lm::MotorCommand c = tick(400, 150);
  EXPECT_EQ(fake.motor_writes, writes + 1);
  EXPECT_EQ(fake.motors, c);
  EXPECT_EQ(fake.tx_at_motors, 0u);
  EXPECT_FALSE(fake.tx.empty()) << "the row came after";
}

TEST_F(AppTest, ResetAndHangRequests) {
  boot();
  EXPECT_EQ(cmd("reset"), "OK reset\n");
  EXPECT_TRUE(app.reset_requested());
  EXPECT_EQ(cmd("test hang"), "OK hang: the watchdog resets in 250 ms\n");
  EXPECT_TRUE(app.hang_requested());
}

}  // namespace
