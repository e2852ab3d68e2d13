// The settings in EEPROM (settings_store.h): both copies, the background
// save, and what a reset during it leaves.
#include "settings_store.h"

#include <gtest/gtest.h>

#include "app_fixture.h"
#include "record.h"

namespace {

class SettingsStoreTest : public lm_test::AppFixture {
 protected:
  void store(const lm::Settings& s) {
    lm::RecordEncoder enc;
    enc.begin(&s, 1);
    for (uint16_t i = 0; i < enc.size(); ++i) fake.eeprom[i] = enc.next();
  }
};

TEST_F(SettingsStoreTest, BootWithErasedEepromUsesDefaultsAndSaysSo) {
  app.boot(lm::kResetPowerOn);
  const auto lines = fake.lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "# LineMaster 0.2.0 reset=PORF");
  EXPECT_EQ(lines[1], "# eeprom: empty, using built-in defaults");
  EXPECT_EQ(app.settings().config.kp_milli, lm::tuned_config().kp_milli);
  EXPECT_EQ(fake.tick_ms, lm::tuned_config().tick_ms);
}

TEST_F(SettingsStoreTest, BootLoadsAValidRecord) {
  lm::Settings s = lm::default_settings();
  s.config.base_pwm = 111;
  s.config.tick_ms = 25;
  s.robot.wheel_track_mm = 120;
  store(s);
  app.boot(lm::kResetWatchdog);
  const auto lines = fake.lines();
  EXPECT_EQ(lines[0], "# LineMaster 0.2.0 reset=WDRF");
  EXPECT_EQ(lines[1], "# eeprom: ok, settings loaded");
  EXPECT_EQ(app.settings().config.base_pwm, 111);
  EXPECT_EQ(app.settings().robot.wheel_track_mm, 120);
  EXPECT_EQ(fake.tick_ms, 25);
}

TEST_F(SettingsStoreTest, BootWithCorruptedRecordFallsBackWithMessage) {
  lm::Settings s = lm::default_settings();
  s.config.base_pwm = 111;
  store(s);
  fake.eeprom[7] ^= 0x10;
  app.boot(lm::kResetPowerOn);
  EXPECT_EQ(fake.lines()[1], "# eeprom: bad-crc, using built-in defaults");
  EXPECT_EQ(app.settings().config.base_pwm, lm::tuned_config().base_pwm);
}

TEST_F(SettingsStoreTest, SaveWritesARecordThatLoads) {
  boot();
  cmd("set base_pwm 123");
  EXPECT_EQ(cmd("save").rfind("OK saved " + std::to_string(lm::record_size()) + " B crc=", 0), 0u);
  lm::Settings loaded = lm::default_settings();
  ASSERT_EQ(lm::record_decode(fake.eeprom.data(), lm::record_size(), &loaded), lm::LoadResult::Ok);
  EXPECT_EQ(loaded.config.base_pwm, 123);
  lm::App fresh;  // after a reset the setting is back
  fake.tx.clear();
  fresh.boot(lm::kResetExternal);
  EXPECT_EQ(fresh.settings().config.base_pwm, 123);
}

TEST_F(SettingsStoreTest, SaveRunsInTheBackgroundAndRefusesChanges) {
  boot();
  fake.eeprom_async = true;
  EXPECT_EQ(cmd("save"), "");
  EXPECT_TRUE(app.saving());
  EXPECT_EQ(cmd("set kp 1"), "ERR busy: saving\r\n");
  EXPECT_EQ(cmd("save"), "ERR busy: saving\r\n");
  EXPECT_EQ(cmd("get kp"), "OK kp=" + kp_text() + "\r\n");  // reading is fine
  ticks(3);                                                 // the loop keeps running
  fake.finish_eeprom();
  fake.tx.clear();
  app.poll();
  EXPECT_EQ(fake.tx.rfind("OK saved ", 0), 0u);
  EXPECT_EQ(fake.eeprom_writes, 1);
}

TEST_F(SettingsStoreTest, EachSaveWritesTheOtherCopy) {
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
TEST_F(SettingsStoreTest, AResetDuringSaveKeepsTheSettingsSavedBefore) {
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

}  // namespace
