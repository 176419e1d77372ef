#pragma once
// ClusterSuite: a gtest fixture whose tests share one LocalCluster, started before the suite's
// first test and stopped after its last (the binaries take seconds to start).
//
//   class ObjectChecksTest : public testing::ClusterSuite {};
//   TEST_F(ObjectChecksTest, ...) { auto stub = cluster_->GatewayStub(); ... }
//
// A suite that needs other options hides SetUpTestSuite with one that calls StartCluster:
//   static void SetUpTestSuite() {
//     ClusterOptions options;
//     options.start_physics = false;
//     StartCluster(options);
//   }

#include "absl/status/status.h"
#include "gtest/gtest.h"
#include "tests/integration/cluster.h"

namespace negrasp::testing {

class ClusterSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { StartCluster({}); }
  static void TearDownTestSuite() {
    delete cluster_;
    cluster_ = nullptr;
  }

  static void StartCluster(const ClusterOptions& options) {
    cluster_ = new LocalCluster;
    const absl::Status started = cluster_->Start(options);
    ASSERT_TRUE(started.ok()) << started;
  }

  // Suites run one after another, so one pointer serves every suite of a binary.
  inline static LocalCluster* cluster_ = nullptr;
};

}  // namespace negrasp::testing
