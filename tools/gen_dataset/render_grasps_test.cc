// negrasp-render-grasps as a user runs it: the real binary on data/tiny.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/testing/service_process.h"
#include "common/testing/source_dir.h"

namespace negrasp {
namespace {

using ::testing::HasSubstr;

std::string TinyDataset() { return testing::SourceDir() + "/data/tiny"; }

std::string TempPng(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("render_grasps_test_" + name + ".png"))
      .string();
}

TEST(RenderGraspsTest, WritesAPngOfTheRequestedGrasps) {
  const std::string out = TempPng("ok");
  std::filesystem::remove(out);
  const testing::BinaryRun run =
      testing::RunBinary("negrasp-render-grasps",
                         {"--dataset=" + TinyDataset(), "--out=" + out, "--first=1", "--count=2"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // One line per rendered row, numbered from --first.
  EXPECT_THAT(run.output, HasSubstr("row 0: grasp 1 "));
  EXPECT_THAT(run.output, HasSubstr("row 1: grasp 2 "));
  EXPECT_THAT(run.output, ::testing::Not(HasSubstr("row 2:")));
  std::ifstream png(out, std::ios::binary);
  std::string signature(8, '\0');
  png.read(signature.data(), signature.size());
  EXPECT_EQ(signature, "\x89PNG\r\n\x1a\n");
  std::filesystem::remove(out);
}

TEST(RenderGraspsTest, BadFlagsAreRefusedNamingTheFlag) {
  const std::string out = TempPng("bad");
  const std::string dataset = "--dataset=" + TinyDataset();
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--out=" + out}, "--dataset is required"},
      {{dataset}, "--out is required"},
      {{dataset, "--out=" + out, "--first=-1"}, "--first must be >= 0, got -1"},
      {{dataset, "--out=" + out, "--count=0"}, "--count must be in [1, 64], got 0"},
      {{dataset, "--out=" + out, "--first=100000"}, "--first must be below the dataset's"},
      // The old positional form is refused rather than half understood.
      {{TinyDataset(), out}, "unexpected argument"},
  };
  for (const Case& c : cases) {
    const testing::BinaryRun run = testing::RunBinary("negrasp-render-grasps", c.args, true);
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_THAT(run.output, HasSubstr("INVALID_ARGUMENT")) << run.output;
    EXPECT_THAT(run.output, HasSubstr(c.message)) << run.output;
  }
  // A value that is not a number never reaches the tool: absl's parser refuses it.
  const testing::BinaryRun text =
      testing::RunBinary("negrasp-render-grasps", {dataset, "--out=" + out, "--count=four"}, true);
  EXPECT_NE(text.exit_code, 0);
  EXPECT_THAT(text.output, HasSubstr("count"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace negrasp
