#pragma once
// A thread's centreline as a polyline for the topology functions.

#include <vector>

#include "engine/thread/thread.h"

namespace engine {

// The nodes, with `perSegment` - 1 points sampled in between on each segment's Bezier curve
// (Jourdes 2022, eq. 7-8); perSegment = 1 gives the nodes alone.
std::vector<Vec3> threadCenterline(const Thread& thread, int perSegment);

}  // namespace engine
