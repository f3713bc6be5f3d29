#include "app/bench/bench_case.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "engine/collision/closest_point.h"
#include "engine/collision/contact.h"
#include "engine/math/so3.h"
#include "engine/scene/materials.h"
#include "engine/scene/scene.h"
#include "engine/solver/world.h"
#include "engine/thread/initial_shape.h"
#include "engine/topology/knot_invariants.h"
#include "engine/xpbd/cosserat_rod.h"

namespace app::bench {

using engine::Real;
using engine::Vec3;

Method xpbdMethod(int iterations, int substeps) {
  char name[48];
  if (substeps > 1) std::snprintf(name, sizeof name, "xpbd-i%dx%d", iterations, substeps);
  else std::snprintf(name, sizeof name, "xpbd-i%d", iterations);
  return Method{name, MethodKind::Xpbd, iterations, substeps};
}

std::vector<Method> allMethods(const std::vector<int>& xpbdIterations) {
  std::vector<Method> m = {{"bezier", MethodKind::Bezier, 0, 1},
                           {"no-length", MethodKind::NoLength, 0, 1},
                           {"chord", MethodKind::Chord, 0, 1},
                           {"polyline", MethodKind::Polyline, 0, 1}};
  for (int i : xpbdIterations) m.push_back(xpbdMethod(i));
  m.push_back(xpbdMethod(5, 20));
  m.push_back(xpbdMethod(1, 100));
  return m;
}

const char* sceneName(SceneKind s) {
  switch (s) {
    case SceneKind::Pendulum: return "pendulum";
    case SceneKind::Stretch5: return "stretch-5n";
    case SceneKind::Stretch15: return "stretch-15n";
    case SceneKind::CylinderWrap: return "cylinder-wrap";
    case SceneKind::Knot: return "knot";
    case SceneKind::FastPull: return "fast-pull";
    case SceneKind::Scaling: return "scaling";
  }
  return "?";
}

bool sceneHasContacts(SceneKind s) {
  return s == SceneKind::CylinderWrap || s == SceneKind::Knot || s == SceneKind::FastPull;
}

namespace {
engine::Material presets[2];  // real, paper: set once by loadBenchMaterials
}  // namespace

std::string loadBenchMaterials() {
  const std::string path = engine::findMaterialsFile("bench");
  if (path.empty()) return "no assets/materials.yaml here or above (or set SUTURESIM_ASSETS)";
  const engine::MaterialsLoad load = engine::loadMaterials(path);
  if (!load.library) return load.errors.front().str();
  const char* names[2] = {"vicryl-3-0", "paper-vicryl-3-0"};
  for (int k = 0; k < 2; ++k) {
    const engine::Material* m = load.library->find(names[k]);
    if (m == nullptr) return path + ": no preset '" + names[k] + "'";
    presets[k] = *m;
  }
  return {};
}

const engine::Material& benchMaterial(bool paper) { return presets[paper ? 1 : 0]; }

std::string benchSceneFile(const std::string& name) {
  // The shipped scenes sit beside the materials file the presets came from.
  const std::string materials = engine::findMaterialsFile("bench");
  return (std::filesystem::path(materials).parent_path() / "scenes" / name).string();
}

namespace {

engine::Shape cylinder(Real radius, const Vec3& axis, Real friction) {
  engine::Shape s;
  s.type = engine::ShapeType::Cylinder;
  s.radius = radius;
  s.halfLength = 0.02;
  s.friction = friction;
  s.pose.rotation = engine::alignRotation(Vec3::UnitZ(), axis);
  return s;
}

}  // namespace

SceneSetup buildScene(const Case& c) {
  SceneSetup s;
  engine::ThreadDef& d = s.thread;
  d.material = benchMaterial(c.paperMaterial);
  d.segments = c.segments;
  s.world.timeStep = c.timeStep;
  const Real r = 0.5 * d.material.collisionDiameter;
  switch (c.scene) {
    // The paper's Figure 6: 12 cm pinned at one end (free to rotate), released horizontally.
    case SceneKind::Pendulum:
    case SceneKind::Scaling:
      d.length = 0.12;
      d.clamps.push_back({0, true, false});
      s.duration = c.scene == SceneKind::Pendulum ? pendulumSampleTimes().back() : 0.05;
      break;
    // assets/scenes/stretch-*.yaml: hanging from a clamp, the load ramped over 0.2 s, damped.
    case SceneKind::Stretch5:
    case SceneKind::Stretch15:
      d.length = 0.12;
      d.direction = Vec3(0, 0, -1);
      d.clamps.push_back({0, true, true});
      d.loads.push_back({-1, Vec3(0, 0, c.scene == SceneKind::Stretch5 ? -5.0 : -15.0), Vec3::Zero(), 0.2});
      s.world.solver.dampingMass = 1.0;
      s.duration = 1.0;
      break;
    // The paper's Figure 8 (tests/engine/solver/friction_test.cpp): two turns round a 5 mm
    // cylinder (friction 0.2), both ends pulled along their tangents with 2 N, no gravity.
    case SceneKind::CylinderWrap: {
      const Real R = 5e-3, rp = R + r, pitch = 6 * r;
      s.shapes.push_back(cylinder(R, Vec3::UnitZ(), 0.2));
      s.world.gravity.setZero();
      s.world.solver.dampingMass = 2.0;
      d.length = 2 * std::hypot(2 * engine::kPi * rp, pitch);
      d.centerline = engine::helixCenterline(rp * Vec3::UnitZ().unitOrthogonal(), Vec3::UnitZ(), rp, pitch, 1.01 * d.length);
      const engine::Thread probe(d);
      const auto& n = probe.nodes();
      const int last = probe.nodeCount() - 1;
      d.loads.push_back({0, 2.0 * (n[0].x - n[1].x).normalized(), Vec3::Zero(), 0, 0});
      d.loads.push_back({-1, 2.0 * (n[last].x - n[last - 1].x).normalized(), Vec3::Zero(), 0, 0});
      s.duration = 0.3;
      break;
    }
    // Figure 9, assets/scenes/knot-tighten.yaml itself: the loose overhand knot relaxed for
    // 0.6 s, then pulled by both ends with a force rising to 10 N over 2 s, held 0.3 s. The
    // paper's thread, 570 times stiffer in bending, gets the larger knot of its test
    // (tests/engine/solver/knot_test.cpp).
    case SceneKind::Knot: {
      std::vector<std::string> overrides = {"thread.segments=" + std::to_string(c.segments),
                                            "time_step=" + std::to_string(c.timeStep)};
      if (c.paperMaterial)
        overrides.insert(overrides.end(), {"thread.material=paper-vicryl-3-0", "thread.length=0.12",
                                           "thread.shape={type: overhand_knot, size: 0.012, clearance: 1.2e-3}"});
      const engine::SceneLoad load = engine::loadScene(benchSceneFile("knot-tighten.yaml"), overrides);
      if (!load.scene || load.scene->threads.size() != 1) {
        s.error = load.errors.empty() ? "knot-tighten.yaml: not one thread" : load.errors.front().str();
        return s;
      }
      s.world = load.scene->world;
      d = load.scene->threads[0];
      s.duration = load.scene->duration;
      break;
    }
    // Half a turn over a 2.5 mm rod (an instrument shaft), one end dragged down 15 mm at 1 m/s
    // (less than the 2 cm tails) while 0.2 N holds the other: the thread must slide round the
    // rod, not through it.
    case SceneKind::FastPull: {
      const Real R = 2.5e-3, rp = R + r, tail = 0.02;
      s.shapes.push_back(cylinder(R, Vec3::UnitY(), 0.1));
      std::vector<Vec3> p;
      for (int k = 20; k > 0; --k) p.push_back(Vec3(-rp, 0, -tail * k / 20));
      for (int k = 0; k <= 100; ++k) {
        const Real phi = engine::kPi * (1 - k / 100.0);
        p.push_back(Vec3(rp * std::cos(phi), 0, rp * std::sin(phi)));
      }
      for (int k = 1; k <= 20; ++k) p.push_back(Vec3(rp, 0, -tail * k / 20));
      d.length = 0.999 * engine::polylineLength(p);
      d.centerline = p;
      const engine::Thread probe(d);
      const Vec3 end = probe.nodes().back().x;
      d.drives.push_back({-1, {{0, end}, {0.015, end - Vec3(0, 0, 0.015)}}});
      d.loads.push_back({0, Vec3(0, 0, -0.2), Vec3::Zero(), 0, 0});
      s.world.solver.dampingMass = 1.0;
      s.duration = 0.015;
      break;
    }
  }
  if (c.duration > 0) s.duration = c.duration;
  s.world.contact.enabled = sceneHasContacts(c.scene);
  s.world.contact.polyline = c.method.kind == MethodKind::Polyline;
  if (c.method.kind == MethodKind::NoLength) d.lengthConstraint = engine::LengthConstraintKind::None;
  if (c.method.kind == MethodKind::Chord) d.lengthConstraint = engine::LengthConstraintKind::Chord;
  return s;
}

const std::vector<Real>& pendulumSampleTimes() {
  static const std::vector<Real> times = {0.1, 0.2, 0.3};
  return times;
}

namespace {

// The bench's view of either simulator: step, and read the centreline back.
class Simulation {
 public:
  virtual ~Simulation() = default;
  virtual engine::StepReport step() = 0;
  virtual Real time() const = 0;
  virtual Vec3 tip() const = 0;
  virtual Real length() const = 0;         ///< current length [m]
  virtual Real maxElongation() const = 0;  ///< max segment |l / l0 - 1|
  virtual bool broke() const { return false; }
  // Points along the model's own centreline: the Bezier curves of the beam thread, the chords
  // of the rod; `per` points per segment plus the last node.
  virtual std::vector<Vec3> samples(int per) const = 0;
};

class EngineSimulation : public Simulation {
 public:
  explicit EngineSimulation(const SceneSetup& s) : world_(s.world) {
    world_.createThread(s.thread);
    for (const engine::Shape& shape : s.shapes) world_.addShape(shape);
  }
  engine::StepReport step() override { return world_.step(); }
  Real time() const override { return world_.time(); }
  Vec3 tip() const override { return world_.threads().front().nodes().back().x; }
  // Lengths of the Bezier curves, the thread's geometry whatever length its constraint keeps
  // (a chord-constrained thread's own segmentLength is the chord).
  Real length() const override {
    Real L = 0;
    for (const engine::Thread& t : world_.threads())
      for (int i = 0; i < t.segmentCount(); ++i) L += engine::contactCurve(t, i, false).length();
    return L;
  }
  Real maxElongation() const override {
    Real e = 0;
    for (const engine::Thread& t : world_.threads())
      for (int i = 0; i < t.segmentCount(); ++i)
        e = std::max(e, std::abs(engine::contactCurve(t, i, false).length() / t.restLength(i) - 1));
    return e;
  }
  bool broke() const override { return world_.threads().size() > 1; }
  std::vector<Vec3> samples(int per) const override {
    std::vector<Vec3> out;
    const engine::Thread& t = world_.threads().front();
    for (int i = 0; i < t.segmentCount(); ++i) {
      const engine::CubicBezier curve = engine::contactCurve(t, i, false);
      for (int k = 0; k < per; ++k) out.push_back(curve.position(Real(k) / per));
    }
    out.push_back(t.nodes().back().x);
    return out;
  }

