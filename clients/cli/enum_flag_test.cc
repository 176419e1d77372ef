#include "clients/cli/enum_flag.h"

#include <gtest/gtest.h>

#include "negrasp/v1/common.pb.h"

namespace negrasp::cli {
namespace {

absl::StatusOr<int> Mode(absl::string_view value) {
  return ParseEnumFlag("mode", value, v1::SteeringMode_descriptor(), "STEERING_MODE_");
}

TEST(EnumFlagTest, EveryModeOfTheContractParses) {
  EXPECT_EQ(*Mode("full"), v1::STEERING_MODE_FULL);
  EXPECT_EQ(*Mode("bon"), v1::STEERING_MODE_BON);
  EXPECT_EQ(*Mode("cfg"), v1::STEERING_MODE_CFG);
  EXPECT_EQ(*Mode("smc"), v1::STEERING_MODE_SMC);
  EXPECT_EQ(*Mode("single"), v1::STEERING_MODE_SINGLE);
}

TEST(EnumFlagTest, TyposAndUnspecifiedAreRefusedWithTheAcceptedNames) {
  for (absl::string_view bad : {"fulll", "FULL", "", "unspecified", "Full"}) {
    const absl::Status s = Mode(bad).status();
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << bad;
    EXPECT_EQ(s.message(), absl::StrCat("--mode: unknown value '", bad,
                                        "' (expected one of: full, bon, cfg, smc, single)"));
  }
}

TEST(EnumFlagTest, ChoiceFlags) {
  EXPECT_TRUE(CheckChoiceFlag("parser_backend", "", {"", "rules", "llm"}).ok());
  EXPECT_TRUE(CheckChoiceFlag("parser_backend", "llm", {"", "rules", "llm"}).ok());
  EXPECT_EQ(CheckChoiceFlag("parser_backend", "rule", {"", "rules", "llm"}).message(),
            "--parser_backend: unknown value 'rule' (expected one of: '', rules, llm)");
}

}  // namespace
}  // namespace negrasp::cli
