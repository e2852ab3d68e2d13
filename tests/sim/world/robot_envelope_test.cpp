// The envelope (robot_envelope.h): ranges that hold their nominal values,
// keys a robot file has, and a joint draw inside every range.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "sim/world/robot_envelope.h"
#include "sim/world/robot_spec.h"

namespace {

using namespace lmsim::world;

TEST(WorldRobotEnvelope, EveryRangeHoldsTheNominalRobot) {
  const Build nominal;
  std::set<std::string> keys;
  for (const EnvelopeParam& p : envelope()) {
    SCOPED_TRACE(p.key);
    EXPECT_TRUE(keys.insert(p.key).second) << "listed twice";
    EXPECT_LT(p.lo, p.hi);
    EXPECT_LE(p.lo, p.nominal);
    EXPECT_GE(p.hi, p.nominal);
    EXPECT_EQ(p.get(nominal), p.nominal);
    EXPECT_FALSE(p.why.empty());
  }
}

TEST(WorldRobotEnvelope, KeysAreRobotFileKeysOrTheTape) {
  const std::vector<std::string>& file_keys = robot_keys();
  for (const EnvelopeParam& p : envelope()) {
    SCOPED_TRACE(p.key);
    const std::string top = p.key.substr(0, p.key.find('.'));
    EXPECT_TRUE(top == "line_width_cm" || std::find(file_keys.begin(), file_keys.end(), top) != file_keys.end());
  }
  EXPECT_NE(envelope_param("battery_v"), nullptr);
  EXPECT_EQ(envelope_param("wheelbase_cm"), nullptr);
}

TEST(WorldRobotEnvelope, SetChangesOnlyItsParameter) {
  for (const EnvelopeParam& p : envelope()) {
    SCOPED_TRACE(p.key);
    Build b;
    p.set(b, p.hi);
    EXPECT_EQ(p.get(b), p.hi);
    for (const EnvelopeParam& q : envelope()) {
      if (q.key != p.key) {
        EXPECT_EQ(q.get(b), q.nominal) << q.key;
      }
    }
  }
}

TEST(WorldRobotEnvelope, EdgesAreRunnableRobots) {
  for (const EnvelopeParam& p : envelope())
    for (double v : {p.lo, p.hi}) {
      Build b;
      p.set(b, v);
      EXPECT_NO_THROW(validate(b.robot, p.key));
    }
}

TEST(WorldRobotEnvelope, JointDrawIsInsideEveryRangeAndRepeatable) {
  std::mt19937 a(11), b(11);
  bool differs = false;
  for (int i = 0; i < 50; ++i) {
    const Build x = draw_build(a, "x"), y = draw_build(b, "x");
    EXPECT_EQ(x.robot, y.robot);
    EXPECT_EQ(x.line_width_cm, y.line_width_cm);
    EXPECT_EQ(x.robot.name, "x");
    EXPECT_NO_THROW(validate(x.robot, "drawn"));
    for (const EnvelopeParam& p : envelope()) {
      EXPECT_GE(p.get(x), p.lo) << p.key;
      EXPECT_LE(p.get(x), p.hi) << p.key;
    }
    differs = differs || x.robot.motor_gain[0] != x.robot.motor_gain[1];
  }
  EXPECT_TRUE(differs);  // the two motors are drawn independently
}

}  // namespace
