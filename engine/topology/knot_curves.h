#pragma once
// Analytic and constructed curves with known topology: test inputs for the topology module and
// initial thread shapes (a loosely tied square knot through a ring, for instance).

#include <vector>

#include "engine/math/types.h"

namespace engine {

// Closed torus knot T(p, q) on the torus of radii R > r about z: ((R + r cos q t) cos p t,
// (R + r cos q t) sin p t, -r sin q t): positive crossings for p, q > 0 (T(2, 3) is the right-handed
// trefoil), T(2, -3) its mirror image.
std::vector<Vec3> torusKnot(int p, int q, Real majorRadius, Real minorRadius, int samples);

// Closed figure-eight knot ((2 + cos 2t) cos 3t, (2 + cos 2t) sin 3t, sin 4t) times `scale`.
std::vector<Vec3> figureEightKnot(Real scale, int samples);

// Open overhand knots (engine's overhandKnotCenterline, a left-handed trefoil, or its mirror image
// where `mirrored`) tied one after the other along +z, joined by straight pieces and with straight
// tails `tail` long: their closure at infinity is the connected sum (two of opposite handedness: a
// square knot; the same: a granny).
std::vector<Vec3> overhandKnotSequence(const std::vector<bool>& mirrored, Real size, Real clearance, Real tail);

// One throw of a surgical knot: the two strands twist around each other along the throw, 3 half
// twists for a half knot (turns = 1) and 5 for a double throw (turns = 2), as a right- or
// left-handed helix. A right-handed half knot off its ring is a right-handed overhand knot.
struct ThrowDef {
  int turns = 1;
  bool rightHanded = true;
};

// A thread through a ring, tied above it. The ring is a circle in the y-z plane whose top strand
// runs through the bight at z = -postHeight; the throws lie along x, stacked up the z axis, each
// strand leaving a throw at the end opposite to where it came in; the tails leave upwards and
// outwards from the last throw.
struct SurgicalKnotDef {
  std::vector<ThrowDef> throws;
  Real wrapRadius = 2.5e-4;   ///< distance of each strand's centreline from the throw's axis [m]
  Real pitch = 1.5e-3;        ///< advance of the twist along its axis per turn [m]
  Real throwGap = 2.0e-3;     ///< rise from the top of one throw to the bottom of the next [m]
  Real postHeight = 0.5e-3;   ///< from the ring's top strand to the first throw [m]
  Real ringRadius = 5e-3;     ///< [m]
  Real tail = 2e-2;           ///< length of each tail [m]
  // A curl (a full loop of this radius, displaced sideways by `loopOffset` so that it does not
  // touch itself) half way along the tail on the +x side; zero for none [m].
  Real loopRadius = 0;
  Real loopOffset = 5e-4;
};

struct SurgicalKnotCurves {
  std::vector<Vec3> thread;  ///< open, from the first tail's end to the second's [m]
  std::vector<Vec3> ring;    ///< closed, the first point not repeated [m]
};

SurgicalKnotCurves surgicalKnot(const SurgicalKnotDef& def);

}  // namespace engine
