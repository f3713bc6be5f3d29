#pragma once
// Triangle meshes of the FRS dome and its eyelets, and their OBJ text. The generator
// (tools/frs_dome_geometry) writes them to assets/meshes/frs-dome/; a test checks that the
// committed files are what these functions produce.

#include <array>
#include <string>
#include <vector>

#include "engine/math/types.h"
#include "exercises/frs_dome_knot/dome_geometry.h"

namespace exercises {

// A closed mesh (or several): every edge is shared by two triangles, which are wound
// counter-clockwise seen from outside.
struct MeshData {
  std::vector<engine::Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// The hemispherical shell (outer and inner surface, and the rim joining them at z = 0) and the
// base plate under it (a disk from z = -baseThickness to 0), in the dome frame [m].
MeshData domeMesh(const DomeDef& dome);
// A ring (torus) at its pose on the dome, in the dome frame [m].
MeshData eyeletMesh(const DomeGeometry& geometry, const EyeletDef& eyelet);
// Wavefront OBJ: the comment lines, then "v x y z" in metres (7 decimals) and "f a b c" (1-based).
std::string objText(const MeshData& mesh, const std::vector<std::string>& comments);

// File names written by the generator, next to the geometry file.
inline const char* const kDomeMeshFile = "dome.obj";
std::string eyeletMeshFile(const EyeletDef& eyelet);  ///< "eyelet-NAME.obj"

}  // namespace exercises
