#include "common/rpc/auth.h"

#include <fstream>

#include "gtest/gtest.h"

namespace negrasp::rpc {
namespace {

TEST(AuthTest, ConstantTimeEquals) {
  EXPECT_TRUE(ConstantTimeEquals("secret", "secret"));
  EXPECT_FALSE(ConstantTimeEquals("secret", "secreT"));
  EXPECT_FALSE(ConstantTimeEquals("secret", "secret2"));
  EXPECT_FALSE(ConstantTimeEquals("", "x"));
  EXPECT_TRUE(ConstantTimeEquals("", ""));
}

TEST(AuthTest, FromFileSkipsCommentsAndBlanks) {
  const std::string path = ::testing::TempDir() + "/tokens";
  {
    std::ofstream out(path);
    out << "# robots\n\n  token-a  \ntoken-b\n";
  }
  auto auth = TokenAuthenticator::FromFile(path);
  ASSERT_TRUE(auth.ok()) << auth.status();
  EXPECT_TRUE(auth->enabled());
  EXPECT_TRUE(auth->Accepts("token-a"));
  EXPECT_TRUE(auth->Accepts("token-b"));
  EXPECT_FALSE(auth->Accepts("# robots"));
  EXPECT_FALSE(auth->Accepts("token"));
}

TEST(AuthTest, EmptyOrMissingFileIsAnError) {
  EXPECT_EQ(TokenAuthenticator::FromFile("/nonexistent/tokens").status().code(),
            absl::StatusCode::kNotFound);
  const std::string path = ::testing::TempDir() + "/empty_tokens";
  {
    std::ofstream out(path);
    out << "# nothing\n";
  }
  EXPECT_EQ(TokenAuthenticator::FromFile(path).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(AuthTest, DisabledAdmitsEveryone) {
  TokenAuthenticator off;
  EXPECT_FALSE(off.enabled());
}

}  // namespace
}  // namespace negrasp::rpc
