#pragma once
// Knot invariants of a diagram: the determinant |Delta(-1)| from the colouring matrix and the
// signature from the Goeritz matrix (Gordon and Litherland 1978), and the knot type they identify.

#include <cstdint>
#include <vector>

#include "engine/topology/knot_diagram.h"

namespace engine {

enum class KnotType {
  Unknot,            ///< determinant 1, signature 0 (or a knot these two cannot tell from it)
  RightTrefoil,      ///< determinant 3, signature -2 (positive crossings)
  LeftTrefoil,       ///< determinant 3, signature +2
  FigureEight,       ///< determinant 5, signature 0
  SquareKnot,        ///< determinant 9, signature 0: right # left trefoil (or 6_1, same pair)
  RightGranny,       ///< determinant 9, signature -4: right # right trefoil
  LeftGranny,        ///< determinant 9, signature +4
  Other,
};

const char* knotTypeName(KnotType type);

struct KnotInvariants {
  std::int64_t determinant = 1;  ///< |Delta(-1)|, odd for a knot
  int signature = 0;             ///< sign convention: -2 for the right-handed trefoil
  int crossings = 0;             ///< crossings of the diagram they came from
  KnotType type = KnotType::Unknot;
  // The same determinant and signature: still the same knot as far as these invariants tell (what
  // a contact test checks when a knot must survive a simulation).
  bool sameKnot(const KnotInvariants& o) const { return determinant == o.determinant && signature == o.signature; }
};

// Determinant of a knot diagram: |det| of the colouring matrix (2 at the over-arc, -1 at each
// under-arc, per crossing; Fox's 3-colouring matrix = Alexander matrix at t = -1) with one row and
// column removed (Lickorish 1997, ch. 6). Exact: elimination modulo two primes and the Chinese
// remainder theorem.
std::int64_t knotDeterminant(const KnotDiagram& diagram);

// Signature by Gordon and Litherland (1978): sign(G) - mu, with G the Goeritz matrix of
// the white regions of a checkerboard colouring and mu the sum of the crossing incidences eta over
// the crossings of type II. A diagram of one closed curve only.
// `otherShading` swaps the colours (either colouring gives the same signature: a self-check).
int knotSignature(const KnotDiagram& diagram, bool otherShading = false);

KnotType classifyKnot(std::int64_t determinant, int signature);

// All of the above from a diagram, from a closed polyline, or from an open one closed at infinity.
KnotInvariants knotInvariants(const KnotDiagram& diagram);
KnotInvariants closedCurveInvariants(const std::vector<Vec3>& closed);
KnotInvariants openCurveInvariants(const std::vector<Vec3>& open);

}  // namespace engine
