// The dashboard's web server (cpp-httplib): the page and its files from
// assets.h, the event stream, and the requests that reach the robot.
//   GET  /                      the page (index.html, app.js, style.css, vendor/uplot/*)
//   GET  /api/hello             the session's hello (session.h)
//   GET  /api/events            Server-Sent Events: hello, then the recent past, then every event
//   POST /api/command           {"line": "set kp 120"}       -> {"ok": true} or 400 {"ok": false, "error": ...}
//   POST /api/place             the twin: back at the start
//   POST /api/bench             the bench board: {"ir_mv": [l, r]} {"distance_cm": 15 | null} {"button": "down"}
//   POST /api/record            {"on": true | false}          -> {"ok": true, "path": ..., "rows": ...}
// Tabs only read the robot and queue requests: one that closes or loses its
// connection leaves the robot as it was.
//
//   lmsim::dashboard::Server server(session, hub);
//   int port = server.bind("127.0.0.1", 8080);   // throws SimError: in use, bad address
//   std::thread t([&] { server.listen(); });
//   ... server.stop(); t.join();
#pragma once
#include <memory>
#include <string>

namespace httplib {
class Server;
}

namespace lmsim::dashboard {

class Hub;
class Session;

class Server {
 public:
  static constexpr size_t kBacklogEvents = 3000;  // what a new tab gets of the past (a minute of rows)

  Server(Session& session, Hub& hub);
  ~Server();
  int bind(const std::string& host, int port);  // the port bound (port 0: any free one)
  void listen();                                // until stop()
  void stop();

 private:
  Session& session_;
  Hub& hub_;
  std::unique_ptr<httplib::Server> http_;
};

}  // namespace lmsim::dashboard
