// negrasp-grounding: labels object points with part names and returns the forbidden region F
// (Find3D's role, paper Sec. 3.2) behind negrasp.v1.PartGrounding.
//
// Backends: "labels" always; "learned" from the generator checkpoint's frozen point encoder
// (--model_dir) and the grounding head (--grounding_dir, default <model_dir>/grounding);
// "torchscript" when --torchscript_module names a scripted scorer.
//
// Start-up policy (README.md): when the checkpoint or the head fails to load (missing encoder,
// corrupt files, a head trained on another encoder) the server stays NOT_SERVING and logs
// "model_load_failed". When only the head directory is absent (a checkpoint shipped without
// grounding weights) it serves "labels" (and "torchscript" if configured), logs
// "learned_unavailable", and calls that need "learned" get FAILED_PRECONDITION; with
// --require_learned it stays NOT_SERVING instead.
#include <grpcpp/grpcpp.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/str_join.h"
#include "common/grounding/grounder.h"
#include "common/grounding/learned_grounder.h"
#include "common/model/cpu_runtime.h"
#include "common/model/model_dir.h"
#include "common/rpc/server.h"
#include "nlohmann/json.hpp"
#include "services/grounding/grounding_service.h"

ABSL_FLAG(std::string, model_dir, "",
          "Generator checkpoint whose point encoder gives the point features (default: "
          "$NEGRASP_MODEL_DIR, else models/small of the source tree or /opt/negrasp/models/small)");
ABSL_FLAG(std::string, grounding_dir, "",
          "Grounding head directory (default <model_dir>/grounding)");
ABSL_FLAG(
    std::string, torchscript_module, "",
    "TorchScript scorer forward(points [P,3], names [K,E]) -> [P,K]; empty = no such backend");
ABSL_FLAG(std::string, default_backend, "learned",
          "Backend for requests naming none and carrying no labels: learned or torchscript");
ABSL_FLAG(bool, require_learned, false,
          "Stay NOT_SERVING when the grounding head is missing (instead of serving labels only)");
ABSL_FLAG(int, intra_op_threads, 1, "libtorch intra-op threads");

namespace {

void LogEvent(const std::string& event, const nlohmann::json& fields) {
  nlohmann::json j = {{"service", "grounding"}, {"event", event}};
  j.update(fields);
  std::cerr << j.dump() << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      "negrasp-grounding --listen=HOST:PORT [--model_dir=DIR] [--torchscript_module=FILE]");
  absl::ParseCommandLine(argc, argv);
  using namespace negrasp;
  negrasp::model::ConfigureCpuRuntime(absl::GetFlag(FLAGS_intra_op_threads));

  const std::string default_backend = absl::GetFlag(FLAGS_default_backend);
  if (default_backend != "learned" && default_backend != "torchscript") {
    std::cerr << "negrasp-grounding: --default_backend must be learned or torchscript" << std::endl;
    return 2;
  }
  grounding::GrounderSet grounders(default_backend);

  std::string model_dir = absl::GetFlag(FLAGS_model_dir);
  if (model_dir.empty()) model_dir = negrasp::model::DefaultModelDir();
  std::string head_dir = absl::GetFlag(FLAGS_grounding_dir);
  if (head_dir.empty()) head_dir = model_dir + "/grounding";

  // Load everything before serving; the grounders are fixed once the server starts.
  grounders.Add(grounding::MakeLabelsGrounder());
  bool fatal = false;
  const bool head_present = access((head_dir + "/config.json").c_str(), R_OK) == 0;
  if (!head_present) {
    grounders.MarkUnavailable("learned", "no grounding head at " + head_dir);
    LogEvent(absl::GetFlag(FLAGS_require_learned) ? "model_load_failed" : "learned_unavailable",
             {{"model_dir", model_dir},
              {"grounding_dir", head_dir},
              {"error", "no grounding head (config.json) at " + head_dir +
                            "; train one with negrasp-train-grounding"}});
    fatal = absl::GetFlag(FLAGS_require_learned);
  } else {
    auto learned = grounding::LoadLearnedGrounder(model_dir, head_dir);
    if (!learned.ok()) {
      grounders.MarkUnavailable("learned", std::string(learned.status().message()));
      LogEvent("model_load_failed", {{"model_dir", model_dir},
                                     {"grounding_dir", head_dir},
                                     {"error", std::string(learned.status().message())}});
      fatal = true;
    } else {
      grounders.Add(std::move(*learned));
    }
  }
  const std::string module = absl::GetFlag(FLAGS_torchscript_module);
  if (!module.empty()) {
    std::string fingerprint;
    auto head = grounding::LoadHead(head_dir, &fingerprint);
    absl::StatusOr<std::unique_ptr<grounding::Grounder>> scripted =
        head.ok() ? grounding::LoadTorchScriptGrounder(module, *head)
                  : absl::StatusOr<std::unique_ptr<grounding::Grounder>>(head.status());
    if (!scripted.ok()) {
      grounders.MarkUnavailable("torchscript", std::string(scripted.status().message()));
      LogEvent("model_load_failed", {{"torchscript_module", module},
                                     {"error", std::string(scripted.status().message())}});
      fatal = true;
    } else {
      grounders.Add(std::move(*scripted));
    }
  } else {
    grounders.MarkUnavailable("torchscript", "no --torchscript_module configured");
  }

  rpc::ServiceHost host(rpc::ServerOptionsFromFlags("grounding"));
  grounding::GroundingService service(&grounders, &host, &host.metrics());
  host.AddService(&service, "negrasp.v1.PartGrounding");
  const absl::Status started = host.Start();
  if (!started.ok()) {
    std::cerr << "negrasp-grounding: " << started << std::endl;
    return 1;
  }
  if (fatal) {
    // Stay up and NOT_SERVING so orchestrators see why, rather than crash-looping.
    return host.WaitForShutdown();
  }
  LogEvent("ready", {{"model_dir", model_dir},
                     {"backends", absl::StrJoin(grounders.Available(), ",")},
                     {"unavailable", absl::StrJoin(grounders.Unavailable(), "; ")}});
  host.SetServing(true);
  return host.WaitForShutdown();
}
