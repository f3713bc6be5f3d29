#include "engine/topology/surgical_knot.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "engine/topology/knot_curves.h"
#include "tests/engine/topology/topology_fixtures.h"

namespace engine {
namespace {

void dump(const char* name, const SurgicalKnotReport& r) {
  std::printf("%s: class %s, lk %.3f, bight %.4f, crossings %zu, stray %d, loops %zu, radius %.5f, arc %.5f, ring %.5f, air %d, det %lld sig %d\n",
              name, surgicalKnotClassName(r.knotClass), r.ringLinking, r.bight, r.diagram.crossings.size(), r.strayCrossings,
              r.loops.size(), r.knotRadius, r.knotArcLength, r.ringDistance, r.airKnot, static_cast<long long>(r.topology.determinant),
              r.topology.signature);
  for (const Throw& t : r.throws)
    std::printf("  throw %s double %d turns %.3f crossings %d legs [%.4f %.4f] [%.4f %.4f]\n", t.handedness == Handedness::Right ? "R" : "L",
                t.isDouble, t.turns, t.crossings, t.firstLeg[0], t.firstLeg[1], t.secondLeg[0], t.secondLeg[1]);
  for (const ThreadLoop& l : r.loops) std::printf("  loop [%.4f %.4f] writhe %.3f\n", l.begin, l.end, l.writhe);
}

TEST(SurgicalKnot, Explore) {
  const std::vector<std::pair<const char*, std::vector<ThrowDef>>> cases{
      {"half R", {{1, true}}}, {"half L", {{1, false}}}, {"double", {{2, true}}}, {"square", {{1, true}, {1, false}}},
      {"granny", {{1, true}, {1, true}}}, {"surgeon", {{2, true}, {1, false}}}, {"square3", {{1, true}, {1, false}, {1, true}}}};
  for (const auto& [name, throws] : cases) {
    SurgicalKnotDef def;
    def.throws = throws;
    const SurgicalKnotCurves c = surgicalKnot(def);
    dump(name, analyzeSurgicalKnot(c.thread, c.ring));
    dump(name, analyzeSurgicalKnot(c.thread, {}));
  }
  SurgicalKnotDef def;
  def.throws = {{1, true}, {1, false}};
  def.loopRadius = 2e-3;
  const SurgicalKnotCurves c = surgicalKnot(def);
  dump("loop", analyzeSurgicalKnot(c.thread, c.ring));
  def.loopRadius = 0;
  def.postHeight = 1e-2;
  const SurgicalKnotCurves a = surgicalKnot(def);
  dump("air", analyzeSurgicalKnot(a.thread, a.ring));
}

}  // namespace
}  // namespace engine
