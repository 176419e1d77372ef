// negrasp-cli: health, grasp and metrics from the command line.
//
//   negrasp-cli health  --target=127.0.0.1:7000 [--service=negrasp.v1.GraspGateway]
//   negrasp-cli wait    --target=127.0.0.1:7000 --timeout_s=60     (until SERVING)
//   negrasp-cli grasp   --target=127.0.0.1:7000 --category=mug
//                       --instruction="Grasp the mug by the body but never touch the handle"
//                       [--object=mug.ply] [--mode=full] [--particles=16] [--seed=1]
//                       [--validate] [--all_particles] [--token_file=FILE]
//   negrasp-cli metrics --url=http://127.0.0.1:9000/metrics
//
// grasp prints the GraspResponse as JSON on stdout; errors go to stderr with the gRPC code, and
// the exit status is 0 only when the call succeeded.
#include <curl/curl.h>
#include <google/protobuf/util/json_util.h>
#include <grpcpp/grpcpp.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/match.h"
#include "common/convert/convert.h"
#include "common/geometry/mesh_io.h"
#include "common/rpc/client.h"
#include "gateway.grpc.pb.h"
#include "grpc/health/v1/health.grpc.pb.h"

ABSL_FLAG(std::string, target, "127.0.0.1:7000", "gRPC target (gateway or any service)");
ABSL_FLAG(std::string, service, "", "Service name for health (empty = whole server)");
ABSL_FLAG(double, timeout_s, 60, "Deadline of the call (grasp, health) or of wait");
ABSL_FLAG(std::string, category, "mug", "Object category");
ABSL_FLAG(std::string, instruction, "Grasp the mug by the body but never touch the handle",
          "The instruction");
ABSL_FLAG(std::string, object, "", "OBJ or PLY mesh or point cloud; empty = built-in example");
ABSL_FLAG(uint64_t, example_seed, 1, "Seed of the built-in example object");
ABSL_FLAG(std::string, mode, "full", "full | bon | cfg | smc | single");
ABSL_FLAG(int, particles, 0, "Particles N (0 = default 16)");
ABSL_FLAG(int, steps, 0, "Steps S (0 = default 25)");
ABSL_FLAG(uint64_t, seed, 1, "Sampler seed (0 = random)");
ABSL_FLAG(bool, validate, false, "Run physics validation on the chosen grasp");
ABSL_FLAG(bool, all_particles, false, "Return every particle");
ABSL_FLAG(std::string, parser_backend, "", "'' | rules | llm");
ABSL_FLAG(std::string, url, "http://127.0.0.1:9000/metrics", "Metrics URL");
ABSL_FLAG(std::string, ca, "", "PEM CA to verify the server (TLS)");
ABSL_FLAG(std::string, cert, "", "PEM client certificate (mTLS)");
ABSL_FLAG(std::string, key, "", "PEM client key (mTLS)");
ABSL_FLAG(std::string, token_file, "", "File holding a bearer token for the gateway");
ABSL_FLAG(std::string, request_id, "", "x-request-id sent with the call");

