// negrasp-cli: health, grasp and metrics from the command line.
//
//   negrasp-cli health  --target=127.0.0.1:7000 [--service=negrasp.v1.GraspGateway]
//   negrasp-cli wait    --target=127.0.0.1:7000 --timeout_s=60     (until SERVING)
//   negrasp-cli grasp   --target=127.0.0.1:7000 --category=mug
//                       --instruction="Grasp the mug by the body but never touch the handle"
//                       [--object=mug.ply] [--grounding_backend=labels|learned]
//                       [--mode=full] [--particles=16] [--seed=1] [--return_grounding]
//                       [--forbidden_region=union|first_part]
//                       [--validate] [--all_particles] [--token_file=FILE] [--json]
//                       [--scene=grasp.glb|grasp.ply [--scene_particles]] [--lookahead]
//   negrasp-cli scene   --response_file=r.json [--request_file=req.pb | the grasp flags]
//                       --scene=grasp.glb [--scene_particles]
//   negrasp-cli metrics --url=http://127.0.0.1:9000/metrics
//
// grasp prints a short summary (clients/cli/summary.h) on stdout, or with --json the whole
// GraspResponse as JSON; errors go to stderr with the gRPC code. The exit status is 0 only when
// the call succeeded, 2 for a bad flag (an unknown --mode names the accepted values). --scene
// writes the grasp for a viewer (clients/cli/grasp_scene.h); `scene` does the same for a saved
// response (what the Python client's save_scene runs). --object's part labels (a PLY `label`
// property on vertices or faces named by `comment part <label> <name>` header lines, or OBJ `g`
// groups; clients/cli/object_file.h) go out as the object's point labels for the grounding's
// `labels` backend.
#include <curl/curl.h>
#include <google/protobuf/util/json_util.h>
#include <grpcpp/grpcpp.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "clients/cli/enum_flag.h"
#include "clients/cli/grasp_scene.h"
#include "clients/cli/object_file.h"
#include "clients/cli/summary.h"
#include "common/convert/convert.h"
#include "common/geometry/mesh_io.h"
#include "common/rpc/client.h"
#include "common/rpc/files.h"
#include "common/scene/scene.h"
#include "common/status/status_macros.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "negrasp/v1/gateway.grpc.pb.h"

ABSL_FLAG(std::string, target, "127.0.0.1:7000", "gRPC target (gateway or any service)");
ABSL_FLAG(std::string, service, "", "Service name for health (empty = whole server)");
ABSL_FLAG(double, timeout_s, 60, "Deadline of the call (grasp, health) or of wait");
ABSL_FLAG(std::string, category, "mug", "Object category");
ABSL_FLAG(std::string, instruction, "Grasp the mug by the body but never touch the handle",
          "The instruction");
ABSL_FLAG(std::string, object, "",
          "OBJ or PLY mesh or point cloud; empty = built-in example. Its part labels are sent "
          "for the `labels` grounding backend: PLY: int property `label` on the vertex or face "
          "element, each named by a header line `comment part <label> <name>`; OBJ: faces "
          "grouped by `g <name>`");
ABSL_FLAG(std::string, grounding_backend, "",
          "'' (labels when --object has part labels, else the server default) | labels | "
          "learned | torchscript");
ABSL_FLAG(bool, return_grounding, false,
          "grasp: return the object's points and the grounding's per-point labels and "
          "confidences (object_points, grounding in --json)");
ABSL_FLAG(uint64_t, example_seed, 1, "Seed of the built-in example object");
ABSL_FLAG(std::string, mode, "full", "Steering mode: full | bon | cfg | smc | single");
ABSL_FLAG(std::string, forbidden_region, "union",
          "With several forbidden parts: union (avoid every one) | first_part (the paper's rule: "
          "F and prompt B from the first named; the others are reported unenforced)");
