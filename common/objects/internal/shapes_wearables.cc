#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "common/geometry/primitives.h"
#include "common/objects/internal/builders.h"
#include "common/objects/internal/shape_helpers.h"
#include "common/objects/internal/sweep.h"

namespace negrasp::objects::internal {

// Wearables (facing +x, wearer's left on +y).

void BuildHeadphones(ShapeRng& rng, Assembly* a) {
  const double rc = rng.Uniform(0.035, 0.045), tc = rng.Uniform(0.025, 0.035);
  const double span = rng.Uniform(0.075, 0.09);  // cup centre distance from the midplane
  const std::vector<V2> cup = {{0.0, -0.5 * tc},        {rc - 0.006, -0.5 * tc},
                               {rc, -0.5 * tc + 0.006}, {rc, 0.5 * tc - 0.004},
                               {rc - 0.004, 0.5 * tc},  {0.0, 0.5 * tc}};
  a->Add("headphones_left_ear_cup", Rev(cup, kSegLarge, Tr(0, span, 0) * AlongY()));
  a->Add("headphones_right_ear_cup", Rev(cup, kSegLarge, Tr(0, -span, 0) * AlongY()));

  // Headband: a half-ellipse over the top whose ends sink into the cups.
  const double zb = rc * rng.Uniform(0.2, 0.45), rise = rng.Uniform("band_rise_m", 0.11, 0.14);
  std::vector<V3> band;
  for (int i = 0; i <= 40; ++i) {
    const double phi = kPi * i / 40;
    band.emplace_back(0.0, span * std::cos(phi), zb + rise * std::sin(phi));
  }
  SweepOptions opt;
  opt.exponent = 3.0;
  a->Add("headphones_headband",
         MakeSweep(band, {V2(rng.Uniform(0.003, 0.0045), rng.Uniform(0.01, 0.016))}, V3::UnitX(),
                   opt));
}

void BuildEyeglasses(ShapeRng& rng, Assembly* a) {
  const double ly = rng.Uniform("lens_half_width_m", 0.022, 0.028), lz = rng.Uniform(0.015, 0.021);
  const double gap = rng.Uniform(0.014, 0.02), ex = rng.Uniform(2.2, 3.2);
  const double ar = rng.Uniform(0.0016, 0.0024), br = rng.Uniform(0.0018, 0.0026);
  auto sp = [ex](double c) {
    const double m = std::pow(std::abs(c), 2.0 / ex);
    return c < 0 ? -m : m;
  };
  // Point of the rim (superellipse) of the lens centred at y = cy, parameter th.
  auto rim_point = [&](double cy, double th, double shrink) {
    return V3(0.0, cy + (ly - shrink) * sp(std::cos(th)), (lz - shrink) * sp(std::sin(th)));
  };
  const double left_cy = 0.5 * gap + ly, right_cy = -left_cy;
  for (double cy : {left_cy, right_cy}) {
    std::vector<V3> rim;
    std::vector<Eigen::Vector2f> lens;
    for (int i = 0; i < 48; ++i) {
      const double th = 2.0 * kPi * i / 48;
      rim.push_back(rim_point(cy, th, 0.0));
      const V3 q = rim_point(cy, th, 0.5 * ar);
      // AlongX maps local (x, y) to (z = -x, y): local x = -z.
      lens.emplace_back(static_cast<float>(-q.z()), static_cast<float>(q.y()));
    }
    double area2 = 0.0;
    for (size_t i = 0; i < lens.size(); ++i) {
      const auto& p = lens[i];
      const auto& q = lens[(i + 1) % lens.size()];
      area2 += p.x() * q.y() - q.x() * p.y();
    }
    if (area2 < 0.0) std::reverse(lens.begin(), lens.end());
    SweepOptions opt;
    opt.closed_loop = true;
    a->Add("glasses_frame", MakeSweep(rim, {V2(ar, br)}, V3::UnitX(), opt));
    a->Add("glasses_frame", geometry::MakeExtrudedPolygon(lens, 0.0016f, AlongX()));
  }
  // Bridge between the inner rims, arching up.
  const double th0 = 0.35;
  const V3 pr = rim_point(right_cy, th0, 0.0), pl = rim_point(left_cy, kPi - th0, 0.0);
  const double w = pl.y() - pr.y();
  SweepOptions opt;
  a->Add("glasses_frame", MakeSweep(CubicBezier(pr, pr + V3(0, 0.35 * w, 0.005),
                                                pl + V3(0, -0.35 * w, 0.005), pl, 12),
                                    {V2(0.8 * ar, 0.8 * br)}, V3::UnitX(), opt));
  // Temples: from the outer rim back along -x, splaying out a little, with an ear hook.
  const double len = rng.Uniform(0.13, 0.15), splay = rng.Uniform(0.002, 0.008);
  const double hook = rng.Uniform(0.02, 0.03), th1 = 0.45;
  const V2 temple_sec(0.75 * std::min(ar, br), 0.75 * std::max(ar, br));
  for (int side = 0; side < 2; ++side) {
    const double sy = side == 0 ? 1.0 : -1.0;  // left (+y) first
    const V3 p0 = side == 0 ? rim_point(left_cy, th1, 0.0) : rim_point(right_cy, kPi - th1, 0.0);
    const V3 q(-0.010, p0.y() + sy * 0.007, p0.z());
    const V3 r(-0.8 * len, q.y() + sy * splay, p0.z());
    const V3 e(-len, r.y(), p0.z() - hook);
    std::vector<V3> path = CubicBezier(p0, p0 + V3(0, sy * 0.005, 0), q + V3(0.006, 0, 0), q, 8);
    AppendPath(&path, Segment(q, r, 12));
    AppendPath(&path, CubicBezier(r, r + V3(-0.1 * len, 0, 0), e + V3(0.01, 0, 0.012), e, 10));
    a->Add(side == 0 ? "glasses_left_temple" : "glasses_right_temple",
           MakeSweep(path, {temple_sec}, V3::UnitZ(), opt));
  }
}

}  // namespace negrasp::objects::internal
