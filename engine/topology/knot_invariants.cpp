#include "engine/topology/knot_invariants.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <Eigen/Eigenvalues>

namespace engine {

namespace {

std::int64_t powMod(std::int64_t b, std::int64_t e, std::int64_t p) {
  std::int64_t r = 1;
  b %= p;
  for (; e > 0; e >>= 1, b = b * b % p)
    if (e & 1) r = r * b % p;
  return r;
}

// det(a) mod p by Gaussian elimination over the field Z/p.
std::int64_t determinantMod(std::vector<std::vector<std::int64_t>> a, std::int64_t p) {
  const int n = static_cast<int>(a.size());
  for (auto& row : a)
    for (auto& x : row) x = ((x % p) + p) % p;
  std::int64_t det = 1;
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    while (pivot < n && a[pivot][c] == 0) ++pivot;
    if (pivot == n) return 0;
    if (pivot != c) {
      std::swap(a[pivot], a[c]);
      det = (p - det) % p;
    }
    det = det * a[c][c] % p;
    const std::int64_t inv = powMod(a[c][c], p - 2, p);
    for (int r = c + 1; r < n; ++r) {
      const std::int64_t f = a[r][c] * inv % p;
      if (f == 0) continue;
      for (int k = c; k < n; ++k) a[r][k] = ((a[r][k] - f * a[c][k]) % p + p) % p;
    }
  }
  return det;
}

// One checkerboard-coloured planar map of the diagram: per crossing its four half-edges in
// counter-clockwise order and the face in each corner between consecutive half-edges.
struct PlanarMap {
  // ring[c][k]: half-edge 2 p (the curve leaves passage p) or 2 p + 1 (it arrives at passage p).
  std::vector<std::array<int, 4>> ring;
  std::vector<std::array<int, 4>> cornerFace;  ///< corner k lies between ring[k] and ring[k + 1]
  std::vector<int> faceColour;
};

PlanarMap planarMap(const KnotDiagram& d) {
  const int n = static_cast<int>(d.crossings.size());
  const int np = 2 * n;
  const Vec3 e1 = d.view.unitOrthogonal(), e2 = d.view.cross(e1);
  PlanarMap map;
  map.ring.resize(n);
  map.cornerFace.assign(n, {-1, -1, -1, -1});
  std::vector<int> ringPosition(2 * np, -1), crossingOf(2 * np, -1);
  std::vector<std::array<int, 2>> passagesOf(n);  // [over passage, under passage]
  for (int p = 0; p < np; ++p) passagesOf[d.passages[p].crossing][d.passages[p].over ? 0 : 1] = p;
  for (int c = 0; c < n; ++c) {
    const Crossing& x = d.crossings[c];
    std::array<std::pair<Real, int>, 4> h;
    int k = 0;
    for (int s = 0; s < 2; ++s) {
      const Vec3 t = s == 0 ? x.overTangent : x.underTangent;
      const int p = passagesOf[c][s];
      const Real a = std::atan2(t.dot(e2), t.dot(e1));
      h[k++] = {a, 2 * p};
      h[k++] = {a > 0 ? a - kPi : a + kPi, 2 * p + 1};
    }
    std::sort(h.begin(), h.end());
    for (int j = 0; j < 4; ++j) {
      map.ring[c][j] = h[j].second;
      ringPosition[h[j].second] = j;
      crossingOf[h[j].second] = c;
    }
  }
  // Darts: 2 e runs edge e (passage e to e + 1) forwards, 2 e + 1 backwards. Arriving at a crossing
  // by a half-edge, the face continues along the next half-edge clockwise (face tracing of a
  // rotation system, e.g. Mohar and Thomassen 2001, section 3.2).
  const auto arrival = [&](int dart) {
    const int e = dart / 2;
    return dart % 2 == 0 ? 2 * ((e + 1) % np) + 1 : 2 * e;
  };
  const auto leaving = [&](int halfEdge) {
    const int p = halfEdge / 2;
    return halfEdge % 2 == 0 ? 2 * p : 2 * ((p - 1 + np) % np) + 1;
  };
  std::vector<int> dartFace(2 * np, -1);
  int faces = 0;
  for (int start = 0; start < 2 * np; ++start) {
    if (dartFace[start] >= 0) continue;
    for (int dart = start; dartFace[dart] < 0;) {
      dartFace[dart] = faces;
      const int h = arrival(dart), c = crossingOf[h], j = ringPosition[h];
      const int corner = (j + 3) % 4;
      map.cornerFace[c][corner] = faces;
      dart = leaving(map.ring[c][corner]);
    }
    ++faces;
  }
  assert(n == 0 || faces == n + 2);  // Euler: a connected 4-valent plane graph
  // Faces on the two sides of an edge get opposite colours.
  map.faceColour.assign(faces, -1);
  if (faces > 0) map.faceColour[0] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int e = 0; e < np; ++e) {
      const int a = dartFace[2 * e], b = dartFace[2 * e + 1];
      if (map.faceColour[a] >= 0 && map.faceColour[b] < 0) map.faceColour[b] = 1 - map.faceColour[a], changed = true;
      if (map.faceColour[b] >= 0 && map.faceColour[a] < 0) map.faceColour[a] = 1 - map.faceColour[b], changed = true;
    }
  }
  return map;
}

}  // namespace

