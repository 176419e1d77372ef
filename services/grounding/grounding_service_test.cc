// The real negrasp-grounding binary: health, the learned backend with the default model path,
// the labels backend, the empty-region answer, INVALID_ARGUMENT naming each field, the
// labels-only mode without a head and NOT_SERVING when the model cannot load.
#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "common/objects/objects.h"
#include "common/testing/service_process.h"
#include "common/testing/source_dir.h"
#include "negrasp/v1/grounding.grpc.pb.h"

namespace negrasp::grounding {
namespace {

using ::testing::HasSubstr;
using testing::ServiceProcess;
using testing::SourceDir;

bool ShippedModelPresent() {
  return std::filesystem::exists(SourceDir() + "/models/small/grounding/config.json");
}

// A procedural mug's cloud with its labels (0 body, 1 handle).
v1::GroundRequest MugRequest(bool with_labels) {
  auto mug = objects::MakeInstance("mug", 7);
  EXPECT_TRUE(mug.ok());
  const geometry::PointCloud cloud = objects::SampleObjectPoints(*mug, 2048, 3);
  v1::GroundRequest r;
  for (const Eigen::Vector3f& p : cloud.points) {
    for (int k = 0; k < 3; ++k) r.mutable_points()->add_xyz(p[k]);
  }
  r.add_vocabulary("mug_body");
  r.add_vocabulary("mug_handle");
  r.add_forbidden("mug_handle");
  r.set_category("mug");
  if (with_labels) {
    for (int l : cloud.labels) r.add_object_point_labels(l);
    r.add_object_part_names("body");
    r.add_object_part_names("handle");
  }
  return r;
}

std::vector<int> Labels(const v1::GroundRequest& r) {
  return {r.object_point_labels().begin(), r.object_point_labels().end()};
}

class GroundingServiceTest : public ::testing::Test {
 protected:
  void Start(std::vector<std::string> args) {
    auto p = ServiceProcess::Start("negrasp-grounding", args);
    ASSERT_TRUE(p.ok()) << p.status();
    process_ = std::move(*p);
    stub_ = v1::PartGrounding::NewStub(
        grpc::CreateChannel(process_->address(), grpc::InsecureChannelCredentials()));
  }
  grpc::Status Call(const v1::GroundRequest& request, v1::GroundResponse* response) {
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    return stub_->Ground(&ctx, request, response);
  }
  std::unique_ptr<ServiceProcess> process_;
  std::unique_ptr<v1::PartGrounding::Stub> stub_;
};

TEST_F(GroundingServiceTest, DefaultModelGroundsTheHandleDeterministically) {
  if (!ShippedModelPresent()) GTEST_SKIP() << "no shipped grounding head in models/small";
  Start({});
  ASSERT_TRUE(process_->WaitServing(std::chrono::seconds(60), "negrasp.v1.PartGrounding").ok())
      << process_->ReadLog();
  v1::GroundRequest request = MugRequest(false);
  v1::GroundResponse a, b;
  grpc::Status s = Call(request, &a);
  ASSERT_TRUE(s.ok()) << s.error_message();
  ASSERT_TRUE(Call(request, &b).ok());
  EXPECT_EQ(a.backend(), "learned");
  ASSERT_EQ(a.labels_size(), request.points().xyz_size() / 3);
  ASSERT_EQ(a.confidence_size(), a.labels_size());
  EXPECT_EQ(std::vector<int>(a.labels().begin(), a.labels().end()),
            std::vector<int>(b.labels().begin(), b.labels().end()));
  EXPECT_EQ(std::vector<int>(a.forbidden_indices().begin(), a.forbidden_indices().end()),
            std::vector<int>(b.forbidden_indices().begin(), b.forbidden_indices().end()));
  EXPECT_GT(a.forbidden_indices_size(), 0);
  EXPECT_EQ(a.empty_reason(), "");
  // F against the mug's true handle points.
  const std::vector<int> truth = Labels(MugRequest(true));
  int inter = 0, handle = 0;
  for (int i : a.forbidden_indices()) inter += truth[i] == 1;
  for (int l : truth) handle += l == 1;
  const double iou = double(inter) / (handle + a.forbidden_indices_size() - inter);
  EXPECT_GT(iou, 0.5) << "handle IoU";
}

TEST_F(GroundingServiceTest, LabelsBackendEmptyRegionAndInvalidArguments) {
  // Without a head the server still serves the labels backend (README: start-up policy).
  Start({"--grounding_dir=/nonexistent/grounding"});
  ASSERT_TRUE(process_->WaitServing(std::chrono::seconds(60)).ok()) << process_->ReadLog();
  EXPECT_THAT(process_->ReadLog(), HasSubstr("learned_unavailable"));
  v1::GroundRequest request = MugRequest(true);
  v1::GroundResponse response;
  grpc::Status s = Call(request, &response);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(response.backend(), "labels");
  const std::vector<int> truth = Labels(request);
  ASSERT_EQ(response.labels_size(), static_cast<int>(truth.size()));
  for (size_t i = 0; i < truth.size(); ++i) ASSERT_EQ(response.labels(i), truth[i]);
  int handle = 0;
  for (int l : truth) handle += l == 1;
  EXPECT_EQ(response.forbidden_indices_size(), handle);

  // No point carries the forbidden name: OK, empty F, a reason.
  v1::GroundRequest body_only = request;
  for (int i = 0; i < body_only.object_point_labels_size(); ++i) {
    body_only.set_object_point_labels(i, 0);
  }
  response.Clear();
  ASSERT_TRUE(Call(body_only, &response).ok());
  EXPECT_EQ(response.forbidden_indices_size(), 0);
  EXPECT_EQ(response.empty_reason(), "no point received a forbidden name");

  // The learned backend is reported unavailable with its reason.
  v1::GroundRequest unlabelled = MugRequest(false);
  response.Clear();
  s = Call(unlabelled, &response);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_THAT(s.error_message(), HasSubstr("no grounding head"));

  struct Case {
    std::string name, field;
    std::function<void(v1::GroundRequest*)> edit;
  };
  const std::vector<Case> cases = {
      {"empty cloud", "points", [](v1::GroundRequest* r) { r->mutable_points()->clear_xyz(); }},
      {"ragged xyz", "points.xyz", [](v1::GroundRequest* r) { r->mutable_points()->add_xyz(0); }},
      {"too many points", "points",
       [](v1::GroundRequest* r) {
         r->clear_object_point_labels();
         r->mutable_points()->mutable_xyz()->Resize(3 * 100001, 0.f);
       }},
      {"nan", "points",
       [](v1::GroundRequest* r) {
         r->mutable_points()->set_xyz(4, std::numeric_limits<float>::quiet_NaN());
       }},
      {"no vocabulary", "vocabulary",
       [](v1::GroundRequest* r) {
         r->clear_vocabulary();
         r->clear_forbidden();
       }},
      {"vocabulary too large", "vocabulary",
       [](v1::GroundRequest* r) {
         for (int i = 0; i < 64; ++i) r->add_vocabulary("part_" + std::to_string(i));
       }},
      {"name too long", "vocabulary[1]",
       [](v1::GroundRequest* r) { r->set_vocabulary(1, std::string(65, 'h')); }},
      {"forbidden outside vocabulary", "forbidden[0]",
       [](v1::GroundRequest* r) { r->set_forbidden(0, "mug_lid"); }},
      {"labels of wrong length", "object_point_labels",
       [](v1::GroundRequest* r) { r->add_object_point_labels(0); }},
      {"label out of range", "object_point_labels",
       [](v1::GroundRequest* r) { r->set_object_point_labels(0, 5); }},
      {"unknown backend", "backend", [](v1::GroundRequest* r) { r->set_backend("find4d"); }},
  };
  for (const Case& c : cases) {
    v1::GroundRequest bad = request;
    c.edit(&bad);
    response.Clear();
    s = Call(bad, &response);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << c.name;
    EXPECT_THAT(s.error_message(), HasSubstr(c.field)) << c.name;
  }
  EXPECT_EQ(process_->Terminate(), 0);
}

TEST_F(GroundingServiceTest, ModelThatCannotLoadKeepsTheServerNotServing) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("grounding_bad_model_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "grounding");
  std::ofstream(dir / "config.json") << "{}";
  std::ofstream(dir / "grounding" / "config.json") << "{}";
  Start({"--model_dir=" + dir.string()});
  absl::Status serving = process_->WaitServing(std::chrono::seconds(3));
  EXPECT_FALSE(serving.ok());
  EXPECT_THAT(process_->ReadLog(), HasSubstr("model_load_failed"));
  EXPECT_TRUE(process_->Running());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace negrasp::grounding
