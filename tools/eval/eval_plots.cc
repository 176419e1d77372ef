#include "tools/eval/eval_plots.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"

namespace negrasp::eval {
namespace {

// Single-quoted for /bin/sh: paths may hold spaces.
std::string ShellQuote(const std::string& s) {
  return absl::StrCat("'", absl::StrReplaceAll(s, {{"'", "'\\''"}}), "'");
}

}  // namespace

absl::StatusOr<std::string> WritePlots(const std::string& out_dir, const std::string& cell_method) {
  const std::string dir = out_dir.empty() ? "." : out_dir;
  const std::string command = absl::StrCat(
      ShellQuote(NEGRASP_PYTHON), " ", ShellQuote(NEGRASP_PLOT_SCRIPT), " ",
      ShellQuote(dir + "/results.json"), " --report=", ShellQuote(dir + "/report.md"),
      " --out_dir=", ShellQuote(dir), " --cell_method=", ShellQuote(cell_method), " --markdown");
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), &pclose);
  if (!pipe) return absl::InternalError(absl::StrCat("cannot run ", NEGRASP_PLOT_SCRIPT));
  std::string output;
  std::array<char, 4096> buffer;
  for (size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) > 0;) {
    output.append(buffer.data(), n);
  }
  const int status = pclose(pipe.release());
  if (status != 0) {
    // The script's own message went to our stderr, where the user reads it.
    return absl::InternalError(absl::StrCat(NEGRASP_PLOT_SCRIPT, " failed with status ",
                                            WIFEXITED(status) ? WEXITSTATUS(status) : status,
                                            " (its message is on stderr)"));
  }
  return output;
}

}  // namespace negrasp::eval
