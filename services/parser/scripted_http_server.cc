#include "services/parser/scripted_http_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <cstring>
#include <nlohmann/json.hpp>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"

namespace negrasp::parser::testing {
namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The request line and headers of `data`, whose head ends at `header_end` (its "\r\n\r\n").
void ParseHead(const std::string& data, size_t header_end, ReceivedRequest* request) {
  size_t line_end = data.find("\r\n");
  const std::string first = data.substr(0, line_end);
  const size_t sp1 = first.find(' ');
  const size_t sp2 = first.find(' ', sp1 + 1);
  request->method = first.substr(0, sp1);
  request->path = first.substr(sp1 + 1, sp2 - sp1 - 1);
  size_t pos = line_end + 2;
  while (pos < header_end) {
    const size_t eol = data.find("\r\n", pos);
    const std::string line = data.substr(pos, eol - pos);
    const size_t colon = line.find(':');
    if (colon != std::string::npos) {
      std::string value = line.substr(colon + 1);
      while (!value.empty() && value.front() == ' ') value.erase(0, 1);
      request->headers.emplace_back(Lower(line.substr(0, colon)), value);
    }
    pos = eol + 2;
  }
}

const char* Reason(int status) {
  switch (status) {
    case 200:
      return "OK";
    case 400:
      return "Bad Request";
    case 429:
      return "Too Many Requests";
    case 500:
      return "Internal Server Error";
    case 503:
      return "Service Unavailable";
    default:
      return "Status";
  }
}

void WriteAll(int fd, const std::string& data) {
  size_t off = 0;
  while (off < data.size()) {
    const ssize_t n = ::send(fd, data.data() + off, data.size() - off, MSG_NOSIGNAL);
    if (n <= 0) return;
    off += static_cast<size_t>(n);
  }
}

}  // namespace

std::string ReceivedRequest::Header(const std::string& name) const {
  const std::string key = Lower(name);
  for (const auto& [k, v] : headers) {
    if (k == key) return v;
  }
  return "";
}

std::string ChatCompletionBody(const std::string& content) {
  nlohmann::json reply = {{"id", "chatcmpl-test"},
                          {"object", "chat.completion"},
                          {"model", "scripted"},
                          {"choices",
                           {{{"index", 0},
                             {"message", {{"role", "assistant"}, {"content", content}}},
                             {"finish_reason", "stop"}}}}};
  return reply.dump();
}

absl::StatusOr<std::unique_ptr<ScriptedHttpServer>> ScriptedHttpServer::Start() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return absl::InternalError(absl::StrCat("socket: ", std::strerror(errno)));
  int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 || ::listen(fd, 64) != 0) {
    const std::string err = std::strerror(errno);
    ::close(fd);
    return absl::InternalError("bind/listen: " + err);
  }
  socklen_t len = sizeof(addr);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  std::unique_ptr<ScriptedHttpServer> server(new ScriptedHttpServer(fd, ntohs(addr.sin_port)));
  server->acceptor_ = std::thread([s = server.get()] { s->AcceptLoop(); });
  return server;
}

ScriptedHttpServer::ScriptedHttpServer(int fd, int port) : listen_fd_(fd), port_(port) {}

ScriptedHttpServer::~ScriptedHttpServer() {
  {
    absl::MutexLock lock(&mu_);
    stopping_ = true;
  }
  ::shutdown(listen_fd_, SHUT_RDWR);
  acceptor_.join();
  ::close(listen_fd_);
  std::vector<std::thread> workers;
  {
    absl::MutexLock lock(&mu_);
    workers.swap(workers_);
  }
  for (std::thread& t : workers) t.join();
}

std::string ScriptedHttpServer::base_url() const {
  return absl::StrCat("http://127.0.0.1:", port_, "/v1");
}

void ScriptedHttpServer::Enqueue(ScriptedReply reply) {
  absl::MutexLock lock(&mu_);
  script_.push_back(std::move(reply));
}

std::vector<ReceivedRequest> ScriptedHttpServer::requests() const {
  absl::MutexLock lock(&mu_);
  return received_;
}

bool ScriptedHttpServer::WaitForRequests(size_t n, absl::Duration timeout) const {
  absl::MutexLock lock(&mu_);
  const auto enough = [this, n]() ABSL_SHARED_LOCKS_REQUIRED(mu_) { return received_.size() >= n; };
  return mu_.AwaitWithTimeout(absl::Condition(&enough), timeout);
}

void ScriptedHttpServer::AcceptLoop() {
  while (true) {
    pollfd p{listen_fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, 50);
    {
      absl::MutexLock lock(&mu_);
      if (stopping_) return;
    }
    if (ready <= 0) continue;
    const int client = ::accept(listen_fd_, nullptr, nullptr);
    if (client < 0) continue;
    absl::MutexLock lock(&mu_);
    workers_.emplace_back([this, client] { Serve(client); });
  }
}

void ScriptedHttpServer::Serve(int client) {
  std::string data;
  char buf[8192];
  size_t header_end = std::string::npos;
  size_t content_length = 0;
  ReceivedRequest request;
  // Read the head, then Content-Length bytes of body.
  while (true) {
    pollfd p{client, POLLIN, 0};
    if (::poll(&p, 1, 5000) <= 0) break;
    const ssize_t n = ::recv(client, buf, sizeof(buf), 0);
    if (n <= 0) break;
    data.append(buf, static_cast<size_t>(n));
    if (header_end == std::string::npos) {
      header_end = data.find("\r\n\r\n");
      if (header_end == std::string::npos) continue;
      ParseHead(data, header_end, &request);
      const std::string cl = request.Header("content-length");
      if (!cl.empty()) absl::SimpleAtoi(cl, &content_length);
      if (request.Header("expect") == "100-continue") {
        WriteAll(client, "HTTP/1.1 100 Continue\r\n\r\n");
      }
    }
    if (header_end != std::string::npos && data.size() >= header_end + 4 + content_length) break;
  }
  if (header_end == std::string::npos) {
    ::close(client);
    return;
  }
  request.body = data.substr(header_end + 4, content_length);
  ScriptedReply reply{500, R"({"error": "no scripted reply"})", absl::ZeroDuration()};
  {
    absl::MutexLock lock(&mu_);
    received_.push_back(request);
    if (next_ < script_.size()) reply = script_[next_++];
  }
  if (reply.delay > absl::ZeroDuration()) {
    // A hang: wait out the delay, or until the server stops.
    absl::MutexLock lock(&mu_);
    const auto stopping = [this]() ABSL_SHARED_LOCKS_REQUIRED(mu_) { return stopping_; };
    if (mu_.AwaitWithTimeout(absl::Condition(&stopping), reply.delay)) {
      ::close(client);
      return;
    }
  }
  WriteAll(client, absl::StrCat("HTTP/1.1 ", reply.status, " ", Reason(reply.status),
                                "\r\nContent-Type: application/json\r\nContent-Length: ",
                                reply.body.size(), "\r\nConnection: close\r\n\r\n", reply.body));
  ::shutdown(client, SHUT_WR);
  ::close(client);
}

}  // namespace negrasp::parser::testing
