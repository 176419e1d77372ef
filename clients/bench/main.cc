// negrasp-bench: batch load benchmark of the gateway, over unary Grasp or GraspStream.
//
//   negrasp-bench --target=127.0.0.1:7000 --concurrency=1,2,4,8 --count=32 --mode=unary
//                 [--duration_s=0] [--rate=0] [--csv=sweep.csv] [--steering=full]
//                 [--particles=16] [--steps=25] [--mix=examples|FILE.tsv]
//                 [--stream_in_flight=K] [--json=run.json] [--ca=ca.pem [--cert= --key=]]
//                 [--token_file=FILE]
//
// For every concurrency level it prints a ghz-style report (count, total, requests/s,
// fastest/slowest/average, quantiles over successful requests, histogram, status and error
// distributions, the server's per-stage times from the responses' stage reports), checks that
// every request sent got exactly one response, and appends a CSV row. Concurrency is the number
// of requests in flight in unary mode and the number of streams in stream mode, where
// --stream_in_flight caps the requests outstanding on each stream (0: a stream writes its share
// without waiting). --json writes every level and the run's metadata (git revision, flags,
// machine) to one file. Exit status 0 only when nothing was lost or duplicated at every level.
#include <grpcpp/grpcpp.h>

#include <atomic>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/reflection.h"
#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/synchronization/mutex.h"
#include "clients/bench/load_report.h"
#include "common/ontology/ontology.h"
#include "common/rpc/client.h"
#include "common/rpc/files.h"
#include "negrasp/v1/gateway.grpc.pb.h"
#include "proto/enum_names.h"

ABSL_FLAG(std::string, target, "127.0.0.1:7000", "Gateway address");
ABSL_FLAG(std::string, mode, "unary", "unary | stream");
ABSL_FLAG(std::string, concurrency, "1", "Comma-separated concurrency levels (a sweep)");
ABSL_FLAG(int, count, 16, "Requests per level (ignored when --duration_s > 0)");
ABSL_FLAG(double, duration_s, 0, "Run each level for this long instead of --count");
ABSL_FLAG(double, rate, 0, "Requests per second across all workers (0 = as fast as possible)");
ABSL_FLAG(std::string, csv, "", "Append one CSV row per level to this file");
ABSL_FLAG(std::string, steering, "full", "full | bon | cfg | smc | single");
ABSL_FLAG(int, particles, 0, "Particles N (0 = default)");
ABSL_FLAG(int, steps, 0, "Steps S (0 = default)");
ABSL_FLAG(bool, validate, false, "Ask for physics validation");
ABSL_FLAG(double, timeout_s, 300, "Deadline of each request (unary) or of each stream");
ABSL_FLAG(std::string, mix, "examples",
          "'examples' (built-in objects of every multi-part category) or a TSV file of "
          "category<TAB>instruction lines");
ABSL_FLAG(std::string, token_file, "", "Bearer token file for the gateway");
ABSL_FLAG(std::string, ca, "", "PEM CA to verify a TLS gateway (empty = plaintext)");
ABSL_FLAG(std::string, cert, "", "PEM client certificate (mTLS)");
ABSL_FLAG(std::string, key, "", "PEM client key (mTLS)");
ABSL_FLAG(std::string, tls_server_name, "",
          "Name expected in the gateway's certificate (empty = the target's host)");
ABSL_FLAG(int, stream_in_flight, 0,
          "stream mode: requests outstanding on each stream at most (0 = no limit: each stream "
          "writes its share without waiting for responses)");
ABSL_FLAG(std::string, json, "", "Write the run (metadata and every level) as JSON to this file");
ABSL_FLAG(std::string, git_revision, "",
          "Revision recorded in --json (empty = the revision the build was configured at)");

#ifndef NEGRASP_GIT_REVISION
#define NEGRASP_GIT_REVISION "unknown"
#endif

namespace {

using namespace negrasp;

struct MixEntry {
  std::string category;
  std::string instruction;
};

std::vector<MixEntry> LoadMix(const std::string& mix) {
  std::vector<MixEntry> out;
  if (mix == "examples") {
    for (const auto& c : ontology::Categories()) {
      if (c.parts.size() < 2) continue;
      out.push_back({c.name, absl::StrCat("Grasp the ", c.display, " by the ", c.parts[0].display,
                                          " but never touch the ", c.parts[1].display)});
    }
    return out;
  }
  std::ifstream in(mix);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cols = absl::StrSplit(line, '\t');
    if (cols.size() >= 2 && !cols[0].empty()) out.push_back({cols[0], cols[1]});
  }
  return out;
}

