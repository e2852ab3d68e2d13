#include "dashboard/server.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <thread>

#include "dashboard/hub.h"
#include "dashboard/session.h"
#include "sim/error.h"

namespace lmsim::dashboard {
namespace {

using nlohmann::json;

class QuietLink : public RobotLink {
 public:
  std::string describe() const override { return "quiet"; }
  void pump(int64_t, std::vector<LinkLine>*) override { std::this_thread::sleep_for(std::chrono::milliseconds(1)); }
  bool ready() const override { return true; }
  void send(const std::string& l) override { sent.push_back(l); }
  std::string condition() const override { return ""; }
  std::vector<std::string> sent;
};

class ServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    session = std::make_unique<Session>(std::make_unique<QuietLink>(), hub, SessionOptions{});
    server = std::make_unique<Server>(*session, hub);
    port = server->bind("127.0.0.1", 0);
    http = std::thread([this] { server->listen(); });
    pump = std::thread([this] { session->run(stop); });
  }
  void TearDown() override {
    stop = true;
    pump.join();
    hub.close();
    server->stop();
    http.join();
  }
  Hub hub;
  std::unique_ptr<Session> session;
  std::unique_ptr<Server> server;
  int port = 0;
  std::atomic<bool> stop{false};
  std::thread http, pump;
};

TEST_F(ServerTest, ServesThePageAndTheHello) {
  httplib::Client c("127.0.0.1", port);
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<title>LineMaster dashboard</title>"), std::string::npos);
  auto js = c.Get("/vendor/uplot/uPlot.iife.min.js");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->status, 200);
  EXPECT_EQ(c.Get("/nope.html")->status, 404);
  auto hello = c.Get("/api/hello");
  ASSERT_TRUE(hello);
  const json h = json::parse(hello->body);
  EXPECT_EQ(h["k"], "hello");
  EXPECT_EQ(h["kind"], "serial");
}

TEST_F(ServerTest, BadRequestsGet400WithTheReason) {
  httplib::Client c("127.0.0.1", port);
  auto r = c.Post("/api/command", "{\"line\": ", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(json::parse(r->body)["error"].get<std::string>().find("not JSON"), std::string::npos);
  r = c.Post("/api/command", "[1]", "application/json");
  EXPECT_EQ(r->status, 400);
  r = c.Post("/api/command", "{\"cmd\": \"go\"}", "application/json");
  EXPECT_NE(json::parse(r->body)["error"].get<std::string>().find("expected {\"line\""), std::string::npos);
  r = c.Post("/api/record", "{\"on\": 1}", "application/json");
  EXPECT_EQ(r->status, 400);
  r = c.Post("/api/place", "{}", "application/json");
  EXPECT_NE(json::parse(r->body)["error"].get<std::string>().find("only the twin"), std::string::npos);
  r = c.Post("/api/command", "{\"line\": \"status\"}", "application/json");
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(json::parse(r->body)["ok"], true);
}

TEST_F(ServerTest, EventStreamStartsWithHelloThenEvents) {
  hub.publish("{\"k\":\"line\",\"text\":\"OK go\"}");
  httplib::Client c("127.0.0.1", port);
  std::string got;
  c.Get("/api/events", [&](const char* data, size_t n) {
    got.append(data, n);
    return got.find("OK go") == std::string::npos;  // stop reading once it came
  });
  const size_t hello = got.find("\"k\":\"hello\"");
  ASSERT_NE(hello, std::string::npos) << got;
  EXPECT_LT(hello, got.find("OK go"));
  EXPECT_EQ(got.rfind("retry: ", 0), 0u);
}

TEST(Server, PortInUseIsNamed) {
  Hub hub;
  Session s(std::make_unique<QuietLink>(), hub, SessionOptions{});
  Server a(s, hub), b(s, hub);
  const int port = a.bind("127.0.0.1", 0);
  try {
    b.bind("127.0.0.1", port);
    FAIL() << "bound a port in use";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on 127.0.0.1:" + std::to_string(port)), std::string::npos);
  }
}

}  // namespace
}  // namespace lmsim::dashboard