ABSL_FLAG(int, particles, 0, "Particles N (0 = default 16)");
ABSL_FLAG(int, steps, 0, "Steps S (0 = default 25)");
ABSL_FLAG(uint64_t, seed, 1, "Sampler seed (0 = random)");
ABSL_FLAG(bool, validate, false, "Run physics validation on the chosen grasp");
ABSL_FLAG(bool, all_particles, false, "Return every particle");
ABSL_FLAG(bool, physics_checked_selection, false,
          "With --validate: validate the refined candidates in the sampler's order and return "
          "the first stable one");
ABSL_FLAG(bool, refine, true, "Test-time refinement of the top candidates (off: as sampled)");
ABSL_FLAG(int, refine_top_k, 0,
          "Candidates refined, in the selection's order (0 = default 16; at most 64 and N)");
ABSL_FLAG(std::string, parser_backend, "", "'' (server default) | rules | llm");
ABSL_FLAG(bool, json, false, "grasp: print the full response as JSON instead of the summary");
ABSL_FLAG(
    std::string, scene, "",
    "grasp, scene: write the object (parts coloured, F red) and the hand to this .glb or .ply");
ABSL_FLAG(bool, scene_particles, false,
          "grasp, scene: add every particle's hand to --scene, translucent");
ABSL_FLAG(bool, lookahead, false,
          "grasp: return every step's look-ahead contacts (sample.lookahead), drawn by --scene as "
          "one marker mesh per step (lookahead/step i)");
ABSL_FLAG(std::string, request_file, "", "scene: the GraspRequest (protobuf binary or .json)");
ABSL_FLAG(std::string, response_file, "",
          "scene: the GraspResponse (protobuf binary, or .json as grasp --json prints it)");
ABSL_FLAG(std::string, url, "http://127.0.0.1:9000/metrics", "Metrics URL");
ABSL_FLAG(std::string, ca, "", "PEM CA to verify the server (TLS)");
ABSL_FLAG(std::string, cert, "", "PEM client certificate (mTLS)");
ABSL_FLAG(std::string, key, "", "PEM client key (mTLS)");
ABSL_FLAG(std::string, token_file, "", "File holding a bearer token for the gateway");
ABSL_FLAG(std::string, request_id, "", "x-request-id sent with the call");

