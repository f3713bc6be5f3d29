#include "engine/solver/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "engine/collision/closest_point.h"
#include "engine/math/bezier.h"
#include "engine/math/so3.h"

namespace engine {
namespace {

// No part of a suture moves this fast; beyond it the step is reported as diverged [m/s].
constexpr Real kDivergenceSpeed = 1e3;
// A contact may end a step this far into a surface, a fraction of the thread radius: the issue's
// penetration limit. Deeper, and deeper than at the start, the step is redone in halves.
constexpr Real kAllowedPenetration = 0.1;

bool stateFinite(const Thread& thread) {
  for (const ThreadNode& n : thread.nodes())
    if (!n.x.allFinite() || !n.q.coeffs().allFinite() || !n.v.allFinite() || !n.w.allFinite()) return false;
  for (const ThreadSegment& s : thread.segments())
    if (!std::isfinite(s.tension)) return false;
  return true;
}

// The two node entries of the row d . p(u) for a point of a segment (eq. 19's H_n through the
// Bernstein weights and eq. 7's control points; DESIGN.md errata); polyline contacts move with
// the straight chord.
int curvePointEntries(const Thread& t, const CurveLocation& at, const Vec3& d, Real sign, bool polyline,
                      RowEntry* out) {
  const int s = at.segment;
  Vec6 J0 = Vec6::Zero(), J1 = Vec6::Zero();
  if (polyline) {
    J0.head<3>() = (1 - at.u) * d;
    J1.head<3>() = at.u * d;
  } else {
    const CubicBezier c = segmentCurve(t.nodes()[s].frame(), t.nodes()[s + 1].frame(), t.restLength(s));
    const auto B = bernstein(at.u);
    J0.head<3>() = (B[0] + B[1]) * d;
    J0.tail<3>() = B[1] * (c.p[1] - c.p[0]).cross(d);
    J1.head<3>() = (B[2] + B[3]) * d;
    J1.tail<3>() = B[2] * (c.p[2] - c.p[3]).cross(d);
  }
  out[0] = {at.thread, s, sign * J0};
  out[1] = {at.thread, s + 1, sign * J1};
  return 2;
}

// The curve location `distance` along the thread from `at` (negative: towards the first node),
// by the segments' rest lengths (their arc lengths); none beyond an end.
std::optional<CurveLocation> alongThread(const Thread& t, CurveLocation at, Real distance) {
  Real s = at.u * t.restLength(at.segment) + distance;
  while (s < 0) {
    if (at.segment == 0) return std::nullopt;
    s += t.restLength(--at.segment);
  }
  while (s > t.restLength(at.segment)) {
    if (at.segment + 1 == t.segmentCount()) return std::nullopt;
    s -= t.restLength(at.segment++);
  }
  at.u = s / t.restLength(at.segment);
  return at;
}

// Where the thread point a jaw radius along the thread from a grasp (side -1 behind, +1 ahead)
// lies across the jaw plane of normal n, from the grasped point; none beyond an end.
std::optional<std::pair<CurveLocation, Real>> acrossJawPlane(const Thread& t, const Grasp& g, Real jawRadius, Real side,
                                                             const Vec3& n, bool polyline) {
  const std::optional<CurveLocation> q = alongThread(t, CurveLocation{g.thread, g.segment, g.u}, side * jawRadius);
  if (!q) return std::nullopt;
  const Vec3 p = contactCurve(t, g.segment, polyline).position(g.u);
  return std::pair{*q, n.dot(contactCurve(t, q->segment, polyline).position(q->u) - p)};
}

}  // namespace

World::Row World::contactRow(const Contact& c, const CurveLocation& a, const CurveLocation& b, const Vec3& d,
                             bool polyline) const {
  Row row;
  row.count = curvePointEntries(threads_[a.thread], a, d, 1, polyline, row.entries);
  if (c.threadThread()) row.count += curvePointEntries(threads_[b.thread], b, d, -1, polyline, row.entries + 2);
  return row;
}

std::pair<Vec3, Vec3> World::contactTangents(const Contact& c) const {
  // The first tangent follows thread a, so that sliding along the thread meets the friction
  // pyramid's face, not its corner.
  const Thread& t = threads_[c.a.thread];
  const Vec3 along = contactCurve(t, c.a.segment, def_.contact.polyline).tangent(c.a.u);
  Vec3 t1 = along - along.dot(c.normal) * c.normal;
  t1 = t1.norm() > 1e-12 * along.norm() ? Vec3(t1.normalized()) : c.normal.unitOrthogonal();
  return {t1, c.normal.cross(t1)};
}

int World::createThread(const ThreadDef& def) {
  threads_.emplace_back(def);
  return static_cast<int>(threads_.size()) - 1;
}

int World::addShape(const Shape& shape) {
  shapes_.push_back(shape);
  buildCollisionShapes({}, 0);
  return static_cast<int>(shapes_.size()) - 1;
}

int World::mountShape(int shape, const ShapeMount& mount) {
  MountedShape m;
  m.shape = shape;
  m.def = mount;
  m.rest = shapes_.at(shape).pose.position;
  mounts_.push_back(m);
  return static_cast<int>(mounts_.size()) - 1;
}

void World::addMountResponses(Real h) {
  const int first = contactRowStart_;  // three rows a contact: normal, two tangents
  for (const MountedShape& m : mounts_) {
    std::vector<std::pair<int, Vec3>> rows;  // row, direction
    for (std::size_t c = 0; c < contacts_.size(); ++c) {
      const Contact& ct = contacts_[c];
      if (ct.threadThread() || ct.shape != m.shape) continue;
      const auto [t1, t2] = contactTangents(ct);
      const Vec3 dirs[3] = {ct.normal, t1, t2};
      for (int d = 0; d < 3; ++d) rows.emplace_back(first + 3 * static_cast<int>(c) + d, dirs[d]);
    }
    const Real inverse = 1 / m.effectiveMass(h);
    for (const auto& [i, di] : rows)
      for (const auto& [j, dj] : rows) problem_.W(i, j) += inverse * di.dot(dj);
  }
}

void World::moveMounts(Real h) {
  for (MountedShape& m : mounts_) {
    Shape& shape = shapes_[m.shape];
    m.velocity = m.freeVelocity(shape.pose.position, h) + m.impulse / m.effectiveMass(h);
    m.force = m.impulse / h;
    m.impulse.setZero();
    shape.pose.position += h * m.velocity;
    shape.velocity = m.velocity;
  }
}

int World::addInstrument(const InstrumentDef& def) {
  InstrumentState s;
  s.def = def;
  s.pose = s.target = s.goal = def.pose;
  s.pose.jaw = s.target.jaw = s.goal.jaw = std::clamp<Real>(def.pose.jaw, 0, def.maxJaw);
  const int id = nextInstrument_++;
  instruments_.emplace(id, s);
  buildCollisionShapes({}, 0);
  passing_.clear();  // keyed by collision shape index
  return id;
}

void World::removeInstrument(int id) {
  const InstrumentState& s = instruments_.at(id);
  if (s.grasp.active())
    instrumentEvents_.push_back({time_, InstrumentEventKind::Drop, id, s.grasp.thread, s.grasp.segment, s.grasp.u, -1});
  for (auto& [nid, n] : needles_)
    if (n.grasp.instrument == id) {
      needleEvents_.push_back({time_, NeedleEventKind::Release, nid, id, n.grasp.angle, 0});
      n.grasp = NeedleGrasp{};
    }
  instruments_.erase(id);
  buildCollisionShapes({}, 0);
  passing_.clear();
}

void World::setInstrumentTarget(int id, const InstrumentPose& target) { instruments_.at(id).target = target; }

void World::buildCollisionShapes(const std::map<int, InstrumentPose>& next, Real h) {
  collisionShapes_ = shapes_;
  shapeOwner_.assign(shapes_.size(), -1);
  for (const auto& [id, s] : instruments_) {
    const auto q = next.find(id);
    const InstrumentShapes parts = instrumentShapes(s.def, s.pose, q != next.end() ? q->second : s.pose, h);
    collisionShapes_.insert(collisionShapes_.end(), parts.begin(), parts.end());
    shapeOwner_.insert(shapeOwner_.end(), kInstrumentShapes, id);
  }
  shapeNeedle_.assign(collisionShapes_.size(), -1);
  for (const auto& [id, n] : needles_) {
    const std::vector<Shape> parts = needleShapes(n.def, n.pose, needlePoseAfter(n, next), h);
    collisionShapes_.insert(collisionShapes_.end(), parts.begin(), parts.end());
    shapeOwner_.insert(shapeOwner_.end(), parts.size(), -1);
    shapeNeedle_.insert(shapeNeedle_.end(), parts.size(), id);
  }
}

int World::dropPinchedContacts(Real h) {
  // A kinematic body cannot be stopped: one that presses the thread against another surface with
  // no room left between them (a jaw lowered onto thread lying on the dome) asks of the thread two
  // contacts no motion keeps, and the solve answered them with impulses no thread carries (62 N
  // two steps after touching, and the thread broke: tests/engine/rigid/pinch_test.cpp). The thread
  // stays on the surface that ranks first (static and mounted shapes, then needles, then
  // instruments in id order, and within one its shaft, upper jaw, lower jaw) and the other passes
  // through it there, as a real jaw squeezes into silicone: its contacts go where they press the
  // thread on that surface, and they stay gone until the two are clear of each other (once past
  // the centreline they would push the thread on through the surface). Jaws closing on thread
  // they do not hold squeeze it between them alike (9.7 MN in one step: pinch_test.cpp).
  const auto rank = [this](int shape) {
    if (shapeOwner_[shape] >= 0) return 2 + kInstrumentShapes * shapeOwner_[shape] + instrumentPart(shape);
    return shapeNeedle_[shape] >= 0 ? 1 : 0;
  };
  const auto key = [](const Contact& c) { return std::tuple<int, int, int>(c.a.thread, c.shape, c.a.segment); };
  const auto radius = [this](const Contact& c) { return 0.5 * threads_[c.a.thread].material().collisionDiameter; };
  for (auto it = passing_.begin(); it != passing_.end();) {
    const bool overlapping = std::any_of(contacts_.begin(), contacts_.end(),
                                         [&](const Contact& c) { return !c.threadThread() && key(c) == *it && c.gap < 0; });
    it = overlapping ? std::next(it) : passing_.erase(it);
  }
  // How far a moving surface closes on the thread at a contact in the step.
  const auto closing = [&](const Contact& c) {
    return h * std::max<Real>(0, collisionShapes_[c.shape].velocityAt(c.pointB).dot(c.normal));
  };
  // A gap as the rows can give it: with `openOnly`, overlaps count as none (an overlapping
  // contact may go no deeper, but need not come out in the step).
  const auto given = [](bool openOnly, Real gap) { return openOnly ? std::max<Real>(0, gap) : gap; };
  // The room at `point` of `thread` (near `segment`, or anywhere for -1) towards the surfaces it
  // touches that rank above `rankLimit`: their gaps there, less what they close in the step;
  // `facing`: only those that face `push` (from the others the thread squeezes out sideways).
  const auto surfaceRoom = [&](int thread, int segment, const Vec3& point, const Vec3& push, int rankLimit, bool facing,
                               bool openOnly) {
    const Real r = 0.5 * threads_[thread].material().collisionDiameter;
    Real least = std::numeric_limits<Real>::infinity();
    for (const Contact& c : contacts_) {
      if (c.threadThread() || c.a.thread != thread || rank(c.shape) >= rankLimit) continue;
      if (segment >= 0 && std::abs(c.a.segment - segment) > 1) continue;
      const Shape& other = collisionShapes_[c.shape];
      const SurfacePoint sp = c.triangle < 0 ? other.closest(point) : other.closestOnTriangle(c.triangle, point);
      if (facing && sp.normal.dot(push) > -std::sqrt(0.5)) continue;
      const Real otherClosing = h * std::max<Real>(0, other.velocityAt(sp.point).dot(sp.normal));
      least = std::min(least, given(openOnly, sp.distance - r - def_.contact.tolerance) - otherClosing);
    }
    return least;
  };
  // The room a yielding contact's thread point has towards the higher-ranked surfaces, less what
  // the yielding surface closes in the step.
  const auto room = [&](const Contact& yielding, bool facing, bool openOnly = false) {
    return surfaceRoom(yielding.a.thread, -1, yielding.pointA, yielding.normal, rank(yielding.shape), facing, openOnly) -
           closing(yielding);
  };
  // A strand pressed onto another strand that lies on a higher-ranked surface (a wrap under a
  // driver's jaw onto the tail on the dome) has no more room: the gap between the two strands
  // and the lower one's room on that surface, less what the yielding surface closes.
  const auto stackedRoom = [&](const Contact& yielding, bool openOnly = false) {
    Real least = std::numeric_limits<Real>::infinity();
    for (const Contact& c : contacts_) {
      if (!c.threadThread()) continue;
      // The yielding thread point as c's a or b; n from the other strand towards it.
      const bool isA = c.a.thread == yielding.a.thread && std::abs(c.a.segment - yielding.a.segment) <= 1;
      const bool isB = c.b.thread == yielding.a.thread && std::abs(c.b.segment - yielding.a.segment) <= 1;
      if (!isA && !isB) continue;
      const CurveLocation& under = isA ? c.b : c.a;
      const Vec3 n = isA ? c.normal : Vec3(-c.normal);
      if (n.dot(yielding.normal) > -std::sqrt(0.5)) continue;  // not beneath it, seen from the surface
      least = std::min(least, given(openOnly, c.gap) + surfaceRoom(under.thread, under.segment, isA ? c.pointB : c.pointA,
                                                                   -n, rank(yielding.shape), true, openOnly));
    }
    return least - closing(yielding);
  };
  const auto allowance = [&](const Contact& c) { return kAllowedPenetration * radius(c); };
  // A pinch: no room between the two surfaces for the thread, either overlapping past the
  // allowance after the step, or jammed: a surface closing on thread that touches the other,
  // with less open gap between them than it closes (a jaw lowered at 5 mm/s closes 5 um a step,
  // under the allowance, and the rows asked 6.4 N of a thread nothing pulls:
  // Pinch.ClosedJawsPressedSlowlyOnThreadOnAPlaneLetItThrough). Round it the yielding surface has
  // sunk into the thread too, and its contacts there push the thread apart along itself, which
  // it cannot stretch to: those that overlap, or will in the step, where the thread lies on the
  // other surface go too.
  std::vector<std::size_t> seeds;
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const Contact& c = contacts_[i];
    if (c.threadThread() || rank(c.shape) == 0) continue;
    const bool overlapping = c.gap + std::min(room(c, true), stackedRoom(c)) < -allowance(c);
    const bool jammed = closing(c) > 0 && given(true, c.gap) + std::min(room(c, true, true), stackedRoom(c, true)) < 0;
    if (passing_.count(key(c)) || overlapping || jammed) seeds.push_back(i);
  }
  for (std::size_t i : seeds) {
    const Contact& p = contacts_[i];
    passing_.insert(key(p));
    const Real reach = collisionShapes_[p.shape].radius + 2 * radius(p);
    for (const Contact& c : contacts_)
      if (c.shape == p.shape && c.a.thread == p.a.thread && c.gap < closing(c) && (c.pointA - p.pointA).norm() < reach &&
          std::min(room(c, false), stackedRoom(c)) < allowance(c))
        passing_.insert(key(c));
  }
  const std::size_t before = contacts_.size();
  contacts_.erase(std::remove_if(contacts_.begin(), contacts_.end(),
                                 [&](const Contact& c) { return !c.threadThread() && passing_.count(key(c)); }),
                  contacts_.end());
  return static_cast<int>(before - contacts_.size());
}

