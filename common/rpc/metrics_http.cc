#include "common/rpc/metrics_http.h"

#include <arpa/inet.h>
#include <httplib.h>
#include <prometheus/registry.h>
#include <prometheus/text_serializer.h>

#include <chrono>
#include <sstream>
#include <string_view>
#include <thread>

#include "absl/cleanup/cleanup.h"
#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"

namespace negrasp::rpc {

namespace {

// A silent connection (a browser's speculative preconnect) is closed unanswered after this long,
// and a request must arrive whole within it.
constexpr time_t kReadTimeout_s = 2;
// Pool threads beyond the handlers' share, so /metrics and /healthz answer while every handler
// slot is busy.
constexpr int kSpareThreads = 4;
// How long Start() waits for the listener thread to accept (stop() before that would be lost).
constexpr auto kStartTimeout = std::chrono::seconds(5);

// cpp-httplib routes by std::regex; our routes are literal paths.
std::string LiteralPattern(const std::string& path) {
  std::string pattern;
  for (const char c : path) {
    if (std::string_view("\\^$.|?*+()[]{}").find(c) != std::string_view::npos) pattern += '\\';
    pattern += c;
  }
  return pattern;
}

void Reply(httplib::Response& res, const HttpResponse& r) {
  res.status = r.status;
  res.set_content(r.body, r.content_type.c_str());
}

}  // namespace

struct MetricsHttpServer::Impl {
  httplib::Server server;
  std::thread thread;
  std::atomic<int> handlers_in_flight{0};
};

MetricsHttpServer::MetricsHttpServer(std::shared_ptr<prometheus::Registry> registry)
    : registry_(std::move(registry)), impl_(std::make_unique<Impl>()) {}

MetricsHttpServer::~MetricsHttpServer() {
  // Closes the listening socket, then the pool finishes the requests it holds and joins.
  impl_->server.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

void MetricsHttpServer::Handle(std::string method, std::string path, HttpHandler handler) {
  handlers_[{std::move(method), std::move(path)}] = std::move(handler);
}

absl::Status MetricsHttpServer::Start(const std::string& address) {
  const size_t colon = address.rfind(':');
  if (colon == std::string::npos) {
    return absl::InvalidArgumentError(absl::StrCat("metrics address '", address, "' lacks a port"));
  }
  std::string host = address.substr(0, colon);
  int port = 0;
  if (!absl::SimpleAtoi(address.substr(colon + 1), &port) || port < 0 || port > 65535) {
    return absl::InvalidArgumentError(absl::StrCat("metrics address '", address, "': bad port"));
  }
  if (host.empty() || host == "localhost") host = "127.0.0.1";
  if (host == "[::]" || host == "*") host = "0.0.0.0";
  // An IPv4 literal only: cpp-httplib would resolve a name, and a service must not bind to
  // whatever a name resolves to at start-up.
  in_addr parsed{};
  if (inet_pton(AF_INET, host.c_str(), &parsed) != 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("metrics address '", address, "': host must be an IPv4 literal"));
  }

  httplib::Server& server = impl_->server;
  for (const auto& [route, handler] : handlers_) {
    const auto& [method, path] = route;
    httplib::Server::Handler wrapped = [this, handler = handler](const httplib::Request& req,
                                                                 httplib::Response& res) {
      // At most kMaxHandlerThreads handlers at once: a grasp holds its thread for about a second.
      const int before = impl_->handlers_in_flight.fetch_add(1);
      absl::Cleanup leave = [this] { impl_->handlers_in_flight.fetch_sub(1); };
      if (before >= kMaxHandlerThreads) {
        return Reply(res, {503, "text/plain", "too many requests in flight\n"});
      }
      HttpRequest request{req.method, req.path, {}, req.body};
      for (const auto& [name, value] : req.headers) {
        request.headers[absl::AsciiStrToLower(name)] = value;
      }
      Reply(res, handler(request));
    };
    const std::string pattern = LiteralPattern(path);
    if (method == "GET") {
      server.Get(pattern, std::move(wrapped));
    } else if (method == "POST") {
      server.Post(pattern, std::move(wrapped));
    } else if (method == "PUT") {
      server.Put(pattern, std::move(wrapped));
    } else if (method == "PATCH") {
      server.Patch(pattern, std::move(wrapped));
    } else if (method == "DELETE") {
      server.Delete(pattern, std::move(wrapped));
    } else {
      return absl::InvalidArgumentError(
          absl::StrCat("HTTP route ", path, ": unsupported method '", method, "'"));
    }
  }
  const httplib::Server::Handler metrics = [this](const httplib::Request&, httplib::Response& res) {
    Reply(res, {200, "text/plain; version=0.0.4", Render()});
  };
  const httplib::Server::Handler health = [](const httplib::Request&, httplib::Response& res) {
    Reply(res, {200, "text/plain", "ok\n"});
  };
  server.Get("/metrics", metrics);
  server.Get("/healthz", health);
  server.Get("/", health);
  // The library's own refusals (404, 413, 400) come with an empty body; say what happened. A
  // handler's own error keeps its body.
  server.set_error_handler(
      httplib::Server::HandlerWithResponse([this](const httplib::Request&, httplib::Response& res) {
        if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        if (res.status == 404) {
          res.set_content("not found\n", "text/plain");
        } else if (res.status == 413) {
          res.set_content(absl::StrCat("body over the limit of ", max_body_bytes_, " bytes\n"),
                          "text/plain");
        } else {
          res.set_content(absl::StrCat("HTTP ", res.status, "\n"), "text/plain");
        }
        return httplib::Server::HandlerResponse::Handled;
      }));
  server.set_payload_max_length(max_body_bytes_);
  // One request per connection, as a scrape or a grasp call needs; an idle keep-alive connection
  // would hold a pool thread.
  server.set_keep_alive_max_count(1);
  server.set_keep_alive_timeout(kReadTimeout_s);
  server.set_read_timeout(kReadTimeout_s, 0);
  server.set_write_timeout(kReadTimeout_s, 0);
  server.new_task_queue = [] {
    return new httplib::ThreadPool(kMaxHandlerThreads + kSpareThreads);
  };

  int bound = port;
  if (port == 0) {
    bound = server.bind_to_any_port(host);
  } else if (!server.bind_to_port(host, port)) {
    bound = -1;
  }
  if (bound <= 0) {
    return absl::UnavailableError(absl::StrCat("cannot listen on ", address));
  }
  port_ = bound;
  impl_->thread = std::thread([&server] { server.listen_after_bind(); });
  const auto give_up = std::chrono::steady_clock::now() + kStartTimeout;
  while (!server.is_running()) {
    if (std::chrono::steady_clock::now() > give_up) {
      return absl::InternalError(absl::StrCat("HTTP listener on ", address, " did not start"));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return absl::OkStatus();
}

std::string MetricsHttpServer::Render() const {
  std::ostringstream out;
  prometheus::TextSerializer().Serialize(out, registry_->Collect());
  return out.str();
}

}  // namespace negrasp::rpc
