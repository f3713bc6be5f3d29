#include "engine/collision/closest_point.h"

#include <algorithm>
#include <cmath>

namespace engine {
namespace {

constexpr int kSamples = 8;        // coarse sampling per curve, to start Newton near the minimum
constexpr int kNewtonIterations = 12;

Real clamp01(Real u) { return std::clamp<Real>(u, 0, 1); }

// Newton on d(u) = 1/2 |p(u) - q|^2: d' = p'.(p - q), d'' = p''.(p - q) + p'.p' (section 3.4.1).
Real newtonPoint(const CubicBezier& c, const Vec3& q, Real u) {
  for (int it = 0; it < kNewtonIterations; ++it) {
    const Vec3 r = c.position(u) - q;
    const Vec3 d1 = c.tangent(u);
    const Real g = d1.dot(r);
    Real H = c.secondDerivative(u).dot(r) + d1.squaredNorm();
    if (H <= 1e-14 * d1.squaredNorm() + 1e-300) H = d1.squaredNorm() + 1e-300;  // not convex: gradient step
    const Real next = clamp01(u - g / H);
    if (std::abs(next - u) < 1e-12) return next;
    u = next;
  }
  return u;
}

// Projected Newton on d(u, v) = 1/2 |p(u) - q(v)|^2 with the Hessian of section 3.4.2,
// Levenberg-damped where it is not positive definite (parallel curves, saddles) and with a
// backtracking line search, so that d never increases. A parameter on a bound whose gradient
// points outwards is held there.
CurvePair newtonPair(const CubicBezier& p, const CubicBezier& q, Real u, Real v) {
  auto dist2 = [&](Real a, Real b) { return (p.position(a) - q.position(b)).squaredNorm(); };
  Real d = dist2(u, v);
  for (int it = 0; it < 3 * kNewtonIterations; ++it) {
    const Vec3 r = p.position(u) - q.position(v);
    const Vec3 pu = p.tangent(u), qv = q.tangent(v);
    Eigen::Matrix<Real, 2, 1> g(pu.dot(r), -qv.dot(r));
    Eigen::Matrix<Real, 2, 2> H;
    H(0, 0) = p.secondDerivative(u).dot(r) + pu.squaredNorm();
    H(1, 1) = -q.secondDerivative(v).dot(r) + qv.squaredNorm();
    H(0, 1) = H(1, 0) = -pu.dot(qv);
    const bool holdU = (u <= 0 && g(0) > 0) || (u >= 1 && g(0) < 0);
    const bool holdV = (v <= 0 && g(1) > 0) || (v >= 1 && g(1) < 0);
    if (holdU) g(0) = 0, H(0, 1) = H(1, 0) = 0, H(0, 0) = 1;
    if (holdV) g(1) = 0, H(0, 1) = H(1, 0) = 0, H(1, 1) = 1;
    if (g.isZero(0)) break;
    // Shift the spectrum up to a small positive floor relative to the curves' speeds.
    const Real scale = pu.squaredNorm() + qv.squaredNorm() + 1e-300;
    const Real tr = H.trace(), det = H.determinant();
    const Real minEig = 0.5 * tr - std::sqrt(std::max<Real>(0.25 * tr * tr - det, 0));
    const Real floor = 1e-8 * scale;
    if (minEig < floor) H += (floor - minEig) * Eigen::Matrix<Real, 2, 2>::Identity();
    const Eigen::Matrix<Real, 2, 1> step = H.inverse() * g;
    Real alpha = 1, nu = u, nv = v, nd = d;
    for (int ls = 0; ls < 30; ++ls, alpha *= 0.5) {
      nu = clamp01(u - alpha * step(0));
      nv = clamp01(v - alpha * step(1));
      nd = dist2(nu, nv);
      if (nd <= d) break;
    }
    if (nd > d) break;
    const bool done = std::abs(nu - u) < 1e-13 && std::abs(nv - v) < 1e-13;
    u = nu, v = nv, d = nd;
    if (done) break;
  }
  return {u, v, std::sqrt(d)};
}

}  // namespace

CurvePoint closestPointOnCurve(const CubicBezier& c, const Vec3& q) {
  Real best = 0, bestD = (c.position(0) - q).squaredNorm();
  for (int k = 1; k <= kSamples; ++k) {
    const Real u = Real(k) / kSamples;
    const Real d = (c.position(u) - q).squaredNorm();
    if (d < bestD) best = u, bestD = d;
  }
  const Real u = newtonPoint(c, q, best);
  const Real d = (c.position(u) - q).norm();
  return std::sqrt(bestD) < d ? CurvePoint{best, std::sqrt(bestD)} : CurvePoint{u, d};
}

CurvePair closestPointsBetweenCurves(const CubicBezier& p, const CubicBezier& q) {
  // Start Newton from the closest pair of pieces of the two curves' 8-piece polylines: unlike a
  // grid of sample pairs, it lands in the narrow valley of d(u, v) that nearly parallel or
  // crossing curves have.
  Vec3 ps[kSamples + 1], qs[kSamples + 1];
  for (int k = 0; k <= kSamples; ++k) {
    ps[k] = p.position(Real(k) / kSamples);
    qs[k] = q.position(Real(k) / kSamples);
  }
  // Thread segments are gently curved, but two of them can still have a few local minima: run
  // Newton from the three best starts.
  constexpr int kStarts = 3;
  CurvePair starts[kStarts];
  for (CurvePair& c : starts) c.distance = 1e300;
  for (int i = 0; i < kSamples; ++i) {
    for (int j = 0; j < kSamples; ++j) {
      const SegmentPair s = closestPointsBetweenSegments(ps[i], ps[i + 1], qs[j], qs[j + 1]);
      CurvePair c{(i + s.s) / kSamples, (j + s.t) / kSamples, s.distance};
      for (CurvePair& slot : starts)
        if (c.distance < slot.distance) std::swap(c, slot);
    }
  }
  CurvePair best = newtonPair(p, q, starts[0].u, starts[0].v);
  for (int k = 1; k < kStarts; ++k) {
    const CurvePair c = newtonPair(p, q, starts[k].u, starts[k].v);
    if (c.distance < best.distance) best = c;
  }
  // End points of each curve against the other curve (section 3.4.3's vertex-edge tests).
  const auto consider = [&best](const CurvePair& c) { if (c.distance < best.distance) best = c; };
  for (Real u : {0.0, 1.0}) {
    const CurvePoint c = closestPointOnCurve(q, p.position(u));
    consider({u, c.u, c.distance});
  }
  for (Real v : {0.0, 1.0}) {
    const CurvePoint c = closestPointOnCurve(p, q.position(v));
    consider({c.u, v, c.distance});
  }
  return best;
}

SegmentPair closestPointsBetweenSegments(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  // Ericson, Real-Time Collision Detection, 5.1.9.
  const Vec3 d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
  const Real a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  Real s = 0, t = 0;
  if (a <= 1e-300 && e <= 1e-300) {
    s = t = 0;
  } else if (a <= 1e-300) {
    t = clamp01(f / e);
  } else {
    const Real c = d1.dot(r);
    if (e <= 1e-300) {
      s = clamp01(-c / a);
    } else {
      const Real b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-14 * a * e ? clamp01((b * f - c * e) / denom) : 0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = clamp01(-c / a);
      } else if (t > 1) {
        t = 1;
        s = clamp01((b - c) / a);
      }
    }
  }
  return {s, t, (a0 + s * d1 - b0 - t * d2).norm()};
}

CubicBezier lineAsBezier(const Vec3& a, const Vec3& b) {
  return CubicBezier{{a, a + (b - a) / 3, a + 2 * (b - a) / 3, b}};
}

}  // namespace engine
