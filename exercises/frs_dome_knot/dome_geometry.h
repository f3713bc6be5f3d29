#pragma once
// Geometry of the Fundamentals of Robotic Surgery (FRS) dome and the eyelets of its knot-tying
// task, read from a YAML file (assets/meshes/frs-dome/geometry.yaml, whose README gives the
// source or the assumption behind every number).
//
// Dome frame: z up, origin at the centre of the hemisphere's base circle, which sits on the top
// face of the base plate (z = 0). The rings' axes are the x axis projected onto the dome's
// tangent plane at each eyelet, so the rings of a pair on either side of the top face each other
// along x, between the two needle drivers.

#include <optional>
#include <string>
#include <vector>

#include "engine/math/types.h"
#include "engine/scene/config_error.h"

namespace exercises {

struct DomeDef {
  engine::Real outerDiameter = 0.180;  ///< outer diameter of the hemispherical shell [m]
  engine::Real wallThickness = 0.003;  ///< shell wall [m]
  engine::Real baseDiameter = 0.240;   ///< diameter of the base plate [m]
  engine::Real baseThickness = 0.006;  ///< height of the base plate below z = 0 [m]
  int segments = 96;                   ///< tessellation around z
  int rings = 24;                      ///< tessellation from the pole to the rim

  engine::Real outerRadius() const { return 0.5 * outerDiameter; }
  engine::Real innerRadius() const { return outerRadius() - wallThickness; }
};

struct EyeletDef {
  std::string name;
  engine::Real offsetX = 0;            ///< horizontal position of the eyelet from the dome axis [m]
  engine::Real offsetY = 0;            ///< [m]
  engine::Real height = 0.0036;        ///< ring centre above the dome surface, along its normal [m]
  engine::Real ringRadius = 0.003;     ///< radius of the ring's centreline [m]
  engine::Real tubeRadius = 0.0006;    ///< radius of the ring's wire [m]
  int segments = 48;                   ///< tessellation around the ring
  int sides = 16;                      ///< tessellation around the wire
};

// Where an eyelet is, in the dome frame.
struct EyeletPose {
  engine::Vec3 surfacePoint;  ///< on the outer dome surface under the ring [m]
  engine::Vec3 normal;        ///< the dome's outward normal there
  engine::Vec3 center;        ///< ring centre [m]
  engine::Vec3 axis;          ///< ring axis (unit), the direction a thread passes through it
};

struct DomeGeometry {
  DomeDef dome;
  std::vector<EyeletDef> eyelets;

  const EyeletDef* findEyelet(const std::string& name) const;
  std::string eyeletNamesText() const;  ///< "a, b or c"
  EyeletPose pose(const EyeletDef& e) const;
};

// geometry is set exactly when errors is empty.
struct DomeGeometryLoad {
  std::optional<DomeGeometry> geometry;
  std::vector<engine::ConfigError> errors;
};

// Reads the geometry file; every problem is a ConfigError at file:line:column. Never throws.
DomeGeometryLoad loadDomeGeometry(const std::string& path);

}  // namespace exercises
