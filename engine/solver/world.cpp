#include "engine/solver/world.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace engine {
namespace {

// No part of a suture moves this fast; beyond it the step is reported as diverged [m/s].
constexpr Real kDivergenceSpeed = 1e3;

bool stateFinite(const Thread& thread) {
  for (const ThreadNode& n : thread.nodes())
    if (!n.x.allFinite() || !n.q.coeffs().allFinite() || !n.v.allFinite() || !n.w.allFinite()) return false;
  for (const ThreadSegment& s : thread.segments())
    if (!std::isfinite(s.tension)) return false;
  return true;
}

}  // namespace

int World::createThread(const ThreadDef& def) {
  threads_.emplace_back(def);
  return static_cast<int>(threads_.size()) - 1;
}

StepReport World::step() {
  StepReport report;
  breakEvents_.clear();
  const int threadCount = static_cast<int>(threads_.size());
  for (int k = 0; k < threadCount; ++k) {
    Thread& thread = threads_[k];
    before_ = thread.nodes();
    const ThreadStepResult r = solver_.step(thread, def_, time_);
    report.iterations = std::max(report.iterations, r.iterations);
    report.solverFailed |= r.solverFailed;
    if (!r.solverFailed && !stateFinite(thread)) {
      // Keep the last good state; the caller decides what to do about it.
      thread.nodes() = before_;
      for (ThreadSegment& s : thread.segments()) s.tension = s.work = 0;
      ++report.nanCount;
      report.diverged = true;
      continue;
    }
    report.residual = std::max(report.residual, r.residual);
    for (const ThreadNode& n : thread.nodes())
      if (n.v.norm() > kDivergenceSpeed) report.diverged = true;
  }
  time_ += def_.timeStep;
  ++steps_;

  // Rupture (section 3.5): a thread breaks at its most loaded segment once the tension passes the
  // material's threshold; one break per thread and step.
  for (int k = 0; k < threadCount; ++k) {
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
    breakEvents_.push_back(BreakEvent{time_, k, static_cast<int>(threads_.size()) - 1, worst, worstTension});
  }
  report.breaks = static_cast<int>(breakEvents_.size());

  for (const Thread& thread : threads_) {
    for (int i = 0; i < thread.segmentCount(); ++i) {
      const Real rest = thread.restLength(i);
      report.maxElongation = std::max(report.maxElongation, std::abs(thread.segmentLength(i) - rest) / rest);
      report.maxTension = std::max(report.maxTension, thread.segments()[i].tension);
    }
  }
  report.time = time_;
  return report;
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
  return hash;
}

}  // namespace engine
