// The CLI links the RPC client library only: its --helpfull lists its own flags and none of the
// server's (common/rpc/server.cc), which a user could set to no effect.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/testing/service_process.h"

namespace negrasp {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(CliFlagsTest, HelpfullListsNoServerFlag) {
  const testing::BinaryRun run = testing::RunBinary("negrasp-cli", {"--helpfull"}, true);
  // The listing itself came back (the CLI's own flags), so the absences below mean something.
  ASSERT_THAT(run.output, HasSubstr("--target (")) << run.output;
  for (const char* flag :
       {"--listen", "--metrics_listen", "--tls_cert", "--tls_key", "--tls_client_ca", "--port_file",
        "--max_inflight", "--drain_timeout_ms"}) {
    // absl lists a flag as "--name (help); default: ...".
    EXPECT_THAT(run.output, Not(HasSubstr(std::string(flag) + " ("))) << flag;
  }
}

}  // namespace
}  // namespace negrasp
