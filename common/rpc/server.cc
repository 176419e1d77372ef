#include "common/rpc/server.h"

#include <fcntl.h>
#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/resource_quota.h>
#include <grpcpp/security/server_credentials.h>
#include <grpcpp/support/server_interceptor.h>
#include <prometheus/counter.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/rpc/files.h"
#include "common/rpc/metrics_http.h"
#include "nlohmann/json.hpp"

ABSL_FLAG(std::string, listen, "127.0.0.1:0", "gRPC listen address (port 0 = pick a free port)");
ABSL_FLAG(std::string, metrics_listen, "127.0.0.1:0",
          "Prometheus metrics HTTP address (empty disables)");
ABSL_FLAG(int, max_message_bytes, 64 << 20, "Max gRPC message size in bytes, both directions");
ABSL_FLAG(int, drain_timeout_ms, 10000, "Graceful-shutdown drain bound in milliseconds");
ABSL_FLAG(int, max_inflight, 64, "Concurrent calls admitted before RESOURCE_EXHAUSTED");
ABSL_FLAG(int, max_threads, 32, "Sync server thread cap");
ABSL_FLAG(std::string, port_file, "", "If set, bound ports are written here once serving");
ABSL_FLAG(std::string, tls_cert, "", "PEM server certificate (enables TLS)");
ABSL_FLAG(std::string, tls_key, "", "PEM server private key");
ABSL_FLAG(std::string, tls_client_ca, "",
          "PEM CA bundle; when set, clients must present a certificate signed by it (mTLS)");
ABSL_FLAG(bool, log_requests, true, "Log one JSON line per request to stderr");

namespace negrasp::rpc {
namespace {

constexpr char kVersion[] = "0.1.0";

int g_shutdown_pipe[2] = {-1, -1};

void OnSignal(int) {
  const char byte = 1;
  // write() is async-signal-safe; the result is irrelevant (a full pipe already wakes).
  [[maybe_unused]] ssize_t n = write(g_shutdown_pipe[1], &byte, 1);
}

std::string CodeName(grpc::StatusCode code) {
  return absl::StatusCodeToString(static_cast<absl::StatusCode>(code));
}

// Shared metric families of the scaffold.
struct RpcMetrics {
  prometheus::Family<prometheus::Counter>* requests;
  prometheus::Family<prometheus::Histogram>* duration;
  prometheus::Family<prometheus::Gauge>* in_flight;
  prometheus::Family<prometheus::Counter>* rejected;
  std::string service;
};

// Records per-method counts by status code, a latency histogram, the in-flight gauge and one
// structured log line per request.
class MetricsInterceptor : public grpc::experimental::Interceptor {
 public:
  MetricsInterceptor(grpc::experimental::ServerRpcInfo* info, RpcMetrics* metrics, bool log)
      : info_(info), metrics_(metrics), log_(log), start_(absl::Now()) {
    metrics_->in_flight->Add({{"service", metrics_->service}}).Increment();
  }
  ~MetricsInterceptor() override {
    metrics_->in_flight->Add({{"service", metrics_->service}}).Decrement();
  }

  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    using grpc::experimental::InterceptionHookPoints;
    if (methods->QueryInterceptionHookPoint(InterceptionHookPoints::POST_RECV_INITIAL_METADATA)) {
      auto* md = methods->GetRecvInitialMetadata();
      if (md != nullptr) {
        auto it = md->find("x-request-id");
        if (it != md->end()) request_id_.assign(it->second.data(), it->second.size());
      }
    }
    if (methods->QueryInterceptionHookPoint(InterceptionHookPoints::PRE_SEND_STATUS)) {
      Record(methods->GetSendStatus());
    }
    methods->Proceed();
  }

