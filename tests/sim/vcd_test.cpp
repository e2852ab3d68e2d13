// sim/src/vcd.cpp: which pins the recorder wires to which trace names (from
// the pin map, contract/pins.h), and the file it leaves. No firmware: a blank chip spins on one `rjmp .-2` while the
// test raises the pins' IRQs itself, so every value change is known.
#include "sim/vcd.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/error.h"
#include "sim/mcu.h"
#include "spin_chip.h"

extern "C" {
#include <avr_ioport.h>
#include <avr_timer.h>
#include <sim_avr.h>
}

namespace {

struct Var {
  int size;
  std::string name;
};

struct Change {
  uint64_t t;  // in the file's 10 ns units
  std::string name;
  std::string value;  // "0", "1", "x" or the bits of a vector
};

struct Vcd {
  std::vector<std::string> header;  // every line up to $enddefinitions
  std::map<char, Var> vars;         // by alias
  std::vector<std::string> dumpvars;
  std::vector<uint64_t> stamps;     // every #t in file order
  std::vector<Change> changes;      // after $dumpvars ... $end
};

Vcd parse(const std::string& path) {
  std::ifstream f(path);
  Vcd v;
  std::string l;
  while (std::getline(f, l)) {
    v.header.push_back(l);
    std::istringstream in(l);
    std::string kw, type, alias, name;
    int size = 0;
    if (in >> kw && kw == "$var" && in >> type >> size >> alias >> name) v.vars[alias[0]] = {size, name};
    if (l == "$enddefinitions $end") break;
  }
  if (std::getline(f, l) && l == "$dumpvars")
    while (std::getline(f, l) && l != "$end") v.dumpvars.push_back(l);
  uint64_t t = 0;
  while (std::getline(f, l)) {
    if (l.empty()) continue;
    if (l[0] == '#') {
      t = std::stoull(l.substr(1));
      v.stamps.push_back(t);
    } else if (l[0] == 'b') {  // b<bits> <alias>
      const size_t sp = l.find(' ');
      v.changes.push_back({t, v.vars.at(l[sp + 1]).name, l.substr(1, sp - 1)});
    } else {  // <bit><alias>
      v.changes.push_back({t, v.vars.at(l[1]).name, l.substr(0, 1)});
    }
  }
  return v;
}

class VcdRecorderTest : public ::testing::Test {
 protected:
  VcdRecorderTest()
      : path(testing::TempDir() + "/vcd_test_" + std::to_string(getpid()) + ".vcd"), mcu(lmsim::Mcu::Erased{}) {
    lmsim::test::load_program(mcu, lmsim::test::kSpin);  // time passes without any pin moving
  }
  ~VcdRecorderTest() override { std::remove(path.c_str()); }

  avr_irq_t* pin(char port, int bit) {
    return avr_io_getirq(mcu.avr(), AVR_IOCTL_IOPORT_GETIRQ(port), IOPORT_IRQ_PIN0 + bit);
  }
  avr_irq_t* pwm(int channel) {
    return avr_io_getirq(mcu.avr(), AVR_IOCTL_TIMER_GETIRQ('1'), channel == 0 ? TIMER_IRQ_OUT_PWM0 : TIMER_IRQ_OUT_PWM1);
  }
  // Drives an IRQ as a part would (a defined level, not floating).
  void raise(avr_irq_t* irq, uint32_t value) { avr_raise_irq_float(irq, value, 0); }
  // The file's time of the current cycle: 10 ns units since recording began.
  uint64_t now() const { return (mcu.cycle() - start) * 1000000000ull / lmsim::Mcu::kFrequencyHz / 10; }