 private:
  engine::World world_;
};

class RodSimulation : public Simulation {
 public:
  RodSimulation(const SceneSetup& s, const Method& m)
      : world_(s.world), shapes_(s.shapes), rod_(s.thread, settings(s, m)) {}
  engine::StepReport step() override { return rod_.step(world_, shapes_); }
  Real time() const override { return rod_.time(); }
  Vec3 tip() const override { return rod_.positions().back(); }
  Real length() const override { return rod_.totalLength(); }
  Real maxElongation() const override {
    Real e = 0;
    const auto& x = rod_.positions();
    for (int i = 0; i < rod_.segmentCount(); ++i)
      e = std::max(e, std::abs((x[i + 1] - x[i]).norm() / rod_.restLength(i) - 1));
    return e;
  }
  std::vector<Vec3> samples(int per) const override {
    std::vector<Vec3> out;
    const auto& x = rod_.positions();
    for (int i = 0; i < rod_.segmentCount(); ++i)
      for (int k = 0; k < per; ++k) out.push_back(x[i] + (Real(k) / per) * (x[i + 1] - x[i]));
    out.push_back(x.back());
    return out;
  }

 private:
  static engine::xpbd::RodSettings settings(const SceneSetup& s, const Method& m) {
    engine::xpbd::RodSettings r;
    r.iterations = m.iterations;
    r.substeps = m.substeps;
    r.contacts = s.world.contact.enabled;
    r.selfContact = s.world.contact.enabled && s.world.contact.selfContact;
    r.threadFriction = s.world.contact.threadFriction;
    return r;
  }
  engine::WorldDef world_;
  std::vector<engine::Shape> shapes_;
  engine::xpbd::CosseratRod rod_;
};

std::unique_ptr<Simulation> makeSimulation(const Case& c, const SceneSetup& s) {
  if (c.method.kind == MethodKind::Xpbd) return std::make_unique<RodSimulation>(s, c.method);
  return std::make_unique<EngineSimulation>(s);
}

constexpr int kSamplesPerSegment = 8;

// Deepest overlap of the sampled centreline with the shapes (collision radius r).
Real shapePenetration(const std::vector<Vec3>& pts, const std::vector<engine::Shape>& shapes, Real r) {
  Real worst = 0;
  for (const engine::Shape& s : shapes)
    for (const Vec3& p : pts) worst = std::max(worst, r - s.closest(p).distance);
  return worst;
}

// Deepest overlap of two pieces of the sampled centreline farther apart along it than a fold of
// radius r (pi r) plus a segment, found between the sample polylines.
Real selfPenetration(const std::vector<Vec3>& pts, Real r, Real segmentLength) {
  const int n = static_cast<int>(pts.size()) - 1;
  const Real step = segmentLength / kSamplesPerSegment;
  const int gap = static_cast<int>(std::ceil((engine::kPi * r + segmentLength) / step)) + 1;
  Real worst = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + gap; j < n; ++j) {
      // Cheap reject: the pieces' midpoints farther apart than both half-lengths and 2 r.
      if ((pts[i] - pts[j]).squaredNorm() > (2 * r + 2 * step) * (2 * r + 2 * step)) continue;
      const engine::SegmentPair sp = engine::closestPointsBetweenSegments(pts[i], pts[i + 1], pts[j], pts[j + 1]);
      worst = std::max(worst, 2 * r - sp.distance);
    }
  }
  return worst;
}

