#pragma once
// The FRS dome (the committed mesh) with a needle driver coming from -x at 45 degrees onto its
// crown, its tip `into` metres into the skin along the jaws (negative: clear of it).

#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "engine/collision/triangle_mesh.h"
#include "engine/solver/world.h"

namespace app::testing_scene {

inline constexpr double kDomeRadius = 0.09;  // [m], assets/meshes/frs-dome/geometry.yaml

inline engine::Vec3 driverDirection() { return engine::Vec3(1, 0, -1).normalized(); }

inline std::unique_ptr<engine::World> domeWithDriver(double into) {
  auto world = std::make_unique<engine::World>(engine::WorldDef{});
  std::string error;
  engine::Shape dome;
  dome.type = engine::ShapeType::Mesh;
  dome.mesh = engine::loadTriangleMesh("assets/meshes/frs-dome/dome.obj", 1.0, error);
  EXPECT_TRUE(dome.mesh) << error;
  world->addShape(dome);
  engine::InstrumentDef driver;
  // The jaws reach the crown along (1, 0, -1); they open in the vertical plane of x and z.
  driver.pose.tip = engine::Vec3(0, 0, kDomeRadius) + into * driverDirection();
  engine::Mat3 r;
  r.col(0) = driverDirection();
  r.col(1) = engine::Vec3::UnitY();
  r.col(2) = r.col(0).cross(r.col(1));
  driver.pose.orientation = engine::Quat(r);
  world->addInstrument(driver);
  return world;
}

}  // namespace app::testing_scene
