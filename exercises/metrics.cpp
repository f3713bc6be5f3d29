#include "exercises/metrics.h"

#include <algorithm>
#include <cmath>

namespace exercises {

double Metrics::totalPathLength() const {
  double s = 0;
  for (double p : pathLength) s += p;
  return s;
}

int Metrics::totalCollisions() const {
  int n = 0;
  for (int c : collisions) n += c;
  return n;
}

double Metrics::totalCollisionTime() const {
  double t = 0;
  for (double c : collisionTime) t += c;
  return t;
}

MetricsAccumulator::MetricsAccumulator(double timeStep, double warningFraction, double instrumentForceWarning,
                                       double domeForceWarning)
    : h_(timeStep),
      warning_(warningFraction),
      instrumentForceWarning_(instrumentForceWarning),
      domeForceWarning_(domeForceWarning) {}

void MetricsAccumulator::addStep(const StepSample& s) {
  double peak = 0;
  bool over = false;
  for (const ThreadTensionSample& thread : s.threads) {
    double threadPeak = 0;
    for (double t : thread.tensions) threadPeak = std::max(threadPeak, t);
    peak = std::max(peak, threadPeak);
    over = over || threadPeak >= warning_ * thread.ruptureForce;
  }
  ++m_.steps;
  m_.time = static_cast<double>(m_.steps) * h_;
  m_.tensionMax = std::max(m_.tensionMax, peak);
  // Welford: stable over the 600 000 steps of a 10-minute session.
  const double delta = peak - meanTension_;
  meanTension_ += delta / static_cast<double>(m_.steps);
  m2Tension_ += delta * (peak - meanTension_);
  if (over) m_.timeOverWarning += h_;
  m_.breakages += s.breaks;
  m_.needleBends += s.needleBends;
  if (s.obstacleLoadMax >= domeForceWarning_) m_.timeOverDomeWarning += h_;
  for (std::size_t i = 0; i < s.tips.size(); ++i) {
    // The first step has no previous position: the path starts there.
    if (m_.steps > 1) m_.pathLength[i] += (s.tips[i] - lastTips_[i]).norm();
    lastTips_[i] = s.tips[i];
    if (s.colliding[i]) {
      m_.collisionTime[i] += h_;
      if (!wasColliding_[i]) ++m_.collisions[i];
    }
    wasColliding_[i] = s.colliding[i];
    if (s.contactForce[i] + s.obstacleForce[i] >= instrumentForceWarning_) m_.timeOverForceWarning[i] += h_;
    m_.contactForceMax[i] = std::max(m_.contactForceMax[i], s.contactForce[i]);
    m_.contactForceMean[i] += (s.contactForce[i] - m_.contactForceMean[i]) / static_cast<double>(m_.steps);
    m_.grasps[i] += s.grasps[i];
    m_.releases[i] += s.releases[i];
    m_.drops[i] += s.drops[i];
    m_.cuts[i] += s.cuts[i];
  }
}

Metrics MetricsAccumulator::metrics() const {
  Metrics m = m_;
  m.tensionMean = m.steps > 0 ? meanTension_ : 0;
  m.tensionStd = m.steps > 0 ? std::sqrt(std::max(0.0, m2Tension_ / static_cast<double>(m.steps))) : 0;
  return m;
}

Score score(const Metrics& m, const ScoringWeights& w) {
  Score s;
  s.time = w.time * m.time;
  s.overWarning = w.timeOverWarning * m.timeOverWarning;
  s.breakage = w.breakage * m.breakages;
  s.collisions = w.collision * m.totalCollisions();
  s.collisionTime = w.collisionTime * m.totalCollisionTime();
  s.pathLength = w.pathLength * m.totalPathLength();
  s.total = std::max(0.0, w.maxScore - s.penalties());
  return s;
}

}  // namespace exercises