 private:
  void Record(const grpc::Status& status) {
    const double seconds = absl::ToDoubleSeconds(absl::Now() - start_);
    const std::string method = info_->method();
    const std::string code = CodeName(status.error_code());
    metrics_->requests->Add({{"service", metrics_->service}, {"method", method}, {"code", code}})
        .Increment();
    static const prometheus::Histogram::BucketBoundaries kBuckets = {
        0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30};
    metrics_->duration->Add({{"service", metrics_->service}, {"method", method}}, kBuckets)
        .Observe(seconds);
    if (log_) {
      nlohmann::json line = {{"ts", absl::FormatTime(absl::Now(), absl::UTCTimeZone())},
                             {"service", metrics_->service},
                             {"method", method},
                             {"code", code},
                             {"duration_s", seconds},
                             {"request_id", request_id_}};
      if (!status.ok()) line["message"] = status.error_message();
      const std::string text = line.dump() + "\n";
      std::fwrite(text.data(), 1, text.size(), stderr);
    }
  }

  grpc::experimental::ServerRpcInfo* info_;
  RpcMetrics* metrics_;
  bool log_;
  absl::Time start_;
  std::string request_id_;
};

class MetricsInterceptorFactory : public grpc::experimental::ServerInterceptorFactoryInterface {
 public:
  MetricsInterceptorFactory(RpcMetrics* metrics, bool log) : metrics_(metrics), log_(log) {}
  grpc::experimental::Interceptor* CreateServerInterceptor(
      grpc::experimental::ServerRpcInfo* info) override {
    // Health checks and reflection are counted too: they are requests like any other.
    return new MetricsInterceptor(info, metrics_, log_);
  }

 private:
  RpcMetrics* metrics_;
  bool log_;
};

}  // namespace

ServerOptions ServerOptionsFromFlags(std::string service_name) {
  ServerOptions o;
  o.service_name = std::move(service_name);
  o.listen = absl::GetFlag(FLAGS_listen);
  o.metrics_listen = absl::GetFlag(FLAGS_metrics_listen);
  o.max_message_bytes = absl::GetFlag(FLAGS_max_message_bytes);
  o.drain_timeout = std::chrono::milliseconds(absl::GetFlag(FLAGS_drain_timeout_ms));
  o.max_inflight = absl::GetFlag(FLAGS_max_inflight);
  o.max_threads = absl::GetFlag(FLAGS_max_threads);
  o.port_file = absl::GetFlag(FLAGS_port_file);
  o.tls.cert_file = absl::GetFlag(FLAGS_tls_cert);
  o.tls.key_file = absl::GetFlag(FLAGS_tls_key);
  o.tls.client_ca_file = absl::GetFlag(FLAGS_tls_client_ca);
  o.log_requests = absl::GetFlag(FLAGS_log_requests);
  return o;
}

void InstallShutdownSignalHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (pipe(g_shutdown_pipe) != 0) {
      std::perror("pipe");
      std::abort();
    }
    fcntl(g_shutdown_pipe[1], F_SETFL, O_NONBLOCK);
    struct sigaction sa {};
    sa.sa_handler = OnSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGTERM, &sa, nullptr);
    sigaction(SIGINT, &sa, nullptr);
    signal(SIGPIPE, SIG_IGN);
  });
}

struct ServiceHost::Impl {
  std::vector<std::pair<grpc::Service*, std::string>> services;
  std::unique_ptr<grpc::Server> server;
  std::shared_ptr<prometheus::Registry> registry = std::make_shared<prometheus::Registry>();
  std::unique_ptr<MetricsHttpServer> exposer;
  std::vector<std::tuple<std::string, std::string, HttpHandler>> http_handlers;
  RpcMetrics rpc_metrics{};
  std::atomic<int> inflight{0};
  prometheus::Counter* rejected_overload = nullptr;
  prometheus::Counter* rejected_deadline = nullptr;
};

