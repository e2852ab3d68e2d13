// sim/src/board.cpp: the board file wires each part to the pins of the map
// (contract/pins.h). Most tests use an erased chip running a two-instruction
// program, so only the test moves the MCU's pins; the last one checks the
// same wiring through the real firmware.
#include "sim/board.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "contract/pins.h"
#include "spin_chip.h"

extern "C" {
#include <avr_ioport.h>
#include <sim_avr.h>
#include <sim_irq.h>
}

namespace {

namespace pins = lm::pins;

// ldi r16, 0x21; out PORTB, r16; rjmp .-2: PB0's pull-up and PB5 set, as the
// firmware's PORTB writes do, with every pin an input.
const std::vector<uint8_t> kWritePortB = {0x01, 0xE2, 0x05, 0xB9, 0xFF, 0xCF};

class BoardWiring : public ::testing::Test {
 protected:
  BoardWiring() : board(lmsim::Mcu::Erased{}, [this] { return echo; }) { load(lmsim::test::kSpin); }

  void load(const std::vector<uint8_t>& program) { lmsim::test::load_program(board.mcu, program); }
  // Drives a pin as a part would (a defined level, not floating).
  void drive(pins::Pin p, uint32_t level) { avr_raise_irq_float(board.mcu.pin_irq(p), level, 0); }
  // What the firmware would read from the pin's PINx bit.
  bool reads(pins::Pin p) {
    avr_ioport_state_t st{};
    avr_ioctl(board.mcu.avr(), AVR_IOCTL_IOPORT_GETSTATE(p.port), &st);
    return (st.pin >> p.bit) & 1;
  }

