#include "engine/topology/surgical_knot.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <tuple>

#include <Eigen/Eigenvalues>

#include "engine/topology/writhe.h"

namespace engine {

namespace {

// A crossing of the thread with itself, by arc length along it (s1 < s2).
struct SelfCrossing {
  Real s1 = 0, s2 = 0;
  int sign = 0;
  Vec3 point = Vec3::Zero();
};

// The polyline between arc lengths a <= b: its interpolated ends and the points in between.
std::vector<Vec3> piece(const std::vector<Vec3>& p, const std::vector<Real>& s, Real a, Real b) {
  const auto at = [&](Real x) {
    const std::size_t i = std::min<std::size_t>(std::upper_bound(s.begin(), s.end(), x) - s.begin(), s.size() - 1);
    if (i == 0) return p.front();
    const Real l = s[i] - s[i - 1];
    return Vec3(l > 0 ? p[i - 1] + (x - s[i - 1]) / l * (p[i] - p[i - 1]) : p[i]);
  };
  std::vector<Vec3> out{at(a)};
  for (std::size_t i = 0; i < p.size(); ++i)
    if (s[i] > a && s[i] < b) out.push_back(p[i]);
  out.push_back(at(b));
  return out;
}

// Arc-length centroid.
Vec3 centroid(const std::vector<std::vector<Vec3>>& pieces) {
  Vec3 c = Vec3::Zero();
  Real length = 0;
  for (const auto& q : pieces)
    for (std::size_t i = 1; i < q.size(); ++i) {
      const Real l = (q[i] - q[i - 1]).norm();
      c += 0.5 * l * (q[i] + q[i - 1]);
      length += l;
    }
  return length > 0 ? Vec3(c / length) : c;
}

// The direction along which the pieces extend most about their centroid c: the principal axis of
// their second moment by arc length (a straight segment of length l, midpoint m and span d adds
// l ((m - c)(m - c)^T + d d^T / 12)), so that it does not depend on how the thread is sampled.
Vec3 principalDirection(const std::vector<std::vector<Vec3>>& pieces, const Vec3& c) {
  Mat3 m = Mat3::Zero();
  for (const auto& q : pieces)
    for (std::size_t i = 1; i < q.size(); ++i) {
      const Vec3 d = q[i] - q[i - 1], mid = 0.5 * (q[i] + q[i - 1]) - c;
      m += d.norm() * (mid * mid.transpose() + d * d.transpose() / 12);
    }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(m);
  return eig.eigenvectors().col(2);  // eigenvalues ascending
}

// Largest distance of a point of the pieces from the line through c along unit axis a, and the
// pieces' extent along it.
std::pair<Real, Real> radiusAndLengthAbout(const std::vector<std::vector<Vec3>>& pieces, const Vec3& c, const Vec3& a) {
  Real radius = 0, lo = 0, hi = 0;
  for (const auto& q : pieces)
    for (const Vec3& x : q) {
      const Vec3 d = x - c;
      const Real z = d.dot(a);
      radius = std::max(radius, (d - z * a).norm());
      lo = std::min(lo, z), hi = std::max(hi, z);
    }
  return {radius, hi - lo};
}

Real pointSegmentDistance(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const Real l2 = ab.squaredNorm();
  const Real t = l2 > 0 ? std::clamp((x - a).dot(ab) / l2, Real(0), Real(1)) : Real(0);
  return (a + t * ab - x).norm();
}

Real distanceToClosedPolyline(const Vec3& x, const std::vector<Vec3>& ring) {
  Real d = 1e300;
  for (std::size_t j = 0; j < ring.size(); ++j) d = std::min(d, pointSegmentDistance(x, ring[j], ring[(j + 1) % ring.size()]));
  return d;
}

Real median(std::vector<Real> v) {
  assert(!v.empty());
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

const char* surgicalKnotClassName(SurgicalKnotClass c) {
  switch (c) {
    case SurgicalKnotClass::None: return "none";
    case SurgicalKnotClass::HalfKnot: return "half knot";
    case SurgicalKnotClass::DoubleThrow: return "double throw";
    case SurgicalKnotClass::Square: return "square knot";
    case SurgicalKnotClass::Surgeons: return "surgeon's knot";
    case SurgicalKnotClass::Granny: return "granny knot";
  }
  return "none";
}

KnotInvariants throwInvariants(const std::vector<Throw>& throws) {
  KnotInvariants k;
  for (const Throw& t : throws) {
    const int m = t.isDouble ? 5 : 3;
    k.determinant *= m;
    k.signature += t.handedness == Handedness::Right ? -(m - 1) : m - 1;
  }
  k.type = classifyKnot(k.determinant, k.signature);
  return k;
}

bool throwsMatchTopology(const SurgicalKnotReport& report) {
  return throwInvariants(report.throws).sameKnot(report.topology);
}

SurgicalKnotReport analyzeSurgicalKnot(const std::vector<Vec3>& thread, const std::vector<Vec3>& ring,
                                       const SurgicalKnotOptions& options,
                                       const std::vector<std::vector<Vec3>>& seats) {
  assert(thread.size() >= 2);
  SurgicalKnotReport r;
  const int n = static_cast<int>(thread.size());
  std::vector<Real> s(n, 0);
  for (int i = 1; i < n; ++i) s[i] = s[i - 1] + (thread[i] - thread[i - 1]).norm();
  const Real length = s.back();

  const ClosedCurve closed = closeAtInfinity(thread);
  r.diagram = projectGeneric(closed.points);
  r.topology = knotInvariants(r.diagram);

  std::vector<SelfCrossing> crossings;
  for (const Crossing& c : r.diagram.crossings) {
    if (c.overSegment >= closed.curveSegments || c.underSegment >= closed.curveSegments) continue;
    const auto arc = [&](int seg, Real t) { return s[seg] + t * (s[seg + 1] - s[seg]); };
    const Real a = arc(c.overSegment, c.overT), b = arc(c.underSegment, c.underT);
    // A thread cannot loop back on itself within less than the circumference of its own section:
    // such crossings are kinks in the polyline (sampling, noise), not structure.
    if (std::abs(a - b) < 2 * kPi * options.threadRadius) continue;
    crossings.push_back(SelfCrossing{std::min(a, b), std::max(a, b), c.sign, c.point});
  }

  // Reidemeister II pairs: two crossings of opposite sign between the same two short stretches of
  // thread (a polyline wiggle where two strands pass at a shallow angle) cancel.
  {
    const Real near = 2 * kPi * options.threadRadius;
    std::vector<bool> gone(crossings.size(), false);
    for (std::size_t i = 0; i < crossings.size(); ++i)
      for (std::size_t j = i + 1; j < crossings.size() && !gone[i]; ++j)
        if (!gone[j] && crossings[i].sign != crossings[j].sign && std::abs(crossings[i].s1 - crossings[j].s1) < near &&
            std::abs(crossings[i].s2 - crossings[j].s2) < near)
          gone[i] = gone[j] = true;
    std::vector<SelfCrossing> kept;
    for (std::size_t i = 0; i < crossings.size(); ++i)
      if (!gone[i]) kept.push_back(crossings[i]);
    crossings = std::move(kept);
  }

  // The bight: where the thread passes through the ring, i.e. where the Gauss integral of the
  // thread so far with the ring (the ring's solid angle seen from the thread, over 4 pi) reaches
  // half its total.
  bool bightFound = false;
  if (ring.size() >= 3) {
    r.hasRing = true;
    r.ringLinking = gaussLinkingIntegral(closed.points, true, ring, true);
    r.ringLinkingNumber = static_cast<int>(std::lround(r.ringLinking));
    if (r.ringLinkingNumber != 0) {
      std::vector<Real> cumulative(n, 0);
      for (int i = 0; i + 1 < n; ++i)
        cumulative[i + 1] = cumulative[i] + gaussLinkingIntegral({thread[i], thread[i + 1]}, false, ring, true);
      const Real half = 0.5 * cumulative.back();
      for (int i = 0; i + 1 < n && !bightFound; ++i) {
        if ((cumulative[i] - half) * (cumulative[i + 1] - half) > 0 || cumulative[i + 1] == cumulative[i]) continue;
        r.bight = s[i] + (half - cumulative[i]) / (cumulative[i + 1] - cumulative[i]) * (s[i + 1] - s[i]);
        bightFound = true;
      }
    }
  }
  // Without a ring, the bight is where most self-crossings have one passage before and one after
  // (the middle of the widest such gap).
  if (!bightFound) {
    r.bight = 0.5 * length;
    std::vector<Real> arcs;
    for (const SelfCrossing& c : crossings) arcs.insert(arcs.end(), {c.s1, c.s2});
    std::sort(arcs.begin(), arcs.end());
    int best = -1;
    Real bestWidth = 0;
    for (std::size_t k = 0; k + 1 < arcs.size(); ++k) {
      const Real b = 0.5 * (arcs[k] + arcs[k + 1]), width = arcs[k + 1] - arcs[k];
      int count = 0;
      for (const SelfCrossing& c : crossings) count += c.s1 < b && b < c.s2;
      if (count > best || (count == best && width > bestWidth)) best = count, bestWidth = width, r.bight = b;
    }
  }

  // Leg crossings in order outwards along the first leg. Within a throw the two strands run side by
  // side the same way along the thread (one came in at each end), so going outwards along the
  // first leg its partner moves inwards along the second; from one throw to the next both move
  // outwards. A throw is thus a run of crossings whose partners move inwards, all of one sign.
  std::vector<SelfCrossing> legs;
  for (const SelfCrossing& c : crossings)
    if (c.s1 < r.bight && r.bight < c.s2) legs.push_back(c);
  std::stable_sort(legs.begin(), legs.end(), [](const SelfCrossing& a, const SelfCrossing& b) { return a.s1 > b.s1; });
  std::vector<std::vector<SelfCrossing>> groups;
  std::vector<Real> spacing;  // along the first leg between crossings of one throw: half a turn
  for (std::size_t k = 0; k < legs.size(); ++k) {
    const bool split = k == 0 || legs[k].sign != legs[k - 1].sign || legs[k].s2 > legs[k - 1].s2;
    if (split)
      groups.emplace_back();
    else
      spacing.push_back(legs[k - 1].s1 - legs[k].s1);
    groups.back().push_back(legs[k]);
  }
  const Real typical = spacing.empty() ? 0 : median(spacing);

  // Each group's leg ranges, widened by `amount` but not past half way to the next group, the bight
  // or the ends.
  struct Range {
    Real a0, a1, b0, b1;
  };
  std::vector<Range> ranges;
  for (const auto& g : groups) {
    Range q{1e300, -1e300, 1e300, -1e300};
    for (const SelfCrossing& c : g) {
      q.a0 = std::min(q.a0, c.s1), q.a1 = std::max(q.a1, c.s1);
      q.b0 = std::min(q.b0, c.s2), q.b1 = std::max(q.b1, c.s2);
    }
    ranges.push_back(q);
  }
  const auto widened = [&](std::size_t k, Real amount) {
    Range w{std::max(Real(0), ranges[k].a0 - amount), std::min(r.bight, ranges[k].a1 + amount),
            std::max(r.bight, ranges[k].b0 - amount), std::min(length, ranges[k].b1 + amount)};
    if (k + 1 < ranges.size()) {
      w.a0 = std::max(w.a0, 0.5 * (ranges[k].a0 + ranges[k + 1].a1));
      w.b1 = std::min(w.b1, 0.5 * (ranges[k].b1 + ranges[k + 1].b0));
    }
    if (k > 0) {
      w.a1 = std::min(w.a1, 0.5 * (ranges[k].a1 + ranges[k - 1].a0));
      w.b0 = std::max(w.b0, 0.5 * (ranges[k].b0 + ranges[k - 1].b1));
    }
    // Throws that overlap along a leg (not stacked): no clipping there.
    if (w.a0 > ranges[k].a0 || w.a1 < ranges[k].a1) w.a0 = std::min(w.a0, ranges[k].a0), w.a1 = std::max(w.a1, ranges[k].a1);
    if (w.b0 > ranges[k].b0 || w.b1 < ranges[k].b1) w.b0 = std::min(w.b0, ranges[k].b0), w.b1 = std::max(w.b1, ranges[k].b1);
    return w;
  };
  // Consecutive crossings of a wrap are half a turn apart: the turns are counted over the crossings
  // widened by half a turn (whole turns and a little straight leg, which adds nearly nothing), the
  // throw's extent is the crossings widened by a quarter turn.
  const Real spacingGuess = typical > 0 ? typical : 4 * options.threadRadius;
  Real a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
  std::vector<Range> wraps;  // the throws' half-turn widened ranges, which take in their whole wraps
  for (std::size_t k = 0; k < groups.size(); ++k) {
    const Range u = widened(k, spacingGuess), w = widened(k, 0.5 * spacingGuess);
    const Real lk = gaussLinkingIntegral(piece(thread, s, u.a0, u.a1), false, piece(thread, s, u.b0, u.b1), false);
    const std::vector<Vec3> legA = piece(thread, s, w.a0, w.a1), legB = piece(thread, s, w.b0, w.b1);
    // Both strands of a throw run the same way along the thread: a right-handed twist links
    // positively. Legs crossed once (half a twist) are no throw.
    if (std::abs(lk) < options.minThrowTurns) {
      r.strayCrossings += static_cast<int>(groups[k].size());
      continue;
    }
    Throw t;
    t.handedness = lk > 0 ? Handedness::Right : Handedness::Left;
    t.turns = std::abs(lk);
    t.isDouble = t.turns >= options.doubleThrowTurns;
    t.crossings = static_cast<int>(groups[k].size());
    t.firstLeg[0] = w.a0, t.firstLeg[1] = w.a1, t.secondLeg[0] = w.b0, t.secondLeg[1] = w.b1;
    t.center = centroid({legA, legB});
    t.axis = principalDirection({legA, legB}, t.center);
    r.throws.push_back(t);
    wraps.push_back(u);
    a0 = std::min(a0, w.a0), a1 = std::max(a1, w.a1), b0 = std::min(b0, w.b0), b1 = std::max(b1, w.b1);
  }

  if (r.throws.size() == 1) {
    r.knotClass = r.throws[0].isDouble ? SurgicalKnotClass::DoubleThrow : SurgicalKnotClass::HalfKnot;
  } else if (r.throws.size() > 1) {
    bool alternating = true;
    for (std::size_t k = 1; k < r.throws.size(); ++k) alternating &= r.throws[k].handedness != r.throws[k - 1].handedness;
    r.knotClass = !alternating ? SurgicalKnotClass::Granny
                  : r.throws[0].isDouble ? SurgicalKnotClass::Surgeons
                                         : SurgicalKnotClass::Square;
  }

  // Loops: the thread outside the throws, cut at them and at the bight, writhes about +-1 per curl
  // whichever way it is seen (writhe is the crossing number averaged over all views), while a
  // straight or planar-bent piece writhes 0. The loop lies where a piece's writhe builds up.
  // A leg's own helix writhes too (1 - cos of its pitch angle per turn), so the pieces are cut at
  // the throws' whole wraps.
  std::vector<Real> cuts{0, r.bight, length};
  for (const Range& u : wraps) cuts.insert(cuts.end(), {u.a0, u.a1, u.b0, u.b1});
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const Real p0 = cuts[k], p1 = cuts[k + 1];
    bool inThrow = false;
    for (const Range& u : wraps) inThrow |= (p0 >= u.a0 && p1 <= u.a1) || (p0 >= u.b0 && p1 <= u.b1);
    if (inThrow || p1 - p0 <= 0) continue;
    const std::vector<Vec3> q = piece(thread, s, p0, p1);
    // Writhe of each prefix of the piece, one segment at a time.
    std::vector<Real> prefix(q.size(), 0);
    for (std::size_t j = 1; j + 1 < q.size(); ++j) {
      Real add = 0;
      for (std::size_t i = 0; i + 1 < j; ++i) add += segmentPairGaussIntegral(q[i], q[i + 1], q[j], q[j + 1]);
      prefix[j + 1] = prefix[j] + add / (2 * kPi);
    }
    const Real w = prefix.back();
    if (std::abs(w) < options.loopWrithe) continue;
    ThreadLoop l;
    l.writhe = w;
    Real walked = p0;
    std::vector<Vec3> inside;
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (j > 0) walked += (q[j] - q[j - 1]).norm();
      const Real f = prefix[j] / w;
      if (f < 0.1) l.begin = walked;
      if (f <= 0.9) l.end = walked;
      if (f >= 0.1 && f <= 0.9) inside.push_back(q[j]);
    }
    // The writhe of the tightest curl (radius r) builds up over most of its 2 pi r; a shorter
    // build-up is a kink or noise, not a loop.
    if (l.end - l.begin < 4 * options.threadRadius) continue;
    l.center = inside.empty() ? q[q.size() / 2] : centroid({inside});
    r.loops.push_back(l);
  }