namespace {

using namespace negrasp;

absl::StatusOr<std::shared_ptr<grpc::Channel>> Channel() {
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
  absl::StatusOr<std::shared_ptr<grpc::Channel>> channel = Channel();
  if (!channel.ok()) {
    std::cerr << "health: " << channel.status().message() << "\n";
    return 2;
  }
  auto stub = grpc::health::v1::Health::NewStub(*channel);
  const auto give_up =
      std::chrono::steady_clock::now() +
      std::chrono::milliseconds(static_cast<int64_t>(absl::GetFlag(FLAGS_timeout_s) * 1000));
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

// The GraspRequest the grasp flags describe. INVALID_ARGUMENT names a bad flag.
absl::StatusOr<v1::GraspRequest> RequestFromFlags() {
  absl::StatusOr<int> mode = cli::ParseEnumFlag("mode", absl::GetFlag(FLAGS_mode),
                                                v1::SteeringMode_descriptor(), "STEERING_MODE_");
  if (!mode.ok()) return mode.status();
  absl::StatusOr<int> forbidden_region =
      cli::ParseEnumFlag("forbidden_region", absl::GetFlag(FLAGS_forbidden_region),
                         v1::ForbiddenRegion_descriptor(), "FORBIDDEN_REGION_");
  if (!forbidden_region.ok()) return forbidden_region.status();
  RETURN_IF_ERROR(cli::CheckChoiceFlag("parser_backend", absl::GetFlag(FLAGS_parser_backend),
                                       {"", "rules", "llm"}));
  const std::string grounding_backend = absl::GetFlag(FLAGS_grounding_backend);
  RETURN_IF_ERROR(cli::CheckChoiceFlag("grounding_backend", grounding_backend,
                                       {"", "labels", "learned", "torchscript"}));
  const std::string scene = absl::GetFlag(FLAGS_scene);
  if (!scene.empty() && !absl::EndsWithIgnoreCase(scene, ".glb") &&
      !absl::EndsWithIgnoreCase(scene, ".ply")) {
    return absl::InvalidArgumentError(
        absl::StrCat("--scene: '", scene, "' must end in .glb or .ply"));
  }
  v1::GraspRequest request;
  request.set_request_id(absl::GetFlag(FLAGS_request_id));
  request.set_instruction(absl::GetFlag(FLAGS_instruction));
  request.mutable_object()->set_category(absl::GetFlag(FLAGS_category));
  request.set_example_seed(absl::GetFlag(FLAGS_example_seed));
  request.set_forbidden_region(static_cast<v1::ForbiddenRegion>(*forbidden_region));
  const std::string path = absl::GetFlag(FLAGS_object);
  if (!path.empty()) {
    request.mutable_object()->set_id(path);
    absl::StatusOr<cli::ObjectFile> file = cli::ReadObjectFile(path);
    if (!file.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("--object: ", file.status().message()));
    }
    // The seed the gateway samples an unlabelled mesh with (services/gateway/example_object.h).
    cli::ObjectFileToProto(*file, absl::GetFlag(FLAGS_example_seed) + 1, request.mutable_object());
  }
  if (grounding_backend == "labels" && request.object().point_labels_size() == 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--grounding_backend=labels: ",
        path.empty() ? "needs --object with part labels"
                     : path + " has no part labels (PLY: a `label` property; OBJ: `g` groups)"));
  }
  auto* steering = request.mutable_steering();
  steering->set_mode(static_cast<v1::SteeringMode>(*mode));
  steering->set_num_particles(absl::GetFlag(FLAGS_particles));
  steering->set_num_steps(absl::GetFlag(FLAGS_steps));
  steering->set_seed(absl::GetFlag(FLAGS_seed));
  if (!absl::GetFlag(FLAGS_refine)) steering->mutable_refine()->set_mode(v1::REFINE_MODE_OFF);
  // Out of range is the gateway's INVALID_ARGUMENT naming steering.refine.top_k.
  steering->mutable_refine()->set_top_k(absl::GetFlag(FLAGS_refine_top_k));
  request.set_validate(absl::GetFlag(FLAGS_validate));
  request.set_physics_checked_selection(absl::GetFlag(FLAGS_physics_checked_selection));
  // The particles' hands need every particle back.
  request.set_return_all_particles(absl::GetFlag(FLAGS_all_particles) ||
                                   absl::GetFlag(FLAGS_scene_particles));
  request.set_parser_backend(absl::GetFlag(FLAGS_parser_backend));
  request.set_grounding_backend(grounding_backend);
  request.set_return_grounding(absl::GetFlag(FLAGS_return_grounding));
  request.set_return_lookahead(absl::GetFlag(FLAGS_lookahead));
  return request;
}

// Writes --scene when set; the note on what F is goes to stderr with the file name.
int WriteScene(const v1::GraspRequest& request, const v1::GraspResponse& response) {
  const std::string path = absl::GetFlag(FLAGS_scene);
  if (path.empty()) return 0;
  // The --object file again: its face labels and part names colour the parts.
  std::optional<geometry::TriangleMesh> labelled;
  if (const std::string object = absl::GetFlag(FLAGS_object); !object.empty()) {
    if (auto file = cli::ReadObjectFile(object); file.ok() && file->is_mesh()) {
      labelled = std::move(file->mesh);
    }
  }
  absl::StatusOr<cli::GraspScene> scene = cli::GraspSceneOf(
      request, response, absl::GetFlag(FLAGS_scene_particles), labelled ? &*labelled : nullptr);
  absl::Status written = scene.ok() ? scene::WriteSceneFile(scene->scene, path) : scene.status();
  if (!written.ok()) {
    std::cerr << "scene: " << written.message() << "\n";
    return 1;
  }
  std::cerr << "scene: wrote " << path << " (" << scene->scene.meshes.size() << " meshes; "
            << scene->note << ")\n";
  return 0;
}

