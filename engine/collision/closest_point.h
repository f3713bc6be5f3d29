#pragma once
// Closest points on cubic Bezier curves (Jourdes 2022, section 3.4.1-3.4.2): Newton on the squared
// distance with its Hessian, parameters clamped to [0, 1], started from the best of a coarse
// sampling and checked against the end points, so that parallel, crossing and end-to-end
// configurations all find the global minimum over the parameter box.

#include "engine/math/bezier.h"

namespace engine {

struct CurvePoint {
  Real u = 0;         ///< curve parameter in [0, 1]
  Real distance = 0;  ///< |p(u) - q| [m]
};

// argmin_u |p(u) - q|.
CurvePoint closestPointOnCurve(const CubicBezier& curve, const Vec3& q);

struct CurvePair {
  Real u = 0, v = 0;  ///< parameters on the first and second curve, in [0, 1]
  Real distance = 0;  ///< |p(u) - q(v)| [m]
};

// argmin_{u,v} |p(u) - q(v)|.
CurvePair closestPointsBetweenCurves(const CubicBezier& p, const CubicBezier& q);

struct SegmentPair {
  Real s = 0, t = 0;  ///< parameters on a0-a1 and b0-b1, in [0, 1]
  Real distance = 0;
};

// Closest points between two straight segments (polyline contacts, and Newton's start).
SegmentPair closestPointsBetweenSegments(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1);

// A straight segment a-b as a cubic Bezier curve (for capsules and polyline contacts).
CubicBezier lineAsBezier(const Vec3& a, const Vec3& b);

}  // namespace engine
