#include "sim/experiment/trace_measures.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/obstacle.h"

namespace {

using namespace lmsim;
using namespace lmsim::experiment;

// A robot driving along +x at v cm/s from x0, lateral error e(t), sampled at 240 Hz.
std::vector<twin::Sample> drive(double v_cm_s, double x0, double duration_s, double lateral_cm = 0,
                                lm::RunState state = lm::RunState::Follow) {
  std::vector<twin::Sample> s;
  for (int i = 0; i <= static_cast<int>(duration_s * 240); ++i) {
    const double t = i / 240.0;
    s.push_back(twin::Sample{t, x0 + v_cm_s * t, lateral_cm, 0, x0 + v_cm_s * t, lateral_cm, state});
  }
  return s;
}

TEST(ExperimentTraceMeasures, StretchSpeed) {
  const std::vector<twin::Sample> s = drive(40, 0, 20);
  EXPECT_NEAR(stretch_speed_m_s(s, 100, 500), 0.40, 0.002);
  EXPECT_EQ(stretch_speed_m_s(s, 100, 900), -1);  // never got there
  // Frames far off the line do not count as progress.
  EXPECT_EQ(stretch_speed_m_s(drive(40, 0, 20, 30), 100, 500), -1);
}

TEST(ExperimentTraceMeasures, WindowRmseOnlyWhileFollowing) {
  std::vector<twin::Sample> s = drive(40, 0, 4, 2.0);
  for (twin::Sample& f : s)
    if (f.t_s > 2) f.state = lm::RunState::Search;
  EXPECT_NEAR(window_rmse_cm(s, 0, 10), 2.0, 1e-12);
  EXPECT_EQ(window_rmse_cm(s, 3, 4), 0);
}

TEST(ExperimentTraceMeasures, SonarTruthToABoxAhead) {
  // Sonar 14 cm ahead of the axle; a 10 x 10 box centred at x = 50: near face at 45.
  const std::vector<world::Obstacle> box = {world::make_obstacle(world::Pose{50, 0, 0}, 10, 10)};
  struct Case {
    double axle_x, heading_rad, truth;
  };
  const Case cases[] = {{0, 0, 31}, {21, 0, 10}, {31, 0, 0}, {0, 3.14159, -1}, {0, 0.5, -1}};
  for (const Case& c : cases) {
    const twin::Sample f{0, c.axle_x, 0, c.heading_rad, 0, 0, lm::RunState::Follow};
    EXPECT_NEAR(sonar_truth_cm(f, box), c.truth, 1e-9) << c.axle_x << " " << c.heading_rad;
  }
  const std::vector<twin::Sample> s = drive(40, 0, 2);
  EXPECT_NEAR(first_within_s(s, box, 25), (31 - 25) / 40.0, 1.0 / 240 + 1e-9);
  EXPECT_EQ(first_within_s(s, {}, 25), -1);
}

TEST(ExperimentTraceMeasures, ChassisGapToTheBox) {
  // Chassis 20 x 15 cm, front 14 cm ahead of the axle; box x 45..55, y -5..5.
  const std::vector<world::Obstacle> box = {world::make_obstacle(world::Pose{50, 0, 0}, 10, 10)};
  struct Case {
    double x, y, heading_rad, gap;
  };
  const Case cases[] = {{0, 0, 0, 31},       {21, 0, 0, 10},         {31, 0, 0, 0},  {35, 0, 0, 0},
                        {50, 20, 0, 20 - 7.5 - 5}, {50, 0, 3.14159265358979, 0}};
  for (const Case& c : cases) {
    const twin::Sample f{0, c.x, c.y, c.heading_rad, 0, 0, lm::RunState::Avoid};
    EXPECT_NEAR(chassis_gap_cm(f, box), c.gap, 1e-6) << c.x << " " << c.y;
  }
  EXPECT_EQ(chassis_gap_cm(twin::Sample{0, 0, 0, 0, 0, 0, lm::RunState::Avoid}, {}), -1);
  EXPECT_NEAR(min_gap_cm(drive(40, 0, 2), box, 0, 0.5), 31 - 20, 1e-9);
  EXPECT_EQ(min_gap_cm(drive(40, 0, 2), box, 5, 6), -1);
}

TEST(ExperimentTraceMeasures, DecimateKeepsTheFirstAndTheSpacing) {
  const std::vector<twin::Sample> s = drive(40, 0, 1);
  const std::vector<twin::Sample> d = decimate(s, 0.1);
  ASSERT_EQ(d.size(), 11u);
  EXPECT_EQ(d.front().t_s, 0);
  for (size_t i = 1; i < d.size(); ++i) EXPECT_NEAR(d[i].t_s - d[i - 1].t_s, 0.1, 1.0 / 240);
}

}  // namespace
