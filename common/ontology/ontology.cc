#include "common/ontology/ontology.h"

#include <cctype>

namespace negrasp::ontology {
namespace {

PartSpec Part(std::string name, std::string display, std::vector<std::string> synonyms,
              std::string side = "") {
  synonyms.insert(synonyms.begin(), display);
  return PartSpec{std::move(name), std::move(display), std::move(synonyms), std::move(side)};
}

std::vector<CategorySpec> BuildCategories() {
  // Part lists follow the categories of the paper's NegGrasp (OakInk objects, Appendix
  // "Datasets") and the parser appendix's example (teapot: handle, spout, body, lid).
  return {
      {"mug",
       "mug",
       "mug",
       {"coffee mug", "cup with a handle"},
       {Part("mug_body", "body", {"side", "cup part", "main body", "outside", "wall"}),
        Part("mug_handle", "handle", {"grip", "loop", "ear"})}},
      {"knife",
       "knife",
       "knife",
       {"kitchen knife", "blade tool"},
       {Part("knife_blade", "blade", {"cutting edge", "edge", "sharp part", "steel"}),
        Part("knife_handle", "handle", {"grip", "hilt", "haft"})}},
      {"teapot",
       "teapot",
       "teapot",
       {"tea pot"},
       {Part("teapot_body", "body", {"pot", "belly", "main body"}),
        Part("teapot_spout", "spout", {"nozzle", "pouring spout"}),
        Part("teapot_handle", "handle", {"grip", "loop"}),
        Part("teapot_lid", "lid", {"cover", "top", "cap", "knob"})}},
      {"hammer",
       "hammer",
       "hammer",
       {"mallet"},
       {Part("hammer_head", "head", {"striking head", "metal head", "face", "claw"}),
        Part("hammer_handle", "handle", {"grip", "shaft", "haft"})}},
      {"bottle",
       "bottle",
       "bottle",
       {"water bottle", "flask"},
       {Part("bottle_body", "body", {"side", "main body", "middle"}),
        Part("bottle_cap", "cap", {"lid", "top", "neck", "screw cap"})}},
      {"frying_pan",
       "frying pan",
       "pan",
       {"pan", "skillet", "fryingpan"},
       {Part("pan_body", "body", {"pan", "bowl", "base", "cooking surface", "rim"}),
        Part("pan_handle", "handle", {"grip", "long handle"})}},
      {"power_drill",
       "power drill",
       "drill",
       {"drill", "electric drill", "cordless drill"},
       {Part("drill_chuck", "chuck", {"bit", "drill bit", "tip", "front"}),
        Part("drill_body", "body", {"motor housing", "housing", "top"}),
        Part("drill_grip", "grip", {"handle", "pistol grip"}),
        Part("drill_battery", "battery", {"battery pack", "base", "bottom"})}},
      {"hair_dryer",
       "hair dryer",
       "dryer",
       {"dryer", "hairdryer", "blow dryer"},
       {Part("dryer_nozzle", "nozzle", {"outlet", "front", "barrel end"}),
        Part("dryer_body", "body", {"barrel", "motor housing", "back"}),
        Part("dryer_handle", "handle", {"grip"})}},
      {"scissors",
       "scissors",
       "scissors",
       {"scissor", "shears"},
       {Part("scissors_blades", "blades", {"blade", "cutting edges", "edges", "tips"}),
        Part("scissors_handles", "handles",
             {"handle", "finger loops", "finger holes", "loops", "rings", "grip"})}},
      {"kettle",
       "kettle",
       "kettle",
       {"electric kettle", "water kettle"},
       {Part("kettle_body", "body", {"main body", "side", "belly"}),
        Part("kettle_handle", "handle", {"grip", "loop"}),
        Part("kettle_spout", "spout", {"nozzle", "pouring spout"}),
        Part("kettle_lid", "lid", {"cover", "top", "cap"})}},
      {"lotion_pump",
       "lotion pump",
       "lotion",
       {"lotion bottle", "pump bottle", "soap dispenser", "dispenser"},
       {Part("lotion_body", "body", {"bottle", "container", "main body"}),
        Part("lotion_pump", "pump", {"pump head", "nozzle", "pump top", "top", "head"})}},
      {"spray_bottle",
       "spray bottle",
       "spray",
       {"sprayer", "spray can"},
       {Part("spray_body", "body", {"bottle", "container", "reservoir"}),
        Part("spray_trigger", "trigger", {"lever"}),
        Part("spray_nozzle", "nozzle", {"spray head", "head", "tip"})}},
      {"headphones",
       "headphones",
       "headphones",
       {"headphone", "headset", "earphones"},
       {Part("headphones_headband", "headband", {"band", "arch", "top band"}),
        Part("headphones_left_ear_cup", "left ear cup",
             {"left earcup", "left cup", "left ear piece", "left earpiece", "left speaker"},
             "left"),
        Part("headphones_right_ear_cup", "right ear cup",
             {"right earcup", "right cup", "right ear piece", "right earpiece", "right speaker"},
             "right")}},
      {"eyeglasses",
       "eyeglasses",
       "glasses",
       {"glasses", "spectacles", "eyeglass"},
       {Part("glasses_frame", "frame", {"front frame", "lenses", "lens", "rims", "bridge"}),
        Part("glasses_left_temple", "left temple",
             {"left arm", "left earpiece", "left temple arm", "left side arm"}, "left"),
        Part("glasses_right_temple", "right temple",
             {"right arm", "right earpiece", "right temple arm", "right side arm"}, "right")}},
      {"screwdriver",
       "screwdriver",
       "screwdriver",
       {"screw driver"},
       {Part("screwdriver_handle", "handle", {"grip"}),
        Part("screwdriver_shaft", "shaft", {"blade", "tip", "metal shaft", "bit", "rod"})}},
      {"wine_glass",
       "wine glass",
       "glass",
       {"goblet", "stemware", "glass"},
       {Part("glass_bowl", "bowl", {"cup", "rim", "top"}),
        Part("glass_stem", "stem", {"neck", "shank"}),
        Part("glass_base", "base", {"foot", "bottom"})}},
      {"flashlight",
       "flashlight",
       "flashlight",
       {"torch", "flash light"},
       {Part("flashlight_head", "head", {"lens", "bulb end", "front", "light end"}),
        Part("flashlight_body", "body", {"barrel", "handle", "tube", "grip"})}},
      {"pen",
       "pen",
       "pen",
       {"ballpoint", "ballpoint pen", "marker"},
       {Part("pen_cap", "cap", {"lid", "top", "clip"}),
        Part("pen_body", "body", {"barrel", "shaft", "grip"})}},
      {"toothbrush",
       "toothbrush",
       "toothbrush",
       {"tooth brush"},
       {Part("toothbrush_head", "head", {"bristles", "brush", "brush head"}),
        Part("toothbrush_handle", "handle", {"grip", "stem"})}},
      {"bowl",
       "bowl",
       "bowl",
       {"dish", "basin"},
       {Part("bowl_body", "body", {"bowl", "rim", "side"})}},
      {"cup",
       "cup",
       "cup",
       {"tumbler", "beaker", "glass cup"},
       {Part("cup_body", "body", {"cup", "rim", "side"})}},
  };
}

std::string Lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

const std::vector<CategorySpec>& Categories() {
  static const std::vector<CategorySpec>* const kCategories =
      new std::vector<CategorySpec>(BuildCategories());
  return *kCategories;
}

std::string NormalizeName(std::string_view text) {
  std::string out;
  bool pending_sep = false;
  for (char raw : text) {
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(raw)));
    if (c == ' ' || c == '_' || c == '-' || c == '\t') {
      pending_sep = !out.empty();
      continue;
    }
    if (pending_sep) out.push_back('_');
    pending_sep = false;
    out.push_back(c);
  }
  return out;
}

