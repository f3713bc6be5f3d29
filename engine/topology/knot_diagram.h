#pragma once
// Knot diagrams of polygonal curves: the closure of an open curve at infinity, the projection along
// a generic direction, its crossings (over/under, sign) and Gauss code.

#include <vector>

#include "engine/math/types.h"

namespace engine {

// An open curve closed at infinity: both ends extended radially from the centroid out to a sphere
// far beyond the curve, then joined along a great arc of that sphere (the "closure at infinity" of
// Millett, Dobay and Stasiak 2005). Far from the curve, every closing arc between the two far points
// is isotopic to every other, so the knot type depends on the curve and its end directions only.
struct ClosedCurve {
  std::vector<Vec3> points;  ///< closed polyline, the first point not repeated [m]
  int curveSegments = 0;     ///< segments [0, curveSegments) are the input curve's, the rest the closure
};
ClosedCurve closeAtInfinity(const std::vector<Vec3>& open);
// A curve that is closed already (its last point joins its first), with no closure segments.
ClosedCurve asClosedCurve(const std::vector<Vec3>& closed);

struct Crossing {
  int overSegment = 0, underSegment = 0;  ///< segments of the closed polyline
  Real overT = 0, underT = 0;             ///< parameters on those segments, in [0, 1]
  int sign = 0;           ///< +1 right-handed: (t_over x t_under) . view > 0
  Real depthGap = 0;      ///< depth of the over strand above the under strand [m], > 0
  Real sinAngle = 0;      ///< |sin| of the angle between the projected strands
  Vec3 point = Vec3::Zero();  ///< mid-point of the two strands at the crossing [m]
  Vec3 overTangent = Vec3::Zero(), underTangent = Vec3::Zero();  ///< the two segments' vectors [m]
  Real overParam() const { return overSegment + overT; }
  Real underParam() const { return underSegment + underT; }
};

// A crossing met along the curve: its index and whether the curve passes over there.
struct Passage {
  int crossing = 0;
  bool over = false;
  Real param = 0;  ///< segment index + parameter on it
};

struct KnotDiagram {
  Vec3 view = Vec3::UnitZ();  ///< unit direction towards the viewer; depth is x . view
  int segmentCount = 0;
  std::vector<Crossing> crossings;
  std::vector<Passage> passages;  ///< in order along the curve
  // Smallest over/under depth gap relative to the median segment length (small: two strands nearly
  // touch, whatever the view), and the smallest |sin| of a crossing angle (small: a grazing,
  // near-degenerate view).
  Real minDepthGap = 0;
  Real minSinAngle = 1;

  // Sum of the crossing signs (the diagram's writhe).
  int crossingSignSum() const;
  // Gauss code: per passage along the curve +(k+1) over crossing k, -(k+1) under it.
  std::vector<int> gaussCode() const;
};

// The diagram of a closed polyline seen from `view` (a unit vector).
KnotDiagram projectCurve(const std::vector<Vec3>& closed, const Vec3& view);

// The diagram from a generic view: of a fixed, deterministic set of directions spread over a
// hemisphere, those whose crossings are all clearly transversal (no grazing, near-degenerate
// crossing) and, among them, the one with the fewest crossings (the most transversal if none is).
KnotDiagram projectGeneric(const std::vector<Vec3>& closed);

}  // namespace engine
