#pragma once
// The colour a shape is drawn in: its role's own colour, shifted by its load cue (Jourdes 2022,
// section 4.3.2): obstacles toward pink under the instruments' force, jaws from steel to orange
// under their instrument's contact force, a needle toward red near its breakage load.

#include "app/render/color_cues.h"
#include "app/render/snapshot.h"

namespace app {

Rgb shapeCueColor(const ColorCues& cues, const ShapeCueState& shape);

}  // namespace app