ServiceHost::ServiceHost(ServerOptions options)
    : options_(std::move(options)), impl_(std::make_unique<Impl>()) {
  auto& reg = *impl_->registry;
  impl_->rpc_metrics.service = options_.service_name;
  impl_->rpc_metrics.requests = &prometheus::BuildCounter()
                                     .Name("negrasp_rpc_requests_total")
                                     .Help("RPCs handled, by method and status code")
                                     .Register(reg);
  impl_->rpc_metrics.duration = &prometheus::BuildHistogram()
                                     .Name("negrasp_rpc_duration_seconds")
                                     .Help("RPC latency from first byte to status")
                                     .Register(reg);
  impl_->rpc_metrics.in_flight = &prometheus::BuildGauge()
                                      .Name("negrasp_rpc_in_flight")
                                      .Help("RPCs currently being handled")
                                      .Register(reg);
  impl_->rpc_metrics.rejected = &prometheus::BuildCounter()
                                     .Name("negrasp_rpc_rejected_total")
                                     .Help("Calls refused by admission control, by reason")
                                     .Register(reg);
  impl_->rejected_overload = &impl_->rpc_metrics.rejected->Add(
      {{"service", options_.service_name}, {"reason", "overload"}});
  impl_->rejected_deadline = &impl_->rpc_metrics.rejected->Add(
      {{"service", options_.service_name}, {"reason", "deadline_expired"}});
  prometheus::BuildGauge()
      .Name("negrasp_build_info")
      .Help("Build information; the value is always 1")
      .Register(reg)
      .Add({{"service", options_.service_name}, {"version", kVersion}})
      .Set(1);
  impl_->rpc_metrics.in_flight->Add({{"service", options_.service_name}});
}

ServiceHost::~ServiceHost() {
  if (impl_->server) impl_->server->Shutdown(std::chrono::system_clock::now());
}

void ServiceHost::AddService(grpc::Service* service, std::string full_name) {
  impl_->services.emplace_back(service, std::move(full_name));
}

void ServiceHost::AddHttpHandler(std::string method, std::string path, HttpHandler handler) {
  impl_->http_handlers.emplace_back(std::move(method), std::move(path), std::move(handler));
}

prometheus::Registry& ServiceHost::metrics() { return *impl_->registry; }

absl::Status ServiceHost::Start() {
  InstallShutdownSignalHandlers();
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();

  std::shared_ptr<grpc::ServerCredentials> creds;
  if (!options_.tls.cert_file.empty()) {
    grpc::SslServerCredentialsOptions ssl(
        options_.tls.client_ca_file.empty()
            ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
            : GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY);
    const std::string cert = ReadTextFile(options_.tls.cert_file);
    const std::string key = ReadTextFile(options_.tls.key_file);
    if (cert.empty() || key.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("tls: cannot read --tls_cert '", options_.tls.cert_file,
                       "' or --tls_key (path given, contents empty)"));
    }
    ssl.pem_key_cert_pairs.push_back({key, cert});
    if (!options_.tls.client_ca_file.empty()) {
      ssl.pem_root_certs = ReadTextFile(options_.tls.client_ca_file);
      if (ssl.pem_root_certs.empty()) {
        return absl::InvalidArgumentError(
            absl::StrCat("tls: cannot read --tls_client_ca '", options_.tls.client_ca_file, "'"));
      }
    }
    creds = grpc::SslServerCredentials(ssl);
  } else {
    creds = grpc::InsecureServerCredentials();
  }

  grpc::ServerBuilder builder;
  builder.AddListeningPort(options_.listen, creds, &grpc_port_);
  builder.SetMaxReceiveMessageSize(options_.max_message_bytes);
  builder.SetMaxSendMessageSize(options_.max_message_bytes);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, 30000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 10000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10000);
  // Clients re-resolve DNS (headless Services) only when a connection closes: cap connection
  // age so replicas added by an autoscaler start receiving calls within about a minute, and let
  // in-flight calls (long batch streams included) finish during a generous grace period.
  builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_MS, 60000);
  builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_GRACE_MS, 600000);
  grpc::ResourceQuota quota(options_.service_name);
  quota.SetMaxThreads(options_.max_threads);
  builder.SetResourceQuota(quota);
  for (auto& [service, name] : impl_->services) builder.RegisterService(service);
  std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> factories;
  factories.push_back(
      std::make_unique<MetricsInterceptorFactory>(&impl_->rpc_metrics, options_.log_requests));
  builder.experimental().SetInterceptorCreators(std::move(factories));

  impl_->server = builder.BuildAndStart();
  if (!impl_->server || grpc_port_ == 0) {
    return absl::UnavailableError(
        absl::StrCat(options_.service_name, ": cannot listen on ", options_.listen));
  }
  SetServing(false);

  if (!options_.metrics_listen.empty()) {
    impl_->exposer = std::make_unique<MetricsHttpServer>(impl_->registry);
    impl_->exposer->set_max_body_bytes(static_cast<size_t>(options_.max_message_bytes));
    for (auto& [method, path, handler] : impl_->http_handlers) {
      impl_->exposer->Handle(method, path, std::move(handler));
    }
    if (absl::Status s = impl_->exposer->Start(options_.metrics_listen); !s.ok()) {
      return absl::UnavailableError(
          absl::StrCat(options_.service_name, ": cannot serve metrics: ", s.message()));
    }
    metrics_port_ = impl_->exposer->port();
  }

  if (!options_.port_file.empty()) {
    // Write then rename so a reader never sees a half-written file.
    const std::string tmp = options_.port_file + ".tmp";
    {
      std::ofstream out(tmp);
      out << "grpc_port=" << grpc_port_ << "\nmetrics_port=" << metrics_port_ << "\n";
    }
    std::rename(tmp.c_str(), options_.port_file.c_str());
  }
  nlohmann::json line = {{"ts", absl::FormatTime(absl::Now(), absl::UTCTimeZone())},
                         {"service", options_.service_name},
                         {"event", "listening"},
                         {"grpc_port", grpc_port_},
                         {"metrics_port", metrics_port_},
                         {"tls", !options_.tls.cert_file.empty()},
                         {"mtls", !options_.tls.client_ca_file.empty()}};
  std::cerr << line.dump() << std::endl;
  return absl::OkStatus();
}

