// The world's needles (engine/rigid/needle.h): kinematic rigid bodies that move with the driver
// holding them and rest where they were let go, with the thread swaged to one end through the
// grasp's bilateral rows, and their bending load from the swage pull and the thread contacts.
#include <algorithm>
#include <limits>

#include "engine/solver/world.h"

namespace engine {

std::string World::checkNeedle(const NeedleDef& def, int thread, ThreadEnd end) const {
  if (std::string problem = validateNeedleDef(def); !problem.empty()) return problem;
  if (thread < -1 || thread >= static_cast<int>(threads_.size()))
    return "needle thread " + std::to_string(thread) + " does not exist (the world has " +
           std::to_string(threads_.size()) + " threads)";
  if (thread < 0) return {};
  // A double-armed suture has a needle at each end, never two at one.
  const Grasp at = swagedEnd(thread, end);
  for (const auto& [id, n] : needles_)
    if (n.attachment.active() && n.attachment.thread == at.thread && n.attachment.segment == at.segment &&
        n.attachment.u == at.u)
      return "thread " + std::to_string(thread) + "'s " + (end == ThreadEnd::First ? "first" : "last") +
             " end is already swaged to needle " + std::to_string(id);
  return {};
}

Grasp World::swagedEnd(int thread, ThreadEnd end) const {
  const int last = threads_[thread].segmentCount() - 1;
  return end == ThreadEnd::First ? Grasp{thread, 0, 0, Vec3::Zero()} : Grasp{thread, last, 1, Vec3::Zero()};
}

int World::addNeedle(const NeedleDef& def, int thread, ThreadEnd end) {
  NeedleState n;
  n.def = def;
  n.pose = def.pose;
  if (thread >= 0) {
    n.attachment = swagedEnd(thread, end);
    n.attachment.anchor = needleArcPoint(def, 0);
  }
  const int id = nextNeedle_++;
  needles_.emplace(id, n);
  buildCollisionShapes({}, 0);
  passing_.clear();  // keyed by collision shape index
  return id;
}

Pose World::needlePoseAfter(const NeedleState& n, const std::map<int, InstrumentPose>& next) const {
  if (!n.grasp.active()) return n.pose;
  const auto q = next.find(n.grasp.instrument);
  if (q == next.end()) return n.pose;
  return composePoses(instrumentFrame(q->second), n.grasp.inJaws);
}

int World::needleHeldBy(int instrument) const {
  for (const auto& [id, n] : needles_)
    if (n.grasp.instrument == instrument) return id;
  return -1;
}

void World::dropSwageContacts() {
  // The thread enters the needle's drilled end: within a wire plus a thread radius of the swage
  // point its own centreline lies inside the wire, and the attachment holds it there.
  auto swaged = [this](const Contact& c) {
    if (c.threadThread() || shapeNeedle_[c.shape] < 0) return false;
    const NeedleState& n = needles_.at(shapeNeedle_[c.shape]);
    if (!n.attachment.active() || n.attachment.thread != c.a.thread) return false;
    const Real reach = n.def.wireRadius + 0.5 * threads_[c.a.thread].material().collisionDiameter;
    return (c.pointA - n.pose.toWorld(n.attachment.anchor)).norm() < 1.5 * reach;
  };
  contacts_.erase(std::remove_if(contacts_.begin(), contacts_.end(), swaged), contacts_.end());
}

void World::collectNeedleLoads() {
  if (needles_.empty()) return;
  // Contacts: the thread's impulse on the needle is the opposite of the needle's on the thread.
  for (const Contact& c : contacts_) {
    if (c.threadThread() || shapeNeedle_[c.shape] < 0) continue;
    NeedleState& n = needles_.at(shapeNeedle_[c.shape]);
    const auto [t1, t2] = contactTangents(c);
    const Vec3 onThread = c.impulse(0) * c.normal + c.impulse(1) * t1 + c.impulse(2) * t2;
    const Vec3 local = n.pose.toLocal(c.pointB);
    n.impulses.push_back({needleNearestAngle(n.def, local), local, n.pose.rotation.transpose() * -onThread});
    n.contactImpulse += std::abs(c.impulse(0));
  }
  // Swage rows: the last row triples, in needleRows_ order (World::buildRows).
  int r = static_cast<int>(rows_.size()) - 3 * static_cast<int>(needleRows_.size());
  for (int id : needleRows_) {
    NeedleState& n = needles_.at(id);
    const Vec3 onThread = lambda_.segment<3>(r);
    n.impulses.push_back({0, n.attachment.anchor, n.pose.rotation.transpose() * -onThread});
    n.swageImpulse -= onThread;
    r += 3;
  }
}

void World::moveNeedles() {
  // How near the scene the needle ends the (sub)step [m]: reported, not resolved.
  constexpr Real kSceneReach = 1e-3;
  for (auto& [id, n] : needles_) {
    n.pose = needlePoseAfter(n, nextPose_);
    n.sceneShape = -1;
    n.sceneClearance = std::numeric_limits<Real>::infinity();
    for (int i = 0; i < static_cast<int>(shapes_.size()); ++i) {
      const Real c = needleClearance(n.def, n.pose, shapes_[i], kSceneReach);
      if (c < n.sceneClearance) n.sceneShape = i, n.sceneClearance = c;
    }
    const Grasp& g = n.attachment;
    n.attachmentError = 0;
    if (!g.active()) continue;
    const Vec3 p = contactCurve(threads_[g.thread], g.segment, def_.contact.polyline).position(g.u);
    n.attachmentError = (p - n.pose.toWorld(g.anchor)).norm();
  }
}

void World::finishNeedleLoads(Real h) {
  for (auto& [id, n] : needles_) {
    std::vector<NeedleLoad> loads;
    for (const NeedleLoad& l : n.impulses) loads.push_back({l.angle, l.point, l.force / h});
    n.swageForce = n.swageImpulse / h;
    n.contactForce = n.contactImpulse / h;
    const Real before = n.loadFraction;
    // A free needle's support (tissue, the drape) is not modelled: no clamp, no moment.
    n.bendingMoment = n.grasp.active() ? needleMaxBendingMoment(n.def, n.grasp.angle, loads) : 0;
    n.graspMoment = n.grasp.active() ? std::max(needleBendingMoment(n.def, n.grasp.angle, true, loads),
                                                needleBendingMoment(n.def, n.grasp.angle, false, loads))
                                     : 0;
    n.loadFraction = n.bendingMoment / needleYieldMoment(n.def);
    if (n.loadFraction > 1 && before <= 1) {
      n.bent = true;
      needleEvents_.push_back({time_, NeedleEventKind::Bent, id, n.grasp.instrument, n.grasp.angle, n.bendingMoment});
    }
  }
}

void World::updateNeedleJaws(const std::map<int, Real>& jawBefore) {
  for (auto& [id, n] : needles_) {
    if (!n.grasp.active()) continue;
    const InstrumentState& s = instruments_.at(n.grasp.instrument);
    if (s.pose.jaw < s.def.graspAngle) continue;
    needleEvents_.push_back({time_, NeedleEventKind::Release, id, n.grasp.instrument, n.grasp.angle, 0});
    n.grasp = NeedleGrasp{};
  }
  for (const auto& [iid, s] : instruments_) {
    if (s.def.kind != InstrumentKind::NeedleDriver) continue;
    if (!(jawBefore.at(iid) >= s.def.graspAngle && s.pose.jaw < s.def.graspAngle)) continue;
    // The nearest needle between the jaws; one held by the other hand changes hands.
    int best = -1;
    NeedleCapture capture;
    for (const auto& [id, n] : needles_) {
      const NeedleCapture c = captureNeedleBetweenJaws(s.def, s.pose, n.def, n.pose);
      if (c.found && (best < 0 || c.distance < capture.distance)) best = id, capture = c;
    }
    if (best < 0) continue;
    NeedleState& n = needles_.at(best);
    if (n.grasp.active())
      needleEvents_.push_back({time_, NeedleEventKind::Release, best, n.grasp.instrument, n.grasp.angle, 0});
    // Held where it lies: the jaws keep its pose relative to them from now on.
    n.grasp = NeedleGrasp{iid, capture.angle, relativePose(instrumentFrame(s.pose), n.pose)};
    needleEvents_.push_back({time_, NeedleEventKind::Grasp, best, iid, capture.angle, 0});
  }
}

void World::remapNeedles(int thread, int tail, int firstTail, int lost) {
  for (auto& [id, n] : needles_) {
    Grasp& g = n.attachment;
    if (!g.active() || g.thread != thread) continue;
    if (g.segment == lost) {
      needleEvents_.push_back({time_, NeedleEventKind::Detached, id, n.grasp.instrument, 0, 0});
      g = Grasp{};
    } else if (g.segment >= firstTail) {
      g.thread = tail;
      g.segment -= firstTail;
    }
  }
}

}  // namespace engine
