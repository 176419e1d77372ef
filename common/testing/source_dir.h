#pragma once
// The source tree a test reads committed files from (data/, models/, scripts/):
// $NEGRASP_SOURCE_DIR, which negrasp_test sets, so a test binary moved out of the tree still
// finds them; else the tree the build was configured from.

#include <string>

namespace negrasp::testing {

std::string SourceDir();

}  // namespace negrasp::testing
