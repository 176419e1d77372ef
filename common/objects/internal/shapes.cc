#include "common/objects/internal/shapes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/geometry/primitives.h"
#include "common/objects/internal/sweep.h"

// Sizes are metres and follow common household objects (OakInk's categories; a mug ~8 cm across
// and ~10 cm tall, a chef's knife ~25 cm, a hammer ~30 cm, a frying pan ~40-50 cm with its
// handle, a pen ~14 cm). Each range below is the spread drawn per instance.

namespace negrasp::objects::internal {

void Assembly::Add(std::string_view part_name, geometry::TriangleMesh shell) {
  const int label = ontology::PartIndex(spec_, part_name);
  if (label < 0) {
    if (status_.ok()) {
      status_ = absl::InternalError(absl::StrCat(
          "builder for '", spec_.name, "' used unknown part '", std::string(part_name), "'"));
    }
    return;
  }
  if (shell.triangles.empty()) {
    if (status_.ok()) {
      status_ = absl::InternalError(absl::StrCat(
          "builder for '", spec_.name, "' made an empty shell for '", std::string(part_name), "'"));
    }
    return;
  }
  shells_.push_back(std::move(shell));
  labels_.push_back(label);
}

double ShapeRng::Uniform(const char* setting, double lo, double hi) {
  SettingDraw draw{setting, 0.0, lo, hi, false};
  double from = lo, to = hi;
  if (held_out_ != nullptr) {
    for (const HeldOutSetting& h : *held_out_) {
      if (h.setting != setting) continue;
      from = h.lo;
      to = h.hi;
      draw.held_out = true;
    }
  }
  draw.value = rng_.Uniform(from, to);
  draws_.push_back(draw);
  return draw.value;
}

namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;
using geometry::TriangleMesh;
using RadiusFn = std::function<double(double)>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Segments around the axis: vessels get more, small parts fewer.
constexpr int kSegLarge = 48;
constexpr int kSegSmall = 24;

Eigen::Affine3f Tr(const V3& t) { return Eigen::Affine3f(Eigen::Translation3f(t.cast<float>())); }
Eigen::Affine3f Tr(double x, double y, double z) { return Tr(V3(x, y, z)); }
// Maps local +z onto +x (solids of revolution lying along x).
Eigen::Affine3f AlongX() {
  return Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(kPi / 2), Eigen::Vector3f::UnitY()));
}
// Maps local +z onto +y.
Eigen::Affine3f AlongY() {
  return Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(-kPi / 2), Eigen::Vector3f::UnitX()));
}
// Rotation about +z.
Eigen::Affine3f RotZ(double angle_rad) {
  return Eigen::Affine3f(
      Eigen::AngleAxisf(static_cast<float>(angle_rad), Eigen::Vector3f::UnitZ()));
}
// Maps local +y onto +z (extruded polygons drawn in (x, height) standing up in the xz-plane).
Eigen::Affine3f StandUp() {
  return Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(kPi / 2), Eigen::Vector3f::UnitX()));
}

TriangleMesh Rev(const std::vector<V2>& profile_rz, int segments,
                 const Eigen::Affine3f& transform = Eigen::Affine3f::Identity()) {
  return geometry::MakeRevolution(ToFloat(profile_rz), segments, transform);
}

TriangleMesh Box(const V3& centre, const V3& half_extents) {
  return geometry::MakeBox(half_extents.cast<float>(), Tr(centre));
}

double Smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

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

// ---------------------------------------------------------------------------------------------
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

