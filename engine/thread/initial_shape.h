#pragma once
// Initial centrelines for threads: polylines the thread's nodes are laid along by arc length.

#include <vector>

#include "engine/math/types.h"

namespace engine {

// A helix around `axis` through `start`: radius and pitch (rise per turn) [m]; the polyline is
// `length` long (finely sampled, then cut to length).
std::vector<Vec3> helixCenterline(const Vec3& start, const Vec3& axis, Real radius, Real pitch, Real length);

// A loosely tied overhand knot (an open trefoil) centred at `center`, its loop about `size`
// across [m], with straight tails along -z and +z so that the whole curve is `length` long.
// The strands keep at least `clearance` between their centrelines. Fails (returns empty) when
// `length` is too short for the knot or the clearance cannot be met.
std::vector<Vec3> overhandKnotCenterline(const Vec3& center, Real size, Real length, Real clearance);

// Arc length of a polyline.
Real polylineLength(const std::vector<Vec3>& points);

// Smallest distance between centreline points farther apart than `skip` along the curve (the
// clearance of a loose knot).
Real polylineSelfDistance(const std::vector<Vec3>& points, Real skip);

}  // namespace engine