v1::SteeringMode Mode(const std::string& m) {
  if (m == "bon") return v1::STEERING_MODE_BON;
  if (m == "cfg") return v1::STEERING_MODE_CFG;
  if (m == "smc") return v1::STEERING_MODE_SMC;
  if (m == "single") return v1::STEERING_MODE_SINGLE;
  return v1::STEERING_MODE_FULL;
}

v1::GraspRequest MakeRequest(const std::vector<MixEntry>& mix, int64_t index, int level) {
  const MixEntry& e = mix[index % mix.size()];
  v1::GraspRequest r;
  r.set_request_id(absl::StrCat("bench-c", level, "-", index));
  r.set_instruction(e.instruction);
  r.mutable_object()->set_category(e.category);
  r.set_example_seed(1 + index % 7);
  r.mutable_steering()->set_mode(Mode(absl::GetFlag(FLAGS_steering)));
  r.mutable_steering()->set_num_particles(absl::GetFlag(FLAGS_particles));
  r.mutable_steering()->set_num_steps(absl::GetFlag(FLAGS_steps));
  r.mutable_steering()->set_seed(1000 + index);
  r.set_validate(absl::GetFlag(FLAGS_validate));
  return r;
}

// The bearer token, read once; "" without --token_file or when it holds none (main refuses that).
const std::string& Token() {
  static const std::string* const token = [] {
    const std::string path = absl::GetFlag(FLAGS_token_file);
    absl::StatusOr<std::string> read =
        path.empty() ? absl::StatusOr<std::string>("") : rpc::ReadBearerToken(path);
    return new std::string(read.ok() ? *read : "");
  }();
  return *token;
}

// Requests in flight over a level, and the most there were at once.
class InFlight {
 public:
  void Up() {
    const int now = ++now_;
    for (int peak = peak_; now > peak && !peak_.compare_exchange_weak(peak, now);) {
    }
  }
  void Down() { --now_; }
  int peak() const { return peak_; }

 private:
  std::atomic<int> now_{0}, peak_{0};
};

std::vector<std::pair<std::string, double>> StageTimes(const v1::GraspResponse& response) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& st : response.stages()) {
    if (st.code() == v1::STAGE_CODE_OK)
      out.emplace_back(v1::StageName(st.stage()), st.duration_s());
  }
  return out;
}

// Paces request starts at --rate across workers; no-op when the rate is 0.
class Pacer {
 public:
  explicit Pacer(double rate) : rate_(rate), start_(std::chrono::steady_clock::now()) {}
  void Wait() {
    if (rate_ <= 0) return;
    const int64_t n = issued_.fetch_add(1);
    std::this_thread::sleep_until(start_ +
                                  std::chrono::microseconds(static_cast<int64_t>(1e6 * n / rate_)));
  }

 private:
  double rate_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<int64_t> issued_{0};
};

std::string CodeName(grpc::StatusCode code) {
  return absl::StatusCodeToString(static_cast<absl::StatusCode>(code));
}

