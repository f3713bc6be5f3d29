#pragma once
// Length-preserving constraint on the Bezier arc length of a segment (Jourdes 2022, section 3.3).

#include "engine/thread/beam_element.h"

namespace engine {

struct LengthConstraintRow {
  Real length;  ///< current Bezier arc length L = Phi2(Phi1(q)) [m], eq. 11-12
  Row12 H;      ///< dL/dq over [x0, theta0, x1, theta1], eq. 13
};

// H = H2 H1 with H1 from eq. 7: dp1/dtheta0 = -[p1 - p0]x, dp2/dtheta1 = -[p2 - p3]x (errata).
LengthConstraintRow lengthConstraint(const NodeFrame& n0, const NodeFrame& n1, Real restLength);

// The same constraint on the straight chord |x1 - x0| (the alternative the method improves on).
LengthConstraintRow chordConstraint(const NodeFrame& n0, const NodeFrame& n1);

}  // namespace engine

namespace engine {

// Positive semi-definite part of the Hessian d2L/dq2 of the Bezier length: J1^T (d2L/dp2) J1,
// with J1 = dp'(u)/dq at each Gauss point. It is the whole Hessian when the segment is straight
// (the term from the curvature of the map q -> p vanishes there). Times the tension, it is the
// geometric stiffness that makes a taut thread resist transverse motion and node rotations; left
// explicit, it drives an unstable oscillation of the light node rotations (Tournier et al. 2015).
Mat12 lengthCurvature(const NodeFrame& n0, const NodeFrame& n1, Real restLength);
// The same for the chord length: (I - n n^T) / |d| on the positions.
Mat12 chordCurvature(const NodeFrame& n0, const NodeFrame& n1);

}  // namespace engine