void World::forgetPartedCutEnds() {
  // The two ends a cut made start where the node was, overlapping by a whole diameter: the
  // blades part them, not a contact (pushing them apart a diameter in one step is no contact's
  // correction). They collide again once they are clear of each other.
  cutEnds_.erase(std::remove_if(cutEnds_.begin(), cutEnds_.end(),
                                [this](const CutEnds& e) {
                                  const Thread& head = threads_[e.head];
                                  const Thread& tail = threads_[e.tail];
                                  const Real clear = 0.5 * (head.material().collisionDiameter +
                                                            tail.material().collisionDiameter);
                                  return (head.nodes().back().x - tail.nodes().front().x).norm() > clear;
                                }),
                 cutEnds_.end());
}

void World::dropHeldContacts() {
  // Between the closed jaws, inside their length: the region the attachment holds, on the
  // stretch of thread that runs through it from the grasped point. Thread that comes back into
  // the region (a wrap round the closed jaws crossing the groove between them) is not held there
  // and collides with the jaws.
  // Within the closed jaws' length, `width` jaw radii of their axis across them and `depth` jaw
  // radii of the plane between them.
  auto inJaws = [](const InstrumentState& s, const Vec3& p, Real depth = 1, Real width = 1) {
    const Vec3 local = s.pose.orientation.conjugate() * (p - s.pose.tip);
    const InstrumentGeometry& g = s.def.geometry;
    return local.x() > -g.jawLength - g.jawRadius && local.x() < g.jawRadius &&
           std::abs(local.z()) < depth * g.jawRadius && std::abs(local.y()) < width * g.jawRadius;
  };
  // The held stretch is shielded by the jaws: any other shape reaches it only through them, and
  // jaws pressed into the dome (instruments feel it only as a penalty, Instruments) carry the
  // thread they hold in with them. Shielded as far again beyond the jaws' width as the thread
  // leaves them in their plane (the jaw-plane rows' points, a jaw radius along it) and bends out.
  // Kept, the dome's contacts and the grasp's rows asked what no motion gives: 20 kN in one step
  // on thread the jaws took 47 um above the dome and held 0.1 mm lower, their straight axis under
  // its curve (README, "Not done yet"); jaws holding thread
  // pressed 0.6 mm into a plane broke it when shielded only across their width
  // (Pinch.JawsHoldingThreadPressedIntoThePlaneCarryItIn).
  constexpr Real kShieldWidth = 2;
  using Stretch = std::pair<int, int>;  // first and last segment
  auto stretchFrom = [&](const InstrumentState& s, Real width) {
    const auto& nodes = threads_[s.grasp.thread].nodes();
    int first = s.grasp.segment, last = s.grasp.segment;
    while (first > 0 && inJaws(s, nodes[first].x, 1, width)) --first;
    while (last + 2 < static_cast<int>(nodes.size()) && inJaws(s, nodes[last + 1].x, 1, width)) ++last;
    return Stretch{first, last};
  };
  std::map<int, std::pair<Stretch, Stretch>> stretches;  // instrument id -> held, shielded
  for (const auto& [id, s] : instruments_)
    if (s.grasp.active()) stretches[id] = {stretchFrom(s, 1), stretchFrom(s, kShieldWidth)};
  auto held = [&](const Contact& c) {
    if (c.threadThread()) return false;
    for (const auto& [id, both] : stretches) {
      const InstrumentState& s = instruments_.at(id);
      const bool own = shapeOwner_[c.shape] == id;
      const Stretch& range = own ? both.first : both.second;
      if (s.grasp.thread == c.a.thread && c.a.segment >= range.first && c.a.segment <= range.second &&
          inJaws(s, c.pointA, 1, own ? 1 : kShieldWidth))
        return true;
    }
    return false;
  };
  // Inside scissor blades closed below the cutting angle (within their length and width, and three
  // jaw radii of the plane between them: both blades whole, their axes at most 1.75 radii out):
  // the thread there is cut (Thread::splitAtNode at the blades) and its ends lie in the blades'
  // shear plane. Real blades shear past each other; the two capsules close onto each other,
  // squeezed the ends between them as they closed to 0 rad (111 kN on the blades in one step,
  // Cut.ScissorsCutTheThreadInTwoWhoseLengthsAddUp) and held an end that whipped 2 mm sideways
  // into one past its axis (0.64 mm deep, the exercise's tail cut under 7.6 N).
  auto inBlades = [&](const Contact& c) {
    if (c.threadThread() || shapeOwner_[c.shape] < 0) return false;
    const InstrumentState& s = instruments_.at(shapeOwner_[c.shape]);
    return s.def.kind == InstrumentKind::Scissors && s.pose.jaw < s.def.graspAngle && inJaws(s, c.pointA, 3);
  };
  contacts_.erase(std::remove_if(contacts_.begin(), contacts_.end(),
                                 [&](const Contact& c) { return held(c) || inBlades(c); }),
                  contacts_.end());
  // The two ends a cut made (forgetPartedCutEnds) do not collide with each other.
  auto cutPair = [this](const Contact& c) {
    if (!c.threadThread()) return false;
    for (const CutEnds& e : cutEnds_) {
      const int last = threads_[e.head].segmentCount() - 1;
      if ((c.a.thread == e.head && c.a.segment == last && c.b.thread == e.tail && c.b.segment == 0) ||
          (c.b.thread == e.head && c.b.segment == last && c.a.thread == e.tail && c.a.segment == 0))
        return true;
    }
    return false;
  };
  contacts_.erase(std::remove_if(contacts_.begin(), contacts_.end(), cutPair), contacts_.end());
}

