#include "line_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using R = lm::LineReader::Result;

std::vector<std::pair<R, std::string>> feed(lm::LineReader& r, const std::string& bytes) {
  std::vector<std::pair<R, std::string>> out;
  for (unsigned char c : bytes) {
    const R res = r.feed(c);
    if (res != R::None) out.push_back({res, r.line()});
  }
  return out;
}

TEST(LineReader, TerminatorsAndEmptyLines) {
  lm::LineReader r;
  const auto got = feed(r, "go\rstop\nstatus\r\n\r\n\nhelp\n");
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0].second, "go");
  EXPECT_EQ(got[1].second, "stop");
  EXPECT_EQ(got[2].second, "status");
  EXPECT_EQ(got[3].second, "help");
}

TEST(LineReader, OverlongLineIsRejectedWhole) {
  lm::LineReader r;
  const auto got = feed(r, std::string(200, 'x') + "\nget kp\n");
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].first, R::TooLong);
  EXPECT_EQ(got[1].first, R::Line);
  EXPECT_EQ(got[1].second, "get kp");
}

TEST(LineReader, ExactlyMaxLengthIsAccepted) {
  lm::LineReader r;
  const std::string s(lm::LineReader::kMaxLine, 'a');
  const auto got = feed(r, s + "\n");
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].first, R::Line);
  EXPECT_EQ(got[0].second, s);
}

TEST(LineReader, JunkBytesFlagTheLine) {
  lm::LineReader r;
  const auto got = feed(r, std::string("se\x01t kp 1\n\xff\xfe\nok\n", 16));
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].first, R::BadByte);
  EXPECT_EQ(got[1].first, R::BadByte);
  EXPECT_EQ(got[2].first, R::Line);
  EXPECT_EQ(got[2].second, "ok");
}

TEST(LineReader, TabsBecomeSpaces) {
  lm::LineReader r;
  const auto got = feed(r, "set\tkp\t5\n");
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].second, "set kp 5");
}

}  // namespace
