#include "params.h"

#include "contract/params.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace {

std::string format(const lm::Settings& s, const char* name) {
  char buf[48];
  lm::Text t(buf, sizeof buf);
  lm::param_format(t, s, static_cast<uint8_t>(lm::param_find(name)));
  return t.c_str();
}

TEST(Params, NamesAreUniqueAndFindable) {
  std::set<std::string> names;
  for (uint8_t i = 0; i < lm::param_count(); ++i) {
    lm::ParamInfo info;
    lm::param_info(i, &info);
    const char* name = lm::param_flash_name(i);
    EXPECT_TRUE(names.insert(name).second) << name;
    EXPECT_EQ(lm::param_find(name), i);
    EXPECT_LE(info.min, info.max) << name;
  }
  EXPECT_EQ(lm::param_find("nope"), -1);
  EXPECT_EQ(lm::param_find(""), -1);
  EXPECT_EQ(lm::param_find("k"), -1);  // prefixes do not match
}

// Every default lies inside its documented range, so a fresh record always loads.
TEST(Params, DefaultsAreInRange) {
  for (const lm::Settings& s : {lm::default_settings(), lm::Settings{lm::paper_config(), lm::default_calibration(), lm::nominal_robot()}}) {
    for (uint8_t i = 0; i < lm::param_count(); ++i) {
      lm::ParamInfo info;
      lm::param_info(i, &info);
      EXPECT_TRUE(lm::param_in_range(info, lm::param_get_raw(s, i))) << lm::param_flash_name(i);
    }
  }
}

TEST(Params, FormatsWithUnitsScale) {
  const lm::Settings s{lm::paper_config(), lm::default_calibration(), lm::nominal_robot()};
  EXPECT_EQ(format(s, "kp"), "kp=4.800");
  EXPECT_EQ(format(s, "ki"), "ki=22.000");
  EXPECT_EQ(format(s, "kd"), "kd=0.180");
  EXPECT_EQ(format(s, "i_limit"), "i_limit=50.000");
  EXPECT_EQ(format(s, "temp_c"), "temp_c=20.0");
  EXPECT_EQ(format(s, "line_mode"), "line_mode=binary");
  EXPECT_EQ(format(s, "controller"), "controller=pid");
  EXPECT_EQ(format(s, "search_dir"), "search_dir=last");
  EXPECT_EQ(format(s, "base_pwm"), "base_pwm=150");
  EXPECT_EQ(format(s, "white_l"), "white_l=150");
  EXPECT_EQ(format(s, "trim"), "trim=0");
}

TEST(Params, SetTable) {
  struct Case { const char* name; const char* value; lm::SetResult result; const char* shown; };
  const Case cases[] = {
      {"kp", "5.2", lm::SetResult::Ok, "kp=5.200"},
      {"kp", "1000", lm::SetResult::Ok, "kp=1000.000"},
      {"kp", "1000.001", lm::SetResult::OutOfRange, "kp=1000.000"},
      {"kp", "-1", lm::SetResult::OutOfRange, "kp=1000.000"},
      {"kp", "abc", lm::SetResult::BadValue, "kp=1000.000"},
      {"kp", "1.0001", lm::SetResult::TooManyDecimals, "kp=1000.000"},
      {"base_pwm", "255", lm::SetResult::Ok, "base_pwm=255"},
      {"base_pwm", "256", lm::SetResult::OutOfRange, "base_pwm=255"},
      {"base_pwm", "1.5", lm::SetResult::TooManyDecimals, "base_pwm=255"},
      {"tick_ms", "9", lm::SetResult::OutOfRange, "tick_ms=20"},
      {"tick_ms", "20", lm::SetResult::Ok, "tick_ms=20"},
      {"temp_c", "-12.5", lm::SetResult::Ok, "temp_c=-12.5"},
      {"temp_c", "86", lm::SetResult::OutOfRange, "temp_c=-12.5"},
      {"controller", "onoff", lm::SetResult::Ok, "controller=onoff"},
      {"controller", "pi", lm::SetResult::BadValue, "controller=onoff"},
      {"controller", "pidx", lm::SetResult::BadValue, "controller=onoff"},
      {"controller", "1", lm::SetResult::BadValue, "controller=onoff"},
      {"line_mode", "weighted", lm::SetResult::Ok, "line_mode=weighted"},
      {"recover_dir", "left", lm::SetResult::Ok, "recover_dir=left"},
      {"recover_dir", "last", lm::SetResult::Ok, "recover_dir=last"},
      {"black_r", "1024", lm::SetResult::OutOfRange, "black_r=800"},
      {"trim", "-501", lm::SetResult::OutOfRange, "trim=0"},
      {"trim", "-500", lm::SetResult::Ok, "trim=-500"},
  };
  lm::Settings s = lm::default_settings();
  for (const auto& c : cases) {
    EXPECT_EQ(lm::param_set_text(s, static_cast<uint8_t>(lm::param_find(c.name)), c.value), c.result)
        << c.name << " " << c.value;
    EXPECT_EQ(format(s, c.name), c.shown) << c.name << " " << c.value;
  }
}