// Radius of a body that widens from `bottom` to `widest` at z_max and narrows to `top` at h.
RadiusFn BulgeRadius(double bottom, double widest, double top, double z_max, double h) {
  return [=](double z) {
    if (z <= z_max)
      return bottom + (widest - bottom) * std::sin(0.5 * kPi * std::clamp(z / z_max, 0.0, 1.0));
    const double s = std::clamp((z - z_max) / (h - z_max), 0.0, 1.0);
    return top + (widest - top) * std::cos(0.5 * kPi * s);
  };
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

// Radius of a bottle: straight body to z_shoulder, cosine shoulder to the neck at z_neck.
RadiusFn BottleRadius(double body, double neck, double z_shoulder, double z_neck) {
  return [=](double z) {
    if (z <= z_shoulder) return body;
    if (z >= z_neck) return neck;
    const double s = (z - z_shoulder) / (z_neck - z_shoulder);
    return neck + (body - neck) * 0.5 * (1.0 + std::cos(kPi * s));
  };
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

// ---------------------------------------------------------------------------------------------
// Tools (long axis along +x, working end at +x).

void BuildKnife(ShapeRng& rng, Assembly* a) {
  const double handle_len = rng.Uniform(0.095, 0.125), blade_len = rng.Uniform(0.12, 0.2);
  const double hz = rng.Uniform(0.009, 0.012), hy = rng.Uniform(0.006, 0.009);
  std::vector<V3> path = Segment(V3(0, 0, 0), V3(handle_len, 0, 0), 12);
  std::vector<V2> sections;
  for (size_t i = 0; i < path.size(); ++i) {
    const double s = static_cast<double>(i) / (path.size() - 1);
    const double swell = 1.0 + 0.12 * std::sin(kPi * s);  // palm swell
    // In the sweep frame (hint z): N = y across, B = z up.
    sections.emplace_back(hy * swell, hz * swell);
  }
  SweepOptions opt;
  opt.exponent = 3.0;
  a->Add("knife_handle", MakeSweep(path, sections, V3::UnitZ(), opt));

  // Blade: a flat polygon in (x, height), spine on top, edge curving up to the tip; its heel
  // runs 12 mm into the handle (the tang).
  const double blade_h = rng.Uniform("blade_height_m", 0.022, 0.045),
               thick = rng.Uniform(0.0016, 0.0025);
  const double x0 = handle_len - 0.012, top = 0.6 * hz, low = top - blade_h;
  const double p = rng.Uniform(2.0, 3.5);
  std::vector<Eigen::Vector2f> poly;
  const int n = 24;
  for (int i = 0; i <= n; ++i) {  // cutting edge, heel to tip
    const double s = static_cast<double>(i) / n;
    poly.emplace_back(x0 + s * blade_len, low + 0.85 * blade_h * std::pow(s, p));
  }
  for (int i = n - 1; i >= 0; --i) {  // spine, tip back to heel
    const double s = static_cast<double>(i) / n;
    const double drop = s > 0.7 ? 0.15 * blade_h * std::pow((s - 0.7) / 0.3, 2) : 0.0;
    poly.emplace_back(x0 + s * blade_len, top - drop);
  }
  a->Add("knife_blade", geometry::MakeExtrudedPolygon(poly, thick, StandUp()));
}

void BuildHammer(ShapeRng& rng, Assembly* a) {
  const double len = rng.Uniform(0.26, 0.33);
  const double hz = rng.Uniform(0.012, 0.016), hy = rng.Uniform(0.009, 0.011);
  // The handle stops 3 mm inside the head so no end face is coplanar with the head's side.
  std::vector<V3> path = Segment(V3(0, 0, 0), V3(len - 0.003, 0, 0), 16);
  std::vector<V2> sections;
  for (size_t i = 0; i < path.size(); ++i) {
    const double s = static_cast<double>(i) / (path.size() - 1);
    const double k = 1.1 - 0.3 * s;  // thicker grip end, slimmer near the head
    sections.emplace_back(hy * k, hz * k);
  }
  SweepOptions opt;
  opt.exponent = 2.5;
  a->Add("hammer_handle", MakeSweep(path, sections, V3::UnitZ(), opt));

  // Head across the handle's end, along z: a round striking face above, a tapering claw below.
  const double hw = rng.Uniform(0.022, 0.03);            // head size along x
  const double head_half_y = rng.Uniform(0.010, 0.013);  // wider than the slim handle end
  const double xc = len - 0.5 * hw;
  const double face_r = rng.Uniform(0.0125, 0.016),
               face_len = rng.Uniform("face_length_m", 0.05, 0.065);
  a->Add("hammer_head", Rev({{0.0, -0.005},
                             {face_r, -0.005},
                             {face_r, face_len - 0.003},
                             {face_r - 0.003, face_len},
                             {0.0, face_len}},
                            kSegSmall * 2, Tr(xc, 0, 0)));
  const double claw = rng.Uniform("claw_length_m", 0.045, 0.06);
  std::vector<Eigen::Vector2f> wedge = {
      {static_cast<float>(xc - 0.5 * hw), 0.002f},
      {static_cast<float>(xc - 0.5 * hw), static_cast<float>(-0.3 * claw)},
      {static_cast<float>(xc - 0.2 * hw), static_cast<float>(-claw)},
      {static_cast<float>(xc + 0.15 * hw), static_cast<float>(-claw)},
      {static_cast<float>(xc + 0.5 * hw), static_cast<float>(-0.3 * claw)},
      {static_cast<float>(xc + 0.5 * hw), 0.002f}};
  // Extruded along y (StandUp maps local y to z), thickness across y.
  a->Add("hammer_head", geometry::MakeExtrudedPolygon(wedge, 2.0 * head_half_y, StandUp()));
}

void BuildScrewdriver(ShapeRng& rng, Assembly* a) {
  const double hl = rng.Uniform(0.08, 0.11), rh = rng.Uniform(0.012, 0.017);
  std::vector<V2> handle = {{0.0, 0.0}};
  for (int i = 1; i <= 6; ++i) {  // rounded butt
    const double phi = 0.5 * kPi * i / 6;
    handle.emplace_back(rh * std::sin(phi), 0.012 * (1.0 - std::cos(phi)));
  }
  handle.emplace_back(0.93 * rh, 0.5 * hl);
  handle.emplace_back(rh, hl - 0.02);
  handle.emplace_back(0.55 * rh, hl);
  handle.emplace_back(0.0, hl);
  a->Add("screwdriver_handle", Rev(handle, kSegLarge, AlongX()));

  const double rs = rng.Uniform(0.0025, 0.004), sl = rng.Uniform("shaft_length_m", 0.07, 0.15);
  const double end = hl + sl - 0.006;
  a->Add("screwdriver_shaft",
         Rev({{0.0, hl - 0.015}, {rs, hl - 0.015}, {rs, end}, {0.0, end}}, kSegSmall, AlongX()));
  // Flat tip: a thin plate, its root inside the shaft, flattened across y.
  const float w0 = static_cast<float>(0.9 * rs), w1 = static_cast<float>(0.55 * rs);
  const float xa = static_cast<float>(end - 0.012), xb = static_cast<float>(hl + sl);
  a->Add("screwdriver_shaft",
         geometry::MakeExtrudedPolygon({{xa, -w0}, {xb, -w1}, {xb, w1}, {xa, w0}},
                                       static_cast<float>(0.7 * rs), StandUp()));
}

void BuildFlashlight(ShapeRng& rng, Assembly* a) {
  const double rb = rng.Uniform(0.011, 0.016), lb = rng.Uniform(0.1, 0.16);
  a->Add("flashlight_body",
         Rev({{0.0, 0.0}, {rb - 0.002, 0.0}, {rb, 0.002}, {rb, lb}}, kSegLarge, AlongX()));
  // Switch button on top of the barrel.
  a->Add("flashlight_body", Box(V3(0.65 * lb, 0.0, rb), V3(0.006, 0.004, 0.0018)));
  const double rh = rb * rng.Uniform("head_radius_ratio", 1.3, 1.7), lh = rng.Uniform(0.03, 0.045);
  a->Add("flashlight_head", Rev({{0.0, lb - 0.004},
                                 {rb * 1.03, lb - 0.004},
                                 {rh, lb + 0.5 * lh},
                                 {rh, lb + lh},
                                 {rh - 0.0025, lb + lh},
                                 {0.85 * rh, lb + lh - 0.002},
                                 {0.0, lb + lh - 0.002}},
                                kSegLarge, AlongX()));
}

void BuildPen(ShapeRng& rng, Assembly* a) {
  const double rp = rng.Uniform("barrel_radius_m", 0.0038, 0.005), lp = rng.Uniform(0.12, 0.135);
  a->Add("pen_body", Rev({{0.0, 0.0},
                          {rp - 0.0008, 0.0},
                          {rp, 0.0015},
                          {rp, lp - 0.016},
                          {0.45 * rp, lp - 0.002},
                          {0.0007, lp},
                          {0.0, lp}},
                         kSegSmall, AlongX()));
  // Cap over the writing end, with a clip on its top.
  const double rc = rp + rng.Uniform(0.0006, 0.001), lc = rng.Uniform(0.045, 0.06);
  const double xs = lp - lc + 0.004, xe = lp + 0.004;
  a->Add("pen_cap", Rev({{0.0, xs}, {rc, xs}, {rc, xe - 0.003}, {rc - 0.002, xe}, {0.0, xe}},
                        kSegSmall, AlongX()));
  a->Add("pen_cap", Box(V3(xe - 0.003 - 0.4 * lc, 0.0, rc + 0.0012), V3(0.4 * lc, 0.0015, 0.0005)));
  a->Add("pen_cap", Box(V3(xe - 0.0055, 0.0, rc + 0.0003), V3(0.0025, 0.0015, 0.0012)));
}

void BuildToothbrush(ShapeRng& rng, Assembly* a) {
  const double hl = rng.Uniform(0.125, 0.145), bow = rng.Uniform(0.002, 0.006);
  const double wy = rng.Uniform(0.0055, 0.007), wz = rng.Uniform(0.0038, 0.0048);
  std::vector<V3> path;
  std::vector<V2> sections;
  const int n = 24;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    path.emplace_back(s * hl, 0.0, bow * std::sin(kPi * s));
    const double neck = Smoothstep((s - 0.55) / 0.35);  // narrows into the neck
    sections.emplace_back(wy * (1.0 - 0.55 * neck), wz * (1.0 - 0.45 * neck));
  }
  SweepOptions opt;
  opt.exponent = 2.5;
  a->Add("toothbrush_handle", MakeSweep(path, sections, V3::UnitZ(), opt));

  const double head_len = rng.Uniform("head_length_m", 0.022, 0.03),
               hy = rng.Uniform(0.005, 0.0065);
  const double hz = rng.Uniform(0.0022, 0.003);
  const double zc = path.back().z();
  opt.exponent = 4.0;
  a->Add("toothbrush_head", MakeSweep(Segment(V3(hl - 0.005, 0, zc), V3(hl + head_len, 0, zc), 4),
                                      {V2(hy, hz)}, V3::UnitZ(), opt));
  const double bristle_h = rng.Uniform(0.008, 0.011);
  a->Add("toothbrush_head",
         Box(V3(hl + 0.5 * head_len - 0.0015, 0.0, zc + hz + 0.5 * bristle_h - 0.0008),
             V3(0.5 * head_len - 0.002, hy - 0.0012, 0.5 * bristle_h)));
}

void BuildPowerDrill(ShapeRng& rng, Assembly* a) {
  const double lb = rng.Uniform(0.15, 0.2), rb = rng.Uniform(0.027, 0.034);
  std::vector<V2> body = {{0.0, 0.0}};
  for (int i = 1; i <= 8; ++i) {  // rounded back
    const double phi = 0.5 * kPi * i / 8;
    body.emplace_back(rb * std::sin(phi), 0.02 * (1.0 - std::cos(phi)));
  }
  body.emplace_back(rb, lb - 0.03);
  body.emplace_back(0.8 * rb, lb);
  a->Add("drill_body", Rev(body, kSegLarge, AlongX()));

  const double rc = rng.Uniform(0.012, 0.017), lc = rng.Uniform(0.035, 0.05);
  a->Add("drill_chuck", Rev({{0.0, lb - 0.004},
                             {rc, lb - 0.004},
                             {rc, lb + 0.6 * lc},
                             {0.75 * rc, lb + lc},
                             {0.0, lb + lc}},
                            kSegLarge, AlongX()));
  const double bit_r = rng.Uniform(0.002, 0.003), bit_len = rng.Uniform(0.03, 0.06);
  const double b0 = lb + lc - 0.003, b1 = lb + lc + bit_len;
  a->Add("drill_chuck",
         Rev({{0.0, b0}, {bit_r, b0}, {bit_r, b1 - 0.004}, {0.0, b1}}, kSegSmall, AlongX()));

  // Pistol grip down from the barrel, raked back, into the battery pack.
  const double xg = lb * rng.Uniform(0.3, 0.42),
               rake = rng.Uniform("grip_rake_deg", 10.0, 20.0) * kDeg;
  const double lg = rng.Uniform(0.09, 0.115);
  const V3 g0(xg, 0.0, 0.0), g1 = g0 + lg * V3(-std::sin(rake), 0.0, -std::cos(rake));
  SweepOptions opt;
  opt.exponent = 2.4;
  a->Add("drill_grip",
         MakeSweep(Segment(g0, g1, 10), {V2(rng.Uniform(0.017, 0.022), rng.Uniform(0.013, 0.017))},
                   V3::UnitY(), opt));
  const double bh = rng.Uniform(0.03, 0.045);
  a->Add("drill_battery",
         Box(V3(g1.x() + rng.Uniform(0.0, 0.015), 0.0, g1.z() + 0.008 - 0.5 * bh),
             V3(0.5 * rng.Uniform(0.08, 0.1), 0.5 * rng.Uniform(0.06, 0.075), 0.5 * bh)));
}

void BuildHairDryer(ShapeRng& rng, Assembly* a) {
  const double lb = rng.Uniform(0.12, 0.16), r = rng.Uniform(0.035, 0.045);
  const double back = r * rng.Uniform(0.4, 0.7);
  std::vector<V2> body = {{0.0, 0.0}};
  for (int i = 1; i <= 10; ++i) {  // domed back
    const double phi = 0.5 * kPi * i / 10;
    body.emplace_back(r * std::sin(phi), back * (1.0 - std::cos(phi)));
  }
  body.emplace_back(r, lb);
  a->Add("dryer_body", Rev(body, kSegLarge, AlongX()));

  const double ln = rng.Uniform(0.04, 0.065), rn = r * rng.Uniform(0.45, 0.65);
  a->Add("dryer_nozzle",
         Rev({{0.0, lb - 0.005}, {0.9 * r, lb - 0.005}, {rn, lb + ln}, {0.0, lb + ln}}, kSegLarge,
             AlongX()));

  const double xh = lb * rng.Uniform(0.3, 0.45),
               rake = rng.Uniform("handle_rake_deg", 5.0, 20.0) * kDeg;
  const double lh = rng.Uniform(0.1, 0.13);
  const V3 h0(xh, 0.0, 0.0), h1 = h0 + lh * V3(-std::sin(rake), 0.0, -std::cos(rake));
  const std::vector<V3> path = Segment(h0, h1, 12);
  const V2 sec(rng.Uniform(0.014, 0.018), rng.Uniform(0.012, 0.015));
  SweepOptions opt;
  opt.exponent = 2.4;
  a->Add("dryer_handle",
         MakeSweep(path, RampSections(sec, 0.9 * sec, static_cast<int>(path.size())), V3::UnitY(),
                   opt));
}

void BuildScissors(ShapeRng& rng, Assembly* a) {
  const double lb = rng.Uniform("blade_length_m", 0.075, 0.11),
               wb = rng.Uniform("blade_width_m", 0.012, 0.017);
  const double t = rng.Uniform(0.0018, 0.0028), open = rng.Uniform(2.0, 8.0) * kDeg;
  const double xb = -0.016;
  // Blade outline (piece A, before rotation): slanted cutting edge below, curved spine above.
  std::vector<Eigen::Vector2f> blade;
  const int n = 16;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    blade.emplace_back(xb + s * (lb - xb), -0.5 * wb + 0.3 * wb * s);
  }
  for (int i = n - 1; i >= 0; --i) {
    const double s = static_cast<double>(i) / n;
    blade.emplace_back(xb + s * (lb - xb), 0.5 * wb - 0.7 * wb * std::pow(s, 1.8));
  }
  blade.emplace_back(xb - 0.004, 0.25 * wb);
  blade.emplace_back(xb - 0.004, -0.25 * wb);
  std::vector<Eigen::Vector2f> mirrored;
  for (auto it = blade.rbegin(); it != blade.rend(); ++it) mirrored.emplace_back(it->x(), -it->y());

  // The blades are stacked in z and overlap by 0.1 t, so they fuse at the pivot.
  const double za = 0.45 * t, zb = -0.45 * t;
  a->Add("scissors_blades", geometry::MakeExtrudedPolygon(blade, static_cast<float>(1.1 * t),
                                                          Tr(0, 0, za) * RotZ(open)));
  a->Add("scissors_blades", geometry::MakeExtrudedPolygon(mirrored, static_cast<float>(1.1 * t),
                                                          Tr(0, 0, zb) * RotZ(-open)));
  a->Add("scissors_blades",
         geometry::MakeCylinder(0.0032f, static_cast<float>(2.6 * t), kSegSmall));

  // Finger loops, each joined to its blade by a shank; piece A's loop is below the axis.
  for (int piece = 0; piece < 2; ++piece) {
    const double side = piece == 0 ? -1.0 : 1.0;  // y side of the loop
    const double z = piece == 0 ? za : zb;
    const double rot = piece == 0 ? open : -open;
    const double ex = piece == 0 ? rng.Uniform(0.012, 0.016) : rng.Uniform(0.018, 0.024);
    const double ey = rng.Uniform(0.009, 0.012);
    const double rt = rng.Uniform(0.0028, 0.0038), rz = rng.Uniform(0.0025, 0.0035);
    const Eigen::Rotation2D<double> r2(rot);
    auto place = [&](double x, double y) {
      const V2 q = r2 * V2(x, y);
      return V3(q.x(), q.y(), z);
    };
    const V2 c(-(0.024 + ex), side * (rng.Uniform(0.004, 0.008) + 0.5 * ey));
    std::vector<V3> loop;
    for (int i = 0; i < 40; ++i) {
      const double th = 2.0 * kPi * i / 40;
      loop.push_back(place(c.x() + ex * std::cos(th), c.y() + ey * std::sin(th)));
    }
    SweepOptions opt;
    opt.closed_loop = true;
    a->Add("scissors_handles", MakeSweep(loop, {V2(rt, rz)}, V3::UnitZ(), opt));
    const V3 s0 = place(-0.006, 0.0), s1 = place(c.x() + ex, c.y());
    const V3 d = (s1 - s0);
    const std::vector<V3> shank = CubicBezier(s0, s0 + 0.35 * d, s1 - 0.35 * d, s1, 10);
    SweepOptions shank_opt;
    a->Add("scissors_handles",
           MakeSweep(shank,
                     RampSections(V2(0.0035, 0.45 * t), V2(0.85 * rt, 0.85 * rz),
                                  static_cast<int>(shank.size())),
                     V3::UnitZ(), shank_opt));
  }
}

