// lmsim bench on the real firmware: it measures the firmware's own periods and
// the obstacle reaction, whose target (issue 13) is a mean of at most 100 ms
// from a box at 15 cm to the brake. The latency is simulated time, so the
// figure is the same on any machine.
#include "sim/bench.h"

#include <gtest/gtest.h>

namespace {

lmsim::BenchOptions quick() {
  lmsim::BenchOptions o;
  o.elf = LM_FIRMWARE_ELF;
  o.seconds = 1;
  o.latency_trials = 6;
  return o;
}

TEST(Bench, MeasuresTheFirmwaresOwnPeriods) {
  const lmsim::BenchReport r = lmsim::run_bench(quick());
  EXPECT_EQ(r.tick_ms, 20);
  EXPECT_EQ(r.ping_ms, 30);
  EXPECT_EQ(r.samples_to_avoid, 2);  // detect 1 + confirm 1
  EXPECT_GT(r.ticks, 40u);
  EXPECT_EQ(r.static_ram_bytes, 512u) << "the RAM budget (docs/size.md)";
  EXPECT_GE(r.free_ram_bytes, 400u) << "stack margin";
}

TEST(Bench, ReactsToABoxWithin100Ms) {
  const lmsim::BenchReport r = lmsim::run_bench(quick());
  EXPECT_LE(r.latency_mean_ms, 100.0);
  EXPECT_GE(r.latency_min_ms, r.latency_floor_ms - 1.0) << "nothing is faster than the ping it needs";
  EXPECT_LE(r.latency_max_ms, 2.0 * r.ping_ms + 2.0 * r.tick_ms + 5.0);
}

TEST(Bench, AConfiguredPingPeriodIsUsed) {
  lmsim::BenchOptions o = quick();
  o.ping_ms = 60;
  const lmsim::BenchReport r = lmsim::run_bench(o);
  EXPECT_EQ(r.ping_ms, 60);
  EXPECT_GT(r.latency_mean_ms, 60.0) << "a slower ping reacts later";
}

}  // namespace
