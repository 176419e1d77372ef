#include "common/model/model_dir.h"

#include <unistd.h>

#include <cstdlib>

namespace negrasp::model {

std::string DefaultModelDir() {
  if (const char* env = std::getenv("NEGRASP_MODEL_DIR")) return env;
  char self[4096] = {0};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  const std::string exe(self, n > 0 ? n : 0);
  const std::string bin_dir = exe.substr(0, exe.rfind('/'));
  for (const std::string& candidate :
       {bin_dir + "/../../models/small", bin_dir + "/../models/small",
        std::string("/opt/negrasp/models/small")}) {
    if (access((candidate + "/config.json").c_str(), R_OK) == 0) return candidate;
  }
  return bin_dir + "/../../models/small";
}

}  // namespace negrasp::model
