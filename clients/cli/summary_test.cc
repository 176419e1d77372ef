#include "clients/cli/summary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "google/protobuf/text_format.h"

namespace negrasp::cli {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

v1::GraspResponse Parse(const std::string& text) {
  v1::GraspResponse r;
  EXPECT_TRUE(google::protobuf::TextFormat::ParseFromString(text, &r)) << text;
  return r;
}

// A validated mug grasp as the gateway returns it (one particle kept).
constexpr char kValidated[] = R"pb(
  request_id: "mug"
  parse {
    backend: "rules"
    prompt_a: "Grasp the mug by the body"
    forbidden_part: "mug_handle"
    prompt_b: "Grasp the mug by the handle"
  }
  forbidden_points: 412
  sample {
    particles {
      clearance_m: 0.0234
      object_distance_m: 0.0012
      refinement {
        accepted: true
        steps: 30
        before { max_penetration_mm: 6.1 forbidden_distance_mm: 24.0 contact_links: 3 }
        after { max_penetration_mm: 0.8 forbidden_distance_mm: 23.4 contact_links: 5 }
      }
    }
    selected: 0
    model: "small"
    diagnostics {
      seed: 7
      refined: true
      unique_particles: [ 16, 12, 9 ]
      resampling { step: 10 }
      resampling { step: 20 }
      timings { queue_s: 0.001 encode_s: 0.01 model_s: 0.2 refine_s: 0.05 total_s: 0.3 }
    }
  }
  contacts { occupancy: 1 link: 3 link_name: "ffdistal" }
  contacts { occupancy: 0.2 link: 6 link_name: "mfdistal" }
  contacts { occupancy: 0.9 link: 16 link_name: "thdistal" }
  contacts { occupancy: 0.8 link: 3 link_name: "ffdistal" }
  contacts { occupancy: 0.9 link: 17 link_name: "none" }
  physics {
    state: PHYSICS_STATE_VALIDATED
    result {
      stable: false
      reason: "lost contact under +x"
      max_penetration_m: 0.0031
      directions {
        gravity: [ 0, 0, -1 ]
        held: true
        displacement_m: 0.0004
        contact_count: 3
      }
      directions {
        gravity: [ 1, 0, 0 ]
        held: false
        displacement_m: 9.4666
        rotation_rad: 0.5
      }
    }
  }
  stages { stage: STAGE_PARSE code: STAGE_CODE_OK duration_s: 0.002 attempts: 1 }
  stages { stage: STAGE_GROUND code: STAGE_CODE_OK duration_s: 0.05 attempts: 1 }
  stages { stage: STAGE_SAMPLE code: STAGE_CODE_OK duration_s: 0.31 attempts: 2 }
  stages { stage: STAGE_VALIDATE code: STAGE_CODE_OK duration_s: 0.04 attempts: 1 }
  total_s: 0.41
  physics_candidates_tried: 2
)pb";

TEST(GraspSummaryTest, SaysWhatAPersonChecksFirst) {
  const std::string s = GraspSummary(Parse(kValidated));
  EXPECT_THAT(s, HasSubstr("request mug\n"));
  EXPECT_THAT(s, HasSubstr("parse (rules)\n"));
  EXPECT_THAT(s, HasSubstr("  prompt A        Grasp the mug by the body\n"));
  EXPECT_THAT(s, HasSubstr("  forbidden part  mug_handle\n"));
  EXPECT_THAT(s, HasSubstr("  prompt B        Grasp the mug by the handle\n"));
  EXPECT_THAT(s, HasSubstr("forbidden region F: 412 points\n"));
  EXPECT_THAT(s, HasSubstr("grasp, model small, seed 7\n"));
  EXPECT_THAT(s, HasSubstr("  distance to F       23.4 mm\n"));
  EXPECT_THAT(s, HasSubstr("  distance to object  1.2 mm\n"));
  // Only occupied slots with a link count; mfdistal's slot is empty.
  EXPECT_THAT(s, HasSubstr("  contact links       ffdistal, thdistal (2 links, 3 slots)\n"));
  EXPECT_THAT(s, HasSubstr("  steering            resampled at step 10, 20, 9 unique particles "
                           "at the end\n"));
  EXPECT_THAT(s, HasSubstr("  refinement          accepted after 30 steps: penetration 6.1 -> 0.8 "
                           "mm, distance to F 24.0 -> 23.4 mm, links in contact 3 -> 5 "
                           "(point-cloud estimates)\n"));
  EXPECT_THAT(s, HasSubstr("physics: UNSTABLE (lost contact under +x), max penetration 3.1 mm, "
                           "after validating 2 candidates\n"));
  EXPECT_THAT(s,
              HasSubstr("  gravity -z   held    moved    0.4 mm, turned   0.0 deg, 3 contacts\n"));
  EXPECT_THAT(s,
              HasSubstr("  gravity +x   DROPPED moved    9.47 m, turned  28.6 deg, 0 contacts\n"));
  EXPECT_THAT(s, HasSubstr("time 0.410 s: parse 0.002 s, ground 0.050 s, sample 0.310 s "
                           "(2 attempts), validate 0.040 s\n"));
  EXPECT_THAT(s, HasSubstr("  sampler: queue 0.001 s, encode 0.010 s, model 0.200 s"));
  EXPECT_THAT(s, HasSubstr(", refine 0.050 s, selection 0.000 s\n"));
}