const CategorySpec* FindCategory(std::string_view name_or_alias) {
  const std::string key = NormalizeName(name_or_alias);
  if (key.empty()) return nullptr;
  for (const CategorySpec& c : Categories()) {
    if (c.name == key || NormalizeName(c.display) == key) return &c;
  }
  for (const CategorySpec& c : Categories()) {
    for (const std::string& alias : c.aliases) {
      if (NormalizeName(alias) == key) return &c;
    }
  }
  return nullptr;
}

int CategoryIndex(std::string_view name) {
  const auto& all = Categories();
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int PartIndex(const CategorySpec& category, std::string_view part_name) {
  for (size_t i = 0; i < category.parts.size(); ++i) {
    if (category.parts[i].name == part_name) return static_cast<int>(i);
  }
  return -1;
}

std::string PromptB(const CategorySpec& category, const PartSpec& part) {
  return "Grasp the " + category.display + " by the " + part.display;
}

std::string PromptB(std::string_view category, std::string_view part_name) {
  if (const CategorySpec* spec = FindCategory(category)) {
    const int idx = PartIndex(*spec, part_name);
    if (idx >= 0) return PromptB(*spec, spec->parts[idx]);
  }
  std::string cat = Lower(category);
  for (char& c : cat) {
    if (c == '_') c = ' ';
  }
  std::string part = Lower(part_name);
  // Drop a leading object noun ("mug_handle" → "handle") when it repeats the category.
  const std::string prefix = NormalizeName(category) + "_";
  if (part.rfind(prefix, 0) == 0) part = part.substr(prefix.size());
  for (char& c : part) {
    if (c == '_') c = ' ';
  }
  return "Grasp the " + cat + " by the " + part;
}

}  // namespace negrasp::ontology
