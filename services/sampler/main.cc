// negrasp-sampler: the steered particle sampler (Algorithm 1) behind negrasp.v1.GraspSampler.
#include <grpcpp/grpcpp.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "common/model/cpu_runtime.h"
#include "common/model/grasp_generator.h"
#include "common/model/model_dir.h"
#include "common/rpc/server.h"
#include "services/sampler/sampler_service.h"
#include "services/sampler/velocity_batcher.h"

ABSL_FLAG(std::string, model_dir, "",
          "Checkpoint directory (default: $NEGRASP_MODEL_DIR, else models/small of the source "
          "tree or /opt/negrasp/models/small)");
// Defaults measured with sampler_bench on 2 cores (small, full): one intra-op thread per request
// and no cross-request batching gives 3.2 req/s at concurrency 1 and 6.1 at 2; batching (one
// worker thread for every forward) 2.3 and 2.9. Batching is meant for a device where one large
// forward costs little more than a small one (a GPU; not measured here).
ABSL_FLAG(int, intra_op_threads, 1, "libtorch intra-op threads per request");
ABSL_FLAG(bool, batching, false, "Batch the particles of concurrent requests into one forward");
ABSL_FLAG(int, max_batch_rows, 512, "Rows of one batched forward pass");
ABSL_FLAG(int, max_queue_delay_us, 2000, "How long a forward waits for concurrent requests");
ABSL_FLAG(std::string, prompt_b_pass, "gated",
          "When prompt B runs: 'gated' (a second pass over only the rows whose gate fired, "
          "docs/design.md, Sampler speed) or 'with_a' (every row under A and B in one pass)");
ABSL_FLAG(int, max_queued_jobs, 256, "Batcher queue bound; beyond it RESOURCE_EXHAUSTED");

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage("negrasp-sampler --listen=HOST:PORT [--model_dir=DIR]");
  absl::ParseCommandLine(argc, argv);
  using namespace negrasp;
  model::ConfigureCpuRuntime(absl::GetFlag(FLAGS_intra_op_threads));

  rpc::ServiceHost host(rpc::ServerOptionsFromFlags("sampler"));
  sampler::SamplerService service(&host, &host.metrics());
  host.AddService(&service, "negrasp.v1.GraspSampler");
  if (absl::Status s = host.Start(); !s.ok()) {
    std::cerr << "negrasp-sampler: " << s << std::endl;
    return 1;
  }
  std::string model_dir = absl::GetFlag(FLAGS_model_dir);
  if (model_dir.empty()) model_dir = negrasp::model::DefaultModelDir();
  auto generator = model::GraspGenerator::Load(model_dir);
  if (!generator.ok()) {
    // Stay up and NOT_SERVING so orchestrators see why, rather than crash-looping.
    std::cerr << "{\"service\":\"sampler\",\"event\":\"model_load_failed\",\"model_dir\":\""
              << model_dir << "\",\"error\":\"" << generator.status().message() << "\"}"
              << std::endl;
    return host.WaitForShutdown();
  }
  sampler::BatcherOptions batcher;
  batcher.enabled = absl::GetFlag(FLAGS_batching);
  batcher.max_batch_rows = absl::GetFlag(FLAGS_max_batch_rows);
  batcher.max_queue_delay_us = absl::GetFlag(FLAGS_max_queue_delay_us);
  batcher.max_queued_jobs = absl::GetFlag(FLAGS_max_queued_jobs);
  const std::string name = model_dir.substr(model_dir.find_last_of('/') + 1) + " (" +
                           std::to_string((*generator)->NumParameters()) + " parameters)";
  const std::string b_pass = absl::GetFlag(FLAGS_prompt_b_pass);
  if (b_pass != "gated" && b_pass != "with_a") {
    std::cerr << "negrasp-sampler: --prompt_b_pass must be 'gated' or 'with_a', got '" << b_pass
              << "'" << std::endl;
    return 2;
  }
  service.SetModel(std::move(*generator), name, batcher, /*prompt_b_with_a=*/b_pass == "with_a");
  std::cerr << "{\"service\":\"sampler\",\"event\":\"model_loaded\",\"model_dir\":\"" << model_dir
            << "\"}" << std::endl;
  host.SetServing(true);
  return host.WaitForShutdown();
}
