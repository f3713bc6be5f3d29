#include "app/render/shape_color.h"

namespace app {

Rgb shapeCueColor(const ColorCues& cues, const ShapeCueState& shape) {
  if (shape.loadFraction) return loadColor(cues.needleLoad, cues.needleColor, *shape.loadFraction);
  switch (shape.role) {
    case ShapeRole::InstrumentShaft:
      return cues.shaftColor;
    case ShapeRole::InstrumentJaw:
      return loadColor(cues.instrumentForce, cues.instrumentColor, shape.force);
    case ShapeRole::Needle:
      return cues.needleColor;  // no load known
    case ShapeRole::Obstacle:
      break;
  }
  return loadColor(cues.obstacleForce, cues.shapeColor, shape.force);
}

}  // namespace app
