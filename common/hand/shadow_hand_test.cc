// Torch-path tests of the ShadowHand model: agreement with the Eigen path, batching, dtype,
// gradients against finite differences, clamping and limit violation, normalisation.

#include "common/hand/shadow_hand.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <random>

namespace negrasp::hand {
namespace {

// Random poses: translation +-0.2 m, axis-angle +-2 rad, joints within their limits (seeded).
torch::Tensor RandomPoses(int batch, uint64_t seed, torch::ScalarType dtype = torch::kFloat64) {
  std::mt19937_64 rng(seed);
  auto u = [&rng]() { return static_cast<double>(rng() >> 11) / 9007199254740992.0; };
  torch::Tensor poses = torch::empty({batch, kPoseDim}, torch::kFloat64);
  auto a = poses.accessor<double, 2>();
  for (int b = 0; b < batch; ++b) {
    for (int k = 0; k < 3; ++k) a[b][k] = 0.4 * u() - 0.2;
    for (int k = 3; k < 6; ++k) a[b][k] = 4.0 * u() - 2.0;
    for (int j = 0; j < kNumJoints; ++j) {
      a[b][kJointOffset + j] = JointLower(j) + u() * (JointUpper(j) - JointLower(j));
    }
  }
  return poses.to(dtype);
}

std::array<double, kPoseDim> Row(const torch::Tensor& poses, int b) {
  std::array<double, kPoseDim> out;
  torch::Tensor row = poses[b].to(torch::kFloat64).contiguous();
  for (int i = 0; i < kPoseDim; ++i) out[i] = row[i].item<double>();
  return out;
}

TEST(ShadowHandTorchTest, LinkTransformsMatchEigenPath) {
  const auto& hand = ShadowHandModel::Default();
  torch::Tensor poses = RandomPoses(16, 1);
  poses[0].zero_();  // include the zero pose (zero axis-angle)
  const torch::Tensor frames = hand.LinkTransforms(poses);
  ASSERT_EQ(frames.sizes(), (std::vector<int64_t>{16, kNumLinks, 4, 4}));
  for (int b = 0; b < 16; ++b) {
    const auto pose = Row(poses, b);
    const auto links = hand.LinkTransformsEigen(pose.data());
    for (int l = 0; l < kNumLinks; ++l) {
      const Eigen::Matrix4d m = links[l].matrix();
      auto f = frames[b][l];
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
          EXPECT_NEAR(f[r][c].item<double>(), m(r, c), 1e-12) << b << " " << l << " " << r << c;
        }
      }
    }
  }
}

TEST(ShadowHandTorchTest, PoseGradientFromLinkWrenchesMatchesAutograd) {
  // E = Σ_i g_i · x_i(pose) over the surface points with fixed random g_i: autograd through the
  // torch path against the wrench sums of the plain path.
  const auto& hand = ShadowHandModel::Default();
  torch::Tensor poses = RandomPoses(6, 3);
  poses[0].zero_();  // zero axis-angle (the series branch of the left Jacobian)
  torch::manual_seed(4);
  const torch::Tensor g = torch::randn({hand.num_surface_points(), 3}, torch::kFloat64);
  torch::Tensor p = poses.clone().requires_grad_(true);
  (hand.SurfacePoints(p) * g.unsqueeze(0)).sum().backward();
  const torch::Tensor autograd = p.grad();
  auto ga = g.accessor<double, 2>();
  for (int b = 0; b < 6; ++b) {
    const auto pose = Row(poses, b);
    const auto points = hand.SurfacePointsEigen(pose.data());
    std::array<Eigen::Vector3d, kNumLinks> force, moment;
    force.fill(Eigen::Vector3d::Zero());
    moment.fill(Eigen::Vector3d::Zero());
    for (int i = 0; i < hand.num_surface_points(); ++i) {
      const Eigen::Vector3d gi(ga[i][0], ga[i][1], ga[i][2]);
      force[hand.surface_point_links()[i]] += gi;
      moment[hand.surface_point_links()[i]] += points[i].cross(gi);
    }
    const auto grad = hand.PoseGradientFromLinkWrenchesEigen(pose.data(), force, moment);
    for (int k = 0; k < kPoseDim; ++k) {
      EXPECT_NEAR(grad[k], autograd[b][k].item<double>(), 1e-9) << b << " " << k;
    }
  }
}

