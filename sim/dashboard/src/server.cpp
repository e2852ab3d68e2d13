#include "dashboard/server.h"

#include <httplib.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "dashboard/assets.h"
#include "dashboard/hub.h"
#include "dashboard/session.h"
#include "sim/error.h"

namespace lmsim::dashboard {
namespace {

using nlohmann::json;

void reply(httplib::Response& res, const json& j, int status = 200) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(j.dump(), "application/json");
}

// The body as a JSON object, or a 400 naming what is wrong with it.
bool body_object(const httplib::Request& req, httplib::Response& res, json* out) {
  try {
    *out = json::parse(req.body);
  } catch (const json::parse_error& e) {
    reply(res, json{{"ok", false}, {"error", std::string("body is not JSON: ") + e.what()}}, 400);
    return false;
  }
  if (!out->is_object()) {
    reply(res, json{{"ok", false}, {"error", "body must be a JSON object"}}, 400);
    return false;
  }
  return true;
}

void answer(httplib::Response& res, const std::string& why) {
  if (why.empty()) reply(res, json{{"ok", true}});
  else reply(res, json{{"ok", false}, {"error", why}}, 400);
}

}  // namespace

Server::Server(Session& session, Hub& hub) : session_(session), hub_(hub), http_(std::make_unique<httplib::Server>()) {
  // Every open tab holds one thread for its event stream.
  http_->new_task_queue = [] { return new httplib::ThreadPool(32); };
  // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, with which a
  // second dashboard on the same port would quietly share it with the first.
  http_->set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });

  http_->Get(R"(/|/index\.html|/app\.js|/style\.css|/vendor/uplot/[A-Za-z0-9_.\-]+)",
             [](const httplib::Request& req, httplib::Response& res) {
               const Asset* a = find_asset(req.path);
               if (!a) {
                 res.status = 404;
                 res.set_content("no such file: " + req.path, "text/plain");
                 return;
               }
               res.set_header("Cache-Control", "no-cache");
               res.set_content(reinterpret_cast<const char*>(a->data), a->size, a->mime);
             });

  http_->Get("/api/hello", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(session_.hello(), "application/json");
  });

  http_->Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    auto seen = std::make_shared<uint64_t>(hub_.start_for_reader(kBacklogEvents));
    auto greeted = std::make_shared<bool>(false);
    res.set_chunked_content_provider("text/event-stream", [this, seen, greeted](size_t, httplib::DataSink& sink) {
      std::string chunk;
      if (!*greeted) {
        *greeted = true;
        chunk = "retry: 1000\ndata: " + session_.hello() + "\n\n";
      }
      std::vector<std::string> events;
      *seen = hub_.wait(*seen, std::chrono::milliseconds(chunk.empty() ? 1000 : 0), &events);
      for (const std::string& e : events) chunk += "data: " + e + "\n\n";
      if (hub_.closed()) return false;
      if (chunk.empty()) chunk = ": still here\n\n";  // finds a closed tab within a second
      return sink.write(chunk.data(), chunk.size());
    });
  });

  http_->Post("/api/command", [this](const httplib::Request& req, httplib::Response& res) {
    json j;
    if (!body_object(req, res, &j)) return;
    if (!j.contains("line") || !j["line"].is_string())
      return reply(res, json{{"ok", false}, {"error", "expected {\"line\": \"a firmware command\"}"}}, 400);
    answer(res, session_.command(j["line"].get<std::string>()));
  });

  http_->Post("/api/place", [this](const httplib::Request&, httplib::Response& res) {
    answer(res, session_.place_at_start());
  });

  http_->Post("/api/bench", [this](const httplib::Request& req, httplib::Response& res) {
    json j;
    if (!body_object(req, res, &j)) return;
    answer(res, session_.bench(j));
  });

  http_->Post("/api/record", [this](const httplib::Request& req, httplib::Response& res) {
    json j;
    if (!body_object(req, res, &j)) return;
    if (!j.contains("on") || !j["on"].is_boolean())
      return reply(res, json{{"ok", false}, {"error", "expected {\"on\": true} or {\"on\": false}"}}, 400);
    const json r = session_.record(j["on"].get<bool>());
    reply(res, r, r["ok"].get<bool>() ? 200 : 400);
  });
}

Server::~Server() = default;

int Server::bind(const std::string& host, int port) {
  const int bound = port == 0 ? http_->bind_to_any_port(host) : (http_->bind_to_port(host, port) ? port : -1);
  if (bound <= 0)
    throw SimError("cannot listen on " + host + ":" + std::to_string(port) +
                   " (in use by another program, or not an address of this machine)");
  return bound;
}

void Server::listen() { http_->listen_after_bind(); }

void Server::stop() { http_->stop(); }

}  // namespace lmsim::dashboard
