#pragma once
// Corotational Timoshenko beam element (Jourdes 2022, section 3.2; Przemieniecki 1985).
// Degrees of freedom per node: position x and a world-frame rotation increment theta, applied as
// R <- exp([theta]x) R; the 12 element dofs are [x0, theta0, x1, theta1].

#include <array>

#include "engine/math/bezier.h"
#include "engine/math/types.h"
#include "engine/thread/material.h"

namespace engine {

struct NodeFrame {
  Vec3 x;  ///< position [m]
  Mat3 R;  ///< cross-section orientation; its first column is the thread tangent
};

// Local 12x12 Timoshenko stiffness in the element frame (x along the axis): axial, torsion and
// two bendings with shear parameters Phi = 12 E I / (G kappa A l^2). `withAxial` false drops the
// axial row, for when the length constraint carries the axial behaviour.
Mat12 timoshenkoStiffness(const Material& material, Real length, bool withAxial);

// Bezier control points of a segment from its end nodes and rest length (eq. 7).
CubicBezier segmentCurve(const NodeFrame& n0, const NodeFrame& n1, Real restLength);

// Corotational frame F: origin at p(0.5), first axis along the mid-point tangent, rotation halfway
// between the end rotations aligned with that tangent (eq. 8-9, R_F with the DESIGN.md errata).
NodeFrame corotationalFrame(const CubicBezier& curve, const NodeFrame& n0, const NodeFrame& n1);

// Node coordinates in the frame F: [F^T (x0 - xF), log(RF^T R0), F^T (x1 - xF), log(RF^T R1)].
Vec12 localCoordinates(const NodeFrame& F, const NodeFrame& n0, const NodeFrame& n1);

// Rest data of one element, built once from the stress-free configuration.
struct BeamElement {
  Real restLength = 0;  ///< l [m]
  Vec12 restLocal;      ///< u-bar, eq. 10
  Mat12 stiffness;      ///< K_e in the local frame
  // For a round section each 3x3 block of K_e is a I + b e_x e_x^T + c [e_x]x, so in the world
  // frame it is a I + b t t^T + c [t]x with t = R_F e_x: cheaper than R_F K_e R_F^T.
  std::array<Vec3, 16> blockForm;  ///< (a, b, c) per block, row-major over the 4x4 blocks
  bool axisymmetric = false;       ///< every block has that form

  static BeamElement make(const Material& material, const NodeFrame& rest0, const NodeFrame& rest1,
                          Real restLength, bool withAxial);
};

// Elastic force on the element's nodes, -R_F K_e (u - u-bar), and the corotational tangent
// stiffness R_F K_e R_F^T (both in world coordinates, eq. 10 and the text below it). The frame's
// own dependence on the dofs is neglected, as in the reference method: exact at rest, with an
// error proportional to the element's local deformation.
struct ElementForces {
  Vec12 force;      ///< [N, N m]
  Mat12 stiffness;  ///< symmetric positive semi-definite
  Real energy;      ///< 1/2 (u - u-bar)^T K_e (u - u-bar) [J]
  Real axialForce;  ///< tension carried by the axial term, positive when stretched [N]
};
ElementForces elementForces(const BeamElement& element, const NodeFrame& n0, const NodeFrame& n1);

}  // namespace engine
