// MakeChannel's refusals of certificate files it cannot use (it used to fall back to gRPC's
// system roots on an unreadable CA), on a throwaway PKI from scripts/make-test-certs.sh.
#include "common/rpc/client.h"

#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "common/testing/source_dir.h"

namespace negrasp::rpc {
namespace {

using ::testing::HasSubstr;

class MakeChannelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pki_ = ::testing::TempDir() + "/negrasp-channel-pki";
    const std::string script = testing::SourceDir() + "/scripts/make-test-certs.sh";
    ASSERT_EQ(std::system(("bash " + script + " " + pki_ + " >/dev/null").c_str()), 0);
    std::ofstream(P("not-pem.txt")) << "just text\n";
  }
  static std::string P(const std::string& name) { return pki_ + "/" + name; }
  static ChannelOptions Tls() {
    ChannelOptions options;
    options.ca_file = P("ca.pem");
    options.cert_file = P("gateway-client.pem");
    options.key_file = P("gateway-client.key");
    return options;
  }
  static std::string pki_;
};
std::string MakeChannelTest::pki_;

TEST_F(MakeChannelTest, PlaintextAndReadableFilesMakeAChannel) {
  EXPECT_TRUE(MakeChannel("127.0.0.1:1", ChannelOptions{}).ok());
  absl::StatusOr<std::shared_ptr<grpc::Channel>> tls = MakeChannel("127.0.0.1:1", Tls());
  ASSERT_TRUE(tls.ok()) << tls.status();
  EXPECT_NE(*tls, nullptr);
  ChannelOptions ca_only;
  ca_only.ca_file = P("ca.pem");
  EXPECT_TRUE(MakeChannel("127.0.0.1:1", ca_only).ok());
}

TEST_F(MakeChannelTest, UnreadableOrNonPemFilesAreInvalidArgumentsNamingThePath) {
  for (std::string ChannelOptions::*field :
       {&ChannelOptions::ca_file, &ChannelOptions::cert_file, &ChannelOptions::key_file}) {
    for (const std::string& path : {P("missing.pem"), P("not-pem.txt"), pki_}) {
      ChannelOptions options = Tls();
      options.*field = path;
      const absl::Status s = MakeChannel("127.0.0.1:1", options).status();
      EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << path << ": " << s;
      EXPECT_THAT(s.message(), HasSubstr("'" + path + "'"));
    }
  }
}

TEST_F(MakeChannelTest, HalfAClientIdentityOrOneWithoutACaIsRefused) {
  ChannelOptions no_key = Tls();
  no_key.key_file.clear();
  EXPECT_EQ(MakeChannel("127.0.0.1:1", no_key).status().code(),
            absl::StatusCode::kFailedPrecondition);
  ChannelOptions no_cert = Tls();
  no_cert.cert_file.clear();
  EXPECT_EQ(MakeChannel("127.0.0.1:1", no_cert).status().code(),
            absl::StatusCode::kFailedPrecondition);
  ChannelOptions no_ca = Tls();
  no_ca.ca_file.clear();
  const absl::Status s = MakeChannel("127.0.0.1:1", no_ca).status();
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(s.message(), HasSubstr(no_ca.cert_file));
}

}  // namespace
}  // namespace negrasp::rpc
