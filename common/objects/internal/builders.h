#pragma once
// The per-category shape builders (internal to common/objects), one per ontology category, by
// family; shapes.cc maps category names to them (FindBuilder).
//
// Sizes are metres and follow common household objects (OakInk's categories; a mug ~8 cm across
// and ~10 cm tall, a chef's knife ~25 cm, a hammer ~30 cm, a frying pan ~40-50 cm with its
// handle, a pen ~14 cm). Each range below is the spread drawn per instance.

#include "common/objects/internal/shapes.h"

namespace negrasp::objects::internal {

// Vessels and containers, upright along +z (shapes_vessels.cc).
void BuildMug(ShapeRng& rng, Assembly* a);
void BuildCup(ShapeRng& rng, Assembly* a);
void BuildBowl(ShapeRng& rng, Assembly* a);
void BuildFryingPan(ShapeRng& rng, Assembly* a);
void BuildTeapot(ShapeRng& rng, Assembly* a);
void BuildKettle(ShapeRng& rng, Assembly* a);
void BuildBottle(ShapeRng& rng, Assembly* a);
void BuildLotionPump(ShapeRng& rng, Assembly* a);
void BuildSprayBottle(ShapeRng& rng, Assembly* a);
void BuildWineGlass(ShapeRng& rng, Assembly* a);

// Tools, long axis along +x with the working end at +x (shapes_tools.cc).
void BuildKnife(ShapeRng& rng, Assembly* a);
void BuildHammer(ShapeRng& rng, Assembly* a);
void BuildScrewdriver(ShapeRng& rng, Assembly* a);
void BuildFlashlight(ShapeRng& rng, Assembly* a);
void BuildPen(ShapeRng& rng, Assembly* a);
void BuildToothbrush(ShapeRng& rng, Assembly* a);
void BuildPowerDrill(ShapeRng& rng, Assembly* a);
void BuildHairDryer(ShapeRng& rng, Assembly* a);
void BuildScissors(ShapeRng& rng, Assembly* a);

// Wearables, facing +x with the wearer's left on +y (shapes_wearables.cc).
void BuildHeadphones(ShapeRng& rng, Assembly* a);
void BuildEyeglasses(ShapeRng& rng, Assembly* a);

}  // namespace negrasp::objects::internal
