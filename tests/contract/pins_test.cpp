// contract/pins.h against docs/wiring.md's "Pin map": every row of the table
// is a pin of kPinTable (same Nano pin, same AVR port and bit), in the same
// order, and the helpers agree with the datasheet.
#include "contract/pins.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace pins = lm::pins;

struct DocRow {
  std::string nano;  // "A0", "D9"
  std::string avr;   // "PC0 / ADC0", "PB1 / OC1A"
  int line;
};

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(' ');
  const size_t b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream in(row.substr(1));  // after the leading '|'
  for (std::string c; std::getline(in, c, '|');) out.push_back(trim(c));
  return out;
}

// The table under "## Pin map": its data rows, header and rule left out.
std::vector<DocRow> wiring_pin_map() {
  std::ifstream f(std::string(LM_SOURCE_DIR) + "/docs/wiring.md");
  EXPECT_TRUE(f) << "docs/wiring.md not found";
  std::vector<DocRow> rows;
  bool in_section = false, in_table = false;
  int n = 0;
  for (std::string line; std::getline(f, line);) {
    ++n;
    if (line.rfind("## ", 0) == 0) {
      in_section = line == "## Pin map";
      continue;
    }
    if (!in_section) continue;
    if (line.rfind("|", 0) != 0) {
      if (in_table) break;  // the table has ended
      continue;
    }
    const std::vector<std::string> c = cells(line);
    if (!in_table) {  // the header row
      in_table = true;
      EXPECT_EQ(c.at(0), "Nano pin") << "docs/wiring.md:" << n;
      EXPECT_EQ(c.at(1), "AVR pin") << "docs/wiring.md:" << n;
      continue;
    }
    if (c.at(0).rfind("---", 0) == 0) continue;  // |---|---|
    rows.push_back({c.at(0), c.at(1), n});
  }
  return rows;
}

// "PC0 / ADC0" -> {'C', 0}; false if it does not start with P<port><bit>.
bool avr_pin(const std::string& text, pins::Pin* p) {
  if (text.size() < 3 || text[0] != 'P' || text[2] < '0' || text[2] > '7') return false;
  *p = pins::Pin{text[1], static_cast<uint8_t>(text[2] - '0')};
  return text.size() == 3 || text[3] == ' ';
}

TEST(ContractPins, WiringTableMatchesThePinTableRowForRow) {
  const std::vector<DocRow> doc = wiring_pin_map();
  ASSERT_EQ(doc.size(), pins::kPinCount) << "rows in docs/wiring.md's pin map vs kPinTable";
  for (size_t i = 0; i < doc.size(); ++i) {
    const pins::PinRole& want = pins::kPinTable[i];
    const std::string where = "docs/wiring.md:" + std::to_string(doc[i].line);
    EXPECT_EQ(doc[i].nano, want.nano) << where;
    pins::Pin p{};
    ASSERT_TRUE(avr_pin(doc[i].avr, &p)) << where << ": '" << doc[i].avr << "' is not P<port><bit>";
    EXPECT_EQ(p.port, want.pin.port) << where << " " << want.role;
    EXPECT_EQ(p.bit, want.pin.bit) << where << " " << want.role;
  }
}

TEST(ContractPins, ArduinoNumbersAndNamesAgree) {
  for (const pins::PinRole& r : pins::kPinTable) {
    const std::string nano = r.nano;
    const int number = std::stoi(nano.substr(1));
    EXPECT_EQ(pins::arduino_number(r.pin), nano[0] == 'A' ? 14 + number : number) << nano;
  }
}

TEST(ContractPins, EveryPinOnceEveryRoleOnce) {
  for (size_t i = 0; i < pins::kPinCount; ++i)
    for (size_t j = i + 1; j < pins::kPinCount; ++j) {
      EXPECT_FALSE(pins::kPinTable[i].pin == pins::kPinTable[j].pin) << pins::kPinTable[i].nano;
      EXPECT_STRNE(pins::kPinTable[i].role, pins::kPinTable[j].role);
    }
}

// The datasheet: ADCn is PCn; OC1A is PB1 and OC1B PB2; ECHO needs INT1 (PD3).
TEST(ContractPins, PeripheralsSitWhereTheAtmega328pHasThem) {
  EXPECT_EQ(pins::adc_channel(pins::kIrLeft), 0);
  EXPECT_EQ(pins::adc_channel(pins::kIrRight), 1);
  EXPECT_TRUE(pins::is_timer1_output(pins::kLeftEnable));
  EXPECT_TRUE(pins::is_timer1_output(pins::kRightEnable));
  EXPECT_EQ(pins::timer1_output(pins::kLeftEnable), 0);   // OC1A
  EXPECT_EQ(pins::timer1_output(pins::kRightEnable), 1);  // OC1B
  EXPECT_FALSE(pins::is_timer1_output(pins::kButton));    // PB0
  EXPECT_FALSE(pins::is_timer1_output(pins::Pin{'D', 1}));
  EXPECT_TRUE(pins::kSonarEcho == (pins::Pin{'D', 3}));
  EXPECT_TRUE(pins::kRxd == (pins::Pin{'D', 0}));
  EXPECT_TRUE(pins::kTxd == (pins::Pin{'D', 1}));
}

}  // namespace