void RunUnary(v1::GraspGateway::Stub* stub, const std::vector<MixEntry>& mix, int level,
              bench::LoadReport* report, InFlight* in_flight) {
  const int count = absl::GetFlag(FLAGS_count);
  const double duration = absl::GetFlag(FLAGS_duration_s);
  const auto stop_at = std::chrono::steady_clock::now() +
                       std::chrono::milliseconds(static_cast<int64_t>(duration * 1000));
  std::atomic<int64_t> next{0};
  Pacer pacer(absl::GetFlag(FLAGS_rate));
  const std::string& token = Token();
  auto worker = [&] {
    for (;;) {
      if (duration > 0 && std::chrono::steady_clock::now() >= stop_at) return;
      const int64_t i = next.fetch_add(1);
      if (duration <= 0 && i >= count) return;
      pacer.Wait();
      v1::GraspRequest request = MakeRequest(mix, i, level);
      grpc::ClientContext ctx;
      ctx.set_deadline(
          std::chrono::system_clock::now() +
          std::chrono::milliseconds(static_cast<int64_t>(absl::GetFlag(FLAGS_timeout_s) * 1000)));
      ctx.AddMetadata("x-request-id", request.request_id());
      if (!token.empty()) ctx.AddMetadata("authorization", "Bearer " + token);
      report->Sent(request.request_id());
      v1::GraspResponse response;
      const auto t0 = std::chrono::steady_clock::now();
      in_flight->Up();
      grpc::Status s = stub->Grasp(&ctx, request, &response);
      in_flight->Down();
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      report->Record(request.request_id(), dt, CodeName(s.error_code()), s.error_message(),
                     StageTimes(response));
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < level; ++w) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
}

void RunStream(v1::GraspGateway::Stub* stub, const std::vector<MixEntry>& mix, int level,
               bench::LoadReport* report, InFlight* in_flight) {
  // `level` streams, each writing its share and reading responses matched by request_id, with
  // at most --stream_in_flight of its requests unanswered at a time.
  const int cap = absl::GetFlag(FLAGS_stream_in_flight);
  const int count = absl::GetFlag(FLAGS_count);
  const double duration = absl::GetFlag(FLAGS_duration_s);
  const std::string& token = Token();
  Pacer pacer(absl::GetFlag(FLAGS_rate));
  std::atomic<int64_t> next{0};
  auto one_stream = [&] {
    grpc::ClientContext ctx;
    ctx.set_deadline(
        std::chrono::system_clock::now() +
        std::chrono::milliseconds(static_cast<int64_t>(absl::GetFlag(FLAGS_timeout_s) * 1000)));
    if (!token.empty()) ctx.AddMetadata("authorization", "Bearer " + token);
    auto stream = stub->GraspStream(&ctx);
    absl::Mutex mu;       // a waiter in Await wakes when a change under mu makes its wait false
    int outstanding = 0;  // this stream's requests without a response, under mu
    bool reading = true;  // false once the stream has no more responses, under mu
    std::map<std::string, std::chrono::steady_clock::time_point> started;
    std::thread reader([&] {
      v1::GraspResponse response;
      while (stream->Read(&response)) {
        std::chrono::steady_clock::time_point t0;
        {
          absl::MutexLock lock(&mu);
          auto it = started.find(response.request_id());
          t0 = it == started.end() ? std::chrono::steady_clock::now() : it->second;
          // Down before the slot frees: the writer wakes as soon as mu is released, and its Up
          // must not count this request still in flight.
          in_flight->Down();
          --outstanding;
        }
        const double dt =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        report->Record(response.request_id(), dt,
                       CodeName(static_cast<grpc::StatusCode>(response.code())), response.error(),
                       StageTimes(response));
      }
      absl::MutexLock lock(&mu);
      reading = false;
    });
    const auto stop_at = std::chrono::steady_clock::now() +
                         std::chrono::milliseconds(static_cast<int64_t>(duration * 1000));
    for (;;) {
      if (duration > 0 && std::chrono::steady_clock::now() >= stop_at) break;
      const int64_t i = next.fetch_add(1);
      if (duration <= 0 && i >= count) break;
      pacer.Wait();
      v1::GraspRequest request = MakeRequest(mix, i, level);
      {
        absl::MutexLock lock(&mu);
        const auto may_send = [&] { return outstanding < cap || !reading; };
        if (cap > 0) mu.Await(absl::Condition(&may_send));
        if (!reading) break;
        started[request.request_id()] = std::chrono::steady_clock::now();
        ++outstanding;
      }
      in_flight->Up();
      report->Sent(request.request_id());
      if (!stream->Write(request)) break;
    }
    stream->WritesDone();
    reader.join();
    grpc::Status s = stream->Finish();
    if (!s.ok())
      std::cerr << "stream finished with " << CodeName(s.error_code()) << ": " << s.error_message()
                << "\n";
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < level; ++w) threads.emplace_back(one_stream);
  for (auto& t : threads) t.join();
}

// What --json records beside the figures: the revision, this tool's flags and the machine.
nlohmann::json RunMetadata() {
  nlohmann::json meta;
  const std::string revision = absl::GetFlag(FLAGS_git_revision);
  meta["git_revision"] = revision.empty() ? NEGRASP_GIT_REVISION : revision;
  std::time_t now = std::time(nullptr);
  char started[32];
  std::strftime(started, sizeof(started), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  meta["started_at"] = started;
  for (const auto& [name, flag] : absl::GetAllFlags()) {
    if (absl::StrContains(flag->Filename(), "clients/bench/")) {
      meta["flags"][std::string(name)] = flag->CurrentValue();
    }
  }
  std::string cpu_model = "unknown";
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (absl::StartsWith(line, "model name")) {
      cpu_model = std::string(absl::StripAsciiWhitespace(line.substr(line.find(':') + 1)));
      break;
    }
  }
  meta["machine"] = {{"cores", std::thread::hardware_concurrency()}, {"cpu_model", cpu_model}};
  return meta;
}

}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  const std::vector<MixEntry> mix = LoadMix(absl::GetFlag(FLAGS_mix));
  if (mix.empty()) {
    std::cerr << "negrasp-bench: empty request mix " << absl::GetFlag(FLAGS_mix) << "\n";
    return 2;
  }
  rpc::ChannelOptions channel_options;
  channel_options.max_attempts = 1;
  channel_options.ca_file = absl::GetFlag(FLAGS_ca);
  channel_options.cert_file = absl::GetFlag(FLAGS_cert);
  channel_options.key_file = absl::GetFlag(FLAGS_key);
  channel_options.server_name_override = absl::GetFlag(FLAGS_tls_server_name);
  if (const std::string path = absl::GetFlag(FLAGS_token_file); !path.empty()) {
    if (absl::StatusOr<std::string> read = rpc::ReadBearerToken(path); !read.ok()) {
      std::cerr << "negrasp-bench: " << read.status().message() << "\n";
      return 2;
    }
  }
  if (absl::GetFlag(FLAGS_stream_in_flight) < 0) {
    std::cerr << "negrasp-bench: --stream_in_flight must be >= 0\n";
    return 2;
  }
  absl::StatusOr<std::shared_ptr<grpc::Channel>> channel =
      rpc::MakeChannel(absl::GetFlag(FLAGS_target), channel_options);
  if (!channel.ok()) {
    std::cerr << "negrasp-bench: " << channel.status().message() << "\n";
    return 2;
  }
  auto stub = v1::GraspGateway::NewStub(*channel);
  std::vector<int> levels;
  for (absl::string_view part : absl::StrSplit(absl::GetFlag(FLAGS_concurrency), ',')) {
    int level = 0;
    if (!absl::SimpleAtoi(part, &level) || level <= 0) {
      std::cerr << "negrasp-bench: bad --concurrency entry '" << part << "'\n";
      return 2;
    }
    levels.push_back(level);
  }
  std::ofstream csv;
  if (!absl::GetFlag(FLAGS_csv).empty()) {
    const bool fresh = !std::ifstream(absl::GetFlag(FLAGS_csv)).good();
    csv.open(absl::GetFlag(FLAGS_csv), std::ios::app);
    if (fresh) csv << bench::LoadReport::CsvHeader() << "\n";
  }
  std::cout << bench::LoadReport::CsvHeader() << "\n";
  bool complete = true;
  std::vector<std::string> rows;
  nlohmann::json run = {{"meta", RunMetadata()}, {"levels", nlohmann::json::array()}};
  const bool stream_mode = absl::GetFlag(FLAGS_mode) == "stream";
  for (int level : levels) {
    bench::LoadReport report;
    InFlight in_flight;
    const auto t0 = std::chrono::steady_clock::now();
    if (stream_mode) {
      RunStream(stub.get(), mix, level, &report, &in_flight);
    } else {
      RunUnary(stub.get(), mix, level, &report, &in_flight);
    }
    report.SetWallTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::cout << report.Text(
        absl::StrCat("== ", absl::GetFlag(FLAGS_mode), ", concurrency ", level, " =="));
    rows.push_back(report.CsvRow(level));
    if (csv.is_open()) csv << rows.back() << "\n";
    complete = complete && report.Complete();
    nlohmann::json j = report.Json();
    j["mode"] = absl::GetFlag(FLAGS_mode);
    j["concurrency"] = level;
    if (stream_mode) {
      j["streams"] = level;
      j["stream_in_flight"] = absl::GetFlag(FLAGS_stream_in_flight);
    }
    j["peak_in_flight"] = in_flight.peak();
    run["levels"].push_back(j);
  }
  run["complete"] = complete;
  if (const std::string path = absl::GetFlag(FLAGS_json); !path.empty()) {
    std::ofstream out(path);
    out << run.dump(2) << "\n";
    if (!out) {
      std::cerr << "negrasp-bench: cannot write --json " << path << "\n";
      return 1;
    }
  }
  std::cout << "\n" << bench::LoadReport::CsvHeader() << "\n";
  for (const auto& row : rows) std::cout << row << "\n";
  std::cout << (complete ? "negrasp-bench: every request got exactly one response\n"
                         : "negrasp-bench: LOST OR DUPLICATED RESPONSES\n");
  return complete ? 0 : 1;
}
