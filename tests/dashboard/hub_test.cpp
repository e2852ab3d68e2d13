#include "dashboard/hub.h"

#include <gtest/gtest.h>

#include <thread>

namespace lmsim::dashboard {
namespace {

using std::chrono::milliseconds;

TEST(Hub, ReaderGetsEventsInOrderAfterWhatItSaw) {
  Hub hub(10);
  EXPECT_EQ(hub.publish("a"), 1u);
  EXPECT_EQ(hub.publish("b"), 2u);
  std::vector<std::string> ev;
  uint64_t seen = hub.wait(0, milliseconds(0), &ev);
  EXPECT_EQ(seen, 2u);
  EXPECT_EQ(ev, (std::vector<std::string>{"a", "b"}));
  ev.clear();
  hub.publish("c");
  EXPECT_EQ(hub.wait(seen, milliseconds(0), &ev), 3u);
  EXPECT_EQ(ev, std::vector<std::string>{"c"});
}

TEST(Hub, NewReaderStartsWithTheBacklogOnly) {
  Hub hub(100);
  for (int i = 1; i <= 50; ++i) hub.publish(std::to_string(i));
  std::vector<std::string> ev;
  hub.wait(hub.start_for_reader(5), milliseconds(0), &ev);
  EXPECT_EQ(ev, (std::vector<std::string>{"46", "47", "48", "49", "50"}));
  ev.clear();
  hub.wait(hub.start_for_reader(1000), milliseconds(0), &ev);  // more than there is: all kept
  EXPECT_EQ(ev.size(), 50u);
}

TEST(Hub, SlowReaderSkipsAheadToWhatIsKept) {
  Hub hub(3);
  for (int i = 1; i <= 10; ++i) hub.publish(std::to_string(i));
  std::vector<std::string> ev;
  EXPECT_EQ(hub.wait(2, milliseconds(0), &ev), 10u);
  EXPECT_EQ(ev, (std::vector<std::string>{"8", "9", "10"}));
}

TEST(Hub, AtMostMaxEventsPerWait) {
  Hub hub(100);
  for (int i = 1; i <= 10; ++i) hub.publish(std::to_string(i));
  std::vector<std::string> ev;
  EXPECT_EQ(hub.wait(0, milliseconds(0), &ev, 4), 4u);
  EXPECT_EQ(ev.back(), "4");
}

TEST(Hub, WaitWakesOnPublishAndOnClose) {
  Hub hub;
  std::vector<std::string> ev;
  std::thread writer([&] {
    std::this_thread::sleep_for(milliseconds(20));
    hub.publish("x");
  });
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(hub.wait(0, milliseconds(5000), &ev), 1u);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, milliseconds(4000));
  writer.join();
  std::thread closer([&] {
    std::this_thread::sleep_for(milliseconds(20));
    hub.close();
  });
  ev.clear();
  EXPECT_EQ(hub.wait(1, milliseconds(5000), &ev), 1u);
  EXPECT_TRUE(ev.empty());
  EXPECT_TRUE(hub.closed());
  closer.join();
}

}  // namespace
}  // namespace lmsim::dashboard
