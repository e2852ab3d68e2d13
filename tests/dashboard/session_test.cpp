#include "dashboard/session.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include "contract/telemetry.h"

namespace lmsim::dashboard {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;

// A robot on a line that the test types for: what it "prints" is fed in,
// what the session sends is kept.
class FakeLink : public RobotLink {
 public:
  std::string describe() const override { return "fake"; }
  void pump(int64_t, std::vector<LinkLine>* out) override {
    std::this_thread::sleep_for(milliseconds(1));
    std::lock_guard<std::mutex> lock(mu);
    for (const std::string& l : incoming) out->push_back(LinkLine{wall_ms_now(), l});
    incoming.clear();
  }
  bool ready() const override { return is_ready; }
  void send(const std::string& line) override {
    std::lock_guard<std::mutex> lock(mu);
    sent.push_back(line);
  }
  std::string condition() const override { return is_ready ? "" : "waiting for the boot banner"; }

  void print(const std::string& l) {
    std::lock_guard<std::mutex> lock(mu);
    incoming.push_back(l);
  }
  std::vector<std::string> sent_lines() {
    std::lock_guard<std::mutex> lock(mu);
    return sent;
  }
  std::atomic<bool> is_ready{false};

 private:
  std::mutex mu;
  std::vector<std::string> incoming, sent;
};

class SessionTest : public ::testing::Test {
 protected:
  void start(SessionOptions o = {}) {
    auto l = std::make_unique<FakeLink>();
    link = l.get();
    session = std::make_unique<Session>(std::move(l), hub, o);
    pump = std::thread([this] { session->run(stop); });
  }
  void TearDown() override {
    stop = true;
    if (pump.joinable()) pump.join();
  }
  // Events of kind k published so far, waiting up to 2 s for at least n.
  std::vector<json> events(const std::string& k, size_t n = 1) {
    std::vector<json> out;
    const auto until = std::chrono::steady_clock::now() + milliseconds(2000);
    do {
      out.clear();
      std::vector<std::string> all;
      hub.wait(0, milliseconds(20), &all, 100000);
      for (const std::string& e : all) {
        json j = json::parse(e);
        if (j["k"] == k) out.push_back(j);
      }
    } while (out.size() < n && std::chrono::steady_clock::now() < until);
    return out;
  }
  bool sent_soon(const std::vector<std::string>& want) {
    const auto until = std::chrono::steady_clock::now() + milliseconds(2000);
    while (std::chrono::steady_clock::now() < until) {
      if (link->sent_lines() == want) return true;
      std::this_thread::sleep_for(milliseconds(2));
    }
    return false;
  }