namespace {

using namespace negrasp;

std::shared_ptr<grpc::Channel> Channel() {
  rpc::ChannelOptions options;
  options.ca_file = absl::GetFlag(FLAGS_ca);
  options.cert_file = absl::GetFlag(FLAGS_cert);
  options.key_file = absl::GetFlag(FLAGS_key);
  return rpc::MakeChannel(absl::GetFlag(FLAGS_target), options);
}

void SetDeadline(grpc::ClientContext* ctx, double seconds) {
  ctx->set_deadline(std::chrono::system_clock::now() +
                    std::chrono::milliseconds(static_cast<int64_t>(seconds * 1000)));
}

int Health(bool wait) {
  auto stub = grpc::health::v1::Health::NewStub(Channel());
  const auto give_up = std::chrono::steady_clock::now() +
                       std::chrono::milliseconds(
                           static_cast<int64_t>(absl::GetFlag(FLAGS_timeout_s) * 1000));
  for (;;) {
    grpc::ClientContext ctx;
    SetDeadline(&ctx, wait ? 2.0 : absl::GetFlag(FLAGS_timeout_s));
    grpc::health::v1::HealthCheckRequest request;
    request.set_service(absl::GetFlag(FLAGS_service));
    grpc::health::v1::HealthCheckResponse response;
    grpc::Status status = stub->Check(&ctx, request, &response);
    const bool serving =
        status.ok() && response.status() == grpc::health::v1::HealthCheckResponse::SERVING;
    if (!wait || serving || std::chrono::steady_clock::now() > give_up) {
      if (!status.ok()) {
        std::cerr << "health: " << status.error_code() << " " << status.error_message() << "\n";
        return 1;
      }
      std::cout << grpc::health::v1::HealthCheckResponse::ServingStatus_Name(response.status())
                << "\n";
      return serving ? 0 : 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

v1::SteeringMode ParseMode(const std::string& mode) {
  if (mode == "bon") return v1::STEERING_MODE_BON;
  if (mode == "cfg") return v1::STEERING_MODE_CFG;
  if (mode == "smc") return v1::STEERING_MODE_SMC;
  if (mode == "single") return v1::STEERING_MODE_SINGLE;
  return v1::STEERING_MODE_FULL;
}

int Grasp() {
  v1::GraspRequest request;
  request.set_request_id(absl::GetFlag(FLAGS_request_id));
  request.set_instruction(absl::GetFlag(FLAGS_instruction));
  request.mutable_object()->set_category(absl::GetFlag(FLAGS_category));
  request.set_example_seed(absl::GetFlag(FLAGS_example_seed));
  const std::string path = absl::GetFlag(FLAGS_object);
  if (!path.empty()) {
    request.mutable_object()->set_id(path);
    auto mesh = geometry::ReadMesh(path);
    if (mesh.ok() && mesh->num_triangles() > 0) {
      convert::MeshToProto(*mesh, request.mutable_object()->mutable_mesh());
    } else {
      auto cloud = geometry::ReadPointCloud(path);
      if (!cloud.ok()) {
        std::cerr << "grasp: cannot read " << path << ": " << cloud.status() << "\n";
        return 2;
      }
      convert::CloudToProto(*cloud, request.mutable_object()->mutable_points());
    }
  }
  auto* steering = request.mutable_steering();
  steering->set_mode(ParseMode(absl::GetFlag(FLAGS_mode)));
  steering->set_num_particles(absl::GetFlag(FLAGS_particles));
  steering->set_num_steps(absl::GetFlag(FLAGS_steps));
  steering->set_seed(absl::GetFlag(FLAGS_seed));
  request.set_validate(absl::GetFlag(FLAGS_validate));
  request.set_return_all_particles(absl::GetFlag(FLAGS_all_particles));
  request.set_parser_backend(absl::GetFlag(FLAGS_parser_backend));

  auto stub = v1::GraspGateway::NewStub(Channel());
  grpc::ClientContext ctx;
  SetDeadline(&ctx, absl::GetFlag(FLAGS_timeout_s));
  if (!request.request_id().empty()) ctx.AddMetadata("x-request-id", request.request_id());
  const std::string token_file = absl::GetFlag(FLAGS_token_file);
  if (!token_file.empty()) {
    std::ifstream in(token_file);
    std::string token;
    std::getline(in, token);
    ctx.AddMetadata("authorization", "Bearer " + token);
  }
  v1::GraspResponse response;
  grpc::Status status = stub->Grasp(&ctx, request, &response);
  if (!status.ok()) {
    std::cerr << "grasp failed: code " << status.error_code() << ": " << status.error_message()
              << "\n";
    return 1;
  }
  std::string json;
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.preserve_proto_field_names = true;
  (void)google::protobuf::util::MessageToJsonString(response, &json, options);
  std::cout << json << "\n";
  return 0;
}

size_t Append(char* data, size_t size, size_t count, void* out) {
  static_cast<std::string*>(out)->append(data, size * count);
  return size * count;
}

int Metrics() {
  CURL* curl = curl_easy_init();
  std::string body;
  curl_easy_setopt(curl, CURLOPT_URL, absl::GetFlag(FLAGS_url).c_str());
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, Append);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &body);
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS,
                   static_cast<long>(absl::GetFlag(FLAGS_timeout_s) * 1000));
  const CURLcode rc = curl_easy_perform(curl);
  long http = 0;
  curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &http);
  curl_easy_cleanup(curl);
  if (rc != CURLE_OK || http != 200) {
    std::cerr << "metrics: " << curl_easy_strerror(rc) << " (HTTP " << http << ")\n";
    return 1;
  }
  std::cout << body;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage("negrasp-cli health|wait|grasp|metrics [--flags]");
  std::vector<char*> args = absl::ParseCommandLine(argc, argv);
  if (args.size() < 2) {
    std::cerr << "usage: negrasp-cli health|wait|grasp|metrics [--flags] (see --help)\n";
    return 2;
  }
  const std::string command = args[1];
  if (command == "health") return Health(false);
  if (command == "wait") return Health(true);
  if (command == "grasp") return Grasp();
  if (command == "metrics") return Metrics();
  std::cerr << "unknown command '" << command << "'\n";
  return 2;
}