TEST(Params, SetReachesTheConfigField) {
  lm::Settings s = lm::default_settings();
  lm::param_set_text(s, static_cast<uint8_t>(lm::param_find("ki")), "22");
  EXPECT_EQ(s.config.ki_milli, 22000);
  lm::param_set_text(s, static_cast<uint8_t>(lm::param_find("search_ms")), "30000");
  EXPECT_EQ(s.config.search_timeout_ms, 30000);
  lm::param_set_text(s, static_cast<uint8_t>(lm::param_find("white_r")), "123");
  EXPECT_EQ(s.cal.right.white, 123);
  lm::param_set_text(s, static_cast<uint8_t>(lm::param_find("search_dir")), "right");
  EXPECT_EQ(s.config.search_turn, lm::TurnDir::Right);
}

TEST(Params, RangeText) {
  char buf[48];
  lm::Text t(buf, sizeof buf);
  lm::param_format_range(t, static_cast<uint8_t>(lm::param_find("controller")));
  EXPECT_STREQ(t.c_str(), "pid|onoff");
  lm::Text u(buf, sizeof buf);
  lm::param_format_range(u, static_cast<uint8_t>(lm::param_find("kd")));
  EXPECT_STREQ(u.c_str(), "0..100");
  lm::Text v(buf, sizeof buf);
  lm::param_format_range(v, static_cast<uint8_t>(lm::param_find("search_dir")));
  EXPECT_STREQ(v.c_str(), "left|right|last");
}

// The names come from contract/params.h, in its order, one row each.
TEST(Params, NamesAreTheContractsInItsOrder) {
  ASSERT_EQ(lm::param_count(), lm::kParamCount);
  for (uint8_t i = 0; i < lm::param_count(); ++i)
    EXPECT_STREQ(lm::param_flash_name(i), lm::param_text(static_cast<lm::Param>(i)));
}

TEST(Params, TooManyDecimalsIsToldApartFromNotANumber) {
  lm::Settings s = lm::default_settings();
  const uint8_t kp = static_cast<uint8_t>(lm::param_find("kp"));
  const uint8_t temp = static_cast<uint8_t>(lm::param_find("temp_c"));
  const uint8_t pwm = static_cast<uint8_t>(lm::param_find("base_pwm"));
  EXPECT_EQ(lm::param_set_text(s, kp, "120.5555"), lm::SetResult::TooManyDecimals);
  EXPECT_EQ(lm::param_set_text(s, temp, "21.25"), lm::SetResult::TooManyDecimals);
  EXPECT_EQ(lm::param_set_text(s, pwm, "1.5"), lm::SetResult::TooManyDecimals);
  EXPECT_EQ(lm::param_set_text(s, kp, "1.2.3"), lm::SetResult::BadValue);
  EXPECT_EQ(lm::param_set_text(s, kp, "."), lm::SetResult::BadValue);
  EXPECT_EQ(lm::param_set_text(s, kp, "-"), lm::SetResult::BadValue);
  EXPECT_EQ(lm::param_set_text(s, kp, "1e3"), lm::SetResult::BadValue);
  EXPECT_EQ(lm::param_get_raw(s, kp), lm::tuned_config().kp_milli);  // nothing changed
}

}  // namespace
