#include "sim/world/robot.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace lmsim::world;
using lmsim::WheelCommand;

constexpr double kDt = 0.001;

RobotParams quiet() {  // no noise, no slip, nominal motors
  RobotParams p;
  p.motor.noise_rel = 0;
  p.motor.traction_limit_m_s2 = 0;
  return p;
}

void run(Robot& r, double seconds, WheelCommand cmd, std::mt19937& rng, double dt = kDt) {
  for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i) r.step(dt, cmd, rng);
}

TEST(WorldRobot, SensorAndChassisPlacement) {
  Robot r(quiet());
  r.set_pose({0, 0, 0});
  EXPECT_NEAR(r.ir_sensor_position(0).x_cm, 8, 1e-12);
  EXPECT_NEAR(r.ir_sensor_position(0).y_cm, 1.5, 1e-12);  // left
  EXPECT_NEAR(r.ir_sensor_position(1).y_cm, -1.5, 1e-12);
  EXPECT_NEAR(r.sonar_pose().x_cm, 14, 1e-12);  // front edge
  const Quad f = r.footprint();
  const Vec2 want[4] = {{-6, -7.5}, {14, -7.5}, {14, 7.5}, {-6, 7.5}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(f[i].x_cm, want[i].x_cm, 1e-12) << i;
    EXPECT_NEAR(f[i].y_cm, want[i].y_cm, 1e-12) << i;
  }
  r.set_pose({10, 20, kPi / 2});  // facing +y: left is -x
  EXPECT_NEAR(r.ir_sensor_position(0).x_cm, 8.5, 1e-12);
  EXPECT_NEAR(r.ir_sensor_position(0).y_cm, 28, 1e-12);
  EXPECT_NEAR(r.sonar_pose().y_cm, 34, 1e-12);
  EXPECT_NEAR(r.sonar_pose().heading_rad, kPi / 2, 1e-12);
}

TEST(WorldRobot, DrivesStraightAtThePapersSpeed) {
  std::mt19937 rng(1);
  Robot r(quiet());
  run(r, 2.0, {150, 150, false, false}, rng);
  EXPECT_NEAR(r.speed_m_s(), 0.40, 0.01);
  EXPECT_EQ(r.pose().y_cm, 0);
  EXPECT_EQ(r.pose().heading_rad, 0);
  // 2 s at 0.398 m/s, less the lag's 0.08 s: 76.4 cm
  EXPECT_NEAR(r.pose().x_cm, 39.8 * (2.0 - 0.08), 0.5);
}

TEST(WorldRobot, SpinsInPlace) {
  std::mt19937 rng(2);
  Robot r(quiet());
  r.set_pose({100, 50, 0});
  run(r, 1.0, {-150, 150, false, false}, rng);
  EXPECT_NEAR(r.pose().x_cm, 100, 1e-9);
  EXPECT_NEAR(r.pose().y_cm, 50, 1e-9);
  EXPECT_NEAR(r.speed_m_s(), 0, 1e-12);
  EXPECT_NEAR(r.yaw_rate_rad_s(), 2 * 39.8 / 14.0, 0.05);  // counter-clockwise: left wheel backwards
}

TEST(WorldRobot, TurnRadiusTable) {
  struct Case { int left, right; };
  const Case cases[] = {{100, 200}, {200, 100}, {150, 175}, {0, 150}, {-100, 200}};
  for (const Case& c : cases) {
    std::mt19937 rng(3);
    Robot r(quiet());
    run(r, 2.0, {c.left, c.right, false, false}, rng);  // steady wheel speeds
    const double vl = r.wheel_speed_m_s(0), vr = r.wheel_speed_m_s(1);
    const double radius = 14.0 / 2 * (vr + vl) / (vr - vl);  // + = centre on the left
    const Pose p0 = r.pose();
    const Vec2 centre = p0.at(0, radius);
    const double h0 = p0.heading_rad;
    for (int i = 0; i < 10; ++i) {
      run(r, 0.1, {c.left, c.right, false, false}, rng);
      EXPECT_NEAR(distance(r.pose().position(), centre), std::fabs(radius), 1e-6) << c.left << "/" << c.right;
    }
    EXPECT_NEAR(wrap_angle(r.pose().heading_rad - h0 - (vr - vl) * 100 / 14.0 * 1.0), 0, 1e-9);
  }
}

