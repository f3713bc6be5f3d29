#pragma once
// From the thread's geometry to a KnotObservation: which thread piece is the suture, how it passes
// through the eyelets (the rounded Gauss linking integral of the open thread with each ring's
// centreline) and
// its knot (engine/topology/surgical_knot.h) read against the ring between the two eyelets.

#include <array>
#include <vector>

#include "engine/math/types.h"
#include "engine/topology/surgical_knot.h"
#include "exercises/frs_dome_knot/dome_geometry.h"

namespace exercises {

struct KnotRings {
  std::array<std::vector<engine::Vec3>, 2> eyelets;  ///< closed centreline circles [m]
  // The stand-in for the tissue the knot approximates: a circle midway between the eyelets, in
  // the plane normal to the line joining them, of their mean ring radius. The suture between the
  // eyelets passes through it as a bight passes under the tissue, and a seated knot sits on it
  // (within the analyser's air-knot distance of its top).
  std::vector<engine::Vec3> knotRing;
};

// A closed circle of n points, the first not repeated.
std::vector<engine::Vec3> circlePolyline(const engine::Vec3& center, const engine::Vec3& axis, engine::Real radius, int n);
KnotRings knotRings(const std::array<EyeletPose, 2>& poses, const std::array<engine::Real, 2>& ringRadii);

struct SutureView {
  int piece = -1;                          ///< index in the centrelines given, -1 for none
  std::array<int, 2> eyeletLinking{0, 0};  ///< rounded linking numbers
  engine::SurgicalKnotReport knot;
};

// The suture among the thread pieces (centrelines, open polylines): the first that links both
// eyelets, else the first that links one, else the longest; its knot analysed with the knot ring.
SutureView observeSuture(const std::vector<std::vector<engine::Vec3>>& pieces, const KnotRings& rings,
                         const engine::SurgicalKnotOptions& options);

}  // namespace exercises