void World::remapGrasps(int thread, int tail, int firstTail, int lost) {
  for (auto& [id, s] : instruments_) {
    Grasp& g = s.grasp;
    if (!g.active() || g.thread != thread) continue;
    if (g.segment == lost) {
      instrumentEvents_.push_back({time_, InstrumentEventKind::Drop, id, g.thread, g.segment, g.u, -1});
      g = Grasp{};
    } else if (g.segment >= firstTail) {
      g.thread = tail;
      g.segment -= firstTail;
    }
  }
  remapNeedles(thread, tail, firstTail, lost);
}

void World::updateJaws(const std::map<int, Real>& jawBefore) {
  for (auto& [id, s] : instruments_) {
    const Real closeAt = s.def.graspAngle;
    const bool closing = jawBefore.at(id) >= closeAt && s.pose.jaw < closeAt;
    if (s.grasp.active() && s.pose.jaw >= closeAt) {
      instrumentEvents_.push_back(
          {time_, InstrumentEventKind::Release, id, s.grasp.thread, s.grasp.segment, s.grasp.u, -1});
      s.grasp = Grasp{};
    }
    if (!closing || needleHeldBy(id) >= 0) continue;
    const JawCapture c = captureBetweenJaws(s.def, s.pose, threads_, def_.contact.polyline);
    if (c.thread < 0) continue;
    if (s.def.kind == InstrumentKind::NeedleDriver) {
      s.grasp = Grasp{c.thread, c.segment, c.u, c.anchor};
      const Vec3 normal = s.pose.orientation * Vec3::UnitZ();
      for (int side = 0; side < 2; ++side) {
        const auto q = acrossJawPlane(threads_[c.thread], s.grasp, s.def.geometry.jawRadius, 2 * side - 1, normal,
                                      def_.contact.polyline);
        if (q) s.grasp.planeOffset[side] = q->second;
      }
      instrumentEvents_.push_back({time_, InstrumentEventKind::Grasp, id, c.thread, c.segment, c.u, -1});
      continue;
    }
    // The blades cut at the nearest node: a cut inside a segment would need a new rest shape
    // for both halves; the node keeps every segment whole, so the lengths add up exactly.
    const int node = c.segment + (c.u < 0.5 ? 0 : 1);
    if (node <= 0 || node >= threads_[c.thread].nodeCount() - 1) continue;  // at a free end: nothing to cut off
    Thread tail = threads_[c.thread].splitAtNode(node);
    threads_.push_back(std::move(tail));
    const int newThread = static_cast<int>(threads_.size()) - 1;
    // The head's last segment is a new one: a pair it headed no longer applies.
    cutEnds_.erase(std::remove_if(cutEnds_.begin(), cutEnds_.end(),
                                  [&](const CutEnds& e) { return e.head == c.thread; }),
                   cutEnds_.end());
    cutEnds_.push_back({c.thread, newThread});
    instrumentEvents_.push_back({time_, InstrumentEventKind::Cut, id, c.thread, node, 0, newThread});
    remapGrasps(c.thread, newThread, node, -1);
  }
}

