#pragma once
// The constraint problem on a dense Delassus operator (Jourdes 2022, eq. 3 and 19-22), and its two
// solvers: bilateral rows (W + reg) lambda = target - base; unilateral normal rows with
// 0 <= lambda_n and J v >= target, each followed by two tangent rows whose impulse stays in the
// Coulomb disk |lambda_t| <= mu lambda_n.

#include <vector>

#include "engine/math/types.h"

namespace engine {

enum class RowKind { Bilateral, Normal, Tangent };

struct ConstraintProblem {
  MatX W;                      ///< J K^-1 J^T
  VecX base;                   ///< J v0: row velocities without impulses [m/s]
  VecX target;                 ///< bilateral: J v + reg lambda = target; normal: J v >= target
  VecX reg;                    ///< bilateral compliance term
  std::vector<RowKind> kind;   ///< a Normal row is followed by its two Tangent rows, or by none (frictionless)
  std::vector<Real> friction;  ///< per Normal row
};

struct ConstraintSolution {
  int iterations = 0;
  Real residual = 0;  ///< max violation: bilateral |error|; normal: |target - J v| if active, else max(0, target - J v) [m/s]
};

// lambda: warm start on entry, impulses on return [N s].
// The paper's method: robust but slow where rows are strongly coupled, as the contacts of a thread
// wrapped around an obstacle are through its inextensibility (W is then badly conditioned).
ConstraintSolution solveProjectedGaussSeidel(const ConstraintProblem& p, int maxIterations, Real tolerance,
                                             VecX& lambda);

// The same problem solved as a box-constrained quadratic program, min 1/2 l^T W l + (base -
// target)^T l with 0 <= lambda_n and |lambda_t| <= mu lambda_n per tangent row (a friction
// pyramid whose first axis follows the sliding direction), by a primal-dual active set method
// (Hintermueller, Ito and Kunisch 2002): exact solves on the free rows, a handful of iterations.
// The friction bounds follow the normal impulses in an outer loop; a few Gauss-Seidel sweeps
// with the Coulomb disk finish. Bilateral rows are always free.
ConstraintSolution solveActiveSet(const ConstraintProblem& p, int maxIterations, Real tolerance, VecX& lambda);

}  // namespace engine
