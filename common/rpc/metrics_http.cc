#include "common/rpc/metrics_http.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <prometheus/registry.h>
#include <prometheus/text_serializer.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"

namespace negrasp::rpc {

MetricsHttpServer::MetricsHttpServer(std::shared_ptr<prometheus::Registry> registry)
    : registry_(std::move(registry)) {}

MetricsHttpServer::~MetricsHttpServer() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (listen_fd_ >= 0) close(listen_fd_);
  absl::MutexLock lock(&workers_mutex_);
  for (auto& [worker, done] : workers_) worker.join();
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
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("metrics address '", address, "': host must be an IPv4 literal"));
  }
  listen_fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int one = 1;
  setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      listen(listen_fd_, 16) != 0) {
    const std::string why = std::strerror(errno);
    close(listen_fd_);
    listen_fd_ = -1;
    return absl::UnavailableError(absl::StrCat("cannot listen on ", address, ": ", why));
  }
  socklen_t len = sizeof(addr);
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  thread_ = std::thread([this] { Serve(); });
  return absl::OkStatus();
}

std::string MetricsHttpServer::Render() const {
  std::ostringstream out;
  prometheus::TextSerializer().Serialize(out, registry_->Collect());
  return out.str();
}

namespace {

std::string Reason(int status) {
  switch (status) {
    case 200: return "OK";
    case 400: return "Bad Request";
    case 401: return "Unauthorized";
    case 403: return "Forbidden";
    case 404: return "Not Found";
    case 409: return "Conflict";
    case 413: return "Payload Too Large";
    case 429: return "Too Many Requests";
    case 499: return "Client Closed Request";
    case 501: return "Not Implemented";
    case 503: return "Service Unavailable";
    case 504: return "Gateway Timeout";
    default: return status < 500 ? "Error" : "Internal Server Error";
  }
}

void Send(int fd, const HttpResponse& r) {
  const std::string response = absl::StrCat(
      "HTTP/1.1 ", r.status, " ", Reason(r.status), "\r\nContent-Type: ", r.content_type,
      "\r\nContent-Length: ", r.body.size(), "\r\nConnection: close\r\n\r\n", r.body);
  size_t sent = 0;
  while (sent < response.size()) {
    const ssize_t n = send(fd, response.data() + sent, response.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;
    sent += static_cast<size_t>(n);
  }
  close(fd);
}

// Method, path (query dropped) and lower-cased headers of a request head.
HttpRequest ParseHead(const std::string& head) {
  HttpRequest request;
  std::vector<std::string> lines = absl::StrSplit(head.substr(0, head.find("\r\n\r\n")), "\r\n");
  if (lines.empty()) return request;
  std::vector<std::string> first = absl::StrSplit(lines[0], ' ');
  if (first.size() >= 2) {
    request.method = first[0];
    request.path = first[1].substr(0, first[1].find('?'));
  }
  for (size_t i = 1; i < lines.size(); ++i) {
    const size_t colon = lines[i].find(':');
    if (colon == std::string::npos) continue;
    request.headers[absl::AsciiStrToLower(lines[i].substr(0, colon))] =
        std::string(absl::StripAsciiWhitespace(lines[i].substr(colon + 1)));
  }
  return request;
}

}  // namespace

void MetricsHttpServer::Handle(std::string method, std::string path, HttpHandler handler) {
  handlers_[{std::move(method), std::move(path)}] = std::move(handler);
}

void MetricsHttpServer::Answer(int fd, std::string head) {
  HttpRequest request = ParseHead(head);
  const auto handler = handlers_.find({request.method, request.path});
  size_t length = 0;
  if (auto it = request.headers.find("content-length"); it != request.headers.end() &&
                                                        !absl::SimpleAtoi(it->second, &length)) {
    return Send(fd, {400, "text/plain", "bad Content-Length\n"});
  }
  if (length > max_body_bytes_) {
    return Send(fd, {413, "text/plain",
                     absl::StrCat("body of ", length, " bytes over the limit of ", max_body_bytes_,
                                  " bytes\n")});
  }
  request.body = head.substr(head.find("\r\n\r\n") + 4);
  char buf[16384];
  while (request.body.size() < length) {
    const ssize_t n = recv(fd, buf, sizeof(buf), 0);
    if (n <= 0) return Send(fd, {400, "text/plain", "body shorter than Content-Length\n"});
    request.body.append(buf, static_cast<size_t>(n));
  }
  request.body.resize(length);
  Send(fd, handler->second(request));
}

void MetricsHttpServer::Serve() {
  while (!stop_) {
    pollfd pfd{listen_fd_, POLLIN, 0};
    if (poll(&pfd, 1, 200) <= 0) continue;
    const int fd = accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    // Read the request head (bounded in size and time).
    timeval timeout{2, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
    setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof(timeout));
    std::string head;
    char buf[2048];
    while (head.find("\r\n\r\n") == std::string::npos && head.size() < 16384) {
      const ssize_t n = recv(fd, buf, sizeof(buf), 0);
      if (n <= 0) break;
      head.append(buf, static_cast<size_t>(n));
    }
    // A connection that sent nothing (a browser's speculative preconnect, idle past the timeout)
    // gets no answer: a response written to it would be read as the reply to whatever request the
    // browser sends on it later, or reset it, and that request would fail empty. A head cut short
    // is a bad request.
    if (head.empty()) {
      close(fd);
      continue;
    }
    if (head.find("\r\n\r\n") == std::string::npos) {
      Send(fd, {400, "text/plain", "incomplete request head\n"});
      continue;
    }
    if (head.rfind("GET /metrics", 0) == 0) {
      Send(fd, {200, "text/plain; version=0.0.4", Render()});
      continue;
    }
    if (head.rfind("GET / ", 0) == 0 || head.rfind("GET /healthz", 0) == 0) {
      Send(fd, {200, "text/plain", "ok\n"});
      continue;
    }
    const HttpRequest parsed = ParseHead(head);
    if (!handlers_.count({parsed.method, parsed.path})) {
      Send(fd, {404, "text/plain", "not found\n"});
      continue;
    }
    absl::MutexLock lock(&workers_mutex_);
    for (auto it = workers_.begin(); it != workers_.end();) {
      if (!*it->second) {
        ++it;
        continue;
      }
      it->first.join();
      it = workers_.erase(it);
    }
    if (static_cast<int>(workers_.size()) >= kMaxHandlerThreads) {
      Send(fd, {503, "text/plain", "too many requests in flight\n"});
      continue;
    }
    auto done = std::make_shared<std::atomic<bool>>(false);
    workers_.emplace_back(std::thread([this, fd, head = std::move(head), done]() mutable {
                            Answer(fd, std::move(head));
                            *done = true;
                          }),
                          done);
  }
}

}  // namespace negrasp::rpc
