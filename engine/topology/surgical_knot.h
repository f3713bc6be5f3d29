#pragma once
// Surgical knots from thread geometry: the throws in the order they were tied, their handedness and
// whether each is a double throw, the knot's class (half knot, square, granny, surgeon's), loops
// the thread makes by accident, the knot's tightness and its seat on the ring (an air knot).
//
// A surgical knot is tied with the two legs of a bight (the thread through the tissue or ring): a
// throw is a stretch where the legs wrap around each other, a half knot one turn, a double throw two.
// The legs are the thread on either side of the bight; a throw shows in a diagram as crossings
// between them (two per turn), all of one sign. Throws are told apart where that sign changes
// (square knots) or where the legs run side by side uncrossed for longer than the crossings within
// a throw are apart (granny knots; a double throw has no such gap). The number of turns comes from
// the Gauss linking integral of the two leg pieces, which does not depend on the view.

#include <vector>

#include "engine/topology/knot_invariants.h"

namespace engine {

// Handedness of the legs' wrap, both legs oriented away from the bight: a right-handed helix
// (Z twist) or a left-handed one (S twist).
enum class Handedness { Left, Right };

struct Throw {
  Handedness handedness = Handedness::Right;
  bool isDouble = false;
  Real turns = 0;     ///< how many times the legs wind around each other here (Gauss integral)
  int crossings = 0;  ///< crossings between the legs in the diagram
  Real firstLeg[2] = {0, 0};   ///< arc-length range on the leg before the bight [m]
  Real secondLeg[2] = {0, 0};  ///< arc-length range on the leg after it [m]
  Vec3 center = Vec3::Zero();  ///< centroid of the thread in both ranges [m]
};

enum class SurgicalKnotClass {
  None,         ///< no throw
  HalfKnot,     ///< one single throw
  DoubleThrow,  ///< one double throw (the first throw of a surgeon's knot)
  Square,       ///< two or more throws, each opposite-handed to the one before, the first single
  Surgeons,     ///< the same, the first double
  Granny,       ///< two or more throws, two consecutive ones of the same hand (a slip knot risk)
};

const char* surgicalKnotClassName(SurgicalKnotClass c);

// An accidental loop (a curl): a piece of thread outside the throws that writhes by about one turn.
struct ThreadLoop {
  Real begin = 0, end = 0;  ///< arc-length range where the piece's writhe builds up (10% to 90%) [m]
  Real writhe = 0;          ///< writhe of the piece (about +-1 per curl)
  Vec3 center = Vec3::Zero();
};

struct SurgicalKnotOptions {
  Real threadRadius = 1.25e-4;   ///< [m] (vicryl 3-0)
  Real doubleThrowTurns = 1.5;   ///< a throw winding at least this many turns is a double throw
  // Consecutive leg crossings of one sign farther apart along the legs than this times the median
  // spacing of leg crossings start a new throw.
  Real throwGapFactor = 1.75;
  // A piece of thread outside the throws that writhes at least this much holds a loop.
  Real loopWrithe = 0.5;
  // An air knot: the knot's nearest point is farther from the ring than this; 0 for 10 thread
  // radii [m].
  Real airKnotDistance = 0;
};

struct SurgicalKnotReport {
  std::vector<Throw> throws;  ///< from the bight outwards: the order they were tied
  SurgicalKnotClass knotClass = SurgicalKnotClass::None;
  std::vector<ThreadLoop> loops;
  int strayCrossings = 0;  ///< leg crossings that wind less than half a turn (tails lying across)
  KnotInvariants topology;  ///< of the thread closed at infinity
  KnotDiagram diagram;      ///< the diagram of the closed thread everything was read from

  bool hasRing = false;
  Real ringLinking = 0;        ///< Gauss linking integral of the closed thread with the ring
  int ringLinkingNumber = 0;   ///< its nearest integer: +-1 when the thread passes through once
  Real bight = 0;              ///< arc length where the legs meet: at the ring, else between the throws [m]

  Real knotArcLength = 0;      ///< thread length inside the throws [m]
  Real knotRadius = 0;         ///< largest distance of that thread from its centroid [m]
  Vec3 knotCenter = Vec3::Zero();
  Real tightness = 0;          ///< knotRadius / threadRadius: about 2 for a tight half knot
  Real ringDistance = 0;       ///< nearest distance from the knot's thread to the ring [m]
  Real centerRingDistance = 0; ///< from the knot's centroid to the ring [m]
  bool airKnot = false;        ///< through the ring, knotted, but not seated on it
};

// The knot in an open thread polyline (e.g. threadCenterline), with the closed polyline of the ring
// it passes through (empty for none).
SurgicalKnotReport analyzeSurgicalKnot(const std::vector<Vec3>& thread, const std::vector<Vec3>& ring,
                                       const SurgicalKnotOptions& options = {});

}  // namespace engine