void World::buildRows(Real h) {
  const ContactSettings& cs = def_.contact;
  rows_.clear();
  std::vector<RowKind> kind;
  std::vector<Real> target, reg, friction, warm;

  // The paper's solver: the length constraints are rows of the same Gauss-Seidel.
  for (int k = 0; k < static_cast<int>(threads_.size()); ++k) {
    if (!prepared_[k]) continue;
    const auto& lengthRows = solvers_[k].lengthRows();
    for (int i = 0; i < static_cast<int>(lengthRows.size()); ++i) {
      Row row;
      row.entries[0] = lengthRows[i].first;
      row.entries[1] = lengthRows[i].second;
      row.count = 2;
      rows_.push_back(row);
      kind.push_back(RowKind::Bilateral);
      target.push_back(lengthRows[i].rhs);
      reg.push_back(lengthRows[i].reg);
      friction.push_back(0);
      warm.push_back(-h * threads_[k].segments()[i].tension);  // lambda = -h T
    }
  }

  // Contacts, eq. 19-22: a normal row and two tangent rows each.
  contactRowStart_ = static_cast<int>(rows_.size());
  for (const Contact& c : contacts_) {
    const auto [t1, t2] = contactTangents(c);
    const Vec3 dirs[3] = {c.normal, t1, t2};
    const auto found = warmStart_.find(c.key());
    for (int d = 0; d < 3; ++d) {
      rows_.push_back(contactRow(c, c.a, c.b, dirs[d], cs.polyline));
      kind.push_back(d == 0 ? RowKind::Normal : RowKind::Tangent);
      // A separated contact may close its gap within the step (no tunnelling); a penetrating one
      // may not go deeper. Pushing it out is the end-of-step projection's (projectContacts): a
      // push-out velocity, depth / h, would stay in the thread as energy, and the more so the
      // smaller a subdivided step.
      const Real gapTarget = c.gap >= 0 ? -c.gap / h : 0;
      // On a moving shape the gap closes relative to its surface, and friction acts on the
      // sliding relative to it.
      const Real surface = c.threadThread() ? 0 : dirs[d].dot(collisionShapes_[c.shape].velocityAt(c.pointB));
      target.push_back((d == 0 ? gapTarget : 0) + surface);
      reg.push_back(0);
      friction.push_back(d == 0 ? c.friction : 0);
      const Real w = found != warmStart_.end() ? found->second.dot(dirs[d]) : 0;
      warm.push_back(d == 0 ? std::max<Real>(0, w) : w);
    }
  }

  // Jaw faces: closed jaws clamp the thread across their width, so it leaves them in the jaw plane
  // (normal to their opening direction z): per side, the point a jaw radius along the thread from
  // the grasp is kept level with it across that plane. A point grasp alone lets the thread pivot
  // there, and jaws turning about their axis sweep through it (0.93 mm deep in the first throw).
  // The thread is held as it lay when grasped (Grasp::planeOffset), not snapped into the plane:
  // snapped, a second driver closing on a straight stretch another holds, at an angle to it, asked
  // of the inextensible stretch a turn it can only make by stretching (455 N in one step).
  planeRows_ = 0;
  for (const auto& [id, s] : instruments_) {
    const Grasp& g = s.grasp;
    if (!g.active() || !prepared_[g.thread]) continue;
    const Thread& t = threads_[g.thread];
    const Vec3 normal = nextPose_.at(id).orientation * Vec3::UnitZ();
    const CurveLocation at{g.thread, g.segment, g.u};
    for (int side = 0; side < 2; ++side) {
      const auto q = acrossJawPlane(t, g, s.def.geometry.jawRadius, 2 * side - 1, normal, cs.polyline);
      if (!q) continue;
      Row row;
      row.count = curvePointEntries(t, q->first, normal, 1, cs.polyline, row.entries);
      row.count += curvePointEntries(t, at, normal, -1, cs.polyline, row.entries + row.count);
      rows_.push_back(row);
      kind.push_back(RowKind::Bilateral);
      target.push_back((g.planeOffset[side] - q->second) / h);
      reg.push_back(0);
      friction.push_back(0);
      warm.push_back(0);
      ++planeRows_;
    }
  }

  // Grasps: three bilateral rows tying the thread point p(u) (the contacts' Bernstein-weight
  // entries) to the jaw point where it ends the step; the target closes the whole error. Swage
  // attachments: the same three rows, to the swage where the needle ends the step.
  // The jaws hold the thread through its surface over about a jaw radius, which stretches as the
  // thread does: a grasp gives r_j / (E A) a newton (2.9 um for the 3-0). Two grasps on a straight
  // stretch are dependent through its inextensibility, and held rigid the least mismatch of their
  // targets (33 nm in a step) read 117 N (Grasp.SecondDriverTakesAHeldThreadAsItLies).
  graspRows_.clear();
  auto attach = [&](const Grasp& g, const Vec3& anchor, Real compliance) {
    if (!g.active() || !prepared_[g.thread]) return false;
    const Thread& t = threads_[g.thread];
    const Vec3 p0 = contactCurve(t, g.segment, cs.polyline).position(g.u);
    for (int d = 0; d < 3; ++d) {
      Row row;
      row.count = curvePointEntries(t, CurveLocation{g.thread, g.segment, g.u}, Vec3::Unit(d), 1, cs.polyline,
                                    row.entries);
      rows_.push_back(row);
      kind.push_back(RowKind::Bilateral);
      target.push_back((anchor(d) - p0(d)) / h);
      reg.push_back(compliance / (h * h));
      friction.push_back(0);
      warm.push_back(0);
    }
    return true;
  };
  for (const auto& [id, s] : instruments_) {
    const InstrumentPose& end = nextPose_.at(id);
    const Real compliance =
        s.grasp.active() ? s.def.geometry.jawRadius / threads_[s.grasp.thread].material().axialStiffness() : 0;
    if (attach(s.grasp, end.tip + end.orientation * s.grasp.anchor, compliance)) graspRows_.push_back(id);
  }
  needleRows_.clear();
  for (const auto& [id, n] : needles_)
    if (attach(n.attachment, needlePoseAfter(n, nextPose_).toWorld(n.attachment.anchor), 0)) needleRows_.push_back(id);

  const int R = static_cast<int>(rows_.size());
  problem_.kind = kind;
  problem_.friction = friction;
  problem_.target = Eigen::Map<VecX>(target.data(), R);
  problem_.reg = Eigen::Map<VecX>(reg.data(), R);
  lambda_ = Eigen::Map<VecX>(warm.data(), R);
}