int Grasp() {
  absl::StatusOr<v1::GraspRequest> request = RequestFromFlags();
  if (!request.ok()) {
    std::cerr << "grasp: " << request.status().message() << "\n";
    return 2;
  }
  absl::StatusOr<std::shared_ptr<grpc::Channel>> channel = Channel();
  if (!channel.ok()) {
    std::cerr << "grasp: " << channel.status().message() << "\n";
    return 2;
  }
  auto stub = v1::GraspGateway::NewStub(*channel);
  grpc::ClientContext ctx;
  SetDeadline(&ctx, absl::GetFlag(FLAGS_timeout_s));
  if (!request->request_id().empty()) ctx.AddMetadata("x-request-id", request->request_id());
  if (const std::string path = absl::GetFlag(FLAGS_token_file); !path.empty()) {
    absl::StatusOr<std::string> token = rpc::ReadBearerToken(path);
    if (!token.ok()) {
      std::cerr << "grasp: " << token.status().message() << "\n";
      return 2;
    }
    ctx.AddMetadata("authorization", "Bearer " + *token);
  }
  v1::GraspResponse response;
  grpc::Status status = stub->Grasp(&ctx, *request, &response);
  if (!status.ok()) {
    std::cerr << "grasp failed: code " << status.error_code() << ": " << status.error_message()
              << "\n";
    return 1;
  }
  if (!absl::GetFlag(FLAGS_json)) {
    std::cout << cli::GraspSummary(response);
  } else {
    std::string json;
    google::protobuf::util::JsonPrintOptions options;
    options.add_whitespace = true;
    options.preserve_proto_field_names = true;
    (void)google::protobuf::util::MessageToJsonString(response, &json, options);
    std::cout << json << "\n";
  }
  return WriteScene(*request, response);
}

// Reads a message saved by `grasp --json` (a .json name) or serialized as protobuf binary.
template <typename Message>
absl::Status ReadMessage(const std::string& flag, const std::string& path, Message* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("--", flag, ": cannot open '", path, "'"));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const bool ok = absl::EndsWithIgnoreCase(path, ".json")
                      ? google::protobuf::util::JsonStringToMessage(bytes, out).ok()
                      : out->ParseFromString(bytes);
  if (!ok) {
    return absl::InvalidArgumentError(
        absl::StrCat("--", flag, ": '", path, "' is not a ", Message::descriptor()->name()));
  }
  return absl::OkStatus();
}

// negrasp-cli scene: the scene of a saved response, for the request in --request_file or the
// one the grasp flags describe.
int Scene() {
  v1::GraspRequest request;
  v1::GraspResponse response;
  absl::Status s;
  if (const std::string file = absl::GetFlag(FLAGS_request_file); !file.empty()) {
    s = ReadMessage("request_file", file, &request);
  } else if (absl::StatusOr<v1::GraspRequest> r = RequestFromFlags(); r.ok()) {
    request = *std::move(r);
  } else {
    s = r.status();
  }
  if (s.ok()) s = ReadMessage("response_file", absl::GetFlag(FLAGS_response_file), &response);
  if (s.ok() && absl::GetFlag(FLAGS_scene).empty()) {
    s = absl::InvalidArgumentError("--scene: give the file to write (.glb or .ply)");
  }
  if (!s.ok()) {
    std::cerr << "scene: " << s.message() << "\n";
    return 2;
  }
  return WriteScene(request, response);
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
  absl::SetProgramUsageMessage("negrasp-cli health|wait|grasp|scene|metrics [--flags]");
  std::vector<char*> args = absl::ParseCommandLine(argc, argv);
  if (args.size() < 2) {
    std::cerr << "usage: negrasp-cli health|wait|grasp|scene|metrics [--flags] (see --help)\n";
    return 2;
  }
  const std::string command = args[1];
  if (command == "health") return Health(false);
  if (command == "wait") return Health(true);
  if (command == "grasp") return Grasp();
  if (command == "scene") return Scene();
  if (command == "metrics") return Metrics();
  std::cerr << "unknown command '" << command << "'\n";
  return 2;
}
