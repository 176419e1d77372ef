#include "common/convert/dexgraspnet.h"

#include <Eigen/Geometry>
#include <cmath>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::convert {
namespace {

// transforms3d's euler2mat(ai, aj, ak, "sxyz"), element by element, written independently of
// the converter's Eigen composition.
Eigen::Matrix3d Sxyz(double ai, double aj, double ak) {
  const double si = std::sin(ai), sj = std::sin(aj), sk = std::sin(ak);
  const double ci = std::cos(ai), cj = std::cos(aj), ck = std::cos(ak);
  const double cc = ci * ck, cs = ci * sk, sc = si * ck, ss = si * sk;
  Eigen::Matrix3d m;
  m << cj * ck, sj * sc - cs, sj * cc + ss,  //
      cj * sk, sj * ss + cc, sj * cs - sc,   //
      -sj, cj * si, cj * ci;
  return m;
}

Eigen::Matrix3d FromAxisAngle(const std::array<double, 3>& v) {
  const Eigen::Vector3d a(v[0], v[1], v[2]);
  if (a.norm() == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a.norm(), a.normalized()).toRotationMatrix();
}

TEST(DexGraspNetTest, EulerIsStaticXyz) {
  const std::array<double, 3> x = AxisAngleFromSxyzEuler(0.3, 0, 0);
  EXPECT_NEAR(x[0], 0.3, 1e-12);
  EXPECT_NEAR(x[1], 0.0, 1e-12);
  const std::array<double, 3> z = AxisAngleFromSxyzEuler(0, 0, M_PI / 2);
  EXPECT_NEAR(z[2], M_PI / 2, 1e-12);
  for (const auto& e :
       {std::array<double, 3>{0.2, -0.4, 1.1}, {1.2, 0.1, -2.9}, {-3.0, 1.5, 2.0}}) {
    EXPECT_TRUE(FromAxisAngle(AxisAngleFromSxyzEuler(e[0], e[1], e[2]))
                    .isApprox(Sxyz(e[0], e[1], e[2]), 1e-9));
  }
}

// A record written by hand in DexGraspNet's layout: every joint a distinct value, so a wrong
// name-to-index mapping shows.
std::string Record(const std::string& drop = "") {
  const char* joints[] = {"FFJ3", "FFJ2", "FFJ1", "FFJ0", "MFJ3", "MFJ2", "MFJ1", "MFJ0",
                          "RFJ3", "RFJ2", "RFJ1", "RFJ0", "LFJ4", "LFJ3", "LFJ2", "LFJ1",
                          "LFJ0", "THJ4", "THJ3", "THJ2", "THJ1", "THJ0"};
  std::string qpos = R"("WRJTx": 0.01, "WRJTy": -0.09, "WRJTz": 0.02, "WRJRx": 1.2, )"
                     R"("WRJRy": 0.1, "WRJRz": -2.9)";
  for (int j = 0; j < 22; ++j) {
    const std::string key = std::string("robot0:") + joints[j];
    if (key != drop) qpos += ", \"" + key + "\": " + std::to_string(0.01 * (j + 1));
  }
  return R"({"scale": 0.08, "qpos": {)" + qpos + "}}";
}

TEST(DexGraspNetTest, ConvertsAHandWrittenRecord) {
  absl::StatusOr<DexGraspNetGrasp> g = DexGraspNetGraspFromJson(Record());
  ASSERT_TRUE(g.ok()) << g.status();
  EXPECT_DOUBLE_EQ(g->object_scale, 0.08);
  EXPECT_DOUBLE_EQ(g->pose[0], 0.01);
  EXPECT_DOUBLE_EQ(g->pose[1], -0.09);
  EXPECT_DOUBLE_EQ(g->pose[2], 0.02);
  EXPECT_TRUE(
      FromAxisAngle({g->pose[3], g->pose[4], g->pose[5]}).isApprox(Sxyz(1.2, 0.1, -2.9), 1e-9));
  EXPECT_DOUBLE_EQ(g->pose[6], 0.01);       // FFJ3
  EXPECT_DOUBLE_EQ(g->pose[6 + 12], 0.13);  // LFJ4
  EXPECT_DOUBLE_EQ(g->pose[6 + 21], 0.22);  // THJ0
  v1::HandPose proto;
  PoseToProto(g->pose, &proto);
  EXPECT_EQ(proto.joints_size(), 22);
  EXPECT_FLOAT_EQ(proto.joints(17), 0.18f);  // THJ4
}

TEST(DexGraspNetTest, ListsAndErrorsNameTheRecord) {
  absl::StatusOr<std::vector<DexGraspNetGrasp>> two =
      ParseDexGraspNetJson("[" + Record() + ", " + Record() + "]");
  ASSERT_TRUE(two.ok()) << two.status();
  EXPECT_EQ(two->size(), 2u);
  const absl::Status missing =
      ParseDexGraspNetJson("[" + Record() + ", " + Record("robot0:THJ1") + "]").status();
  EXPECT_EQ(missing.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(missing.message(), "records[1].qpos.robot0:THJ1: missing");
  EXPECT_EQ(ParseDexGraspNetJson(R"({"scale": 0, "qpos": {}})").status().message(),
            "records[0].scale: must be > 0");
  EXPECT_EQ(ParseDexGraspNetJson("{not json").status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(DexGraspNetTest, ScalesTheMesh) {
  v1::Mesh mesh;
  for (float v : {0.5f, -1.0f, 0.25f}) mesh.add_vertices(v);
  ScaleMesh(0.08, &mesh);
  EXPECT_FLOAT_EQ(mesh.vertices(0), 0.04f);
  EXPECT_FLOAT_EQ(mesh.vertices(1), -0.08f);
}

}  // namespace
}  // namespace negrasp::convert