  lmsim::Hcsr04::Response echo;
  lmsim::Board board;
};

// IN1..IN4 from D4..D7, one bit each, nothing else.
TEST_F(BoardWiring, BridgeSeesTheDirectionPinsOfThePinMap) {
  struct Case {
    pins::Pin pin;
    uint8_t input_bit;
  };
  const Case cases[] = {{pins::kLeftIn1, 0}, {pins::kLeftIn2, 1}, {pins::kRightIn3, 2}, {pins::kRightIn4, 3}};
  for (const Case& c : cases) {
    drive(c.pin, 1);
    EXPECT_EQ(board.bridge.inputs(), 1 << c.input_bit) << c.pin.port << int(c.pin.bit);
    drive(c.pin, 0);
    EXPECT_EQ(board.bridge.inputs(), 0);
  }
  drive(pins::kSonarEcho, 1);
  drive(pins::kLed, 1);
  EXPECT_EQ(board.bridge.inputs(), 0) << "other pins do not reach the bridge";
}

// ENA/ENB from Timer1's OC1A (D9) and OC1B (D10) duty.
TEST_F(BoardWiring, BridgeSeesTimer1DutyOnD9AndD10) {
  avr_raise_irq(board.mcu.timer1_pwm_irq(pins::kLeftEnable), 120);
  avr_raise_irq(board.mcu.timer1_pwm_irq(pins::kRightEnable), 45);
  EXPECT_EQ(board.bridge.duty_left(), 120);
  EXPECT_EQ(board.bridge.duty_right(), 45);
  drive(pins::kLeftIn1, 1);   // left forward
  drive(pins::kRightIn4, 1);  // right reverse
  EXPECT_EQ(board.bridge.command(), (lmsim::WheelCommand{120, -45, false, false}));
}

// A TRIG pulse on D2 starts a ping; ECHO comes back on D3, where INT1 sees it.
TEST_F(BoardWiring, SonarTriggersFromD2AndEchoesOnD3) {
  echo.kind = lmsim::Hcsr04::Response::Kind::Distance;
  echo.value = 20;
  drive(pins::kSonarTrig, 1);
  board.mcu.run_for_us(12);
  drive(pins::kSonarTrig, 0);
  EXPECT_EQ(board.sonar.pings(), 1u);
  const uint64_t fall = board.mcu.cycle();
  board.mcu.run_for_us(lmsim::Hcsr04::kEchoDelayUs - 20);
  EXPECT_FALSE(reads(pins::kSonarEcho));
  board.mcu.run_for_us(40);
  EXPECT_TRUE(reads(pins::kSonarEcho)) << "echo high after the burst delay";
  EXPECT_EQ(board.mcu.pin_irq(pins::kSonarEcho)->value, 1u);
  const uint32_t width = board.sonar.last_width_us();
  EXPECT_NEAR(width, 2 * 0.20 / lmsim::Hcsr04::speed_of_sound_m_s(20) * 1e6, 1);
  board.mcu.run_until(fall + lmsim::Mcu::us_to_cycles(lmsim::Hcsr04::kEchoDelayUs + width + 20));
  EXPECT_FALSE(reads(pins::kSonarEcho)) << "and low again after the round trip";
}

// Left sensor on A0's ADC input, right on A1's, in millivolts.
TEST_F(BoardWiring, IrSensorsDriveTheAdcInputsOfA0AndA1) {
  EXPECT_EQ(board.mcu.adc_irq(pins::kIrLeft)->value, 700u) << "the board starts both on white";
  EXPECT_EQ(board.mcu.adc_irq(pins::kIrRight)->value, 700u);
  board.ir.set_mv(1234, 3210);
  EXPECT_EQ(board.mcu.adc_irq(pins::kIrLeft)->value, 1234u);
  EXPECT_EQ(board.mcu.adc_irq(pins::kIrRight)->value, 3210u);
}

// D8 reads the button: released 1, pressed 0, from the start.
TEST_F(BoardWiring, ButtonDrivesD8) {
  board.mcu.run_for_us(10);
  EXPECT_TRUE(reads(pins::kButton));
  board.button.set_down(true);
  EXPECT_FALSE(reads(pins::kButton));
  board.button.set_down(false);
  EXPECT_TRUE(reads(pins::kButton));
}

// The firmware writes PORTB every tick (PB0's pull-up, the LED): a pressed
// button must still read 0, and a released one 1 after a reset.
TEST_F(BoardWiring, ButtonLevelHoldsAgainstPortWritesAndResets) {
  load(kWritePortB);
  board.button.set_down(true);
  board.mcu.run_for_us(10);
  EXPECT_FALSE(reads(pins::kButton)) << "the pull-up must not win over a pressed button";
  board.button.set_down(false);
  board.mcu.run_for_us(10);
  EXPECT_TRUE(reads(pins::kButton));
  board.mcu.external_reset();
  board.mcu.run_for_us(10);
  EXPECT_TRUE(reads(pins::kButton)) << "released reads 1 again after a reset";
}

// The busy LED watcher listens to D13.
TEST_F(BoardWiring, BusyWatcherListensToD13) {
  drive(pins::kLed, 1);
  board.mcu.run_for_us(100);
  drive(pins::kLed, 0);
  board.mcu.run_for_us(lmsim::BusyPin::kGapUs + 1000);
  drive(pins::kLed, 1);  // the next tick's work: the first one is complete
  const lmsim::WorkStats s = board.busy.stats();
  EXPECT_EQ(s.ticks, 1u);
  EXPECT_EQ(s.total_cycles, lmsim::Mcu::us_to_cycles(100));
}

// The same wiring through the real firmware: the telemetry shows the ADC
// counts of A0 (raw_l) and A1 (raw_r), the pings the part answered, and the
// columns of the header the firmware printed.
TEST(BoardFirmware, TheFirmwareSeesEachPartOnItsPin) {
  lmsim::Hcsr04::Response echo;
  echo.kind = lmsim::Hcsr04::Response::Kind::Distance;
  echo.value = 30;
  lmsim::Board board(LM_FIRMWARE_ELF, [&echo] { return echo; });
  board.boot();
  board.ir.set_mv(lmsim::adc_count_to_mv(300), lmsim::adc_count_to_mv(600));
  board.start_streaming();
  EXPECT_EQ(board.telemetry_layout().fields(), lm::kTelemetryColumns);
  board.run_ms(500);
  ASSERT_NE(board.last_row(), nullptr);
  const lmsim::TelemetryRow& r = *board.last_row();
  EXPECT_EQ(r.raw_l, 300);
  EXPECT_EQ(r.raw_r, 600);
  EXPECT_GT(board.sonar.pings(), 5u);
  ASSERT_FALSE(board.telemetry().empty());
  size_t pings = 0;
  for (const lmsim::TimedRow& t : board.telemetry())
    for (size_t i = 0; i < t.row.echoes.size(); ++i, ++pings) {
      // The firmware times the echo itself (INT1 edges, micros()): within a few us.
      EXPECT_NEAR(t.row.echoes[i].width_us, board.sonar.last_width_us(), 10);
      EXPECT_NEAR(std::atoi(t.row.dists.at(i).c_str()), 300, 3) << "the firmware measured the part's 30 cm";
    }
  EXPECT_GT(pings, 5u);
}

// issue 14: nothing is written before the boot banner (on a Nano, Optiboot
// takes the first second's bytes as programming commands). command() waits
// for "# eeprom:" by itself, and again after a reset.
TEST(BoardFirmware, CommandsWaitForTheBootBanner) {
  lmsim::Board board(LM_FIRMWARE_ELF, [] { return lmsim::Hcsr04::Response{}; });
  EXPECT_FALSE(board.booted());
  EXPECT_EQ(board.command("status").rfind("OK state=", 0), 0u);
  EXPECT_TRUE(board.booted());
  const auto banner_before = [&board](const std::string& first_write) {
    size_t banner = SIZE_MAX, reply = SIZE_MAX;
    for (size_t i = 0; i < board.uart.lines().size(); ++i) {
      const std::string& t = board.uart.lines()[i].text;
      if (t.rfind("# eeprom:", 0) == 0) banner = i;
      if (t.rfind(first_write, 0) == 0 && reply == SIZE_MAX && banner != SIZE_MAX) reply = i;
    }
    return banner != SIZE_MAX && reply != SIZE_MAX && banner < reply;
  };
  EXPECT_TRUE(banner_before("OK state="));
  const int resets = board.mcu.resets();
  board.mcu.external_reset();
  EXPECT_EQ(board.mcu.resets(), resets + 1);
  EXPECT_FALSE(board.booted());
  const size_t from = board.uart.lines().size();
  EXPECT_EQ(board.command("status").rfind("OK state=", 0), 0u);
  EXPECT_TRUE(board.booted());
  bool banner = false;  // the second banner came before the second reply
  for (size_t i = from; i < board.uart.lines().size(); ++i) {
    const std::string& t = board.uart.lines()[i].text;
    if (t.rfind("# eeprom:", 0) == 0) banner = true;
    if (t.rfind("OK state=", 0) == 0) {
      EXPECT_TRUE(banner) << "replied before the banner";
    }
  }
  EXPECT_TRUE(banner);
}

}  // namespace
