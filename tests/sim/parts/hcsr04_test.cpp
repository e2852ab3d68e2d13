// sim/src/parts/hcsr04.cpp: the module on its own TRIG and ECHO lines, timed
// by the MCU's clock (an erased chip spinning on one instruction).
#include "sim/parts/hcsr04.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../spin_chip.h"

extern "C" {
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace {

using lmsim::Hcsr04;

class Hcsr04Test : public ::testing::Test {
 protected:
  Hcsr04Test() : mcu(lmsim::Mcu::Erased{}), sonar(mcu, [this] { return response; }) {
    lmsim::test::load_program(mcu, lmsim::test::kSpin);
    avr_irq_register_notify(sonar.irq(Hcsr04::Echo), &Hcsr04Test::on_echo, this);
  }
  static void on_echo(avr_irq_t*, uint32_t value, void* self) {
    auto* t = static_cast<Hcsr04Test*>(self);
    t->edges.push_back({value != 0, t->mcu.time_us()});
  }
  void trigger(uint32_t width_us) {
    avr_raise_irq(sonar.irq(Hcsr04::Trig), 1);
    mcu.run_for_us(width_us);
    avr_raise_irq(sonar.irq(Hcsr04::Trig), 0);
    fall_us = mcu.time_us();
  }
  void answer_cm(double cm) {
    response.kind = Hcsr04::Response::Kind::Distance;
    response.value = cm;
  }

  struct Edge {
    bool high;
    uint64_t t_us;
  };
  lmsim::Mcu mcu;
  Hcsr04::Response response;
  Hcsr04 sonar;
  std::vector<Edge> edges;
  uint64_t fall_us = 0;
};

// Echo width = 2 d / v(T): 58.3 us per cm at 20 degC.
TEST_F(Hcsr04Test, EchoRisesAfterTheBurstAndLastsTheRoundTrip) {
  struct Case {
    double cm, temperature_c;
  };
  const Case cases[] = {{10, 20}, {20, 20}, {100, 20}, {100, 0}, {100, 40}};
  for (const Case& c : cases) {
    edges.clear();
    answer_cm(c.cm);
    sonar.set_temperature_c(c.temperature_c);
    trigger(Hcsr04::kMinTriggerUs);
    mcu.run_for_us(Hcsr04::kEchoDelayUs + 7000);
    ASSERT_EQ(edges.size(), 2u) << c.cm;
    EXPECT_TRUE(edges[0].high);
    EXPECT_NEAR(static_cast<double>(edges[0].t_us - fall_us), Hcsr04::kEchoDelayUs, 1);
    const double width = 2 * c.cm / 100 / Hcsr04::speed_of_sound_m_s(c.temperature_c) * 1e6;
    EXPECT_NEAR(static_cast<double>(edges[1].t_us - edges[0].t_us), width, 1.5) << c.cm << " cm";
  }
  EXPECT_NEAR(Hcsr04::speed_of_sound_m_s(20), 343.2, 0.1);
}

TEST_F(Hcsr04Test, ShortTriggersAndTriggersWhileBusyAreIgnored) {
  answer_cm(50);
  trigger(Hcsr04::kMinTriggerUs - 5);
  mcu.run_for_us(5000);
  EXPECT_EQ(sonar.pings(), 0u);
  EXPECT_TRUE(edges.empty());
  trigger(Hcsr04::kMinTriggerUs);
  mcu.run_for_us(Hcsr04::kEchoDelayUs + 100);
  trigger(Hcsr04::kMinTriggerUs);  // ECHO is high: the module is busy
  EXPECT_EQ(sonar.pings(), 1u);
}

TEST_F(Hcsr04Test, NothingThereHoldsEchoFor38Ms) {
  trigger(Hcsr04::kMinTriggerUs);  // response: NoEcho
  mcu.run_for_us(Hcsr04::kEchoDelayUs + Hcsr04::kNoEchoUs + 100);
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_NEAR(static_cast<double>(edges[1].t_us - edges[0].t_us), Hcsr04::kNoEchoUs, 1);
  EXPECT_LT(sonar.last_distance_cm(), 0);
}

TEST_F(Hcsr04Test, FaultsNeverAnswerOrHoldEchoHigh) {
  answer_cm(30);
  sonar.set_fault(Hcsr04::Fault::NeverAnswers);
  trigger(Hcsr04::kMinTriggerUs);
  mcu.run_for_us(50000);
  EXPECT_TRUE(edges.empty());
  sonar.set_fault(Hcsr04::Fault::None);
  sonar.set_stuck(true);
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_TRUE(sonar.echo_high());
  mcu.external_reset();  // powered apart from the MCU: a reset does not clear it
  EXPECT_TRUE(sonar.echo_high());
  sonar.set_stuck(false);
  EXPECT_FALSE(sonar.echo_high());
}

}  // namespace
