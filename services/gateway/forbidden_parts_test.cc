#include "services/gateway/forbidden_parts.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::gateway {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

// The teapot's vocabulary with the handle and the spout forbidden, the handle named first (as
// the rule parser answers "... do not touch the handle or the spout").
v1::ParseResponse TeapotParse() {
  v1::ParseResponse parse;
  for (const char* name : {"teapot_body", "teapot_spout", "teapot_handle", "teapot_lid"}) {
    v1::PartEntry* part = parse.add_parts();
    part->set_name(name);
    part->set_forbidden(std::string(name) == "teapot_spout" ||
                        std::string(name) == "teapot_handle");
  }
  parse.set_forbidden_part("teapot_handle");
  return parse;
}

TEST(ForbiddenPartsTest, UnionEnforcesEveryFlaggedPartTheFirstNamedFirst) {
  for (const v1::ForbiddenRegion region :
       {v1::FORBIDDEN_REGION_UNSPECIFIED, v1::FORBIDDEN_REGION_UNION}) {
    std::vector<std::string> unenforced;
    EXPECT_THAT(EnforcedForbiddenParts(TeapotParse(), region, &unenforced),
                ElementsAre("teapot_handle", "teapot_spout"));
    EXPECT_THAT(unenforced, IsEmpty());
  }
}

TEST(ForbiddenPartsTest, FirstPartEnforcesTheFirstNamedAndReportsTheRest) {
  std::vector<std::string> unenforced;
  EXPECT_THAT(EnforcedForbiddenParts(TeapotParse(), v1::FORBIDDEN_REGION_FIRST_PART, &unenforced),
              ElementsAre("teapot_handle"));
  EXPECT_THAT(unenforced, ElementsAre("teapot_spout"));

  // With one flagged part both modes agree and nothing is unenforced.
  v1::ParseResponse one = TeapotParse();
  one.mutable_parts(1)->set_forbidden(false);
  for (const v1::ForbiddenRegion region :
       {v1::FORBIDDEN_REGION_UNION, v1::FORBIDDEN_REGION_FIRST_PART}) {
    std::vector<std::string> none;
    EXPECT_THAT(EnforcedForbiddenParts(one, region, &none), ElementsAre("teapot_handle"));
    EXPECT_THAT(none, IsEmpty());
  }
  // Nothing forbidden: nothing to enforce.
  v1::ParseResponse nothing = TeapotParse();
  for (auto& part : *nothing.mutable_parts()) part.set_forbidden(false);
  nothing.clear_forbidden_part();
  EXPECT_THAT(EnforcedForbiddenParts(nothing, v1::FORBIDDEN_REGION_UNION, &unenforced), IsEmpty());
}

// Six points labelled body, spout, handle, spout, handle, lid (vocabulary indices).
struct Grounded {
  v1::GroundRequest request;
  v1::GroundResponse response;
};
Grounded SixPoints() {
  Grounded g;
  for (int i = 0; i < 18; ++i) g.request.mutable_points()->add_xyz(0.01f * i);
  const v1::ParseResponse parse = TeapotParse();
  for (const auto& part : parse.parts()) g.request.add_vocabulary(part.name());
  for (int label : {0, 1, 2, 1, 2, 3}) g.response.add_labels(label);
  return g;
}

TEST(ForbiddenPartsTest, SplitsFByLabelWithThePromptBOfEachPart) {
  const Grounded g = SixPoints();
  auto parts = SplitForbiddenRegion({"teapot_handle", "teapot_spout"}, "teapot", g.request,
                                    g.response, {1, 2, 3, 4});
  ASSERT_TRUE(parts.ok()) << parts.status();
  ASSERT_EQ(parts->size(), 2u);
  EXPECT_EQ((*parts)[0].name, "teapot_handle");
  EXPECT_EQ((*parts)[0].prompt_b, "Grasp the teapot by the handle");
  EXPECT_THAT((*parts)[0].indices, ElementsAre(2, 4));
  EXPECT_EQ((*parts)[1].prompt_b, "Grasp the teapot by the spout");
  EXPECT_THAT((*parts)[1].indices, ElementsAre(1, 3));

  // A part whose points left F (low confidence) is omitted; an empty F gives no part.
  parts = SplitForbiddenRegion({"teapot_handle", "teapot_spout"}, "teapot", g.request, g.response,
                               {1, 3});
  ASSERT_TRUE(parts.ok());
  ASSERT_EQ(parts->size(), 1u);
  EXPECT_EQ((*parts)[0].name, "teapot_spout");
  parts = SplitForbiddenRegion({"teapot_handle"}, "teapot", g.request, g.response, {});
  ASSERT_TRUE(parts.ok());
  EXPECT_THAT(*parts, IsEmpty());

  // One part takes F as it is, labels or not; several need a label per point.
  v1::GroundResponse unlabelled;
  parts = SplitForbiddenRegion({"teapot_handle"}, "teapot", g.request, unlabelled, {4, 2});
  ASSERT_TRUE(parts.ok());
  EXPECT_THAT((*parts)[0].indices, ElementsAre(4, 2));
  parts = SplitForbiddenRegion({"teapot_handle", "teapot_spout"}, "teapot", g.request, unlabelled,
                               {1, 2});
  EXPECT_EQ(parts.status().code(), absl::StatusCode::kInternal);
}

TEST(ForbiddenPartsTest, OnePartUsesTheSinglePartFieldsSeveralTheListNeverBoth) {
  v1::SampleRequest request;
  SetSamplerForbiddenParts({{"teapot_handle", "Grasp the teapot by the handle", {2, 4}}}, {2, 4},
                           &request);
  EXPECT_EQ(request.prompt_b(), "Grasp the teapot by the handle");
  EXPECT_THAT(request.forbidden_indices(), ElementsAre(2, 4));
  EXPECT_EQ(request.forbidden_parts_size(), 0);

  SetSamplerForbiddenParts({{"teapot_handle", "Grasp the teapot by the handle", {2, 4}},
                            {"teapot_spout", "Grasp the teapot by the spout", {1, 3}}},
                           {1, 2, 3, 4}, &request);
  EXPECT_EQ(request.prompt_b(), "");
  EXPECT_EQ(request.forbidden_indices_size(), 0);
  ASSERT_EQ(request.forbidden_parts_size(), 2);
  EXPECT_EQ(request.forbidden_parts(1).prompt_b(), "Grasp the teapot by the spout");
  EXPECT_THAT(request.forbidden_parts(1).forbidden_indices(), ElementsAre(1, 3));

  // No part (nothing grounded, or the unsteered baseline): F alone, no prompt B.
  SetSamplerForbiddenParts({}, {1, 2, 3, 4}, &request);
  EXPECT_EQ(request.prompt_b(), "");
  EXPECT_EQ(request.forbidden_parts_size(), 0);
  EXPECT_THAT(request.forbidden_indices(), ElementsAre(1, 2, 3, 4));
}

}  // namespace
}  // namespace negrasp::gateway