const char* knotTypeName(KnotType type) {
  switch (type) {
    case KnotType::Unknot: return "unknot";
    case KnotType::RightTrefoil: return "right trefoil";
    case KnotType::LeftTrefoil: return "left trefoil";
    case KnotType::FigureEight: return "figure-eight";
    case KnotType::SquareKnot: return "square knot";
    case KnotType::RightGranny: return "right granny";
    case KnotType::LeftGranny: return "left granny";
    case KnotType::Other: return "other";
  }
  return "other";
}

std::int64_t knotDeterminant(const KnotDiagram& d) {
  const int n = static_cast<int>(d.crossings.size());
  if (n <= 1) return 1;
  // Arcs run from one under-passage to the next; passages before the first under-passage belong to
  // the arc that the last one starts (indices modulo n).
  std::vector<int> overArc(n), inArc(n), outArc(n);
  int arc = 0;
  for (const Passage& p : d.passages) {
    if (p.over) {
      overArc[p.crossing] = arc % n;
    } else {
      inArc[p.crossing] = arc % n;
      ++arc;
      outArc[p.crossing] = arc % n;
    }
  }
  std::vector<std::vector<std::int64_t>> m(n - 1, std::vector<std::int64_t>(n - 1, 0));
  for (int c = 0; c + 1 < n; ++c) {
    if (overArc[c] < n - 1) m[c][overArc[c]] += 2;
    if (inArc[c] < n - 1) m[c][inArc[c]] -= 1;
    if (outArc[c] < n - 1) m[c][outArc[c]] -= 1;
  }
  constexpr std::int64_t p1 = 1000000007, p2 = 998244353;
  const std::int64_t a1 = determinantMod(m, p1), a2 = determinantMod(m, p2);
  // x = a1 + p1 k with x = a2 (mod p2); then the representative nearest zero.
  const std::int64_t k = ((a2 - a1 % p2) % p2 + p2) % p2 * powMod(p1 % p2, p2 - 2, p2) % p2;
  const std::int64_t modulus = p1 * p2;
  std::int64_t x = a1 + p1 * k;
  if (x > modulus / 2) x -= modulus;
  return x < 0 ? -x : x;
}

int knotSignature(const KnotDiagram& d, bool otherShading) {
  const int n = static_cast<int>(d.crossings.size());
  if (n == 0) return 0;
  const PlanarMap map = planarMap(d);
  const int black = otherShading ? 0 : 1;
  std::vector<int> whiteIndex(map.faceColour.size(), -1);
  int whites = 0;
  for (std::size_t f = 0; f < map.faceColour.size(); ++f)
    if (map.faceColour[f] != black) whiteIndex[f] = whites++;
  MatX g = MatX::Zero(whites, whites);
  int mu = 0;
  const auto isOver = [&](int halfEdge) { return d.passages[halfEdge / 2].over; };
  for (int c = 0; c < n; ++c) {
    const int kb = map.faceColour[map.cornerFace[c][0]] == black ? 0 : 1;
    const int h0 = map.ring[c][kb], h1 = map.ring[c][kb + 1];
    // eta: the black corners follow the over-strand counter-clockwise (+1) or the under-strand.
    const int eta = isOver(h0) ? 1 : -1;
    // Type II: the black corner lies between two half-edges both leaving or both entering.
    const bool typeII = (h0 % 2) == (h1 % 2);
    if (typeII) mu += eta;
    const int a = whiteIndex[map.cornerFace[c][kb + 1]], b = whiteIndex[map.cornerFace[c][(kb + 3) % 4]];
    if (a == b) continue;
    g(a, b) -= eta;
    g(b, a) -= eta;
    g(a, a) += eta;
    g(b, b) += eta;
  }
  int sig = 0;
  if (whites > 1) {
    const Eigen::SelfAdjointEigenSolver<MatX> eig(g.bottomRightCorner(whites - 1, whites - 1));
    for (int i = 0; i < whites - 1; ++i) {
      const Real l = eig.eigenvalues()[i];
      if (l > 1e-9) ++sig;
      if (l < -1e-9) --sig;
    }
  }
  return sig - mu;
}

KnotType classifyKnot(std::int64_t det, int sig) {
  if (det == 1 && sig == 0) return KnotType::Unknot;
  if (det == 3 && sig == -2) return KnotType::RightTrefoil;
  if (det == 3 && sig == 2) return KnotType::LeftTrefoil;
  if (det == 5 && sig == 0) return KnotType::FigureEight;
  if (det == 9 && sig == 0) return KnotType::SquareKnot;
  if (det == 9 && sig == -4) return KnotType::RightGranny;
  if (det == 9 && sig == 4) return KnotType::LeftGranny;
  return KnotType::Other;
}

KnotInvariants knotInvariants(const KnotDiagram& d) {
  KnotInvariants k;
  k.determinant = knotDeterminant(d);
  k.signature = knotSignature(d, false);
  k.crossings = static_cast<int>(d.crossings.size());
  k.type = classifyKnot(k.determinant, k.signature);
  return k;
}

KnotInvariants closedCurveInvariants(const std::vector<Vec3>& closed) { return knotInvariants(projectGeneric(closed)); }

KnotInvariants openCurveInvariants(const std::vector<Vec3>& open) {
  return knotInvariants(projectGeneric(closeAtInfinity(open).points));
}

}  // namespace engine
