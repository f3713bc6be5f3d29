#pragma once
// Settings of the time step and the constraint solver.

#include "engine/collision/contact.h"
#include "engine/math/types.h"

namespace engine {

enum class ConstraintSolver {
  Direct,       ///< banded LDL^T of the free motion and length constraints together (default)
  GaussSeidel,  ///< projected Gauss-Seidel on the Delassus operator W = H A^-1 H^T (the paper's)
};

struct SolverSettings {
  ConstraintSolver method = ConstraintSolver::Direct;
  int maxIterations = 200;    ///< Gauss-Seidel sweeps per step (length rows and contacts)
  Real tolerance = 1e-9;      ///< Gauss-Seidel stops below this constraint residual [m/s]
  Real stabilization = 1.0;   ///< fraction of the length error Phi corrected per step, eq. 3
  Real dampingMass = 0.0;     ///< Rayleigh damping alpha: D = alpha M + beta K [1/s]
  Real dampingStiffness = 0.0;  ///< Rayleigh damping beta [s]
  bool quasiStatic = false;   ///< zero the velocities after each step: relaxes to equilibrium
  bool postStabilization = true;  ///< direct solve: project positions back onto rigid lengths
  bool constraintWork = false;  ///< compute the constraint work of section 3.5 (one more solve)
};

struct WorldDef {
  Real timeStep = 1e-3;  ///< h [s]
  Vec3 gravity = Vec3(0, 0, -9.81);  ///< [m/s^2]
  SolverSettings solver;
  ContactSettings contact;
};

}  // namespace engine