void World::assembleDelassus(const std::vector<Row>& rows, MatX& W, RowResponses& out) {
  const int R = static_cast<int>(rows.size());
  const int K = static_cast<int>(threads_.size());
  W.setZero(R, R);
  // Per thread: responses to the rows that touch it, then their products with those rows.
  out.rowsOf.assign(K, {});
  for (int r = 0; r < R; ++r)
    for (int e = 0; e < rows[r].count; ++e) {
      auto& list = out.rowsOf[rows[r].entries[e].thread];
      if (list.empty() || list.back() != r) list.push_back(r);
    }
  out.dv.resize(K);
  out.dmu.resize(K);
  std::vector<std::vector<RowEntry>> columns;
  for (int k = 0; k < K; ++k) {
    const std::vector<int>& mine = out.rowsOf[k];
    if (mine.empty()) continue;
    columns.assign(mine.size(), {});
    for (std::size_t c = 0; c < mine.size(); ++c) {
      const Row& row = rows[mine[c]];
      for (int e = 0; e < row.count; ++e)
        if (row.entries[e].thread == k) columns[c].push_back(row.entries[e]);
    }
    solvers_[k].responses(columns, out.dv[k], out.dmu[k]);
    for (std::size_t c = 0; c < mine.size(); ++c)
      for (std::size_t rr = 0; rr < mine.size(); ++rr)
        for (const RowEntry& e : columns[rr]) W(mine[rr], mine[c]) += e.J.dot(out.dv[k][e.node].col(c));
  }
}

void World::solveContacts(const WorldDef& def, StepReport& report) {
  const int R = static_cast<int>(rows_.size());
  const int K = static_cast<int>(threads_.size());
  problem_.base.setZero(R);
  for (int r = 0; r < R; ++r)
    for (int e = 0; e < rows_[r].count; ++e)
      problem_.base(r) += solvers_[rows_[r].entries[e].thread].baseVelocity(rows_[r].entries[e]);
  assembleDelassus(rows_, problem_.W, responses_);
  addMountResponses(def.timeStep);
  const std::vector<std::vector<int>>& rowsOf = responses_.rowsOf;

  // Two instruments holding the same point (or one the swaged end) give dependent rows, with
  // their jaw-plane rows: at least a compliance far below any physical one (on top of the grasps'
  // own, buildRows) keeps the free block regular.
  const int graspStart = R - 3 * static_cast<int>(graspRows_.size() + needleRows_.size()) - planeRows_;
  for (int i = graspStart; i < R; ++i) problem_.reg(i) = std::max(problem_.reg(i), 1e-12 * problem_.W(i, i));

  const SolverSettings& s = def.solver;
  const ConstraintSolution sol = s.method == ConstraintSolver::Direct
                                     ? solveActiveSet(problem_, s.maxIterations, s.tolerance, lambda_)
                                     : solveProjectedGaussSeidel(problem_, s.maxIterations, s.tolerance, lambda_);
  report.iterations = sol.iterations;
  report.residual = std::max(report.residual, sol.residual);

  for (int k = 0; k < K; ++k) {
    if (rowsOf[k].empty()) continue;
    VecX lk(rowsOf[k].size());
    for (std::size_t c = 0; c < rowsOf[k].size(); ++c) lk(c) = lambda_(rowsOf[k][c]);
    const int n = threads_[k].nodeCount();
    dv_[k].resize(n);
    for (int i = 0; i < n; ++i) dv_[k][i] = responses_.dv[k][i] * lk;
    if (responses_.dmu[k].rows() > 0) {
      const VecX dmu = responses_.dmu[k] * lk;
      dmu_[k].assign(dmu.data(), dmu.data() + dmu.size());
    }
  }
  int r = 0;
  for (int k = 0; k < K; ++k) {
    if (!prepared_[k]) continue;
    const int m = static_cast<int>(solvers_[k].lengthRows().size());
    lengthImpulse_[k].assign(lambda_.data() + r, lambda_.data() + r + m);
    r += m;
  }
  std::map<std::uint64_t, Vec3> warm;
  for (Contact& c : contacts_) {
    c.impulse = lambda_.segment<3>(r);
    const auto [t1, t2] = contactTangents(c);
    const Vec3 impulse = c.impulse(0) * c.normal + c.impulse(1) * t1 + c.impulse(2) * t2;
    warm[c.key()] = impulse;
    if (!c.threadThread() && shapeOwner_[c.shape] >= 0) {
      InstrumentState& owner = instruments_.at(shapeOwner_[c.shape]);
      owner.contactImpulse += std::abs(c.impulse(0));
      owner.jawLoad += impulse.dot(jawOpeningRate(owner.def, owner.pose, instrumentPart(c.shape), c.pointB));
    }
    for (MountedShape& m : mounts_)
      if (!c.threadThread() && c.shape == m.shape) m.impulse -= impulse;  // the thread's, reversed
    r += 3;
  }
  warmStart_ = std::move(warm);
  r += planeRows_;
  for (int id : graspRows_) {
    instruments_.at(id).graspImpulse += lambda_.segment<3>(r);
    r += 3;
  }
}

StepReport World::step() {
  breakEvents_.clear();
  instrumentEvents_.clear();
  needleEvents_.clear();
  for (auto& [id, n] : needles_) {
    n.impulses.clear();
    n.swageImpulse.setZero();
    n.contactImpulse = 0;
  }
  // Kinematic bodies (DESIGN.md step 1): this step's goal, the target under the speed limits.
  std::map<int, Real> jawBefore;
  for (auto& [id, s] : instruments_) {
    s.goal = limitedStep(s.def, s.pose, s.target, def_.timeStep);
    s.contactImpulse = 0;
    s.graspImpulse.setZero();
    jawBefore[id] = s.pose.jaw;
  }
  stepEnd_ = time_ + def_.timeStep;
  StepReport report = advance(def_.timeStep, 0);
  for (auto& [id, s] : instruments_) {
    s.contactForce = s.contactImpulse / def_.timeStep;
    s.graspForce = s.graspImpulse.norm() / def_.timeStep;
  }
  finishNeedleLoads(def_.timeStep);
  updateNeedleJaws(jawBefore);
  updateJaws(jawBefore);
  buildCollisionShapes({}, 0);
  ++steps_;
  report.time = time_;
  return report;
}

World::Snapshot World::snapshot() const {
  Snapshot s{{}, {}, warmStart_, instruments_, needles_, mounts_, {}, passing_, time_, breakEvents_.size(),
             instrumentEvents_.size(), needleEvents_.size()};
  for (const MountedShape& m : mounts_) s.mountPositions.push_back(shapes_[m.shape].pose.position);
  for (const Thread& t : threads_) {
    s.nodes.push_back(t.nodes());
    std::vector<Real>& tension = s.tensions.emplace_back();
    for (const ThreadSegment& seg : t.segments()) tension.push_back(seg.tension);
  }
  return s;
}

void World::restore(const Snapshot& s) {
  for (std::size_t k = 0; k < s.nodes.size(); ++k) {
    threads_[k].nodes() = s.nodes[k];
    for (std::size_t i = 0; i < s.tensions[k].size(); ++i) threads_[k].segments()[i].tension = s.tensions[k][i];
  }
  warmStart_ = s.warmStart;
  passing_ = s.passing;
  instruments_ = s.instruments;
  time_ = s.time;
  breakEvents_.resize(s.events);
  instrumentEvents_.resize(s.instrumentEvents);
  needles_ = s.needles;
  needleEvents_.resize(s.needleEvents);
  mounts_ = s.mounts;
  for (std::size_t i = 0; i < mounts_.size(); ++i) shapes_[mounts_[i].shape].pose.position = s.mountPositions[i];
}