  if (!r.throws.empty()) {
    const std::vector<std::vector<Vec3>> knotPieces{piece(thread, s, a0, a1), piece(thread, s, b0, b1)};
    const Vec3 center = centroid(knotPieces);
    r.knotCenter = center;
    // The knot's axis is the first throw's: the later throws wind round it.
    std::tie(r.knotRadius, r.knotLength) = radiusAndLengthAbout(knotPieces, center, r.throws.front().axis);
    r.knotArcLength = (a1 - a0) + (b1 - b0);
    Real turns = 0;
    for (const Throw& t : r.throws) turns += t.turns;
    r.tightness = std::max(r.knotRadius, 0.5 * r.knotLength / turns) / options.threadRadius;
    if (r.hasRing) {
      r.ringDistance = r.seatDistance = 1e300;
      for (const auto& q : knotPieces)
        for (const Vec3& x : q) {
          r.ringDistance = std::min(r.ringDistance, distanceToClosedPolyline(x, ring));
          for (const std::vector<Vec3>& seat : seats) r.seatDistance = std::min(r.seatDistance, distanceToClosedPolyline(x, seat));
        }
      r.seatDistance = std::min(r.seatDistance, r.ringDistance);
      r.centerRingDistance = distanceToClosedPolyline(center, ring);
      const Real limit = options.airKnotDistance > 0 ? options.airKnotDistance : 10 * options.threadRadius;
      r.airKnot = r.ringLinkingNumber != 0 && r.seatDistance > limit;
    }
  }
  return r;
}

}  // namespace engine
