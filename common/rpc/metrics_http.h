#pragma once
// MetricsHttpServer: serves a Prometheus registry as text exposition format on GET /metrics,
// and the routes a service adds with Handle() (the gateway's POST /v1/grasp).
//
// Built on cpp-httplib (Debian libcpp-httplib-dev), not prometheus-cpp's civetweb Exposer: in
// processes that also load libtorch, Debian's civetweb 1.15 fails to start ("null context when
// constructing CivetServer") although its socket binds. cpp-httplib serves in the sampler, a
// libtorch process (sampler_service_test scrapes the real binary's /metrics).
//
//   MetricsHttpServer server(registry);
//   server.Handle("POST", "/v1/echo", [](const HttpRequest& r) { return HttpResponse{200,
//   "text/plain", r.body}; }); RETURN_IF_ERROR(server.Start("127.0.0.1:0")); int port =
//   server.port();
//
// Requests run on a pool of kMaxHandlerThreads plus a few spare threads, so a slow handler (a
// grasp takes about a second) never holds up a scrape. Thread safety: handlers may run
// concurrently, at most kMaxHandlerThreads at once (503 beyond). One request per connection; a
// connection silent for 2 s is closed unanswered.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "absl/status/status.h"

namespace prometheus {
class Registry;
}

namespace negrasp::rpc {

struct HttpRequest {
  std::string method;                                     // "GET", "POST", ...
  std::string path;                                       // without the query string
  absl::flat_hash_map<std::string, std::string> headers;  // names in lower case
  std::string body;
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "text/plain";
  std::string body;
};

using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;

class MetricsHttpServer {
 public:
  static constexpr int kMaxHandlerThreads = 16;

  explicit MetricsHttpServer(std::shared_ptr<prometheus::Registry> registry);
  ~MetricsHttpServer();  // stops the listener
  MetricsHttpServer(const MetricsHttpServer&) = delete;
  MetricsHttpServer& operator=(const MetricsHttpServer&) = delete;

  // REQUIRES: before Start(). Requests for (method, path) go to `handler`; bodies over
  // max_body_bytes get 413 without reaching it.
  void Handle(std::string method, std::string path, HttpHandler handler);
  void set_max_body_bytes(size_t bytes) { max_body_bytes_ = bytes; }

  // "host:port" (IPv4 literal or "localhost"; port 0 picks a free one). INVALID_ARGUMENT for a
  // bad address or a route whose method is not GET, POST, PUT, PATCH or DELETE.
  absl::Status Start(const std::string& address);
  int port() const { return port_; }
  // The exposition text (what GET /metrics returns).
  std::string Render() const;

 private:
  struct Impl;  // the cpp-httplib server and its thread, kept out of every includer
  std::shared_ptr<prometheus::Registry> registry_;
  std::map<std::pair<std::string, std::string>, HttpHandler> handlers_;
  size_t max_body_bytes_ = 64 << 20;
  int port_ = 0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace negrasp::rpc