StepReport World::advance(Real h, int depth) {
  // Backward Euler linearised once is only as good as its linearisation: a step in which nodes'
  // axes or segment chords turn far (a coiled thread released, a whip) is redone as two half
  // steps, down to a 32nd of h. A node's spin about its own axis does not count: it moves no
  // control point of the curve (eq. 7 uses the axis alone), and the beams' torsion is linear in
  // it. The criterion depends on the state alone, so replays stay deterministic. Threads break
  // only at the end of a step that is kept, so that a violent step's tensions break nothing.
  constexpr int kMaxDepth = 5;
  constexpr Real kMaxTurn = 0.3;  // turn of a node's axis or of a segment's chord in one step [rad]
  WorldDef def = def_;
  def.timeStep = h;
  Snapshot before = snapshot();
  StepReport report = stepOnce(def, before);
  // Kinematic jaws opening inside a wrap that cannot give stretch the inextensible thread round
  // them until it breaks (JawTorque tests): jaws whose drive cannot open against the thread stay
  // where they are for the rest of the step.
  if (const std::vector<int> stalled = stalledJaws(before, h); !stalled.empty()) {
    restore(before);
    for (int id : stalled) {
      InstrumentState& s = instruments_.at(id);
      s.goal.jaw = s.pose.jaw;
    }
    before = snapshot();
    report = stepOnce(def, before);
    report.stalledJaws = static_cast<int>(stalled.size());
  }
  auto keep = [this](StepReport& r) {
    breakThreads(r);
    return r;
  };
  if (depth >= kMaxDepth) return keep(report);
  // The geometric stiffness of taut segments is built with the tension of the previous step. When
  // a load comes on suddenly (the first step, a yank) that tension is far too low: redo the step
  // once with the tension it found.
  bool jumped = false;
  for (std::size_t k = 0; k < before.tensions.size(); ++k) {
    const Thread& now = threads_[k];
    for (int i = 0; i < now.segmentCount(); ++i) {
      const Real after = now.segments()[i].tension;
      jumped |= after > 2 * std::max<Real>(before.tensions[k][i], 0) + 1e-3 * now.material().ruptureForce;
    }
  }
  if (jumped) {
    Snapshot retry = before;
    for (std::size_t k = 0; k < retry.tensions.size(); ++k)
      for (std::size_t i = 0; i < retry.tensions[k].size(); ++i) retry.tensions[k][i] = threads_[k].segments()[i].tension;
    restore(retry);
    report = stepOnce(def, before);
  }
  // Measured on the step's displacement, not on the velocities, so that quasi-static relaxation
  // (velocities zeroed) is judged too; a step that ends far off the rest lengths is violent too.
  constexpr Real kMaxElongation = 1e-2;
  bool violent = report.nanCount > 0 || report.solverFailed || report.contactOverrun ||
                 report.maxElongation > kMaxElongation;
  for (std::size_t k = 0; k < before.nodes.size() && !violent; ++k) {
    const auto& now = threads_[k].nodes();
    const auto& was = before.nodes[k];
    const auto turnsFar = [&](const Vec3& a, const Vec3& b) {
      return a.cross(b).norm() > std::sin(kMaxTurn) * a.norm() * b.norm() || a.dot(b) < 0;
    };
    for (std::size_t i = 0; i < now.size(); ++i) violent |= turnsFar(was[i].q * Vec3::UnitX(), now[i].q * Vec3::UnitX());
    for (std::size_t i = 0; i + 1 < now.size(); ++i) violent |= turnsFar(was[i + 1].x - was[i].x, now[i + 1].x - now[i].x);
  }
  if (!violent) return keep(report);
  restore(before);
  const StepReport a = advance(0.5 * h, depth + 1);
  const StepReport b = advance(0.5 * h, depth + 1);
  return merge(a, b);
}

std::vector<int> World::stalledJaws(const Snapshot& before, Real h) const {
  std::vector<int> out;
  for (const auto& [id, s] : instruments_) {
    const bool opened = s.pose.jaw > before.instruments.at(id).pose.jaw;
    if (opened && s.jawLoad > s.def.maxJawTorque * h) out.push_back(id);
  }
  return out;
}

StepReport World::merge(const StepReport& a, const StepReport& b) {
  StepReport r = b;
  r.maxElongation = std::max(a.maxElongation, b.maxElongation);
  r.maxTension = std::max(a.maxTension, b.maxTension);
  r.iterations = std::max(a.iterations, b.iterations);
  r.residual = std::max(a.residual, b.residual);
  r.nanCount = a.nanCount + b.nanCount;
  r.diverged = a.diverged || b.diverged;
  r.solverFailed = a.solverFailed || b.solverFailed;
  r.breaks = a.breaks + b.breaks;
  r.contacts = std::max(a.contacts, b.contacts);
  r.maxThreadPenetration = std::max(a.maxThreadPenetration, b.maxThreadPenetration);
  r.maxShapePenetration = std::max(a.maxShapePenetration, b.maxShapePenetration);
  r.contactOverrun = a.contactOverrun || b.contactOverrun;
  r.substeps = a.substeps + b.substeps;
  r.maxGraspError = std::max(a.maxGraspError, b.maxGraspError);
  r.pinched = std::max(a.pinched, b.pinched);
  r.stalledJaws = std::max(a.stalledJaws, b.stalledJaws);
  return r;
}

StepReport World::stepOnce(const WorldDef& def, const Snapshot& before) {
  StepReport report;
  for (auto& [id, s] : instruments_) s.jawLoad = 0;
  const int K = static_cast<int>(threads_.size());
  solvers_.resize(K);
  prepared_.assign(K, 0);
  for (int k = 0; k < K; ++k) {
    threads_[k].relaxRestShape(time_ + def.timeStep);  // like the loads, at the end of the step
    prepared_[k] = solvers_[k].prepare(threads_[k], def, time_, k);
    report.solverFailed |= !prepared_[k];
  }

  // Contacts at the start-of-step positions, with those the contact-free motion would close in the
  // step (up to two segment lengths: beyond that the step is subdivided anyway). The free motion,
  // not the start velocity, so that a thread set moving by a force in this step is caught too.
  Real longest = 0;
  motion_.resize(K);
  // The instruments' share of the way to their goal in this (sub)step: contacts are found at
  // the start poses, with the surfaces' velocities over the step.
  nextPose_.clear();
  const Real remaining = stepEnd_ - time_;
  const Real share = remaining > def.timeStep * (1 + 1e-9) ? def.timeStep / remaining : 1;
  for (const auto& [id, s] : instruments_) nextPose_[id] = interpolatePose(s.pose, s.goal, share);
  // A mounted shape moves in the step as its spring and the contacts decide; the rows see its
  // free velocity as the surface's.
  for (const MountedShape& m : mounts_) {
    Shape& shape = shapes_[m.shape];
    shape.velocity = m.freeVelocity(shape.pose.position, def.timeStep);
  }
  buildCollisionShapes(nextPose_, def.timeStep);
  for (int k = 0; k < K; ++k) {
    const Thread& t = threads_[k];
    for (int i = 0; i < t.segmentCount(); ++i) longest = std::max(longest, t.restLength(i));
    motion_[k].resize(t.nodeCount());
    for (int i = 0; i < t.nodeCount(); ++i)
      motion_[k][i] = prepared_[k] ? Vec3(solvers_[k].freeVelocity(i).head<3>()) : t.nodes()[i].v;
  }
  forgetPartedCutEnds();
  detector_.detect(threads_, motion_, collisionShapes_, def.contact, def.timeStep, 2 * longest, contacts_);
  dropHeldContacts();
  dropSwageContacts();
  report.pinched = dropPinchedContacts(def.timeStep);
  contacts_.erase(std::remove_if(contacts_.begin(), contacts_.end(),
                                 [this](const Contact& c) {
                                   return !prepared_[c.a.thread] || (c.threadThread() && !prepared_[c.b.thread]);
                                 }),
                  contacts_.end());
  for (const Contact& c : contacts_) {
    const Real penetration = std::max<Real>(0, -(c.gap + def.contact.tolerance));
    if (c.threadThread()) report.maxThreadPenetration = std::max(report.maxThreadPenetration, penetration);
    else report.maxShapePenetration = std::max(report.maxShapePenetration, penetration);
  }
  const Real startThread = report.maxThreadPenetration, startShape = report.maxShapePenetration;
  report.contacts = static_cast<int>(contacts_.size());

  dv_.assign(K, {});
  dmu_.assign(K, {});
  lengthImpulse_.assign(K, {});
  buildRows(def.timeStep);
  report.iterations = 1;
  if (!rows_.empty()) solveContacts(def, report);
  collectNeedleLoads();
  if (contacts_.empty()) warmStart_.clear();

  for (int k = 0; k < K; ++k) {
    if (!prepared_[k]) continue;
    Thread& thread = threads_[k];
    const ThreadStepResult r = solvers_[k].finish(thread, def, dv_[k], dmu_[k], lengthImpulse_[k]);
    if (!stateFinite(thread)) {
      // Keep the last good state; the caller decides what to do about it.
      thread.nodes() = before.nodes[k];
      for (ThreadSegment& seg : thread.segments()) seg.tension = seg.work = 0;
      ++report.nanCount;
      report.diverged = true;
      continue;
    }
    report.residual = std::max(report.residual, r.residual);
    for (const ThreadNode& n : thread.nodes())
      if (n.v.norm() > kDivergenceSpeed) report.diverged = true;
  }
  time_ += def.timeStep;
  for (auto& [id, s] : instruments_) s.pose = nextPose_.at(id);
  moveNeedles();
  moveMounts(def.timeStep);
  buildCollisionShapes({}, 0);
  if (report.nanCount == 0 && !contacts_.empty()) projectContacts(def);
  for (const auto& [id, s] : instruments_) {
    const Grasp& g = s.grasp;
    if (!g.active()) continue;
    const Vec3 p = contactCurve(threads_[g.thread], g.segment, def.contact.polyline).position(g.u);
    report.maxGraspError = std::max(report.maxGraspError, (p - (s.pose.tip + s.pose.orientation * g.anchor)).norm());
  }
  checkEndGaps(def, report);
  if (report.nanCount == 0) checkNewContacts(def, startThread, startShape, report);

  for (const Thread& thread : threads_) {
    for (int i = 0; i < thread.segmentCount(); ++i) {
      const Real rest = thread.restLength(i);
      report.maxElongation = std::max(report.maxElongation, std::abs(thread.segmentLength(i) - rest) / rest);
      report.maxTension = std::max(report.maxTension, thread.segments()[i].tension);
    }
  }
  return report;
}