  Hub hub{100000};
  FakeLink* link = nullptr;
  std::unique_ptr<Session> session;
  std::atomic<bool> stop{false};
  std::thread pump;
};

TEST_F(SessionTest, NothingIsSentBeforeTheRobotIsReady) {
  start();
  std::this_thread::sleep_for(milliseconds(30));
  const std::string why = session->command("go");
  EXPECT_NE(why.find("waiting for the boot banner"), std::string::npos) << why;
  EXPECT_TRUE(link->sent_lines().empty());
  link->is_ready = true;
  EXPECT_TRUE(sent_soon({"params", "stream on"}));
  EXPECT_EQ(session->command("go"), "");
  EXPECT_TRUE(sent_soon({"params", "stream on", "go"}));
  EXPECT_EQ(events("sent", 3).back()["text"], "go");
}

TEST_F(SessionTest, BadCommandsAreRefusedWithTheReason) {
  start();
  link->is_ready = true;
  EXPECT_TRUE(sent_soon({"params", "stream on"}));
  EXPECT_EQ(session->command(""), "empty command");
  EXPECT_NE(session->command("go\nstop").find("line end"), std::string::npos);
  EXPECT_NE(session->command(std::string(201, 'x')).find("longer than 200"), std::string::npos);
  EXPECT_NE(session->place_at_start().find("only the twin"), std::string::npos);
  EXPECT_NE(session->bench(json{{"ir_mv", {1, 2}}}).find("--board"), std::string::npos);
  std::this_thread::sleep_for(milliseconds(20));
  EXPECT_EQ(link->sent_lines().size(), 2u);  // none of them went out
}

TEST_F(SessionTest, RowsBecomeRowEventsWithSignedPwm) {
  start();
  link->print(LM_TELEMETRY_HEADER);
  link->print("1020,300,800,310,790,1200,206,FOLLOW,1,-250,-48,72,168,FR");
  const std::vector<json> rows = events("row");
  ASSERT_EQ(rows.size(), 1u);
  const json& r = rows[0];
  EXPECT_EQ(r["tm"], 1020);
  EXPECT_EQ(r["err"], -250);
  EXPECT_EQ(r["u"], -48);
  EXPECT_EQ(r["pl"], 72);
  EXPECT_EQ(r["pr"], -168);  // R: reverse
  EXPECT_EQ(r["d"], 206);
  EXPECT_EQ(r["st"], "FOLLOW");
  EXPECT_EQ(r["s"], 0);
  EXPECT_GT(r["t"].get<int64_t>(), 1600000000000);  // wall ms, as Date.now()
  EXPECT_EQ(events("line").at(0)["text"], LM_TELEMETRY_HEADER);  // shown in the log, as printed
}

TEST_F(SessionTest, ParametersComeFromListingsAndReplies) {
  start();
  link->print("OK params 2");
  link->print("# kp=100.000 [0..1000]");
  link->print("# base_pwm=150 [0..255]");
  link->print("OK kp=120.500");
  link->print("OK state=IDLE ee=ok cal=eeprom");  // status: not a parameter
  ASSERT_EQ(events("param", 3).size(), 3u);
  const json hello = json::parse(session->hello());
  ASSERT_EQ(hello["params"].size(), 2u);
  EXPECT_EQ(hello["params"][0]["name"], "kp");
  EXPECT_EQ(hello["params"][0]["value"], "120.500");
  EXPECT_EQ(hello["params"][0]["range"], "0..1000");
  EXPECT_EQ(hello["params"][1]["name"], "base_pwm");
  EXPECT_EQ(hello["kind"], "serial");
}

TEST_F(SessionTest, AResetStartsTheStreamAgain) {
  start();
  link->is_ready = true;
  EXPECT_TRUE(sent_soon({"params", "stream on"}));
  link->print("# LineMaster 1.0 reset=watchdog");
  EXPECT_TRUE(sent_soon({"params", "stream on", "params", "stream on"}));
}

TEST_F(SessionTest, RecordingWritesFromTheStreamsDump) {
  SessionOptions o;
  o.record_dir = ::testing::TempDir();
  start(o);
  link->is_ready = true;
  EXPECT_TRUE(sent_soon({"params", "stream on"}));
  json r = session->record(true);
  ASSERT_TRUE(r["ok"].get<bool>()) << r.dump();
  EXPECT_TRUE(sent_soon({"params", "stream on", "stream on"}));
  EXPECT_FALSE(session->record(true)["ok"].get<bool>());  // already recording
  link->print("OK stream on");
  link->print("# tick_ms=20");
  link->print(LM_TELEMETRY_HEADER);
  link->print("1020,300,800,310,790,1200,206,FOLLOW,1,-250,-48,72,168,FF");
  events("row");
  r = session->record(false);
  ASSERT_TRUE(r["ok"].get<bool>()) << r.dump();
  EXPECT_EQ(r["rows"], 1);
  EXPECT_EQ(r["lines"], 4);
  const std::string path = r["path"];
  std::ifstream f(path);
  std::string first;
  std::getline(f, first);
  EXPECT_EQ(first, "OK stream on");
  unlink(path.c_str());
  EXPECT_FALSE(session->record(false)["ok"].get<bool>());
}

}  // namespace
}  // namespace lmsim::dashboard