void ServiceHost::SetServing(bool serving) {
  if (!impl_->server) return;
  auto* health = impl_->server->GetHealthCheckService();
  if (health == nullptr) return;
  health->SetServingStatus(serving);
  for (auto& [service, name] : impl_->services) health->SetServingStatus(name, serving);
}

absl::Status ServiceHost::Admit(grpc::ServerContext* context, Ticket* ticket) {
  if (context != nullptr && context->deadline() < std::chrono::system_clock::now()) {
    impl_->rejected_deadline->Increment();
    return absl::DeadlineExceededError(
        absl::StrCat(options_.service_name, ": deadline passed before the call was started"));
  }
  const int before = impl_->inflight.fetch_add(1);
  if (before >= options_.max_inflight) {
    impl_->inflight.fetch_sub(1);
    impl_->rejected_overload->Increment();
    return absl::ResourceExhaustedError(absl::StrCat(options_.service_name, ": ", before,
                                                     " calls in flight (limit ",
                                                     options_.max_inflight, ")"));
  }
  *ticket = Ticket(&impl_->inflight);
  return absl::OkStatus();
}

void ServiceHost::RequestShutdown() { OnSignal(0); }

int ServiceHost::WaitForShutdown() {
  InstallShutdownSignalHandlers();
  char byte = 0;
  while (read(g_shutdown_pipe[0], &byte, 1) < 0 && errno == EINTR) {
  }
  std::cerr << nlohmann::json({{"ts", absl::FormatTime(absl::Now(), absl::UTCTimeZone())},
                               {"service", options_.service_name},
                               {"event", "draining"},
                               {"in_flight", impl_->inflight.load()}})
                   .dump()
            << std::endl;
  SetServing(false);
  if (impl_->server) {
    // Stops accepting at once; in-flight calls get until the deadline, then are cancelled.
    impl_->server->Shutdown(std::chrono::system_clock::now() + options_.drain_timeout);
    impl_->server->Wait();
    impl_->server.reset();
  }
  impl_->exposer.reset();
  std::cerr << nlohmann::json({{"service", options_.service_name}, {"event", "stopped"}}).dump()
            << std::endl;
  return 0;
}

}  // namespace negrasp::rpc
