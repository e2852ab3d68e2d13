#include "sim/world/sonar_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace lmsim::world;

SonarParams noiseless() {
  SonarParams p;
  p.noise_sigma_cm = 0;
  p.p_dropout = 0;
  p.p_false_echo = 0;
  return p;
}

// A 10 x 10 cm box whose near face is `face_cm` ahead of the origin.
std::vector<Obstacle> box_ahead(double face_cm, double lateral_cm = 0) {
  return {make_obstacle({face_cm + 5, lateral_cm, 0}, 10, 10)};
}

TEST(WorldSonar, DistanceStraightAheadTable) {
  const SonarModel exact(noiseless());
  std::mt19937 rng(1);
  for (double d : {2.5, 5.0, 10.0, 20.0, 30.0, 40.0, 100.0, 250.0, 399.0}) {
    const auto truth = exact.true_distance_cm({0, 0, 0}, box_ahead(d));
    ASSERT_TRUE(truth) << d;
    EXPECT_NEAR(*truth, d, 1e-9);
    const auto m = exact.measure_cm({0, 0, 0}, box_ahead(d), rng);
    ASSERT_TRUE(m) << d;
    EXPECT_NEAR(*m, d, 0.15 + 1e-9) << d;                                // 3 mm steps
    EXPECT_NEAR(std::remainder(*m, 0.3), 0, 1e-9) << d;
  }
}

TEST(WorldSonar, OutOfRangeTable) {
  const SonarModel exact(noiseless());
  struct Case { double face_cm, lateral_cm; const char* what; };
  const Case cases[] = {
      {1.5, 0, "inside the 2 cm blind zone"},
      {401, 0, "beyond 400 cm"},
      {100, 30, "outside the cone (the near edge is 14 degrees off axis)"},
      {-20, 0, "behind"},
  };
  for (const Case& c : cases) EXPECT_FALSE(exact.true_distance_cm({0, 0, 0}, box_ahead(c.face_cm, c.lateral_cm))) << c.what;
}

TEST(WorldSonar, ConeEdgeSeesAnOffsetBox) {
  const SonarModel exact(noiseless());
  // Box centred 12 cm left at 100 cm: its right edge (y = 7) enters the 7.5-degree cone edge.
  const auto d = exact.true_distance_cm({0, 0, 0}, box_ahead(100, 12));
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, std::hypot(100.0, 7.0), 1e-9);
  // Turning the sonar towards it: the nearest point of the face.
  const auto d2 = exact.true_distance_cm({0, 0, std::atan2(12.0, 100.0)}, box_ahead(100, 12));
  ASSERT_TRUE(d2);
  EXPECT_NEAR(*d2, std::hypot(100.0, 7.0), 1e-9);
}

TEST(WorldSonar, NearestOfSeveral) {
  const SonarModel exact(noiseless());
  std::vector<Obstacle> boxes = box_ahead(80);
  boxes.push_back(box_ahead(35)[0]);
  EXPECT_NEAR(*exact.true_distance_cm({0, 0, 0}, boxes), 35, 1e-9);
}

TEST(WorldSonar, NoiseSigma) {
  const SonarParams p = [] { SonarParams q = noiseless(); q.noise_sigma_cm = 0.3; return q; }();
  const SonarModel sonar(p);
  std::mt19937 rng(2);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double v = *sonar.measure_cm({0, 0, 0}, box_ahead(30), rng);
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 30, 0.02);
  EXPECT_NEAR(sd, std::sqrt(0.09 + 0.09 / 12), 0.02);  // noise and quantization
}

TEST(WorldSonar, DropoutAndFalseEchoRates) {
  const SonarModel sonar;  // defaults: 0.5 % dropouts, 0.3 % false echoes
  std::mt19937 rng(3);
  const int n = 200000;
  int dropped = 0;
  for (int i = 0; i < n; ++i)
    if (!sonar.measure_cm({0, 0, 0}, box_ahead(30), rng)) ++dropped;
  EXPECT_NEAR(dropped / double(n), 0.005, 0.0008);

  int echoes = 0;
  double sum = 0;
  const std::vector<Obstacle> none;
  for (int i = 0; i < n; ++i) {
    if (const auto d = sonar.measure_cm({0, 0, 0}, none, rng)) {
      ++echoes;
      sum += *d;
      EXPECT_GE(*d, 2);
      EXPECT_LE(*d, 400);
    }
  }
  EXPECT_NEAR(echoes / double(n), 0.003, 0.0006);
  EXPECT_NEAR(sum / echoes, 201, 20);  // uniform over 2..400 cm
}

TEST(WorldSonar, SameSeedSameReadings) {
  const SonarModel sonar;
  std::mt19937 a(7), b(7);
  for (int i = 0; i < 200; ++i) EXPECT_EQ(sonar.measure_cm({0, 0, 0}, box_ahead(50), a), sonar.measure_cm({0, 0, 0}, box_ahead(50), b));
}

}  // namespace
