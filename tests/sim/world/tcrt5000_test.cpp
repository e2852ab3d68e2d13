#include "sim/world/tcrt5000.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace lmsim::world;

Track straight_track() {
  TrackSpec spec;
  spec.segments = {SegmentSpec::straight(200)};
  return Track::from_spec(spec, "test");
}

// Noiseless output across the tape (2 cm wide, centre at y = 0).
TEST(WorldTcrt5000, LevelsAcrossTheLine) {
  const Track t = straight_track();
  const Tcrt5000 ir;
  struct Case { double y_cm, mv, tol; };
  const Case cases[] = {
      {0, 3900, 1e-9},     // on black
      {0.7, 3900, 1e-9},   // spot still fully on the tape
      {1.0, 2300, 1e-6},   // half on: (700 + 3900) / 2
      {-1.0, 2300, 1e-6},
      {1.3, 700, 1e-9},    // off the tape
      {10, 700, 1e-9},     // white floor
  };
  for (const Case& c : cases) EXPECT_NEAR(ir.expected_mv(t, {100, c.y_cm}), c.mv, c.tol) << c.y_cm;
  EXPECT_GT(ir.expected_mv(t, {100, 0.9}), ir.expected_mv(t, {100, 1.1}));
}

TEST(WorldTcrt5000, NoiseSigma) {
  const Track t = straight_track();
  const Tcrt5000 ir;
  std::mt19937 rng(1);
  for (double y : {0.0, 5.0}) {
    double sum = 0, sum2 = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double v = ir.read_mv(t, {100, y}, rng);
      sum += v;
      sum2 += v * v;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(mean, y == 0 ? 3900 : 700, 0.5) << y;
    EXPECT_NEAR(sd, 10, 0.5) << y;  // rounding to whole mV adds 1/12 mV^2
    // The paper's consistency check: sigma < 8 LSB of 4.89 mV.
    EXPECT_LT(sd / (5000.0 / 1023), 8);
  }
}

TEST(WorldTcrt5000, OutputIsClampedToTheSupply) {
  const Track t = straight_track();
  TcrtParams p;
  p.black_mv = 5100;
  p.noise_sigma_mv = 50;
  const Tcrt5000 ir(p);
  std::mt19937 rng(2);
  for (int i = 0; i < 1000; ++i) EXPECT_LE(ir.read_mv(t, {100, 0}, rng), 5000);
}

// Ambient IR pulls both levels down by the same amount until the white level
// reaches the phototransistor's saturation floor; past that the contrast shrinks.
TEST(WorldTcrt5000, AmbientLightTable) {
  struct Case { double ambient_mv, white_mv, black_mv; };
  const Case cases[] = {
      {0, 700, 3900},      // indoors
      {300, 400, 3600},    // offset only, contrast intact
      {1500, 150, 2400},   // white saturated: contrast 2250 mV
      {3700, 150, 200},    // direct sunlight: hardly any contrast left
      {5000, 150, 150},
  };
  for (const Case& c : cases) {
    TcrtParams p;
    p.ambient_mv = c.ambient_mv;
    const Tcrt5000 ir(p);
    EXPECT_DOUBLE_EQ(ir.level_mv(0), c.white_mv) << c.ambient_mv;
    EXPECT_DOUBLE_EQ(ir.level_mv(1), c.black_mv) << c.ambient_mv;
  }
}

TEST(WorldTcrt5000, SameSeedSameReadings) {
  const Track t = straight_track();
  const Tcrt5000 ir;
  std::mt19937 a(5), b(5);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(ir.read_mv(t, {100, 0.9}, a), ir.read_mv(t, {100, 0.9}, b));
}

}  // namespace
