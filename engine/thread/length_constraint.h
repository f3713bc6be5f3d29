#pragma once
// Length-preserving constraint on the Bezier arc length of a segment (Jourdes 2022, section 3.3).

#include "engine/thread/beam_element.h"

namespace engine {

struct LengthConstraintRow {
  Real length;  ///< current Bezier arc length L = Phi2(Phi1(q)) [m], eq. 11-12
  Row12 H;      ///< dL/dq over [x0, theta0, x1, theta1], eq. 13
};

// H = H2 H1 with H1 from eq. 7: dp1/dtheta0 = -[p1 - p0]x, dp2/dtheta1 = -[p2 - p3]x (errata).
// With `curvature`, also the positive semi-definite part of the Hessian d2L/dq2,
// J^T (d2L/dp'2) J with J = dp'(u)/dq at each Gauss point. It is the whole Hessian when the
// segment is straight (the term from the curvature of the map q -> p vanishes there). Times the
// tension it is the geometric stiffness that makes a taut thread resist transverse motion and node
// rotations; left explicit, it drives an unstable oscillation of the light node rotations
// (Tournier et al. 2015).
LengthConstraintRow lengthConstraint(const NodeFrame& n0, const NodeFrame& n1, Real restLength,
                                     Mat12* curvature = nullptr);

// The same on the straight chord |x1 - x0| (the alternative the method improves on); its
// curvature is (I - n n^T) / |x1 - x0| on the positions.
LengthConstraintRow chordConstraint(const NodeFrame& n0, const NodeFrame& n1, Mat12* curvature = nullptr);

}  // namespace engine
