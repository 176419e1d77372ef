#include "common/objects/internal/shapes.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "common/objects/internal/builders.h"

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