TEST(GraspSummaryTest, RecordedLookaheadIsCountedWithItsNearestApproachToF) {
  const std::string s = GraspSummary(Parse(R"pb(
    sample {
      particles {}
      selected: 0
      lookahead {
        num_steps: 2
        num_particles: 2
        forbidden_distance_m: [ 0.001, 0.002, 0.0315, 0.012 ]
      }
    }
  )pb"));
  EXPECT_THAT(s, HasSubstr("  look-ahead          2 steps x 2 particles recorded; nearest to F "
                           "at the last step 12.0 mm\n"));
  EXPECT_THAT(GraspSummary(Parse(kValidated)), Not(HasSubstr("look-ahead")));
}

TEST(GraspSummaryTest, SaysWhichForbiddenPartsWereNotAvoided) {
  v1::GraspResponse r = Parse(kValidated);
  EXPECT_THAT(GraspSummary(r), Not(HasSubstr("NOT avoided")));
  r.add_unenforced_forbidden_parts("mug_rim");
  r.add_unenforced_forbidden_parts("mug_base");
  EXPECT_THAT(GraspSummary(r),
              HasSubstr("forbidden region F: 412 points\n  NOT avoided     mug_rim, mug_base "
                        "(forbidden_region first_part)\n"));
}

TEST(GraspSummaryTest, SaysWhatDidNotRun) {
  const std::string s = GraspSummary(Parse(R"pb(
    parse { backend: "rules" prompt_a: "Grasp the mug" }
    no_region: true
    sample {
      particles { clearance_m: 1e9 }
      particles { clearance_m: 1e9 }
      selected: 1
    }
    physics { state: PHYSICS_STATE_SKIPPED }
    stages { stage: STAGE_GROUND code: STAGE_CODE_SKIPPED }
  )pb"));
  EXPECT_EQ(s.rfind("parse (rules)\n", 0), 0u) << "no request line without an id";
  EXPECT_THAT(s, HasSubstr("  forbidden part  none\n"));
  EXPECT_THAT(s, HasSubstr("  prompt B        none\n"));
  EXPECT_THAT(s, HasSubstr("forbidden region F: none grounded (sampled unsteered)\n"));
  EXPECT_THAT(s, HasSubstr("grasp (particle 1 of 2), seed 0\n"));
  EXPECT_THAT(s, HasSubstr("  distance to F       no F\n"));
  EXPECT_THAT(s, HasSubstr("  refinement          off\n"));
  EXPECT_THAT(s, HasSubstr("  contact links       none\n"));
  EXPECT_THAT(s, HasSubstr("physics: skipped (run with --validate)\n"));
  EXPECT_THAT(s, HasSubstr("ground 0.000 s [SKIPPED]"));
  EXPECT_THAT(s, Not(HasSubstr("sampler:")));
  EXPECT_THAT(s, Not(HasSubstr("steering")));
}

TEST(GraspSummaryTest, RefusedRefinementSaysWhy) {
  const std::string s = GraspSummary(Parse(R"pb(
    sample {
      particles {
        refinement {
          rejected_reason: "closer to the forbidden region"
          before { max_penetration_mm: 2 forbidden_distance_mm: 1e9 contact_links: 4 }
          after { max_penetration_mm: 2 forbidden_distance_mm: 1e9 contact_links: 4 }
        }
      }
      particles {}
      selected: 0
      diagnostics { refined: true }
    }
  )pb"));
  EXPECT_THAT(s, HasSubstr("  refinement          not accepted (closer to the forbidden region): "
                           "penetration 2.0 mm, distance to F no F, links in contact 4 "
                           "(point-cloud estimates)\n"));
  v1::GraspResponse unrefined =
      Parse("sample { particles {} selected: 0 diagnostics { refined: true } }");
  EXPECT_THAT(GraspSummary(unrefined),
              HasSubstr("  refinement          not among the refined candidates\n"));
}

TEST(GraspSummaryTest, NoSelectedParticleIsSaid) {
  EXPECT_THAT(GraspSummary(Parse("sample { selected: 3 }")), HasSubstr("grasp: none selected\n"));
}

}  // namespace
}  // namespace negrasp::cli
