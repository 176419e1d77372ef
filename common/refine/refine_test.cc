// Refinement against an analytic mug body (a cylinder of radius 4 cm along z, sampled as the
// gateway samples a mesh: points with outward normals) and the open ShadowHand (zero joints) held
// with its palm (normal -y) over the top of the cylinder: pushed in, resting on it, a centimetre
// away, and with a forbidden region right behind the escape direction. Penetration is also checked
// exactly, with FCL against the mesh, as physics does.

#include "common/refine/refine.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/geometry/mesh_collision.h"
#include "common/geometry/primitives.h"
#include "common/hand/hand_object.h"
#include "common/scores/contact_threshold.h"

namespace negrasp::refine {
namespace {

using ::testing::HasSubstr;

constexpr float kRadius_m = 0.04f;  // 30 cm long: the whole open hand lies over it
constexpr int kObjectPoints = 6000;
// The palm's -y face lies 11.1 mm below the palm frame (docs/reference.md, ShadowHand, palm box).
constexpr double kPalmHalfThickness_m = 0.0111;

class RefineTest : public ::testing::Test {
 protected:
  RefineTest()
      : mesh_(geometry::MakeCylinder(kRadius_m, 0.30f, 128)),
        cloud_(geometry::SampleSurface(mesh_, kObjectPoints, 11)),
        object_(cloud_.points) {}

  // The open hand with its palm face `gap_m` above the cylinder's top line (negative: inside).
  static Pose PalmOverMug(double gap_m) {
    Pose pose{};
    pose[1] = kRadius_m + kPalmHalfThickness_m + gap_m;
    pose[2] = -0.07;
    return pose;
  }

  RefineScene Scene(const geometry::PointKdTree* forbidden = nullptr, float margin_m = 0.f) const {
    return RefineScene{&object_, &cloud_.normals, forbidden, margin_m};
  }

  // Exact penetration of the hand shapes into the mesh (m), as the physics service measures it.
  double MeshPenetration(const Pose& pose) const {
    auto collider = geometry::MeshCollider::Create(mesh_);
    EXPECT_TRUE(collider.ok());
    return hand::HandPenetrationIntoMesh(**collider, pose.data()).max_depth_m;
  }

  geometry::TriangleMesh mesh_;
  geometry::PointCloud cloud_;
  geometry::PointKdTree object_;
};

TEST_F(RefineTest, LowersPenetrationBelowThePhysicsLimit) {
  const Pose start = PalmOverMug(-0.006);
  ASSERT_GT(MeshPenetration(start), 0.0055);
  auto out = RefineGrasps(Scene(), {start}, {{hand::kPalm}}, RefineConfig{});
  ASSERT_TRUE(out.ok()) << out.status();
  const RefinedGrasp& r = (*out)[0];
  EXPECT_TRUE(r.accepted) << r.rejected_reason;
  EXPECT_GT(r.before.max_penetration_m, 0.005f);
  EXPECT_LT(r.after.max_penetration_m, 0.001f);
  EXPECT_LT(r.energy_after, r.energy_before);
  EXPECT_LT(MeshPenetration(r.pose), 0.001);
  // The palm stays on the object: it was named by a contact slot.
  const hand::LinkContacts contacts =
      hand::LinkContactsWithCloud(object_, r.pose.data(), scores::kContactThresholdM);
  EXPECT_TRUE(contacts.in_contact[hand::kPalm]);
}

TEST_F(RefineTest, PullsANamedLinkOntoTheSurface) {
  const Pose start = PalmOverMug(0.010);
  auto out = RefineGrasps(Scene(), {start}, {{hand::kPalm}}, RefineConfig{});
  ASSERT_TRUE(out.ok()) << out.status();
  const RefinedGrasp& r = (*out)[0];
  ASSERT_TRUE(r.accepted) << r.rejected_reason;
  EXPECT_EQ(r.before.contact_links, 0);
  EXPECT_GE(r.after.contact_links, 1);
  const hand::LinkContacts contacts =
      hand::LinkContactsWithCloud(object_, r.pose.data(), scores::kContactThresholdM);
  EXPECT_LT(contacts.min_distance_m[hand::kPalm], 0.003);
  EXPECT_LT(MeshPenetration(r.pose), 0.001);
}

TEST_F(RefineTest, LeavesAValidGraspNearlyUnchanged) {
  // Clear of the object by more than the clearance target c and within the contact target a.
  const Pose start = PalmOverMug(0.0025);
  ASSERT_EQ(MeshPenetration(start), 0.0);
  auto out = RefineGrasps(Scene(), {start}, {{hand::kPalm}}, RefineConfig{});
  ASSERT_TRUE(out.ok()) << out.status();
  const RefinedGrasp& r = (*out)[0];
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.pose[i], start[i], 5e-4) << i;
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(r.pose[i], start[i], 0.01) << i;
  for (int i = 6; i < hand::kPoseDim; ++i) EXPECT_NEAR(r.pose[i], start[i], 0.03) << i;
  EXPECT_LT(MeshPenetration(r.pose), 0.001);
}

TEST_F(RefineTest, NeverBringsTheHandCloserToAForbiddenRegionAtTheMargin) {
  // F: a patch 1 cm behind the palm's back face, exactly where escaping the object would go; the
  // margin is the unrefined clearance itself.
  const Pose start = PalmOverMug(-0.006);
  const double back_y = start[1] + kPalmHalfThickness_m;
  std::vector<Eigen::Vector3f> patch;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      patch.emplace_back(-0.02f + 0.006f * i, static_cast<float>(back_y + 0.01),
                         static_cast<float>(start[2] + 0.01 + 0.006 * j));
    }
  }
  const geometry::PointKdTree forbidden(patch);
  const float margin = ForbiddenClearance(forbidden, start.data());
  ASSERT_GT(margin, 0.009f);
  ASSERT_LT(margin, 0.011f);
  auto out = RefineGrasps(Scene(&forbidden, margin), {start}, {{hand::kPalm}}, RefineConfig{});
  ASSERT_TRUE(out.ok()) << out.status();
  const RefinedGrasp& r = (*out)[0];
  EXPECT_GE(r.after.forbidden_clearance_m, margin - 1e-6f);
  EXPECT_GE(ForbiddenClearance(forbidden, r.pose.data()), margin - 1e-6f);
  // Without F the same grasp moves out along +y, through where F is.
  auto free = RefineGrasps(Scene(), {start}, {{hand::kPalm}}, RefineConfig{});
  ASSERT_TRUE(free.ok());
  EXPECT_LT(ForbiddenClearance(forbidden, (*free)[0].pose.data()), margin - 1e-3f);
}

