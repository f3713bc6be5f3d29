#include "app/bench/bench_sweep.h"

namespace app::bench {
namespace {

struct Axis {
  SceneKind scene;
  std::vector<bool> paper;
  std::vector<int> segments;
  std::vector<double> stepsMs;
  double duration = 0;  ///< [s]; 0: the scene's own
};

// Every method on every point of the axes; polyline contacts only where there are contacts (it
// is the Bezier method otherwise).
void add(const Axis& a, const std::vector<Method>& methods, double budget, std::vector<Case>& out) {
  for (bool paper : a.paper)
    for (int n : a.segments)
      for (double ms : a.stepsMs)
        for (const Method& m : methods) {
          if (m.kind == MethodKind::Polyline && !sceneHasContacts(a.scene)) continue;
          out.push_back(Case{a.scene, m, paper, n, ms * 1e-3, a.duration, budget});
        }
}

}  // namespace

std::vector<Case> sweepCases(bool quick) {
  std::vector<Case> out;
  const std::vector<Method> methods = allMethods({5, 20, 100});
  // Wall time per run (runs over 0.5 s a step stop anyway, bench_case.cpp).
  const double budget = quick ? 10 : 120;
  if (quick) {
    add({SceneKind::Pendulum, {false}, {20, 40}, {1, 4}}, methods, budget, out);
    add({SceneKind::Stretch5, {false}, {40}, {1, 4}}, methods, budget, out);
    add({SceneKind::Stretch15, {false, true}, {40}, {1}}, methods, budget, out);
    add({SceneKind::Stretch15, {false}, {40}, {4}}, methods, budget, out);
    // 20 ms of the wrap show the failures (its contact solve costs ~3.5 ms a step).
    add({SceneKind::CylinderWrap, {false}, {30}, {1}, 0.02}, methods, budget, out);
    // The knot-tightening scene runs 2.9 s: the real thread only (the paper's takes ~8 ms a step).
    add({SceneKind::Knot, {false}, {80}, {1}}, methods, budget, out);
    add({SceneKind::FastPull, {false}, {60}, {1, 4}}, methods, budget, out);
    return out;
  }
  add({SceneKind::Pendulum, {false, true}, {10, 20, 40, 80}, {0.25, 1, 4}}, methods, budget, out);
  add({SceneKind::Stretch5, {false, true}, {20, 40, 80}, {0.25, 1, 4}}, methods, budget, out);
  add({SceneKind::Stretch15, {false, true}, {20, 40, 80}, {0.25, 1, 4}}, methods, budget, out);
  add({SceneKind::CylinderWrap, {false, true}, {30}, {0.5, 1, 2}}, methods, budget, out);
  // Issue 3's benchmark: 80 and 160 segments (60, 1 mm, are too coarse: the knot slips at 8.5 N).
  add({SceneKind::Knot, {false, true}, {80, 160}, {0.5, 1}}, methods, budget, out);
  // Real material only: the inflated 1.5 mm thread bent round the 2.5 mm rod springs back with
  // about E I / R^2 = 110 N and breaks in the first step whatever the method (measured).
  add({SceneKind::FastPull, {false}, {60, 120}, {0.25, 1, 4}}, methods, budget, out);
  return out;
}

std::vector<Case> scalingCases(bool quick) {
  std::vector<Case> out;
  std::vector<Method> methods = {allMethods({}).at(0), allMethods({}).at(1), allMethods({}).at(2), xpbdMethod(20)};
  for (int n : {20, 40, 80, 160, 320, 640})
    for (const Method& m : methods) out.push_back(Case{SceneKind::Scaling, m, false, n, 1e-3, quick ? 0.02 : 0.1, 20});
  return out;
}

}  // namespace app::bench