World::EndGap World::endGap(const Contact& c, const WorldDef& def) const {
  // The contact rows are linear in the step; a step that moves far against the radius (a strand
  // sliding off another, a fast turn) can end deeper than they allow, or through; a strand that
  // went through counts as deep.
  const bool polyline = def.contact.polyline;
  const Thread& ta = threads_[c.a.thread];
  const CubicBezier ca = contactCurve(ta, c.a.segment, polyline);
  const Real ra = 0.5 * ta.material().collisionDiameter;
  EndGap e{c.a, c.b, c.normal, 0, kAllowedPenetration * ra};
  if (c.threadThread()) {
    const Thread& tb = threads_[c.b.thread];
    const CubicBezier cb = contactCurve(tb, c.b.segment, polyline);
    const Real rb = 0.5 * tb.material().collisionDiameter;
    const CurvePair cp = closestPointsBetweenCurves(ca, cb);
    e.a.u = cp.u;
    e.b.u = cp.v;
    // Through when the contact's own points changed sides from close by (a far speculative
    // contact may just have swept round the other strand); the closest points may legitimately
    // face another way where the strands curve round each other. A strand that went through is
    // pushed back to the side it came from.
    const Vec3 d = ca.position(cp.u) - cb.position(cp.v);
    const bool through =
        c.normal.dot(ca.position(c.a.u) - cb.position(c.b.u)) < 0 && c.normal.dot(d) < 0 && c.gap < ra + rb;
    const Real distance = d.norm();
    if (through) e.normal = c.normal;
    else if (distance > 1e-9 * (ra + rb)) e.normal = d / distance;
    e.gap = (through ? -distance : distance) - ra - rb - def.contact.tolerance;
    e.allowed = kAllowedPenetration * std::min(ra, rb);
  } else {
    const Shape& shape = collisionShapes_[c.shape];
    const Vec3 p = ca.position(c.a.u);
    const SurfacePoint sp = c.triangle < 0 ? shape.closest(p) : shape.closestOnTriangle(c.triangle, p);
    e.normal = sp.normal;
    e.gap = sp.distance - ra - def.contact.tolerance;
  }
  return e;
}

void World::projectContacts(const WorldDef& def) {
  // Post-stabilisation of the contacts (Cline and Pai 2003), as projectLengths does for the
  // lengths: the step's rows are linear, and turning frames and the length projection leave the
  // end-of-step curves off them by second-order terms that a tightening knot accumulates. Move
  // the nodes, not the velocities, so that each contact ends outside, re-measured at its new
  // closest points, in the metric of the step's system (its responses): it adds no energy. The
  // grasps are held where they are.
  constexpr Real kSlack = 0.3;  // of the allowance: penetrations this shallow are left alone
  const ContactSettings& cs = def.contact;
  std::vector<Row> rows;
  std::vector<Real> target;
  bool needed = false;
  std::vector<RowKind> kind;
  std::vector<Real> friction;
  for (const Contact& c : contacts_) {
    const EndGap e = endGap(c, def);
    // The normal, then two tangent rows under the contact's friction: sliding along an
    // inextensible thread is the cheapest way out, and without them the projection would slip
    // where friction holds.
    const Vec3 t1 = e.normal.unitOrthogonal();
    const Vec3 dirs[3] = {e.normal, t1, e.normal.cross(t1)};
    for (int d = 0; d < 3; ++d) {
      rows.push_back(contactRow(c, e.a, e.b, dirs[d], cs.polyline));
      kind.push_back(d == 0 ? RowKind::Normal : RowKind::Tangent);
      // A deep overlap is pushed out half a radius (five allowances) a step: see below.
      const Real push = std::min(-cs.stabilization * e.gap, 5 * e.allowed);
      target.push_back(d > 0 ? 0 : e.gap >= 0 ? -e.gap : push);
      friction.push_back(d == 0 ? c.friction : 0);
    }
    needed |= e.gap < -kSlack * e.allowed;
  }
  if (!needed) return;
  // Held points stay where they are held: the grasps in the jaws, the thread ends at the swages.
  auto hold = [&](const Grasp& g, const Vec3& anchor) {
    if (!g.active() || !prepared_[g.thread]) return;
    const CurveLocation at{g.thread, g.segment, g.u};
    const Vec3 miss = anchor - contactCurve(threads_[g.thread], g.segment, cs.polyline).position(g.u);
    for (int d = 0; d < 3; ++d) {
      Row row;
      row.count = curvePointEntries(threads_[g.thread], at, Vec3::Unit(d), 1, cs.polyline, row.entries);
      rows.push_back(row);
      kind.push_back(RowKind::Bilateral);
      target.push_back(miss(d));
      friction.push_back(0);
    }
  };
  for (const auto& [id, s] : instruments_) hold(s.grasp, s.pose.tip + s.pose.orientation * s.grasp.anchor);
  for (const auto& [id, n] : needles_) hold(n.attachment, n.pose.toWorld(n.attachment.anchor));
  const int R = static_cast<int>(rows.size());
  ConstraintProblem p;
  assembleDelassus(rows, p.W, projection_);
  p.base.setZero(R);
  p.target = Eigen::Map<VecX>(target.data(), R);
  p.reg.setZero(R);
  p.kind = std::move(kind);
  p.friction = std::move(friction);
  // Two contacts of one strand pair can be the same rows (W singular): a compliance far below
  // any physical one keeps the solve regular.
  for (int i = 0; i < R; ++i) p.reg(i) = 1e-12 * p.W(i, i);
  VecX x = VecX::Zero(R);
  solveActiveSet(p, def.solver.maxIterations, def.solver.tolerance, x);
  // A cleanup moves nodes by a fraction of the radius (deep overlaps are pushed out half a radius
  // a step: asked to go all the way, a node 0.19 mm inside a thin wire would have moved more
  // than a radius and the overlap stayed for good, ContactStep.ADeepOverlapIsPushedOutOverSteps);
  // a move beyond the radius, or a turn beyond kMaxTurn, answers an infeasible set of contacts
  // (strands squeezed past each other, polyline chords sunk into a curved obstacle): leave the
  // nodes as the step left them, which checkEndGaps judges.
  constexpr Real kMaxTurn = 0.3;  // [rad]
  std::vector<std::vector<Vec6>> moves(threads_.size());
  for (std::size_t k = 0; k < threads_.size(); ++k) {
    const std::vector<int>& mine = projection_.rowsOf[k];
    if (mine.empty()) continue;
    VecX xk(mine.size());
    for (std::size_t c = 0; c < mine.size(); ++c) xk(c) = x(mine[c]);
    const Real radius = 0.5 * threads_[k].material().collisionDiameter;
    for (int i = 0; i < threads_[k].nodeCount(); ++i) {
      moves[k].push_back(projection_.dv[k][i] * xk);
      const Vec6& dq = moves[k].back();
      if (!dq.allFinite() || dq.head<3>().norm() > radius || dq.tail<3>().norm() > kMaxTurn) return;
    }
  }
  for (std::size_t k = 0; k < threads_.size(); ++k) {
    if (moves[k].empty()) continue;
    auto& nodes = threads_[k].nodes();
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      nodes[i].x += moves[k][i].head<3>();
      nodes[i].q = (expQuat(moves[k][i].tail<3>()) * nodes[i].q).normalized();
    }
    // The responses keep the lengths to first order only.
    solvers_[k].reprojectLengths(threads_[k], def);
  }
}

