#include "dashboard/recorder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace lmsim::dashboard {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string temp_path(const char* name) { return ::testing::TempDir() + name + std::to_string(getpid()); }

TEST(Recorder, BeginsAtTheStreamsStartAndCountsRows) {
  const std::string path = temp_path("rec_a");
  Recorder rec;
  std::string why;
  ASSERT_TRUE(rec.start(path, &why)) << why;
  rec.line("12,400,400,400,400,none,none,FOLLOW,0,0,0,120,120,FF");  // before `stream on` answered: not in the file
  rec.line("OK stream on");
  rec.line("# tick_ms=20");
  rec.line("t_ms,raw_l");
  rec.line("40,400,401,400,400,none,none,FOLLOW,0,0,0,120,120,FF");
  rec.line("OK kp=120.000");
  const Recorder::Summary s = rec.stop();
  EXPECT_FALSE(rec.active());
  EXPECT_EQ(s.path, path);
  EXPECT_EQ(s.lines, 5u);
  EXPECT_EQ(s.rows, 1u);
  EXPECT_EQ(read_all(path), "OK stream on\n# tick_ms=20\nt_ms,raw_l\n40,400,401,400,400,none,none,FOLLOW,0,0,0,120,120,FF\n"
                            "OK kp=120.000\n");
  rec.line("OK stream on");  // stopped: nothing more
  EXPECT_EQ(read_all(path).find("OK stream on\n", 1), std::string::npos);
  unlink(path.c_str());
}

TEST(Recorder, UnwritablePathIsRefusedWithItsName) {
  Recorder rec;
  std::string why;
  EXPECT_FALSE(rec.start("/proc/no-such-dir/run.log", &why));
  EXPECT_NE(why.find("/proc/no-such-dir/run.log"), std::string::npos) << why;
  EXPECT_FALSE(rec.active());
}

}  // namespace
}  // namespace lmsim::dashboard