  std::string path;
  lmsim::Mcu mcu;
  uint64_t start = 0;
};

// Every port B/D pin of kPinTable but USART0's, in the table's order.
TEST_F(VcdRecorderTest, HeaderDeclaresTheTenSignalsAsUnknown) {
  { lmsim::VcdRecorder vcd(mcu, path); }
  const Vcd v = parse(path);
  ASSERT_FALSE(v.header.empty());
  EXPECT_EQ(v.header.front(), "$timescale 10ns $end");
  EXPECT_EQ(v.header.back(), "$enddefinitions $end");
  const std::vector<std::pair<int, std::string>> want = {
      {1, "TRIG_D2"}, {1, "ECHO_D3"},       {1, "IN1_D4"},        {1, "IN2_D5"},    {1, "IN3_D6"},
      {1, "IN4_D7"},  {8, "ENA_D9_duty"}, {8, "ENB_D10_duty"}, {1, "BUTTON_D8"}, {1, "LED_D13"}};
  std::vector<std::pair<int, std::string>> got;
  for (const std::string& l : v.header) {
    std::istringstream in(l);
    std::string kw, type, alias, name, end;
    int size = 0;
    if (in >> kw && kw == "$var") {
      ASSERT_TRUE(in >> type >> size >> alias >> name >> end) << l;
      EXPECT_EQ(type, "wire") << l;
      EXPECT_EQ(end, "$end") << l;
      got.push_back({size, name});
    }
  }
  EXPECT_EQ(got, want);
  EXPECT_EQ(v.vars.size(), want.size()) << "every alias distinct";
  ASSERT_EQ(v.dumpvars.size(), want.size());
  for (const std::string& d : v.dumpvars) EXPECT_NE(d.find('x'), std::string::npos) << d;  // nothing known yet
  EXPECT_TRUE(v.changes.empty());
}

// Each board pin lands under its own name, at the time it moved, and the
// timestamps only go forward.
TEST_F(VcdRecorderTest, ValueChangesInTimeOrderUnderTheirPinsNames) {
  std::vector<Change> want;
  {
    start = mcu.cycle();
    lmsim::VcdRecorder vcd(mcu, path);
    struct Step { avr_irq_t* irq; uint32_t value; const char* name; const char* text; };
    const Step steps[] = {
        {pin('D', 2), 1, "TRIG_D2", "1"},  {pin('D', 3), 1, "ECHO_D3", "1"},   {pin('D', 2), 0, "TRIG_D2", "0"},
        {pin('D', 4), 1, "IN1_D4", "1"},   {pin('D', 5), 1, "IN2_D5", "1"},    {pin('D', 6), 1, "IN3_D6", "1"},
        {pin('D', 7), 1, "IN4_D7", "1"},   {pin('B', 5), 1, "LED_D13", "1"},    {pin('B', 0), 1, "BUTTON_D8", "1"},
        {pwm(0), 0x80, "ENA_D9_duty", "10000000"},  {pwm(1), 0x3C, "ENB_D10_duty", "00111100"},
        {pin('D', 3), 0, "ECHO_D3", "0"},
    };
    for (const Step& s : steps) {
      mcu.run_for_us(10);
      ASSERT_FALSE(mcu.crashed());
      raise(s.irq, s.value);
      want.push_back({now(), s.name, s.text});
    }
    mcu.run_for_us(3000);  // past a few 1 ms flush periods
    raise(pin('B', 5), 0);
    want.push_back({now(), "LED_D13", "0"});
  }
  const Vcd v = parse(path);
  ASSERT_EQ(v.changes.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(v.changes[i].t, want[i].t) << i;
    EXPECT_EQ(v.changes[i].name, want[i].name) << i;
    EXPECT_EQ(v.changes[i].value, want[i].value) << i;
  }
  for (size_t i = 1; i < v.stamps.size(); ++i) EXPECT_LT(v.stamps[i - 1], v.stamps[i]) << i;
  EXPECT_EQ(v.stamps.size(), want.size());  // 10 us apart: one timestamp each
}

TEST_F(VcdRecorderTest, UnwritablePathThrows) {
  try {
    lmsim::VcdRecorder vcd(mcu, "/no/such/dir/run.vcd");
    FAIL() << "accepted";
  } catch (const lmsim::SimError& e) {
    EXPECT_STREQ(e.what(), "/no/such/dir/run.vcd: cannot write the VCD file");
  }
}

}  // namespace