TEST(ShadowHandTorchTest, SurfacePointsMatchEigenPathInFloat32) {
  const auto& hand = ShadowHandModel::Default();
  torch::Tensor poses = RandomPoses(8, 2, torch::kFloat32);
  const torch::Tensor points = hand.SurfacePoints(poses);
  ASSERT_EQ(points.scalar_type(), torch::kFloat32);
  ASSERT_EQ(points.sizes(), (std::vector<int64_t>{8, hand.num_surface_points(), 3}));
  for (int b = 0; b < 8; ++b) {
    const auto pose = Row(poses, b);
    const auto expected = hand.SurfacePointsEigen(pose.data());
    torch::Tensor got = points[b].to(torch::kFloat64).contiguous();
    auto a = got.accessor<double, 2>();
    for (int i = 0; i < hand.num_surface_points(); ++i) {
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[i][k], expected[i][k], 2e-6) << b << " " << i;
    }
  }
  const torch::Tensor links = hand.SurfacePointLinks();
  ASSERT_EQ(links.scalar_type(), torch::kInt64);
  ASSERT_EQ(links.size(0), hand.num_surface_points());
  for (int i = 0; i < hand.num_surface_points(); i += 37) {
    EXPECT_EQ(links[i].item<int64_t>(), hand.surface_point_links()[i]);
  }
  EXPECT_EQ(hand.SurfacePointsLocal().sizes(),
            (std::vector<int64_t>{hand.num_surface_points(), 3}));
}

TEST(ShadowHandTorchTest, ShapeSignedDistancesMatchThePlainPath) {
  const auto& hand = ShadowHandModel::Default();
  torch::Tensor poses = RandomPoses(4, 5, torch::kFloat64);
  torch::manual_seed(3);
  // Points around the hand: its own surface points pushed in and out along random offsets.
  const torch::Tensor points = hand.SurfacePoints(poses).slice(1, 0, 400, 7) +
                               0.01 * torch::randn({4, (400 + 6) / 7, 3}, torch::kFloat64);
  const torch::Tensor frames = hand.LinkTransforms(poses);
  const torch::Tensor sd = hand.ShapeSignedDistances(frames, points);
  const auto& shapes = hand.CollisionShapes();
  ASSERT_EQ(sd.sizes(),
            (std::vector<int64_t>{4, points.size(1), static_cast<int64_t>(shapes.size())}));
  int inside = 0;
  for (int b = 0; b < 4; ++b) {
    const auto pose = Row(poses, b);
    const auto links = hand.LinkTransformsEigen(pose.data());
    for (int64_t i = 0; i < points.size(1); ++i) {
      const Eigen::Vector3d p(points[b][i][0].item<double>(), points[b][i][1].item<double>(),
                              points[b][i][2].item<double>());
      for (size_t k = 0; k < shapes.size(); ++k) {
        const double expected =
            SignedDistanceToShape(shapes[k], links[shapes[k].link].inverse() * p);
        EXPECT_NEAR(sd[b][i][k].item<double>(), expected, 1e-8) << b << " " << i << " " << k;
        inside += expected < 0;
      }
    }
  }
  EXPECT_GT(inside, 0);  // the check covered points inside shapes too
}

// Central differences of sum(W * SurfacePoints(pose)) in float64 against autograd.
void CheckGradient(const torch::Tensor& pose0) {
  const auto& hand = ShadowHandModel::Default();
  torch::manual_seed(0);
  const torch::Tensor w = torch::randn({1, hand.num_surface_points(), 3}, torch::kFloat64);
  torch::Tensor pose = pose0.clone().requires_grad_(true);
  const torch::Tensor loss = (hand.SurfacePoints(pose) * w).sum();
  loss.backward();
  const torch::Tensor grad = pose.grad();
  const double h = 1e-6;
  for (int i = 0; i < kPoseDim; ++i) {
    torch::NoGradGuard no_grad;
    torch::Tensor plus = pose0.clone(), minus = pose0.clone();
    plus[0][i] += h;
    minus[0][i] -= h;
    const double fd = ((hand.SurfacePoints(plus) * w).sum().item<double>() -
                       (hand.SurfacePoints(minus) * w).sum().item<double>()) /
                      (2 * h);
    EXPECT_NEAR(grad[0][i].item<double>(), fd, 1e-6 * std::max(1.0, std::abs(fd))) << "dim " << i;
  }
}

