#pragma once
// One run of the speed against accuracy bench: a scene built for a method, a discretisation, a
// time step and a material, stepped to its end while each step is timed, then measured.

#include <string>
#include <vector>

#include "engine/collision/shape.h"
#include "engine/solver/settings.h"
#include "engine/thread/thread.h"

namespace app::bench {

enum class MethodKind {
  Bezier,    ///< this engine: Bezier length constraint and Bezier contacts
  NoLength,  ///< no length constraint: the beam's axial stiffness alone
  Chord,     ///< chord-length constraint
  Polyline,  ///< Bezier length constraint, straight-segment contacts
  Xpbd,      ///< the XPBD Cosserat rod (engine/xpbd)
};

struct Method {
  std::string name;  ///< as in the CSV: bezier, no-length, chord, polyline, xpbd-i20, xpbd-i5x20
  MethodKind kind = MethodKind::Bezier;
  int iterations = 0;  ///< XPBD sweeps per substep (0 for the engine's direct solve)
  int substeps = 1;    ///< XPBD substeps per step
};
Method xpbdMethod(int iterations, int substeps = 1);
// The engine's methods and XPBD at the given iteration counts (one substep), then XPBD with
// 20 substeps of 5 sweeps and 100 substeps of 1 sweep ("small steps", Macklin et al. 2019).
std::vector<Method> allMethods(const std::vector<int>& xpbdIterations);

enum class SceneKind { Pendulum, Stretch5, Stretch15, CylinderWrap, Knot, FastPull, Scaling };
const char* sceneName(SceneKind s);
bool sceneHasContacts(SceneKind s);

struct Case {
  SceneKind scene = SceneKind::Pendulum;
  Method method;
  bool paperMaterial = false;  ///< the reference paper's inflated set instead of real vicryl 3-0
  int segments = 40;
  engine::Real timeStep = 1e-3;  ///< [s]
  engine::Real duration = 0;     ///< [s]; 0: the scene's own
  double budgetSeconds = 120;    ///< wall time after which the run stops, failed as "timeout"
};

struct Result {
  Case c;
  int steps = 0;                 ///< steps taken (fewer when the run failed)
  double msPerStep = 0;          ///< median wall time of one step [ms]
  engine::Real trajectoryError = -1;  ///< pendulum: max tip distance to the reference [m]; -1: none
  engine::Real elongation = -1;  ///< stretch: steady |L / L0 - 1|; others: max segment |l / l0 - 1|
  engine::Real penetration = -1;  ///< contact scenes: deepest overlap, centreline sampled [m]
  bool failed = false;
  std::string reason;  ///< nan, diverged, solver, exploded (elongation > 1), penetrated (centreline
                       ///< inside an obstacle or the other strand), topology (the knot is no
                       ///< longer the same knot at the end), rupture, timeout (over
                       ///< 0.5 s a step, or the budget), setup: ...
};

// Reads the presets the bench compares (vicryl-3-0 and paper-vicryl-3-0) from the project's
// assets/materials.yaml (found as scenes find it, see engine::findMaterialsFile). Empty, or what
// is missing; the other functions here need it to have succeeded.
std::string loadBenchMaterials();
// The real vicryl 3-0 preset, or the reference paper's inflated one.
const engine::Material& benchMaterial(bool paper);

// A scene as a world definition, one thread and its obstacles.
struct SceneSetup {
  engine::WorldDef world;
  engine::ThreadDef thread;
  std::vector<engine::Shape> shapes;
  engine::Real duration = 0;
  std::string error;  ///< a shipped scene file that did not load
};
SceneSetup buildScene(const Case& c);
// A shipped scene file (assets/scenes/NAME), found beside the bench's materials file.
std::string benchSceneFile(const std::string& name);

// Pendulum tip positions at these times are compared with the reference.
const std::vector<engine::Real>& pendulumSampleTimes();
// The converged reference: the Bezier method, 160 segments, h = 0.25 ms.
std::vector<engine::Vec3> pendulumReference(bool paperMaterial);

// Runs the case. reference: tip positions at pendulumSampleTimes() (pendulum only).
Result runCase(const Case& c, const std::vector<engine::Vec3>* reference = nullptr);

}  // namespace app::bench
