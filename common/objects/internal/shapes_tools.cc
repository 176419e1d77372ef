#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "common/geometry/primitives.h"
#include "common/objects/internal/builders.h"
#include "common/objects/internal/shape_helpers.h"
#include "common/objects/internal/sweep.h"

namespace negrasp::objects::internal {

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

}  // namespace negrasp::objects::internal