// A step whose elongation or speed shows the model has blown up even though it stayed finite.
constexpr Real kExplodedElongation = 1.0;
constexpr double kSlowStepSeconds = 0.5;

}  // namespace

std::vector<Vec3> pendulumReference(bool paperMaterial) {
  Case c;
  c.scene = SceneKind::Pendulum;
  c.method = allMethods({}).front();
  c.paperMaterial = paperMaterial;
  c.segments = 160;
  c.timeStep = 2.5e-4;
  const SceneSetup s = buildScene(c);
  EngineSimulation sim(s);
  std::vector<Vec3> tips;
  for (Real t : pendulumSampleTimes()) {
    while (sim.time() < t - 0.5 * c.timeStep) sim.step();
    tips.push_back(sim.tip());
  }
  return tips;
}

Result runCase(const Case& c, const std::vector<Vec3>* reference) {
  Result res;
  res.c = c;
  const SceneSetup setup = buildScene(c);
  res.c.duration = setup.duration;
  const std::string invalid = !setup.error.empty() ? setup.error
                               : c.scene == SceneKind::Knot && setup.thread.centerline.empty()
                                   ? "the knot does not fit the thread"
                                   : engine::validateThreadDef(setup.thread);
  if (!invalid.empty()) {
    res.failed = true;
    res.reason = "setup: " + invalid;
    return res;
  }
  std::unique_ptr<Simulation> sim = makeSimulation(c, setup);
  const Real r = 0.5 * setup.thread.material.collisionDiameter;
  const Real segment = setup.thread.length / setup.thread.segments;
  const bool contacts = sceneHasContacts(c.scene);
  const int total = static_cast<int>(std::lround(setup.duration / c.timeStep));
  // A knot must still be the same knot at the end (the crossing structure of its closure).
  const bool knot = c.scene == SceneKind::Knot;
  const engine::KnotInvariants knotBefore =
      knot ? engine::openCurveInvariants(sim->samples(kSamplesPerSegment)) : engine::KnotInvariants{};
  std::vector<double> ms;
  ms.reserve(total);
  Real maxElongation = 0, penetration = 0, trajectory = 0;
  double spent = 0;  // wall time of the steps so far [s]
  std::size_t nextSample = 0;
  const auto& times = pendulumSampleTimes();
  for (int k = 0; k < total; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const engine::StepReport rep = sim->step();
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    spent += ms.back() * 1e-3;
    res.steps = k + 1;
    if (rep.nanCount > 0 || rep.solverFailed || rep.diverged) {
      res.failed = true;
      res.reason = rep.nanCount > 0 ? "nan" : rep.solverFailed ? "solver" : "diverged";
      break;
    }
    if (sim->broke()) {
      res.failed = true;
      res.reason = "rupture";
      break;
    }
    maxElongation = std::max(maxElongation, sim->maxElongation());
    if (maxElongation > kExplodedElongation) {
      res.failed = true;
      res.reason = "exploded";
      break;
    }
    if (c.scene == SceneKind::Pendulum && reference != nullptr && nextSample < times.size() &&
        sim->time() >= times[nextSample] - 0.5 * c.timeStep) {
      trajectory = std::max(trajectory, (sim->tip() - (*reference)[nextSample]).norm());
      ++nextSample;
    }
    // Far slower than real time (0.5 s a step on average, 500 times at h = 1 ms) or over the
    // run's budget: the sweep cannot wait for it.
    if (k + 1 < total && ((k >= 1 && spent / (k + 1) > kSlowStepSeconds) || spent > c.budgetSeconds)) {
      res.failed = true;
      res.reason = "timeout";
      break;
    }
    // Penetration every step for shapes; self contact (quadratic) every few steps and at the end.
    if (contacts) {
      const bool last = k + 1 == total;
      const std::vector<Vec3> pts = sim->samples(kSamplesPerSegment);
      penetration = std::max(penetration, shapePenetration(pts, setup.shapes, r));
      if (c.scene == SceneKind::Knot && (k % 10 == 0 || last))
        penetration = std::max(penetration, selfPenetration(pts, r, segment));
      // The centreline itself inside a solid: half the thread has passed through the surface.
      if (penetration > r) {
        res.failed = true;
        res.reason = "penetrated";
      }
    }
  }
  if (knot && !res.failed && !engine::openCurveInvariants(sim->samples(kSamplesPerSegment)).sameKnot(knotBefore)) {
    res.failed = true;
    res.reason = "topology";
  }
  std::sort(ms.begin(), ms.end());
  if (!ms.empty()) res.msPerStep = ms[ms.size() / 2];
  const bool stretch = c.scene == SceneKind::Stretch5 || c.scene == SceneKind::Stretch15;
  res.elongation = stretch ? std::abs(sim->length() / setup.thread.length - 1) : maxElongation;
  if (c.scene == SceneKind::Pendulum && reference != nullptr)
    res.trajectoryError = nextSample == times.size() ? trajectory : -1;
  if (contacts) res.penetration = penetration;
  return res;
}

}  // namespace app::bench
