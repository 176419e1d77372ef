#include "clients/cli/summary.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "proto/enum_names.h"

namespace negrasp::cli {
namespace {

// The sampler's encoding of "no forbidden region" in Particle.clearance_m and in
// GraspMeasures.forbidden_distance_mm (sampler.proto), whatever the unit.
constexpr float kNoRegion = 1e9f;

std::string Mm(double metres) { return absl::StrFormat("%.1f mm", 1000.0 * metres); }
// Millimetres for hand-sized distances, metres for a dropped object's fall.
std::string Distance(double metres) {
  return std::abs(metres) < 1.0 ? Mm(metres) : absl::StrFormat("%.2f m", metres);
}
std::string Sec(double seconds) { return absl::StrFormat("%.3f s", seconds); }

// "-z" for an axis-aligned gravity vector, else its components.
std::string DirectionName(const v1::DirectionResult& d) {
  if (d.gravity_size() == 3) {
    for (int k = 0; k < 3; ++k) {
      const float g = d.gravity(k);
      const float others = std::abs(d.gravity((k + 1) % 3)) + std::abs(d.gravity((k + 2) % 3));
      if (std::abs(std::abs(g) - 1.f) < 1e-3f && others < 1e-3f) {
        return absl::StrCat(g < 0 ? "-" : "+", std::string(1, "xyz"[k]));
      }
    }
  }
  return absl::StrCat("(", absl::StrJoin(d.gravity(), ", "), ")");
}

void AppendParse(const v1::GraspResponse& r, std::string* out) {
  const v1::ParseResponse& p = r.parse();
  absl::StrAppend(out, "parse (", p.backend().empty() ? "?" : p.backend(), ")",
                  p.fell_back() ? absl::StrCat(", fell back: ", p.fallback_reason()) : "", "\n");
  absl::StrAppend(out, "  prompt A        ", p.prompt_a(), "\n");
  absl::StrAppend(out, "  forbidden part  ",
                  p.forbidden_part().empty() ? "none" : p.forbidden_part(), "\n");
  absl::StrAppend(out, "  prompt B        ", p.prompt_b().empty() ? "none" : p.prompt_b(), "\n");
  if (r.no_region()) {
    absl::StrAppend(out, "forbidden region F: none grounded (sampled unsteered)\n");
  } else {
    absl::StrAppend(out, "forbidden region F: ", r.forbidden_points(), " points\n");
  }
  if (r.unenforced_forbidden_parts_size() > 0) {
    absl::StrAppend(out, "  NOT avoided     ", absl::StrJoin(r.unenforced_forbidden_parts(), ", "),
                    " (forbidden_region first_part)\n");
  }
}

// "6.1 -> 0.8 mm": a measure before and after refinement (the same when it was not accepted).
std::string BeforeAfter(float before, float after, const char* unit) {
  return before == after ? absl::StrFormat("%.1f %s", before, unit)
                         : absl::StrFormat("%.1f -> %.1f %s", before, after, unit);
}

void AppendRefinement(const v1::Particle& chosen, bool refined, std::string* out) {
  absl::StrAppend(out, "  refinement          ");
  if (!chosen.has_refinement()) {
    absl::StrAppend(out, refined ? "not among the refined candidates\n" : "off\n");
    return;
  }
  const v1::RefinementReport& r = chosen.refinement();
  const v1::GraspMeasures &b = r.before(), &a = r.after();
  const bool no_f = b.forbidden_distance_mm() >= kNoRegion;
  absl::StrAppend(
      out,
      r.accepted() ? absl::StrCat("accepted after ", r.steps(), " steps")
                   : absl::StrCat("not accepted (", r.rejected_reason(), ")"),
      ": penetration ", BeforeAfter(b.max_penetration_mm(), a.max_penetration_mm(), "mm"),
      ", distance to F ",
      no_f ? "no F" : BeforeAfter(b.forbidden_distance_mm(), a.forbidden_distance_mm(), "mm"),
      ", links in contact ",
      b.contact_links() == a.contact_links()
          ? absl::StrCat(a.contact_links())
          : absl::StrCat(b.contact_links(), " -> ", a.contact_links()),
      " (point-cloud estimates)\n");
}

void AppendGrasp(const v1::GraspResponse& r, std::string* out) {
  const v1::SampleResponse& s = r.sample();
  if (s.selected() < 0 || s.selected() >= s.particles_size()) {
    absl::StrAppend(out, "grasp: none selected\n");
    return;
  }
  const v1::Particle& chosen = s.particles(s.selected());
  absl::StrAppend(out, "grasp",
                  s.particles_size() > 1
                      ? absl::StrCat(" (particle ", s.selected(), " of ", s.particles_size(), ")")
                      : "",
                  s.model().empty() ? "" : absl::StrCat(", model ", s.model()), ", seed ",
                  s.diagnostics().seed(), "\n");
  absl::StrAppend(out, "  distance to F       ",
                  chosen.clearance_m() >= kNoRegion ? "no F" : Mm(chosen.clearance_m()), "\n");
  absl::StrAppend(out, "  distance to object  ", Mm(chosen.object_distance_m()), "\n");
  AppendRefinement(chosen, s.diagnostics().refined(), out);
  // Occupied slots, each link once in slot order (two slots may name the same link).
  std::vector<std::string> links;
  int slots = 0;
  for (const v1::ContactSlot& c : r.contacts()) {
    if (c.occupancy() <= 0.5f || c.link_name() == "none") continue;
    ++slots;
    if (std::find(links.begin(), links.end(), c.link_name()) == links.end()) {
      links.push_back(c.link_name());
    }
  }
  absl::StrAppend(out, "  contact links       ",
                  links.empty() ? "none"
                                : absl::StrCat(absl::StrJoin(links, ", "), " (", links.size(),
                                               " links, ", slots, " slots)"),
                  "\n");
  const v1::SamplerDiagnostics& d = s.diagnostics();
  if (d.unique_particles_size() > 0 || d.resampling_size() > 0) {
    std::vector<int> steps;
    for (const v1::ResamplingEvent& e : d.resampling()) steps.push_back(e.step());
    absl::StrAppend(out, "  steering            ",
                    steps.empty() ? "no resampling"
                                  : absl::StrCat("resampled at step ", absl::StrJoin(steps, ", ")),
                    d.unique_particles_size() > 0
                        ? absl::StrCat(", ", d.unique_particles(d.unique_particles_size() - 1),
                                       " unique particles at the end")
                        : "",
                    "\n");
  }
  if (s.has_lookahead()) {
    // The look-ahead's distance to F at the last step, nearest particle first.
    const v1::LookaheadTrajectories& l = s.lookahead();
    float nearest_m = kNoRegion;
    const int last = (l.num_steps() - 1) * l.num_particles();
    for (int k = 0; k < l.num_particles() && last + k < l.forbidden_distance_m_size(); ++k) {
      nearest_m = std::min(nearest_m, l.forbidden_distance_m(last + k));
    }
    absl::StrAppend(out, "  look-ahead          ", l.num_steps(), " steps x ", l.num_particles(),
                    " particles recorded",
                    nearest_m < kNoRegion
                        ? absl::StrCat("; nearest to F at the last step ", Mm(nearest_m))
                        : "",
                    "\n");
  }
}

void AppendPhysics(const v1::GraspResponse& r, std::string* out) {
  const v1::PhysicsStatus& physics = r.physics();
  if (physics.state() != v1::PHYSICS_STATE_VALIDATED) {
    const std::string state = v1::PhysicsStateName(physics.state());
    absl::StrAppend(out, "physics: ", state.empty() ? "not run" : state,
                    physics.state() == v1::PHYSICS_STATE_SKIPPED ? " (run with --validate)" : "",
                    "\n");
    return;
  }
  const v1::PoseResult& result = physics.result();
  absl::StrAppend(
      out, "physics: ", result.stable() ? "stable" : "UNSTABLE",
      result.reason().empty() ? "" : absl::StrCat(" (", result.reason(), ")"), ", max penetration ",
      Mm(result.max_penetration_m()),
      r.physics_candidates_tried() > 1
          ? absl::StrCat(", after validating ", r.physics_candidates_tried(), " candidates")
          : "",
      "\n");
  for (const v1::DirectionResult& d : result.directions()) {
    absl::StrAppend(
        out, absl::StrFormat("  gravity %-4s %-7s moved %9s, turned %5.1f deg, "
                             "%d contacts\n",
                             DirectionName(d), d.held() ? "held" : "DROPPED",
                             Distance(d.displacement_m()),
                             d.rotation_rad() * 180.0 / 3.14159265358979323846, d.contact_count()));
  }
}

void AppendTimings(const v1::GraspResponse& r, std::string* out) {
  std::vector<std::string> stages;
  for (const v1::StageReport& stage : r.stages()) {
    std::string line = absl::StrCat(v1::StageName(stage.stage()), " ", Sec(stage.duration_s()));
    if (stage.code() != v1::STAGE_CODE_OK) {
      absl::StrAppend(&line, " [", v1::StageCodeName(stage.code()), "]");
    }
    if (stage.attempts() > 1) absl::StrAppend(&line, " (", stage.attempts(), " attempts)");
    stages.push_back(line);
  }
  absl::StrAppend(out, "time ", Sec(r.total_s()), ": ", absl::StrJoin(stages, ", "), "\n");
  const v1::StageTimings& t = r.sample().diagnostics().timings();
  if (t.total_s() > 0) {
    absl::StrAppend(out, "  sampler: queue ", Sec(t.queue_s()), ", encode ", Sec(t.encode_s()),
                    ", model ", Sec(t.model_s()), ", guidance ", Sec(t.guidance_s()), ", distance ",
                    Sec(t.distance_s()), ", resample ", Sec(t.resample_s()), ", refine ",
                    Sec(t.refine_s()), ", selection ", Sec(t.selection_s()), "\n");
  }
}

}  // namespace

std::string GraspSummary(const v1::GraspResponse& response) {
  std::string out =
      response.request_id().empty() ? "" : absl::StrCat("request ", response.request_id(), "\n");
  AppendParse(response, &out);
  AppendGrasp(response, &out);
  AppendPhysics(response, &out);
  AppendTimings(response, &out);
  return out;
}

}  // namespace negrasp::cli
