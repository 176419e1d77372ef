#pragma once
// MetricsHttpServer: serves a Prometheus registry as text exposition format on GET /metrics.
//
// A small dedicated HTTP/1.1 listener (one thread, one short-lived connection at a time) rather
// than prometheus-cpp's civetweb Exposer: in processes that also load libtorch, Debian's
// civetweb 1.15 fails to start ("null context when constructing CivetServer") although its
// socket binds. Scrapes are tiny and infrequent, so one thread is plenty.
//
//   MetricsHttpServer server(registry);
//   RETURN_IF_ERROR(server.Start("127.0.0.1:0"));
//   int port = server.port();

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "absl/status/status.h"

namespace prometheus {
class Registry;
}

namespace negrasp::rpc {

class MetricsHttpServer {
 public:
  explicit MetricsHttpServer(std::shared_ptr<prometheus::Registry> registry);
  ~MetricsHttpServer();  // stops the listener
  MetricsHttpServer(const MetricsHttpServer&) = delete;
  MetricsHttpServer& operator=(const MetricsHttpServer&) = delete;

  // "host:port" (IPv4 literal or "localhost"; port 0 picks a free one).
  absl::Status Start(const std::string& address);
  int port() const { return port_; }
  // The exposition text (what GET /metrics returns).
  std::string Render() const;

 private:
  void Serve();
  std::shared_ptr<prometheus::Registry> registry_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace negrasp::rpc
