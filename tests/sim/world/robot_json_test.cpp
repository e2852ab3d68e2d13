// Robot files (robot_spec.h): defaults, every key, the shipped robots, and
// every kind of bad input with a message naming the file and the key.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "sim/error.h"
#include "sim/world/robot_spec.h"

namespace {

using namespace lmsim::world;

std::string message_of(const std::string& text, const std::string& source = "robots/x.json") {
  try {
    parse_robot_json(text, source);
  } catch (const lmsim::SimError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string shipped(const std::string& name) { return std::string(LM_SOURCE_DIR) + "/sim/robots/" + name + ".json"; }

TEST(WorldRobotJson, EmptyObjectIsTheNominalRobot) {
  RobotSpec expected;
  expected.name = "mine";
  EXPECT_EQ(parse_robot_json("{}", "mem", "mine"), expected);
  EXPECT_EQ(parse_robot_json("{}", "mem", "").name, "robot");
}

TEST(WorldRobotJson, ReadsEveryKey) {
  const RobotSpec r = parse_robot_json(R"({
    "name": "demo", "description": "d", "note": "n",
    "wheel_track_cm": 16, "wheel_diameter_cm": 6.7, "chassis_length_cm": 22, "chassis_width_cm": 17,
    "axle_from_front_cm": 15, "sensor_ahead_cm": 9, "sensor_spacing_cm": 3.5,
    "sonar_ahead_cm": 13, "sonar_offset_cm": -1,
    "motor_gain": {"left": 0.9, "right": 1.1}, "battery_v": 8.0, "bridge_drop_v": 1.8,
    "dead_band_v": 0.5, "motor_lag_s": 0.1,
    "ir_white_mv": {"left": 650, "right": 750}, "ir_black_mv": 3500,
    "ir_noise_mv": 12, "sonar_noise_cm": 0.5})",
                                       "mem");
  EXPECT_EQ(r.name, "demo");
  EXPECT_EQ(r.description, "d");
  EXPECT_EQ(r.note, "n");
  EXPECT_EQ(r.wheel_track_cm, 16);
  EXPECT_EQ(r.wheel_diameter_cm, 6.7);
  EXPECT_EQ(r.chassis_length_cm, 22);
  EXPECT_EQ(r.chassis_width_cm, 17);
  EXPECT_EQ(r.axle_from_front_cm, 15);
  EXPECT_EQ(r.sensor_ahead_cm, 9);
  EXPECT_EQ(r.sensor_spacing_cm, 3.5);
  EXPECT_EQ(r.sonar_ahead_cm, 13);
  EXPECT_EQ(r.sonar_offset_cm, -1);
  EXPECT_EQ(r.motor_gain[0], 0.9);
  EXPECT_EQ(r.motor_gain[1], 1.1);
  EXPECT_EQ(r.battery_v, 8.0);
  EXPECT_EQ(r.bridge_drop_v, 1.8);
  EXPECT_EQ(r.dead_band_v, 0.5);
  EXPECT_EQ(r.motor_lag_s, 0.1);
  EXPECT_EQ(r.ir_white_mv[0], 650);
  EXPECT_EQ(r.ir_white_mv[1], 750);
  EXPECT_EQ(r.ir_black_mv[0], 3500);
  EXPECT_EQ(r.ir_black_mv[1], 3500);
  EXPECT_EQ(r.ir_noise_mv, 12);
  EXPECT_EQ(r.sonar_noise_cm, 0.5);
}

TEST(WorldRobotJson, OneSideLeftOutKeepsItsDefault) {
  const RobotSpec r = parse_robot_json(R"({"motor_gain": {"left": 0.85}})", "mem");
  EXPECT_EQ(r.motor_gain[0], 0.85);
  EXPECT_EQ(r.motor_gain[1], 1.0);
}

TEST(WorldRobotJson, TextRoundTrips) {
  RobotSpec r;
  r.name = "round";
  r.note = "trip";
  r.motor_gain = {0.87, 1.05};
  r.ir_white_mv = {640, 710};
  r.battery_v = 6.9;
  EXPECT_EQ(parse_robot_json(robot_json_text(r), "mem"), r);
  EXPECT_EQ(parse_robot_json(robot_json_text(RobotSpec{}), "mem"), RobotSpec{});
}

TEST(WorldRobotJson, FileStemNamesARobotWithoutName) {
  const std::string path = testing::TempDir() + "/robot_json_stem_bot.json";
  std::ofstream(path) << R"({"battery_v": 8.4})";
  const RobotSpec r = load_robot_file(path);
  EXPECT_EQ(r.name, "robot_json_stem_bot");
  EXPECT_EQ(r.battery_v, 8.4);
}

TEST(WorldRobotJson, ShippedNominalIsTheDefault) {
  RobotSpec r = load_robot_file(shipped("nominal"));
  EXPECT_FALSE(r.description.empty());
  r.description.clear();
  EXPECT_EQ(r, RobotSpec{});
}

TEST(WorldRobotJson, ShippedExamplesLoadAndDiffer) {
  for (const char* name : {"weak-left-motor", "wide-track", "tired-battery"}) {
    SCOPED_TRACE(name);
    const RobotSpec r = load_robot_file(shipped(name));
    EXPECT_EQ(r.name, name);
    RobotSpec same = r;
    same.name = "nominal";
    same.description.clear();
    EXPECT_NE(same, RobotSpec{});
  }
  EXPECT_EQ(load_robot_file(shipped("weak-left-motor")).motor_gain[0], 0.85);
}

struct Bad {
  const char* text;
  const char* message;  // the whole message after "robots/x.json: "
};

TEST(WorldRobotJson, BadInputNamesFileAndKey) {
  const Bad cases[] = {
      {R"({"wheelbase_cm": 14})", "unknown key 'wheelbase_cm' (expected one of name, description, note, "
                                  "wheel_track_cm, wheel_diameter_cm, chassis_length_cm, chassis_width_cm, "
                                  "axle_from_front_cm, sensor_ahead_cm, sensor_spacing_cm, sonar_ahead_cm, "
                                  "sonar_offset_cm, motor_gain, battery_v, bridge_drop_v, dead_band_v, motor_lag_s, "
                                  "ir_white_mv, ir_black_mv, ir_noise_mv, sonar_noise_cm)"},
      {R"({"wheel_track_cm": "14"})", "wheel_track_cm: expected a number, got \"14\""},
      {R"({"name": 3})", "name: expected a string, got 3"},
      {R"({"battery_v": true})", "battery_v: expected a number, got true"},
      {R"({"motor_gain": [1, 1]})", "motor_gain: expected a number or {\"left\": .., \"right\": ..}, got [1,1]"},
      {R"({"motor_gain": {"left": "x"}})", "motor_gain.left: expected a number, got \"x\""},
      {R"({"motor_gain": {"middle": 1}})", "motor_gain.middle: unknown key (expected left, right)"},
      {R"({"motor_gain": {"left": -1}})", "motor_gain.left: expected a number in (0, 5], got -1"},
      {R"({"wheel_track_cm": 0})", "wheel_track_cm: expected a number in (0, 50], got 0"},
      {R"({"wheel_diameter_cm": 31})", "wheel_diameter_cm: expected a number in (0, 30], got 31"},
      {R"({"axle_from_front_cm": 25})", "axle_from_front_cm: expected a number in [0, 20], got 25"},
      {R"({"sonar_offset_cm": 30})", "sonar_offset_cm: expected a number in [-25, 25], got 30"},
      {R"({"motor_lag_s": 0})", "motor_lag_s: expected a number in (0, 2], got 0"},
      {R"({"ir_noise_mv": -1})", "ir_noise_mv: expected a number in [0, 500], got -1"},
      {R"({"battery_v": 2.2})",
       "battery_v: 2.2 V leaves the motors nothing: expected more than bridge_drop_v + dead_band_v (2.367 V)"},
      {R"({"ir_white_mv": 4000})",
       "ir_black_mv.left: expected a number above ir_white_mv.left (4000; black tape reads higher), got 3900"},
      {R"({"ir_black_mv": {"right": 6000}})", "ir_black_mv.right: expected a number in [0, 5000], got 6000"},
      {R"([1, 2])", "expected a JSON object at the top level, got [1,2]"},
      {"{\"battery_v\": 7.4,\n \"motor_lag_s\" 0.1}", "not valid JSON at line 2, column 18: syntax error while "
                                                      "parsing object separator - unexpected number literal; expected "
                                                      "':'"},
      {"", "not valid JSON at line 1, column 1: syntax error while parsing value - unexpected end of input; "
           "expected '[', '{', or a literal"},
      {R"({"battery_v": 1e999})", "not valid JSON: number overflow parsing '1e999'"},
  };
  for (const Bad& c : cases) {
    SCOPED_TRACE(c.text);
    EXPECT_EQ(message_of(c.text), std::string("robots/x.json: ") + c.message);
  }
}

TEST(WorldRobotJson, MissingFileIsNamed) {
  try {
    load_robot_file("/no/such/robot.json");
    FAIL() << "no error";
  } catch (const lmsim::SimError& e) {
    EXPECT_EQ(std::string(e.what()), "/no/such/robot.json: cannot read the robot file");
  }
}

}  // namespace