TEST(ShadowHandTorchTest, GradientsMatchFiniteDifferences) {
  CheckGradient(RandomPoses(1, 3));
  // Zero rotation: the Rodrigues series branch must still give the right gradient.
  torch::Tensor zero_rot = RandomPoses(1, 4);
  zero_rot.slice(1, 3, 6).zero_();
  CheckGradient(zero_rot);
}

TEST(ShadowHandTorchTest, GradientFlowsThroughLinkTransforms) {
  const auto& hand = ShadowHandModel::Default();
  torch::Tensor pose = RandomPoses(4, 5).requires_grad_(true);
  hand.LinkTransforms(pose).sum().backward();
  EXPECT_TRUE(pose.grad().defined());
  EXPECT_TRUE(torch::isfinite(pose.grad()).all().item<bool>());
  // Translation gradient of sum over 17 frames: each frame's [0..2, 3] entries count once.
  EXPECT_NEAR(pose.grad()[0][0].item<double>(), kNumLinks, 1e-9);
}

TEST(ShadowHandTorchTest, ClampAndViolation) {
  const auto& hand = ShadowHandModel::Default();
  torch::Tensor pose = torch::zeros({2, kPoseDim}, torch::kFloat64);
  pose[0][kJointOffset + 1] = 2.0;    // 0.429 above
  pose[0][kJointOffset + 17] = -1.5;  // 0.453 below
  pose[1][kJointOffset + 2] = 1.0;    // inside
  pose[1][0] = 3.0;
  const torch::Tensor clamped = hand.ClampJoints(pose);
  EXPECT_DOUBLE_EQ(clamped[0][kJointOffset + 1].item<double>(), 1.571);
  EXPECT_DOUBLE_EQ(clamped[0][kJointOffset + 17].item<double>(), -1.047);
  EXPECT_DOUBLE_EQ(clamped[1][kJointOffset + 2].item<double>(), 1.0);
  EXPECT_DOUBLE_EQ(clamped[1][0].item<double>(), 3.0);
  const torch::Tensor v = hand.JointLimitViolation(pose);
  ASSERT_EQ(v.sizes(), (std::vector<int64_t>{2}));
  EXPECT_NEAR(v[0].item<double>(), (2.0 - 1.571) + (1.5 - 1.047), 1e-12);
  EXPECT_NEAR(v[1].item<double>(), 0.0, 1e-12);
  EXPECT_NEAR(hand.JointLimitViolation(clamped).sum().item<double>(), 0.0, 1e-12);
}

TEST(ShadowHandTorchTest, NormalisationMatchesPlainPathAndInverts) {
  const torch::Tensor poses = RandomPoses(5, 6);
  const torch::Tensor n = NormalizePose(poses);
  for (int b = 0; b < 5; ++b) {
    const auto p = Row(poses, b);
    std::array<double, kPoseDim> expected;
    NormalizePose(p.data(), expected.data());
    for (int i = 0; i < kPoseDim; ++i) EXPECT_NEAR(n[b][i].item<double>(), expected[i], 1e-12);
  }
  EXPECT_TRUE(torch::allclose(DenormalizePose(n), poses, 1e-12, 1e-12));
  EXPECT_LE(n.slice(1, kJointOffset, kPoseDim).abs().max().item<double>(), 1.0 + 1e-12);
}

TEST(ShadowHandTorchTest, RejectsWrongShapes) {
  const auto& hand = ShadowHandModel::Default();
  EXPECT_THROW(hand.LinkTransforms(torch::zeros({3, 27})), c10::Error);
  EXPECT_THROW(hand.SurfacePoints(torch::zeros({28})), c10::Error);
  EXPECT_THROW(hand.SurfacePoints(torch::zeros({2, 28}, torch::kInt64)), c10::Error);
}

}  // namespace
}  // namespace negrasp::hand
