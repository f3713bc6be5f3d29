#pragma once
// Surgical knots from thread geometry: the throws in the order they were tied, their handedness and
// whether each is a double throw, the knot's class (half knot, square, granny, surgeon's), loops
// the thread makes by accident, the knot's tightness and its seat on the ring (an air knot).
//
// A surgical knot is tied with the two strands of a bight (the thread through the tissue or ring).
// A throw is a two-strand twist: each strand comes in at one end and leaves at the other, so the
// strands run the same way along the thread there, and twist 3 half-turns for a half knot (Conway's
// rational tangle 3; off its ring it is an overhand knot, a trefoil) or 5 for a double throw. In a
// diagram a throw shows as a run of crossings between the legs, all of one sign, in which going
// outwards along one leg the partner crossing moves inwards along the other; from one throw to the
// next both move outwards. The twist (turns, handedness) comes from the Gauss linking integral of
// the throw's two pieces of thread, which does not depend on the view.

#include <vector>

#include "engine/topology/knot_invariants.h"

namespace engine {

// Handedness of a throw's twist, a right-handed double helix (Z twist, positive crossings: a
// right-handed half knot off its ring is a right-handed trefoil) or a left-handed one (S twist).
enum class Handedness { Left, Right };

struct Throw {
  Handedness handedness = Handedness::Right;
  bool isDouble = false;
  Real turns = 0;     ///< |Gauss linking integral| of its two strands: ~1.5 half knot, ~2.5 double
  int crossings = 0;  ///< crossings between the legs in the diagram
  Real firstLeg[2] = {0, 0};   ///< arc-length range on the leg before the bight [m]
  Real secondLeg[2] = {0, 0};  ///< arc-length range on the leg after it [m]
  Vec3 center = Vec3::Zero();  ///< centroid of the thread in both ranges [m]
  Vec3 axis = Vec3::UnitX();   ///< its twist's axis: the direction that thread extends most along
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
  Real minThrowTurns = 0.9;      ///< fewer turns: legs lying across each other, no throw
  // A throw winding at least this many turns is a double throw. Measured in the FRS dome probes
  // (README, "Not done yet"): single throws 0.93-1.50 turns, doubles 2.10-2.45 loose and 1.97 drawn
  // tight (wraps drawn flat link less), so the cut lies between.
  Real doubleThrowTurns = 1.75;
  // A piece of thread outside the throws that writhes at least this much holds a loop.
  Real loopWrithe = 0.5;
  // An air knot: the knot's nearest point is farther from the ring and every seat than this; 0 for
  // 10 thread radii [m].
  Real airKnotDistance = 0;
};

struct SurgicalKnotReport {
  std::vector<Throw> throws;  ///< from the bight outwards: the order they were tied
  SurgicalKnotClass knotClass = SurgicalKnotClass::None;
  std::vector<ThreadLoop> loops;
  int strayCrossings = 0;  ///< leg crossings in runs that wind less than minThrowTurns
  KnotInvariants topology;  ///< of the thread closed at infinity
  KnotDiagram diagram;      ///< the diagram of the closed thread everything was read from

  bool hasRing = false;
  Real ringLinking = 0;        ///< Gauss linking integral of the closed thread with the ring
  int ringLinkingNumber = 0;   ///< its nearest integer: +-1 when the thread passes through once
  Real bight = 0;              ///< arc length where the legs meet: at the ring, else between the throws [m]

  Real knotArcLength = 0;      ///< thread length inside the throws [m]
  Real knotRadius = 0;         ///< largest distance of that thread from the first throw's axis through knotCenter [m]
  Real knotLength = 0;         ///< that thread's extent along the axis [m]
  Vec3 knotCenter = Vec3::Zero();
  // The larger of knotRadius and half of knotLength per turn of the throws, over the thread radius:
  // smaller is tighter. Throws tighten by drawing their wraps in across the axis and winding them
  // round each other along it; how long the knot lies along the axis is set by what it spans, so
  // it counts per turn: a double drawn across the eyelets' 6.8 mm gap, 8.2 mm long with 2.39 turns,
  // measures 13.7 (34.2 from its centroid), a half knot's end lying along the strand, 14 mm long
  // with 1.23 turns, 45.6 (its radius 10.3; tests/engine/topology/data).
  Real tightness = 0;
  Real ringDistance = 0;       ///< nearest distance from the knot's thread to the ring [m]
  Real seatDistance = 0;       ///< the same to the ring or the nearest seat (analyzeSurgicalKnot) [m]
  Real centerRingDistance = 0; ///< from the knot's centroid to the ring [m]
  bool airKnot = false;        ///< through the ring, knotted, but not seated on it
};

// The knot a row of throws ties in the thread closed at infinity: the connected sum of their (2, m)
// torus knots, m = 3 half twists for a single throw (a trefoil) or 5 for a double, so determinant
// the product of the m and signature the sum of -(m - 1) for a right-handed throw, m - 1 for a left.
KnotInvariants throwInvariants(const std::vector<Throw>& throws);

// Whether the throws read make the thread's own knot. Not when a knot pulled flat links a throw's
// two strands less than minThrowTurns (README, "Not done yet"): the reading then misses throws
// that the topology still holds.
bool throwsMatchTopology(const SurgicalKnotReport& report);

// The knot in an open thread polyline (e.g. threadCenterline), with the closed polyline of the ring
// it passes through (empty for none). `seats` are closed polylines of what else the knot seats on,
// as on the ring: the eyelets a ring midway between them stands in for, which a knot drawn across
// their gap touches while it lies off the ring's top (README, "Exercises").
SurgicalKnotReport analyzeSurgicalKnot(const std::vector<Vec3>& thread, const std::vector<Vec3>& ring,
                                       const SurgicalKnotOptions& options = {},
                                       const std::vector<std::vector<Vec3>>& seats = {});

}  // namespace engine
