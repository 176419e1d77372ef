#pragma once
// ServiceHost: the one server scaffold every negrasp service runs in.
//
// It owns the gRPC server (health, reflection, keepalive, max message size, TLS), the Prometheus
// exposer on a separate HTTP port, the per-request interceptor (request counts by code, latency
// histogram, in-flight gauge, one structured log line per request) and graceful shutdown on
// SIGTERM/SIGINT (stop accepting, drain in-flight calls within a bounded time, exit 0).
//
//   ServiceHost host(ServerOptionsFromFlags("parser"));
//   ParserService service(...);
//   host.AddService(&service, "negrasp.v1.InstructionParser");
//   RETURN_IF_ERROR(host.Start());          // health NOT_SERVING until SetServing(true)
//   host.SetServing(true);                  // once the service has loaded what it needs
//   return host.WaitForShutdown();          // blocks until a signal, then drains
//
// Admission control: handlers call `Admit(context)` first; past `max_inflight` concurrent calls
// it answers RESOURCE_EXHAUSTED at once, and a call whose deadline has already passed is
// dropped (DEADLINE_EXCEEDED) and counted.

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "common/rpc/metrics_http.h"

namespace grpc {
class Server;
class ServerContext;
class Service;
class Status;
}  // namespace grpc
namespace prometheus {
class Registry;
}

namespace negrasp::rpc {

struct TlsOptions {
  std::string cert_file;       // PEM server certificate; empty = plaintext.
  std::string key_file;        // PEM private key.
  std::string client_ca_file;  // PEM CA; when set, clients must present a certificate it signed.
};

struct ServerOptions {
  std::string service_name;            // short name: "parser", "sampler", ... (metrics label).
  std::string listen = "127.0.0.1:0";  // gRPC address; port 0 picks a free port.
  std::string metrics_listen = "127.0.0.1:0";  // Prometheus HTTP; "" disables.
  int max_message_bytes = 64 << 20;            // both directions; larger → RESOURCE_EXHAUSTED.
  std::chrono::milliseconds drain_timeout{10000};  // graceful-shutdown bound.
  int max_inflight = 64;  // concurrent calls admitted; more → RESOURCE_EXHAUSTED.
  int max_threads = 32;   // sync-server thread cap (ResourceQuota).
  std::string port_file;  // if set, "grpc_port=N\nmetrics_port=M\n" is written here.
  TlsOptions tls;
  bool log_requests = true;  // one JSON line per request on stderr.
};

// Reads the common flags (--listen, --metrics_listen, --max_message_bytes, --drain_timeout_ms,
// --max_inflight, --port_file, --tls_cert, --tls_key, --tls_client_ca, --log_requests). A config
// file is supported through absl's --flagfile.
ServerOptions ServerOptionsFromFlags(std::string service_name);

class ServiceHost {
 public:
  explicit ServiceHost(ServerOptions options);
  ~ServiceHost();
  ServiceHost(const ServiceHost&) = delete;
  ServiceHost& operator=(const ServiceHost&) = delete;

  // REQUIRES: before Start(). `full_name` is the proto service name used for health.
  void AddService(grpc::Service* service, std::string full_name);
  // REQUIRES: before Start(). Serves (method, path) on the metrics HTTP port (metrics_http.h),
  // bodies bounded by max_message_bytes; nothing when metrics_listen is empty.
  void AddHttpHandler(std::string method, std::string path, HttpHandler handler);

  // Binds and starts serving (health NOT_SERVING for every service until SetServing(true)).
  absl::Status Start();

  // Sets health of every registered service and of the overall server ("").
  void SetServing(bool serving);

  // Admission control, see the header comment. Returns OK when admitted; the caller must then
  // hold the returned ticket for the duration of the call.
  class Ticket {
   public:
    Ticket() = default;
    explicit Ticket(std::atomic<int>* counter) : counter_(counter) {}
    Ticket(Ticket&& other) noexcept : counter_(other.counter_) { other.counter_ = nullptr; }
    Ticket& operator=(Ticket&& other) noexcept {
      if (this != &other) {
        Release();
        counter_ = other.counter_;
        other.counter_ = nullptr;
      }
      return *this;
    }
    ~Ticket() { Release(); }

   private:
    void Release() {
      if (counter_) counter_->fetch_sub(1);
      counter_ = nullptr;
    }
    std::atomic<int>* counter_ = nullptr;
  };
  absl::Status Admit(grpc::ServerContext* context, Ticket* ticket);

  // Blocks until SIGTERM/SIGINT (or RequestShutdown()), then shuts down gracefully.
  // Returns the process exit code (0 on a clean drain).
  int WaitForShutdown();
  void RequestShutdown();

  int grpc_port() const { return grpc_port_; }
  int metrics_port() const { return metrics_port_; }
  // The registry services add their own metrics to (negrasp_<service>_... names).
  prometheus::Registry& metrics();
  const ServerOptions& options() const { return options_; }

 private:
  struct Impl;
  ServerOptions options_;
  std::unique_ptr<Impl> impl_;
  int grpc_port_ = 0;
  int metrics_port_ = 0;
};

// Installs SIGTERM/SIGINT handlers that wake WaitForShutdown(). Called by Start().
void InstallShutdownSignalHandlers();

}  // namespace negrasp::rpc