// Exact arcs: with constant wheel speeds, one big step lands where 1000 small ones do.
TEST(WorldRobot, ArcIntegrationIsExactForConstantSpeeds) {
  std::mt19937 rng(4);
  Robot fine(quiet()), coarse(quiet());
  const WheelCommand cmd{90, 210, false, false};
  run(fine, 3.0, cmd, rng);
  run(coarse, 3.0, cmd, rng);
  run(fine, 1.0, cmd, rng, 0.001);
  run(coarse, 1.0, cmd, rng, 0.5);
  EXPECT_NEAR(fine.pose().x_cm, coarse.pose().x_cm, 1e-6);
  EXPECT_NEAR(fine.pose().y_cm, coarse.pose().y_cm, 1e-6);
  EXPECT_NEAR(wrap_angle(fine.pose().heading_rad - coarse.pose().heading_rad), 0, 1e-9);
}

TEST(WorldRobot, MotorSpreadMakesItVeer) {
  std::mt19937 rng(5);
  RobotParams p = quiet();
  p.motor_gain = {1.03, 0.97};  // left wheel faster: drifts right
  Robot r(p);
  run(r, 2.0, {150, 150, false, false}, rng);
  EXPECT_LT(r.pose().heading_rad, -0.1);
  EXPECT_LT(r.pose().y_cm, -1);
}

TEST(WorldRobot, ObstacleBlocksMotion) {
  std::mt19937 rng(6);
  const std::vector<Obstacle> boxes = {make_obstacle({50, 0, 0}, 10, 10)};  // face at x = 45
  Robot r(quiet());
  r.set_obstacles(&boxes);
  run(r, 3.0, {150, 150, false, false}, rng);
  EXPECT_TRUE(r.touching());
  EXPECT_EQ(r.collisions(), 1);
  EXPECT_GT(r.blocked_steps(), 1000);
  const double front = r.pose().x_cm + 14;
  EXPECT_LE(front, 45);
  EXPECT_GT(front, 44.5);                   // stopped within one step of the face
  EXPECT_NEAR(r.speed_m_s(), 0.398, 0.01);  // wheels still turning against it
  const double x = r.pose().x_cm;
  run(r, 0.5, {150, 150, false, false}, rng);
  EXPECT_EQ(r.pose().x_cm, x);
  run(r, 1.0, {-150, -150, false, false}, rng);  // back away
  EXPECT_FALSE(r.touching());
  EXPECT_LT(r.pose().x_cm, x - 5);
  EXPECT_EQ(r.collisions(), 1);  // creeping back in while reversing is the same contact
  run(r, 2.0, {150, 150, false, false}, rng);  // and again
  EXPECT_TRUE(r.touching());
  EXPECT_EQ(r.collisions(), 2);
}

TEST(WorldRobot, SameSeedSameRun) {
  auto drive = [](unsigned seed) {
    std::mt19937 rng(seed);
    Robot r;  // defaults: noise and slip on
    for (int i = 0; i < 3000; ++i) r.step(kDt, {120 + (i / 300) * 10, 160 - (i / 400) * 10, false, false}, rng);
    return r.pose();
  };
  const Pose a = drive(9), b = drive(9), c = drive(10);
  EXPECT_EQ(a.x_cm, b.x_cm);
  EXPECT_EQ(a.y_cm, b.y_cm);
  EXPECT_EQ(a.heading_rad, b.heading_rad);
  EXPECT_NE(a.x_cm, c.x_cm);
}

}  // namespace
