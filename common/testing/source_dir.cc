#include "common/testing/source_dir.h"

#include <cstdlib>

namespace negrasp::testing {

std::string SourceDir() {
  const char* env = std::getenv("NEGRASP_SOURCE_DIR");
  return env != nullptr ? env : NEGRASP_TEST_SOURCE_DIR;
}

}  // namespace negrasp::testing