// ---------------------------------------------------------------------------------------------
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

struct Entry {
  const char* name;
  BuildFn fn;
};

constexpr Entry kBuilders[] = {
    {"mug", BuildMug},
    {"knife", BuildKnife},
    {"teapot", BuildTeapot},
    {"hammer", BuildHammer},
    {"bottle", BuildBottle},
    {"frying_pan", BuildFryingPan},
    {"power_drill", BuildPowerDrill},
    {"hair_dryer", BuildHairDryer},
    {"scissors", BuildScissors},
    {"kettle", BuildKettle},
    {"lotion_pump", BuildLotionPump},
    {"spray_bottle", BuildSprayBottle},
    {"headphones", BuildHeadphones},
    {"eyeglasses", BuildEyeglasses},
    {"screwdriver", BuildScrewdriver},
    {"wine_glass", BuildWineGlass},
    {"flashlight", BuildFlashlight},
    {"pen", BuildPen},
    {"toothbrush", BuildToothbrush},
    {"bowl", BuildBowl},
    {"cup", BuildCup},
};

}  // namespace

BuildFn FindBuilder(std::string_view category_name) {
  for (const Entry& e : kBuilders) {
    if (category_name == e.name) return e.fn;
  }
  return nullptr;
}

}  // namespace negrasp::objects::internal
