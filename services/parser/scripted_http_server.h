#pragma once
// ScriptedHttpServer: a real HTTP/1.1 server on 127.0.0.1 (POSIX sockets, one thread per
// connection) that answers each request with the next scripted reply and records what it got.
// Tests drive the LLM backend through it as they would through an OpenAI-compatible endpoint;
// nothing in the client is replaced.
//
//   ASSIGN_OR_RETURN(auto server, ScriptedHttpServer::Start());
//   server->Enqueue({200, ChatCompletionBody(R"({"positive_instruction": ...})")});
//   server->Enqueue({.status = 200, .body = "...", .delay = absl::Seconds(5)});  // a hang
//   ... client calls server->base_url() + "/chat/completions" ...
//   server->requests()[0].body  // the JSON the client sent
//
// When the script runs out, requests get `500 {"error": "no scripted reply"}`. Test-only.

#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"

namespace negrasp::parser::testing {

struct ScriptedReply {
  int status = 200;
  std::string body;
  absl::Duration delay = absl::ZeroDuration();  // wait before answering (a hang).
};

struct ReceivedRequest {
  std::string method;
  std::string path;
  std::vector<std::pair<std::string, std::string>> headers;  // names lower-cased.
  std::string body;
  std::string Header(const std::string& name) const;
};

// An OpenAI chat-completions reply whose message content is `content`.
std::string ChatCompletionBody(const std::string& content);

class ScriptedHttpServer {
 public:
  static absl::StatusOr<std::unique_ptr<ScriptedHttpServer>> Start();
  ~ScriptedHttpServer();
  ScriptedHttpServer(const ScriptedHttpServer&) = delete;
  ScriptedHttpServer& operator=(const ScriptedHttpServer&) = delete;

  int port() const { return port_; }
  // "http://127.0.0.1:{port}/v1".
  std::string base_url() const;

  void Enqueue(ScriptedReply reply);
  std::vector<ReceivedRequest> requests() const;
  // Waits until `n` requests have arrived (or the timeout passes); returns whether they did.
  bool WaitForRequests(size_t n, absl::Duration timeout) const;

 private:
  ScriptedHttpServer(int fd, int port);
  void AcceptLoop();
  void Serve(int client);

  const int listen_fd_;
  const int port_;
  std::thread acceptor_;
  mutable absl::Mutex mu_;
  bool stopping_ ABSL_GUARDED_BY(mu_) = false;
  std::vector<ScriptedReply> script_ ABSL_GUARDED_BY(mu_);
  size_t next_ ABSL_GUARDED_BY(mu_) = 0;
  std::vector<ReceivedRequest> received_ ABSL_GUARDED_BY(mu_);
  std::vector<std::thread> workers_ ABSL_GUARDED_BY(mu_);
};

}  // namespace negrasp::parser::testing
