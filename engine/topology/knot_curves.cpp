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
  // Throw k is a two-strand twist along a horizontal axis (x) at height z_k: the strand that comes
  // up at its left end winds to its right end and leaves upwards there, the other the opposite way,
  // 3 half-twists for a half knot and 5 for a double throw (Conway's rational tangles 3 and 5). The
  // bight joins the two lower ends of the first throw, the closure at infinity the two upper ends
  // of the last: a half knot off its ring is an overhand knot (numerator closure of tangle 3: a
  // trefoil), a square knot 3_1 # 3_1*, a granny 3_1 # 3_1.
  SurgicalKnotCurves c;
  const Real rho = def.wrapRadius;
  const int perTurn = 48, connectorSamples = 12, tailSamples = 24, bightSamples = 32, legSamples = 8;
  std::vector<Vec3> first, second;  // from the bight outwards: the strand starting at the left, at the right
  std::vector<Vec3>* left = &first;
  std::vector<Vec3>* right = &second;
  const auto connect = [&](std::vector<Vec3>& strand, const Vec3& to) {
    const Vec3 from = strand.back();
    for (int i = 1; i < connectorSamples; ++i) strand.push_back(from + (to - from) * i / connectorSamples);
  };
  Real z = rho;
  Real halfWidth0 = 0;
  for (std::size_t k = 0; k < def.throws.size(); ++k) {
    const ThrowDef& t = def.throws[k];
    const Real turns = t.turns + 0.5, halfWidth = 0.5 * turns * def.pitch, sense = t.rightHanded ? 1 : -1;
    if (k == 0) {
      halfWidth0 = halfWidth;
    } else {
      connect(*left, Vec3(-halfWidth, 0, z - rho));
      connect(*right, Vec3(halfWidth, 0, z - rho));
    }
    const int n = static_cast<int>(std::ceil(perTurn * turns));
    std::vector<Vec3> fromLeft, fromRight;
    for (int i = 0; i <= n; ++i) {
      const Real u = Real(i) / n, x = -halfWidth + 2 * halfWidth * u, phi = -0.5 * kPi + sense * 2 * kPi * turns * u;
      fromLeft.emplace_back(x, rho * std::cos(phi), z + rho * std::sin(phi));
      fromRight.emplace_back(x, -rho * std::cos(phi), z - rho * std::sin(phi));
    }
    left->insert(left->end(), fromLeft.begin(), fromLeft.end());
    right->insert(right->end(), fromRight.rbegin(), fromRight.rend());
    std::swap(left, right);  // each strand leaves at the other end
    z += 2 * rho + def.throwGap;
  }
  // Tails: up and outwards from the last throw's ends, a curl half way along the one on the right.
  const auto addTail = [&](std::vector<Vec3>& strand, bool curl) {
    const Vec3 start = strand.back();
    const Vec3 out = Vec3(start.x() > 0 ? 1 : -1, 0, 1).normalized(), up = Vec3(start.x() > 0 ? -1 : 1, 0, 1).normalized();
    // The curl is a prolate cycloid (advance q / 2 per radian against radius q): one loop that
    // crosses its own path once, its two passages shifted sideways apart.
    const Real half = 0.5 * def.tail, q = curl ? def.loopRadius : 0, adv = 0.5 * q;
    bool curled = q <= 0;
    for (int i = 1; i <= tailSamples; ++i) {
      const Real s = def.tail * i / tailSamples;
      if (!curled && s >= half - adv * kPi) {
        const int loopSamples = 64;
        for (int j = 0; j <= loopSamples; ++j) {
          const Real a = kPi * (2.0 * j / loopSamples - 1);
          strand.push_back(start + out * (half + adv * a - q * std::sin(a)) + up * q * (1 + std::cos(a)) +
                           Vec3::UnitY() * def.loopOffset * std::sin(a));
        }
        curled = true;
      }
      if (q > 0 && std::abs(s - half) <= adv * kPi) continue;
      strand.push_back(start + out * s);
    }
  };
  addTail(first, first.back().x() > 0);
  addTail(second, second.back().x() > 0);
  // The thread: the first strand inwards, the bight under the ring's top strand, the second outwards.
  c.thread.assign(first.rbegin(), first.rend());
  const Real w = halfWidth0, h = def.postHeight;
  for (int i = 1; i <= legSamples; ++i) c.thread.emplace_back(-w, 0, -h * i / legSamples);
  for (int i = 1; i < bightSamples; ++i) {
    const Real a = kPi * i / bightSamples;
    c.thread.emplace_back(-w * std::cos(a), 0, -h - w * std::sin(a));
  }
  for (int i = 0; i < legSamples; ++i) c.thread.emplace_back(w, 0, -h * (1 - Real(i) / legSamples));
  c.thread.insert(c.thread.end(), second.begin(), second.end());
  const int ringSamples = 96;
  const Vec3 ringCenter(0, 0, -h - def.ringRadius);
  for (int k = 0; k < ringSamples; ++k) {
    const Real a = 2 * kPi * k / ringSamples;
    c.ring.push_back(ringCenter + def.ringRadius * Vec3(0, std::sin(a), std::cos(a)));
  }
  return c;
}

}  // namespace engine
