#pragma once
// Writhe, twist and linking of polygonal curves by the Gauss double integral, evaluated exactly per
// pair of straight segments (Levitt 1983; Klenin and Langowski 2000, method 1a).

#include <vector>

#include "engine/math/types.h"

namespace engine {

// Signed solid angle Omega that segment c-d subtends as seen from the points of segment a-b, that
// is the Gauss integral over the pair times 4 pi (Klenin and Langowski 2000, eq. 13-16). Zero for
// coplanar or touching segments.
Real segmentPairGaussIntegral(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Writhe Wr = (1 / 4 pi) sum over ordered pairs of segments of Omega; a closed curve joins its last
// point to its first (do not repeat the first point).
Real writhe(const std::vector<Vec3>& points, bool closed);

// Gauss linking integral (1 / 4 pi) sum Omega between two polylines. For two closed curves it is
// their linking number (an integer up to rounding); for open arcs it measures how many times they
// wind around each other.
Real gaussLinkingIntegral(const std::vector<Vec3>& a, bool aClosed, const std::vector<Vec3>& b, bool bClosed);

// Twist Tw = (1 / 2 pi) integral (U x dU/ds) . T ds of a ribbon: the curve with a unit normal U per
// point. Discretised as the signed angle between the normals of consecutive points, both projected
// onto the plane normal to the segment between them (zero twist across the bend at a point: the
// parallel transport of a polygonal frame).
Real ribbonTwist(const std::vector<Vec3>& points, const std::vector<Vec3>& normals, bool closed);

}  // namespace engine
