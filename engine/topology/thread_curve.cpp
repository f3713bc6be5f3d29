#include "engine/topology/thread_curve.h"

#include <cassert>

namespace engine {

std::vector<Vec3> threadCenterline(const Thread& thread, int perSegment) {
  assert(perSegment >= 1);
  const std::vector<ThreadNode>& nodes = thread.nodes();
  std::vector<Vec3> out;
  for (int i = 0; i + 1 < thread.nodeCount(); ++i) {
    out.push_back(nodes[i].x);
    if (perSegment == 1) continue;
    const CubicBezier c = segmentCurve(nodes[i].frame(), nodes[i + 1].frame(), thread.restLength(i));
    for (int k = 1; k < perSegment; ++k) out.push_back(c.position(Real(k) / perSegment));
  }
  if (thread.nodeCount() > 0) out.push_back(nodes.back().x);
  return out;
}

}  // namespace engine
