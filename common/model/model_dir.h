#pragma once
// Where a service finds the shipped checkpoint when no --model_dir is given, in one place for
// the sampler and the grounding service: $NEGRASP_MODEL_DIR, else models/small of the source
// tree next to the build (build/bin/<binary> -> <source>/models/small), else the container's
// /opt/negrasp/models/small. The first candidate holding a config.json wins.

#include <string>

namespace negrasp::model {

std::string DefaultModelDir();

}  // namespace negrasp::model
