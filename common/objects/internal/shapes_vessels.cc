#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "common/geometry/primitives.h"
#include "common/objects/internal/builders.h"
#include "common/objects/internal/shape_helpers.h"
#include "common/objects/internal/sweep.h"

namespace negrasp::objects::internal {

namespace {

using geometry::TriangleMesh;
using RadiusFn = std::function<double(double)>;

double Slope(const RadiusFn& radius, double z) {
  const double e = 1e-5;
  return (radius(z + e) - radius(z - e)) / (2 * e);
}

// Outward normal (r, z) of the surface of revolution r = radius(z), unit length.
V2 WallNormal(const RadiusFn& radius, double z) { return V2(1.0, -Slope(radius, z)).normalized(); }

// Heights from 0 to h, denser near the bottom where vessel profiles curve most.
std::vector<double> Heights(double z0, double z1, int n) {
  std::vector<double> out;
  for (int i = 0; i <= n; ++i) {
    const double s = 1.0 - std::cos(0.5 * kPi * i / n);
    out.push_back(z0 + (z1 - z0) * (0.5 * s + 0.5 * static_cast<double>(i) / n));
  }
  return out;
}

// Profile of a solid of revolution with outer radius radius(z), z in [0, height], a chamfer of
// `chamfer` at the bottom edge and a flat top.
std::vector<V2> SolidProfile(const RadiusFn& radius, double height, double chamfer, int n) {
  std::vector<V2> p;
  p.emplace_back(0.0, 0.0);
  if (chamfer > 0.0) p.emplace_back(radius(0.0) - chamfer, 0.0);
  for (double z : Heights(chamfer, height, n)) p.emplace_back(radius(z), z);
  p.emplace_back(0.0, height);
  return p;
}

// Profile of an open-topped vessel: outer wall radius(z) for z in [0, height], wall thickness
// `wall` (normal to the wall), floor thickness `floor`, bottom chamfer `chamfer`. Goes up the
// outside, across the rim, down the inside and ends on the axis at the floor, so the revolved
// shell is closed and the material sits on the left of the profile.
std::vector<V2> HollowProfile(const RadiusFn& radius, double height, double wall, double floor,
                              double chamfer, int n) {
  std::vector<V2> p;
  p.emplace_back(0.0, 0.0);
  if (radius(0.0) - chamfer > 1e-6) p.emplace_back(radius(0.0) - chamfer, 0.0);
  for (double z : Heights(chamfer, height, n)) {
    if (radius(z) > 1e-6) p.emplace_back(radius(z), z);
  }
  auto inner = [&](double z) {
    const double horizontal =
        std::min(3.0 * wall, wall * std::sqrt(1.0 + std::pow(Slope(radius, z), 2)));
    return std::max(radius(z) - horizontal, 0.2 * radius(z));
  };
  const std::vector<double> hs = Heights(floor, height, n);
  for (auto it = hs.rbegin(); it != hs.rend(); ++it) p.emplace_back(inner(*it), *it);
  p.emplace_back(0.0, floor);
  return p;
}

// A point `depth` inside the wall r = radius(z) on the +x side, and the wall's outward normal
// there, in the xz-plane.
std::pair<V3, V3> WallAnchor(const RadiusFn& radius, double z, double depth) {
  const V2 n = WallNormal(radius, z);
  const V2 p = V2(radius(z), z) - depth * n;
  return {V3(p.x(), 0.0, p.y()), V3(n.x(), 0.0, n.y())};
}

// D-shaped handle on the +x side of a body of revolution r = radius(z): leaves the wall along
// its normal at z_lo (from `depth` inside it), runs out to `reach` beyond the wall, up, and back
// into the wall at z_hi. Section semi-axes: x = in the path plane, y = across it.
TriangleMesh WallHandle(const RadiusFn& radius, double depth, double z_lo, double z_hi,
                        double reach, const V2& section, double exponent) {
  const auto [p0, n0] = WallAnchor(radius, z_lo, depth);
  const auto [p3, n3] = WallAnchor(radius, z_hi, depth);
  const double xo = std::max(radius(z_lo), radius(z_hi)) + reach;
  const double rc = std::min(0.45 * (z_hi - z_lo), 0.6 * reach);
  const V3 q1(xo, 0.0, z_lo + rc), q2(xo, 0.0, z_hi - rc);
  const V3 up = V3::UnitZ();
  std::vector<V3> path =
      CubicBezier(p0, p0 + n0 * 0.55 * (xo - p0.x()), q1 - up * 0.55 * rc, q1, 16);
  AppendPath(&path, Segment(q1, q2, 6));
  AppendPath(&path, CubicBezier(q2, q2 + up * 0.55 * rc, p3 + n3 * 0.55 * (xo - p3.x()), p3, 16));
  SweepOptions opt;
  opt.exponent = exponent;
  return MakeSweep(path, {section}, V3::UnitY(), opt);
}

// Spout leaving a body on the -x side: starts at `start` (inside the body), ends at `tip`
// pointing along `tip_dir`, radius tapering r0 -> r1.
TriangleMesh Spout(const V3& start, const V3& tip, const V3& tip_dir, double r0, double r1,
                   double squash) {
  const double len = (tip - start).norm();
  std::vector<V3> path = CubicBezier(start, start + V3(-0.35 * len, 0.0, 0.05 * len),
                                     tip - tip_dir.normalized() * 0.35 * len, tip, 20);
  const auto sections =
      RampSections(V2(r0, r0 * squash), V2(r1, r1 * squash), static_cast<int>(path.size()));
  SweepOptions opt;
  opt.segments = 20;
  return MakeSweep(path, sections, V3::UnitY(), opt);
}

// Radius of a body that widens from `bottom` to `widest` at z_max and narrows to `top` at h.
RadiusFn BulgeRadius(double bottom, double widest, double top, double z_max, double h) {
  return [=](double z) {
    if (z <= z_max)
      return bottom + (widest - bottom) * std::sin(0.5 * kPi * std::clamp(z / z_max, 0.0, 1.0));
    const double s = std::clamp((z - z_max) / (h - z_max), 0.0, 1.0);
    return top + (widest - top) * std::cos(0.5 * kPi * s);
  };
}

// Radius of a bottle: straight body to z_shoulder, cosine shoulder to the neck at z_neck.
RadiusFn BottleRadius(double body, double neck, double z_shoulder, double z_neck) {
  return [=](double z) {
    if (z <= z_shoulder) return body;
    if (z >= z_neck) return neck;
    const double s = (z - z_shoulder) / (z_neck - z_shoulder);
    return neck + (body - neck) * 0.5 * (1.0 + std::cos(kPi * s));
  };
}

}  // namespace

// Vessels and containers (upright along +z).

void BuildMug(ShapeRng& rng, Assembly* a) {
  const double r0 = rng.Uniform("body_radius_m", 0.036, 0.044);  // bottom outer radius
  const double taper = rng.Uniform(1.0, 1.12);                   // top radius / bottom radius
  const double h = rng.Uniform("height_m", 0.085, 0.11);
  const double wall = rng.Uniform(0.003, 0.0045);
  const double floor = rng.Uniform(0.006, 0.009);
  // Two styles: straight or tapered walls, or a barrel bulging 5-12 % at mid-height.
  const bool barrel = rng.Bernoulli(0.3);
  const double bulge = barrel ? rng.Uniform(0.05, 0.12) : 0.0;
  const RadiusFn radius = [=](double z) {
    if (barrel) return r0 * (1.0 + bulge * std::sin(kPi * std::clamp(z / h, 0.0, 1.0)));
    return r0 * (1.0 + (taper - 1.0) * z / h);
  };
  a->Add("mug_body", Rev(HollowProfile(radius, h, wall, floor, 0.003, 20), kSegLarge));

  const double z_lo = h * rng.Uniform(0.15, 0.25), z_hi = h * rng.Uniform(0.72, 0.85);
  // Width across the handle stays below sqrt(r * wall) so the flat end disc stays in the wall.
  const V2 section(rng.Uniform(0.004, 0.0055),
                   std::min(rng.Uniform(0.006, 0.009), 0.95 * std::sqrt(r0 * wall)));
  a->Add("mug_handle",
         WallHandle(radius, 0.5 * wall, z_lo, z_hi, rng.Uniform(0.022, 0.032), section, 2.4));
}

void BuildCup(ShapeRng& rng, Assembly* a) {
  const double r0 = rng.Uniform(0.027, 0.035), r1 = r0 * rng.Uniform(1.05, 1.3);
  const double h = rng.Uniform(0.085, 0.13);
  const double wall = rng.Uniform(0.0025, 0.004), floor = rng.Uniform(0.004, 0.007);
  const RadiusFn radius = [=](double z) { return r0 + (r1 - r0) * z / h; };
  a->Add("cup_body", Rev(HollowProfile(radius, h, wall, floor, 0.002, 20), kSegLarge));
}

void BuildBowl(ShapeRng& rng, Assembly* a) {
  const double rim = rng.Uniform(0.065, 0.09), h = rng.Uniform(0.045, 0.075);
  const double foot = rim * rng.Uniform(0.4, 0.55);
  const double wall = rng.Uniform(0.003, 0.005), floor = rng.Uniform(0.005, 0.008);
  // Quadratic flare: steep near the foot, vertical at the rim.
  const RadiusFn radius = [=](double z) {
    const double s = std::clamp(z / h, 0.0, 1.0);
    return foot + (rim - foot) * (1.0 - (1.0 - s) * (1.0 - s));
  };
  a->Add("bowl_body", Rev(HollowProfile(radius, h, wall, floor, 0.002, 24), kSegLarge));
}

void BuildFryingPan(ShapeRng& rng, Assembly* a) {
  const double rim = rng.Uniform(0.11, 0.14), base = rim * rng.Uniform(0.8, 0.88);
  const double h = rng.Uniform(0.04, 0.055);
  const double wall = rng.Uniform(0.004, 0.0055), floor = rng.Uniform(0.004, 0.006);
  const RadiusFn radius = [=](double z) { return base + (rim - base) * z / h; };
  a->Add("pan_body", Rev(HollowProfile(radius, h, wall, floor, 0.006, 16), 64));

  // Handle: leaves the wall along its normal (the end disc lies inside the wall), bends up to an
  // elevation of 8-18 degrees and thickens towards the grip.
  const double z0 = h * rng.Uniform(0.55, 0.72);
  const auto [p0, n0] = WallAnchor(radius, z0, 0.5 * wall);
  const double len = rng.Uniform(0.17, 0.22),
               elev = rng.Uniform("handle_elevation_deg", 8.0, 18.0) * kDeg;
  const V3 dir(std::cos(elev), 0.0, std::sin(elev));
  const V3 end = p0 + V3(0.02, 0.0, 0.0) + dir * len;
  const std::vector<V3> path = CubicBezier(p0, p0 + n0 * 0.03, end - dir * 0.5 * len, end, 30);
  const V2 root(0.0035, 0.009), grip(rng.Uniform(0.008, 0.011), rng.Uniform(0.012, 0.016));
  std::vector<V2> sections;
  for (size_t i = 0; i < path.size(); ++i) {
    const double s = static_cast<double>(i) / (path.size() - 1);
    sections.push_back(root + (grip - root) * Smoothstep(s / 0.35));
  }
  SweepOptions opt;
  opt.exponent = 2.6;
  a->Add("pan_handle", MakeSweep(path, sections, V3::UnitY(), opt));
}

void BuildTeapot(ShapeRng& rng, Assembly* a) {
  const double widest = rng.Uniform(0.065, 0.085), h = rng.Uniform(0.095, 0.125);
  const double bottom = widest * rng.Uniform(0.6, 0.72), top = widest * rng.Uniform(0.45, 0.58);
  const double z_max = h * rng.Uniform(0.38, 0.5);
  const RadiusFn radius = BulgeRadius(bottom, widest, top, z_max, h);
  a->Add("teapot_body", Rev(SolidProfile(radius, h, 0.004, 28), kSegLarge));

  // Lid: a low dome over the opening with a knob.
  const double lid_r = top * 1.04, dome = rng.Uniform(0.012, 0.02);
  std::vector<V2> lid = {{0.0, h - 0.006}, {lid_r, h - 0.006}, {lid_r, h + 0.003}};
  for (int i = 1; i <= 8; ++i) {
    const double phi = 0.5 * kPi * i / 8;
    lid.emplace_back(i == 8 ? 0.0 : lid_r * std::cos(phi), h + 0.003 + dome * std::sin(phi));
  }
  a->Add("teapot_lid", Rev(lid, kSegLarge));
  const double knob = rng.Uniform(0.007, 0.011);
  a->Add("teapot_lid", geometry::MakeEllipsoid(Eigen::Vector3f(knob, knob, 0.8f * knob), 10,
                                               kSegSmall, Tr(0, 0, h + 0.003 + dome + 0.5 * knob)));

  // Spout on -x: from deep inside the body, out and up to a tip near the rim height.
  const double zs = h * rng.Uniform(0.25, 0.4);
  const double reach = rng.Uniform("spout_reach_m", 0.045, 0.07);
  const V3 start(-(radius(zs) - 0.02), 0.0, zs);
  const V3 tip(-(widest + reach), 0.0, h * rng.Uniform(0.85, 1.02));
  a->Add("teapot_spout", Spout(start, tip, V3(-0.55, 0.0, 0.85), rng.Uniform(0.011, 0.015),
                               rng.Uniform(0.005, 0.007), 1.0));

  // Handle on +x.
  const V2 section(rng.Uniform(0.005, 0.007), rng.Uniform(0.007, 0.01));
  a->Add("teapot_handle",
         WallHandle(radius, 0.008, h * rng.Uniform(0.2, 0.3), h * rng.Uniform(0.75, 0.88),
                    rng.Uniform(0.03, 0.045), section, 2.4));
}

void BuildKettle(ShapeRng& rng, Assembly* a) {
  // Two styles: an electric jug kettle with a tall side handle, or a squat stovetop kettle with
  // an arched handle over the lid.
  const bool stovetop = rng.Bernoulli(0.35);
  const double rb = stovetop ? rng.Uniform(0.085, 0.1) : rng.Uniform(0.075, 0.09);
  const double rt = rb * (stovetop ? rng.Uniform(0.6, 0.75) : rng.Uniform(0.75, 0.92));
  const double h = stovetop ? rng.Uniform(0.12, 0.17) : rng.Uniform(0.17, 0.23);
  const double shoulder = 0.014;
  // Straight taper, then a rounded shoulder into the flat top.
  const RadiusFn radius = [=](double z) {
    const double zs = h - shoulder;
    if (z <= zs) return rb + (rt - rb) * z / zs;
    const double s = std::clamp((z - zs) / shoulder, 0.0, 1.0);
    return rt - shoulder + shoulder * std::sqrt(std::max(0.0, 1.0 - s * s));
  };
  a->Add("kettle_body", Rev(SolidProfile(radius, h, 0.006, 28), kSegLarge));

  const double top_r = rt - shoulder;  // radius of the flat top
  const double lid_r = top_r * (stovetop ? rng.Uniform(0.5, 0.6) : rng.Uniform(0.6, 0.8));
  a->Add("kettle_lid", Rev({{0.0, h - 0.005},
                            {lid_r, h - 0.005},
                            {lid_r, h + 0.006},
                            {0.8 * lid_r, h + 0.011},
                            {0.0, h + 0.011}},
                           kSegLarge));
  a->Add("kettle_lid", geometry::MakeEllipsoid(Eigen::Vector3f(0.014f, 0.009f, 0.009f), 10,
                                               kSegSmall, Tr(0, 0, h + 0.015)));

  const double zs = h * rng.Uniform(0.62, 0.74), len = rng.Uniform("spout_length_m", 0.035, 0.05);
  const V3 start(-(radius(zs) - 0.012), 0.0, zs);
  const V3 tip(-(radius(zs) + len), 0.0, zs + 0.55 * len);
  const double r0 = rng.Uniform(0.012, 0.016);
  a->Add("kettle_spout", Spout(start, tip, V3(-0.8, 0.0, 0.6), r0, 0.6 * r0, 1.25));

  if (stovetop) {
    // Arch across the top in the yz-plane (clear of the spout), its feet sunk into the body.
    const double foot = top_r - 0.012, rise = rng.Uniform(0.06, 0.085);
    const V3 p0(0.0, -foot, h - 0.01), p3(0.0, foot, h - 0.01), up(0.0, 0.0, 1.3 * rise);
    SweepOptions opt;
    opt.exponent = 2.6;
    a->Add("kettle_handle",
           MakeSweep(CubicBezier(p0, p0 + up, p3 + up, p3, 30),
                     {V2(rng.Uniform(0.007, 0.009), rng.Uniform(0.01, 0.014))}, V3::UnitX(), opt));
    return;
  }
  const V2 section(rng.Uniform(0.008, 0.011), rng.Uniform(0.011, 0.015));
  a->Add("kettle_handle", WallHandle(radius, 0.01, h * rng.Uniform(0.25, 0.35), h - 0.025,
                                     rng.Uniform(0.035, 0.05), section, 2.8));
}

void BuildBottle(ShapeRng& rng, Assembly* a) {
  const double r = rng.Uniform(0.03, 0.04), h = rng.Uniform(0.17, 0.24);
  const double neck = rng.Uniform(0.012, 0.015);
  const double zs = h * rng.Uniform("shoulder_height_frac", 0.6, 0.72),
               zn = h * rng.Uniform(0.82, 0.88);
  a->Add("bottle_body", Rev(SolidProfile(BottleRadius(r, neck, zs, zn), h, 0.004, 36), kSegLarge));
  const double cap_r = neck + rng.Uniform(0.0015, 0.003), cap_h = rng.Uniform(0.016, 0.024);
  const double z0 = h - 0.7 * cap_h, z1 = h + 0.3 * cap_h;
  a->Add("bottle_cap",
         Rev({{0.0, z0}, {cap_r, z0}, {cap_r, z1 - 0.0015}, {cap_r - 0.0015, z1}, {0.0, z1}},
             kSegLarge));
}

void BuildLotionPump(ShapeRng& rng, Assembly* a) {
  const double r = rng.Uniform(0.028, 0.04), h = rng.Uniform(0.12, 0.17);
  const double neck = rng.Uniform(0.011, 0.014);
  const double zs = h * rng.Uniform(0.8, 0.87), zn = h * rng.Uniform(0.92, 0.95);
  a->Add("lotion_body", Rev(SolidProfile(BottleRadius(r, neck, zs, zn), h, 0.004, 36), kSegLarge));

  const double collar_r = neck + rng.Uniform(0.002, 0.0035), collar_h = rng.Uniform(0.01, 0.016);
  a->Add(
      "lotion_pump",
      Rev({{0.0, h - 0.006}, {collar_r, h - 0.006}, {collar_r, h + collar_h}, {0.0, h + collar_h}},
          kSegLarge));
  const double stem_r = rng.Uniform(0.0035, 0.005),
               stem_len = rng.Uniform("stem_length_m", 0.02, 0.035);
  const double z_top = h + collar_h + stem_len;
  a->Add("lotion_pump", Rev({{0.0, h + collar_h - 0.002},
                             {stem_r, h + collar_h - 0.002},
                             {stem_r, z_top},
                             {0.0, z_top}},
                            kSegSmall));
  const double head_r = rng.Uniform(0.011, 0.015), head_h = rng.Uniform(0.012, 0.018);
  const double zh0 = z_top - 0.002, zh1 = zh0 + head_h;
  a->Add("lotion_pump",
         Rev({{0.0, zh0}, {head_r, zh0}, {head_r, zh1 - 0.003}, {head_r - 0.003, zh1}, {0.0, zh1}},
             kSegLarge));
  // Nozzle: a short tube out along +x from the head, bending slightly down.
  const double zn0 = zh0 + 0.55 * head_h, len = rng.Uniform(0.025, 0.04);
  const V3 p0(0.0, 0.0, zn0), p3(head_r + len, 0.0, zn0 - 0.004);
  const double nr = rng.Uniform(0.003, 0.004);
  SweepOptions opt;
  a->Add("lotion_pump", MakeSweep(CubicBezier(p0, p0 + V3(0.5 * (head_r + len), 0, 0),
                                              p3 - V3(0.3 * len, 0, -0.002), p3, 12),
                                  {V2(nr, nr)}, V3::UnitY(), opt));
}

void BuildSprayBottle(ShapeRng& rng, Assembly* a) {
  const double r = rng.Uniform(0.033, 0.045), h = rng.Uniform(0.15, 0.2);
  const double neck = rng.Uniform(0.013, 0.016);
  const double trigger_len = rng.Uniform("trigger_length_m", 0.04, 0.055);
  // The shoulder sits below the hanging trigger.
  const double zn = h - trigger_len - rng.Uniform(0.008, 0.018);
  const double zs = zn - rng.Uniform(0.015, 0.025);
  a->Add("spray_body", Rev(SolidProfile(BottleRadius(r, neck, zs, zn), h, 0.004, 36), kSegLarge));

  // Spray head: screw collar, a block on top, and the tip on its front (+x).
  a->Add("spray_nozzle", Rev({{0.0, h - 0.015},
                              {neck + 0.0035, h - 0.015},
                              {neck + 0.0035, h + 0.004},
                              {0.0, h + 0.004}},
                             kSegLarge));
  const double front = rng.Uniform(0.03, 0.045), head_h = rng.Uniform(0.035, 0.05);
  const double half_w = rng.Uniform(0.013, 0.017), back = 0.016;
  a->Add("spray_nozzle", Box(V3(0.5 * (front - back), 0.0, h + 0.5 * head_h),
                             V3(0.5 * (front + back), half_w, 0.5 * head_h)));
  const double zt = h + 0.7 * head_h;
  a->Add("spray_nozzle", Rev({{0.0, front - 0.004},
                              {0.0055, front - 0.004},
                              {0.0055, front + 0.006},
                              {0.004, front + 0.009},
                              {0.0, front + 0.009}},
                             kSegSmall, Tr(0, 0, zt) * AlongX()));
  // Trigger: a lever hanging from the head's underside in front of the neck.
  const V3 p0(front - 0.010, 0.0, h + 0.006), p3(front - 0.002, 0.0, h - trigger_len);
  const std::vector<V3> path = CubicBezier(p0, V3(front + 0.004, 0, h - 0.01),
                                           V3(front + 0.006, 0, h - trigger_len + 0.012), p3, 20);
  SweepOptions opt;
  opt.exponent = 2.6;
  a->Add("spray_trigger",
         MakeSweep(path, {V2(rng.Uniform(0.0028, 0.0038), rng.Uniform(0.007, 0.009))}, V3::UnitY(),
                   opt));
}

void BuildWineGlass(ShapeRng& rng, Assembly* a) {
  const double base_r = rng.Uniform(0.03, 0.04), base_t = rng.Uniform(0.003, 0.005);
  const double stem_r = rng.Uniform(0.0032, 0.0045),
               stem_len = rng.Uniform("stem_length_m", 0.055, 0.09);
  a->Add("glass_base", Rev({{0.0, 0.0},
                            {base_r, 0.0},
                            {base_r, 0.5 * base_t},
                            {base_r - 0.003, base_t},
                            {stem_r + 0.006, base_t + 0.002},
                            {stem_r + 0.002, base_t + 0.006},
                            {0.0, base_t + 0.006}},
                           kSegLarge));
  const double z0 = base_t + stem_len;  // bottom of the bowl
  a->Add("glass_stem", Rev({{0.0, base_t + 0.003},
                            {stem_r, base_t + 0.003},
                            {stem_r, z0 + 0.004},
                            {0.0, z0 + 0.004}},
                           kSegSmall));
  const double widest = rng.Uniform(0.038, 0.045), bowl_h = rng.Uniform(0.075, 0.105);
  const double rim = widest * rng.Uniform(0.78, 0.95), z_max = bowl_h * rng.Uniform(0.38, 0.5);
  // Elliptic bottom up to the widest point, then closing in towards the rim.
  const RadiusFn radius = [=](double u) {
    if (u < z_max) {
      const double e = (u - z_max) / z_max;
      return widest * std::sqrt(std::max(0.0, 1.0 - e * e));
    }
    const double s = std::clamp((u - z_max) / (bowl_h - z_max), 0.0, 1.0);
    return widest + (rim - widest) * s * s;
  };
  const double wall = rng.Uniform(0.0015, 0.0022), floor = rng.Uniform(0.009, 0.014);
  a->Add("glass_bowl",
         Rev(HollowProfile(radius, bowl_h, wall, floor, 0.0, 28), kSegLarge, Tr(0, 0, z0)));
}

}  // namespace negrasp::objects::internal
