#pragma once
// ServiceProcess: starts a real negrasp service binary for a test, on an ephemeral loopback port.
//
//   auto parser = ServiceProcess::Start("negrasp-parser", {"--max_inflight=4"});
//   ASSERT_TRUE(parser.ok()) << parser.status();
//   auto channel = grpc::CreateChannel((*parser)->address(), grpc::InsecureChannelCredentials());
//   ...
//   EXPECT_EQ((*parser)->Terminate(), 0);   // SIGTERM, wait, exit code
//
// The binary is looked up in $NEGRASP_BIN_DIR (set by negrasp_test) and started with
// --listen=127.0.0.1:0 --metrics_listen=127.0.0.1:0 --port_file=<tmp>; Start() returns once the
// port file exists, and WaitServing() polls grpc.health.v1 until SERVING.

#include <sys/types.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace negrasp::testing {

class ServiceProcess {
 public:
  static absl::StatusOr<std::unique_ptr<ServiceProcess>> Start(
      const std::string& binary, const std::vector<std::string>& args,
      std::chrono::milliseconds timeout = std::chrono::seconds(60));
  ~ServiceProcess();  // SIGKILL if still running.

  // Polls health until SERVING (service "" = whole server).
  absl::Status WaitServing(std::chrono::milliseconds timeout = std::chrono::seconds(60),
                           const std::string& service = "") const;
  // Sends SIGTERM and waits; returns the exit code (or 128 + signal).
  int Terminate(std::chrono::milliseconds timeout = std::chrono::seconds(30));
  void Kill();  // SIGKILL, no wait for drain.
  bool Running() const;

  std::string address() const { return "127.0.0.1:" + std::to_string(grpc_port_); }
  int grpc_port() const { return grpc_port_; }
  int metrics_port() const { return metrics_port_; }
  pid_t pid() const { return pid_; }
  const std::string& log_path() const { return log_path_; }
  std::string ReadLog() const;

 private:
  ServiceProcess() = default;
  pid_t pid_ = -1;
  int grpc_port_ = 0;
  int metrics_port_ = 0;
  std::string log_path_;
  mutable int exit_code_ = -1;
};

// Path of a built binary: $NEGRASP_BIN_DIR/<name>, else ../bin/<name> next to the test.
std::string BinaryPath(const std::string& name);
// Runs a built binary to completion (for command-line tools): its exit code (-1 when it did not
// exit normally) and its stdout, with stderr too when capture_stderr.
struct BinaryRun {
  int exit_code = -1;
  std::string output;
};
BinaryRun RunBinary(const std::string& name, const std::vector<std::string>& args,
                    bool capture_stderr = false);
// HTTP GET on loopback (for /metrics); returns the body.
absl::StatusOr<std::string> HttpGet(const std::string& url);
struct HttpReply {
  int status = 0;
  std::string body;
};
// HTTP POST of `body` with extra header lines ("Authorization: Bearer t"); any HTTP status is a
// reply, only a failed connection is an error.
absl::StatusOr<HttpReply> HttpPost(const std::string& url, const std::string& body,
                                   const std::vector<std::string>& headers = {});

}  // namespace negrasp::testing