void World::checkEndGaps(const WorldDef& def, StepReport& report) const {
  for (const Contact& c : contacts_) {
    const EndGap e = endGap(c, def);
    const Real penetration = std::max<Real>(0, -e.gap);
    if (c.threadThread()) report.maxThreadPenetration = std::max(report.maxThreadPenetration, penetration);
    else report.maxShapePenetration = std::max(report.maxShapePenetration, penetration);
    // Beyond the allowance and deeper than at the start (by more than round-off and the sway of
    // a resting contact): a resting overlap, the initial sagitta of a wrap, is not this step's.
    report.contactOverrun |= penetration > e.allowed && c.gap - e.gap > 0.1 * e.allowed;
  }
}

void World::checkNewContacts(const WorldDef& def, Real startThread, Real startShape, StepReport& report) {
  // The rows hold the contacts found at the start and in the free motion's reach; another
  // contact's push (a strand squeezed between a jaw and the strand it wraps) can drive a stretch
  // of thread into a surface no row held, within the step: found here at the end positions. With
  // no sweep the motion plays no part (ContactDetector::detect caps every use of it by the sweep).
  std::swap(contacts_, endContacts_);
  detector_.detect(threads_, motion_, collisionShapes_, def.contact, def.timeStep, 0, contacts_);
  dropHeldContacts();
  dropSwageContacts();
  dropPinchedContacts(def.timeStep);
  std::swap(contacts_, endContacts_);
  for (const Contact& c : endContacts_) {
    const Real penetration = std::max<Real>(0, -(c.gap + def.contact.tolerance));
    const Real allowed = kAllowedPenetration * 0.5 * threads_[c.a.thread].material().collisionDiameter;
    Real& deepest = c.threadThread() ? report.maxThreadPenetration : report.maxShapePenetration;
    deepest = std::max(deepest, penetration);
    report.contactOverrun |= penetration > allowed && penetration > (c.threadThread() ? startThread : startShape) + 0.1 * allowed;
  }
}

void World::breakThreads(StepReport& report) {
  // Rupture (section 3.5): a thread breaks at its most loaded segment once the tension passes the
  // material's threshold; one break per thread and step.
  const int K = static_cast<int>(threads_.size());
  for (int k = 0; k < K; ++k) {
    const Thread& thread = threads_[k];
    int worst = -1;
    Real worstTension = thread.material().ruptureForce;
    for (int i = 0; i < thread.segmentCount(); ++i) {
      if (thread.segments()[i].tension > worstTension) {
        worst = i;
        worstTension = thread.segments()[i].tension;
      }
    }
    if (worst < 0) continue;
    Thread tail = threads_[k].splitAt(worst);
    threads_.push_back(std::move(tail));
    const int newThread = static_cast<int>(threads_.size()) - 1;
    breakEvents_.push_back(BreakEvent{time_, k, newThread, worst, worstTension});
    remapGrasps(k, newThread, worst + 1, worst);
    ++report.breaks;
  }
}

Energy World::energy() const {
  Energy e;
  for (const Thread& thread : threads_) {
    for (const ThreadNode& n : thread.nodes()) {
      const Mat3 R = n.q.toRotationMatrix();
      const Vec3 wBody = R.transpose() * n.w;
      e.kinetic += 0.5 * n.mass * n.v.squaredNorm() + 0.5 * wBody.dot(n.inertia.cwiseProduct(wBody));
      e.potential -= n.mass * def_.gravity.dot(n.x);
    }
    e.elastic += thread.elasticEnergy();
  }
  return e;
}

std::uint64_t World::stateHash() const {
  std::uint64_t hash = 1469598103934665603ull;
  auto mix = [&hash](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) {
      hash ^= p[i];
      hash *= 1099511628211ull;
    }
  };
  mix(&time_, sizeof time_);
  for (const Thread& thread : threads_) {
    for (const ThreadNode& n : thread.nodes()) {
      mix(n.x.data(), 3 * sizeof(Real));
      mix(n.q.coeffs().data(), 4 * sizeof(Real));
      mix(n.v.data(), 3 * sizeof(Real));
      mix(n.w.data(), 3 * sizeof(Real));
    }
  }
  for (const auto& [id, s] : instruments_) {
    mix(&id, sizeof id);
    mix(s.pose.tip.data(), 3 * sizeof(Real));
    mix(s.pose.orientation.coeffs().data(), 4 * sizeof(Real));
    mix(&s.pose.jaw, sizeof s.pose.jaw);
    mix(&s.grasp.thread, sizeof s.grasp.thread);
    mix(&s.grasp.segment, sizeof s.grasp.segment);
    mix(&s.grasp.u, sizeof s.grasp.u);
  }
  for (const MountedShape& m : mounts_) {
    mix(shapes_[m.shape].pose.position.data(), 3 * sizeof(Real));
    mix(m.velocity.data(), 3 * sizeof(Real));
  }
  for (const auto& [id, n] : needles_) {
    mix(&id, sizeof id);
    mix(n.pose.position.data(), 3 * sizeof(Real));
    mix(n.pose.rotation.data(), 9 * sizeof(Real));
    mix(&n.grasp.instrument, sizeof n.grasp.instrument);
    mix(&n.grasp.angle, sizeof n.grasp.angle);
    mix(&n.attachment.thread, sizeof n.attachment.thread);
    mix(&n.attachment.segment, sizeof n.attachment.segment);
    mix(&n.attachment.u, sizeof n.attachment.u);
    mix(&n.bent, sizeof n.bent);
  }
  return hash;
}

}  // namespace engine