TEST_F(RefineTest, RefinesCandidatesIndependently) {
  const std::vector<Pose> poses = {PalmOverMug(-0.006), PalmOverMug(0.3)};
  auto both = RefineGrasps(Scene(), poses, {{hand::kPalm}, {}}, RefineConfig{});
  ASSERT_TRUE(both.ok()) << both.status();
  auto alone = RefineGrasps(Scene(), {poses[0]}, {{hand::kPalm}}, RefineConfig{});
  ASSERT_TRUE(alone.ok());
  for (int i = 0; i < hand::kPoseDim; ++i) {
    EXPECT_NEAR((*both)[0].pose[i], (*alone)[0].pose[i], 1e-9) << i;
  }
  // Far from everything with no named link: nothing to do.
  EXPECT_FALSE((*both)[1].accepted);
  EXPECT_EQ((*both)[1].rejected_reason, "nothing to refine");
  EXPECT_EQ((*both)[1].pose, poses[1]);
}

TEST_F(RefineTest, RejectsBadInputWithAClearStatus) {
  Pose nan_pose = PalmOverMug(0.0);
  nan_pose[7] = std::numeric_limits<double>::quiet_NaN();
  auto nan = RefineGrasps(Scene(), {nan_pose}, {{}}, RefineConfig{});
  EXPECT_EQ(nan.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(nan.status().message(), HasSubstr("pose[7] is not finite"));

  auto none = RefineGrasps(Scene(), {}, {}, RefineConfig{});
  EXPECT_EQ(none.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(none.status().message(), HasSubstr("no candidates"));

  const geometry::PointKdTree empty(std::vector<Eigen::Vector3f>{});
  auto no_object = RefineGrasps(RefineScene{&empty, nullptr, nullptr, 0.f}, {PalmOverMug(0.0)},
                                {{}}, RefineConfig{});
  EXPECT_THAT(no_object.status().message(), HasSubstr("empty object"));

  auto bad_link = RefineGrasps(Scene(), {PalmOverMug(0.0)}, {{hand::kNumLinks}}, RefineConfig{});
  EXPECT_THAT(bad_link.status().message(), HasSubstr("link 17 outside"));

  const std::vector<Eigen::Vector3f> few_normals(3, Eigen::Vector3f::UnitY());
  auto normals = RefineGrasps(RefineScene{&object_, &few_normals, nullptr, 0.f}, {PalmOverMug(0.0)},
                              {{}}, RefineConfig{});
  EXPECT_THAT(normals.status().message(), HasSubstr("3 normals for 6000 object points"));

  auto margin =
      RefineGrasps(Scene(nullptr, std::nanf("")), {PalmOverMug(0.0)}, {{}}, RefineConfig{});
  EXPECT_THAT(margin.status().message(), HasSubstr("margin_m"));

  RefineConfig steps;
  steps.steps = 0;
  auto bad_steps = RefineGrasps(Scene(), {PalmOverMug(0.0)}, {{}}, steps);
  EXPECT_THAT(bad_steps.status().message(), HasSubstr("refine.steps"));
}

// A pinch started inside the mug: the palm pushed 6 mm in, the thumb and first fingertips named
// as contacts. Annealing must lower the energy, take the hand out and be a function of its seed.
TEST_F(RefineTest, AnnealingLowersTheEnergyAndIsDeterministicForASeed) {
  const Pose start = PalmOverMug(-0.006);
  const std::vector<int> contacts = {hand::kPalm, hand::kFfDistal, hand::kMfDistal,
                                     hand::kThDistal};
  AnnealConfig config;
  config.steps = 120;
  config.seed = 7;
  auto a = AnnealGrasp(Scene(), start, contacts, config);
  ASSERT_TRUE(a.ok()) << a.status();
  EXPECT_LT(a->energy_end, a->energy_start);
  EXPECT_GT(a->accepted_steps, 0);
  EXPECT_LT(a->end.penetration, a->start.penetration);
  EXPECT_LT(MeshPenetration(a->pose), MeshPenetration(start));
  EXPECT_EQ(a->contact_links.size(), contacts.size());
  // The thresholds are what passes_thresholds says.
  EXPECT_EQ(a->passes_thresholds, a->end.force_closure < kAcceptForceClosure &&
                                      a->end.distance < kAcceptDistance_m &&
                                      a->measures.max_penetration_m < 0.001f);

  auto again = AnnealGrasp(Scene(), start, contacts, config);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->pose, a->pose);
  EXPECT_EQ(again->energy_end, a->energy_end);
  config.seed = 8;
  auto other = AnnealGrasp(Scene(), start, contacts, config);
  ASSERT_TRUE(other.ok());
  EXPECT_NE(other->pose, a->pose);
}

// E_fc of one contact is at least ‖n‖² = 1: a single unit force cannot cancel.
TEST_F(RefineTest, ForceClosureOfASingleContactIsTheNormalsNorm) {
  AnnealConfig config;
  config.steps = 1;
  auto a = AnnealGrasp(Scene(), PalmOverMug(0.0015), {hand::kPalm}, config);
  ASSERT_TRUE(a.ok()) << a.status();
  EXPECT_GE(a->start.force_closure, 1.0 - 1e-6);
}

TEST_F(RefineTest, AnnealingRejectsBadContactsAndConfig) {
  AnnealConfig config;
  EXPECT_THAT(AnnealGrasp(Scene(), PalmOverMug(0.0), {}, config).status().message(),
              HasSubstr("contact_links"));
  EXPECT_THAT(
      AnnealGrasp(Scene(), PalmOverMug(0.0), {hand::kPalm, hand::kPalm}, config).status().message(),
      HasSubstr("twice"));
  EXPECT_THAT(AnnealGrasp(Scene(), PalmOverMug(0.0), {0, 1, 2, 3, 4}, config).status().message(),
              HasSubstr("contact_links"));
  config.steps = 0;
  EXPECT_THAT(AnnealGrasp(Scene(), PalmOverMug(0.0), {hand::kPalm}, config).status().message(),
              HasSubstr("anneal.steps"));
}

TEST(RefineConfigTest, NamesTheField) {
  RefineConfig c;
  EXPECT_TRUE(ValidateRefineConfig(c).ok());
  c.top_k = 0;
  EXPECT_THAT(ValidateRefineConfig(c).message(), HasSubstr("refine.top_k"));
  c = RefineConfig{};
  c.penetration_tolerance_m = 1.0f;  // a millimetre given as a metre
  EXPECT_THAT(ValidateRefineConfig(c).message(), HasSubstr("refine.penetration_tolerance_m"));
}

}  // namespace
}  // namespace negrasp::refine
