#include "engine/topology/knot_curves.h"

#include <cassert>
#include <cmath>

#include "engine/thread/initial_shape.h"

namespace engine {

std::vector<Vec3> torusKnot(int p, int q, Real R, Real r, int samples) {
  std::vector<Vec3> out;
  for (int k = 0; k < samples; ++k) {
    const Real t = 2 * kPi * k / samples;
    const Real rho = R + r * std::cos(q * t);
    out.emplace_back(rho * std::cos(p * t), rho * std::sin(p * t), -r * std::sin(q * t));
  }
  return out;
}

std::vector<Vec3> figureEightKnot(Real scale, int samples) {
  std::vector<Vec3> out;
  for (int k = 0; k < samples; ++k) {
    const Real t = 2 * kPi * k / samples;
    out.push_back(scale * Vec3((2 + std::cos(2 * t)) * std::cos(3 * t), (2 + std::cos(2 * t)) * std::sin(3 * t), std::sin(4 * t)));
  }
  return out;
}

std::vector<Vec3> overhandKnotSequence(const std::vector<bool>& mirrored, Real size, Real clearance, Real tail) {
  // overhandKnotCenterline with the shortest tails it accepts; its own tails run along -z and +z.
  std::vector<Vec3> base;
  for (Real length = 5 * size; base.empty() && length < 100 * size; length *= 1.1)
    base = overhandKnotCenterline(Vec3::Zero(), size, length, clearance);
  assert(!base.empty());
  std::vector<Vec3> out;
  const int tailSamples = 16;
  Real z = 0;
  for (std::size_t k = 0; k < mirrored.size(); ++k) {
    const Real shift = z - base.front().z();
    std::vector<Vec3> knot;
    for (const Vec3& b : base) knot.emplace_back(mirrored[k] ? -b.x() : b.x(), b.y(), b.z() + shift);
    if (k == 0)
      for (int i = tailSamples; i > 0; --i) out.push_back(knot.front() - Vec3(0, 0, tail * i / tailSamples));
    else
      for (int i = 1; i < tailSamples; ++i) out.push_back(out.back() + (knot.front() - out.back()) / (tailSamples - i + 1));
    out.insert(out.end(), knot.begin(), knot.end());
    z = knot.back().z() + 0.5 * size;
  }
  const Vec3 end = out.back();
  for (int i = 1; i <= tailSamples; ++i) out.push_back(end + Vec3(0, 0, tail * i / tailSamples));
  return out;
}

SurgicalKnotCurves surgicalKnot(const SurgicalKnotDef& def) {
  SurgicalKnotCurves c;
  const Real rho = def.wrapRadius;
  // The leg that rises from the bight as the second leg, z upwards: angle theta(z) of the first
  // leg, the second opposite it.
  struct Sample {
    Real z, theta;
  };
  std::vector<Sample> rise;
  const int perTurn = 48, gapSamples = 8;
  Real z = 0, theta = 0;
  rise.push_back({z, theta});
  for (std::size_t k = 0; k < def.throws.size(); ++k) {
    if (k > 0)
      for (int i = 1; i <= gapSamples; ++i) rise.push_back({z + def.throwGap * i / gapSamples, theta});
    if (k > 0) z += def.throwGap;
    const ThrowDef& t = def.throws[k];
    const int n = perTurn * t.turns;
    const Real sense = t.rightHanded ? 1 : -1;
    for (int i = 1; i <= n; ++i) rise.push_back({z + def.pitch * t.turns * i / n, theta + sense * 2 * kPi * t.turns * i / n});
    z += def.pitch * t.turns;
    theta += sense * 2 * kPi * t.turns;
  }
  const auto leg = [&](const Sample& s, Real side) { return Vec3(side * rho * std::cos(s.theta), side * rho * std::sin(s.theta), s.z); };
  const Vec3 outA(std::cos(theta), std::sin(theta), 0);
  const int tailSamples = 24, legSamples = 12, bightSamples = 24;
  // First tail, inwards to the top of the first leg.
  for (int i = tailSamples; i > 0; --i) c.thread.push_back(leg(rise.back(), 1) + def.tail * i / tailSamples * outA);
  // First leg down through the throws, then down to the ring.
  for (auto it = rise.rbegin(); it != rise.rend(); ++it) c.thread.push_back(leg(*it, 1));
  for (int i = 1; i <= legSamples; ++i) c.thread.emplace_back(rho, 0, -def.postHeight * i / legSamples);
  // The bight: half a circle under the ring's top strand.
  for (int i = 1; i < bightSamples; ++i) {
    const Real a = kPi * i / bightSamples;
    c.thread.emplace_back(rho * std::cos(a), 0, -def.postHeight - rho * std::sin(a));
  }
  for (int i = 0; i < legSamples; ++i) c.thread.emplace_back(-rho, 0, -def.postHeight * (1 - Real(i) / legSamples));
  // Second leg up through the throws and out along the second tail, with an optional curl.
  for (const Sample& s : rise) c.thread.push_back(leg(s, -1));
  const Vec3 start = c.thread.back(), side = Vec3::UnitZ().cross(-outA);
  // The curl is a prolate cycloid (advance c = q / 2 per radian against radius q): one loop that
  // crosses its own path once, its two passages shifted sideways apart.
  const Real half = 0.5 * def.tail, q = def.loopRadius, adv = 0.5 * q;
  const int loopSamples = 64;
  bool curled = q <= 0;
  for (int i = 1; i <= tailSamples; ++i) {
    const Real s = def.tail * i / tailSamples;
    if (!curled && s >= half - adv * kPi) {
      for (int j = 0; j <= loopSamples; ++j) {
        const Real a = kPi * (2.0 * j / loopSamples - 1);
        c.thread.push_back(start - outA * (half + adv * a - q * std::sin(a)) + Vec3::UnitZ() * q * (1 + std::cos(a)) +
                           side * def.loopOffset * std::sin(a));
      }
      curled = true;
    }
    if (q > 0 && std::abs(s - half) <= adv * kPi) continue;
    c.thread.push_back(start - outA * s);
  }
  const int ringSamples = 96;
  const Vec3 ringCenter(0, 0, -def.postHeight - def.ringRadius);
  for (int k = 0; k < ringSamples; ++k) {
    const Real a = 2 * kPi * k / ringSamples;
    c.ring.push_back(ringCenter + def.ringRadius * Vec3(0, std::sin(a), std::cos(a)));
  }
  return c;
}

}  // namespace engine
