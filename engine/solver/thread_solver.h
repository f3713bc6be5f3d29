#pragma once
// One backward Euler step of a thread, linearised once (Jourdes 2022, eq. 2-6; DESIGN.md):
// free motion A v* = b with A = M + h D + h^2 K, length constraints H v + C/h^2 (h lambda) = -Phi/h,
// solved either directly on the block-tridiagonal KKT system or by Gauss-Seidel on W = H A^-1 H^T.

#include <vector>

#include "engine/solver/block_tridiagonal.h"
#include "engine/solver/settings.h"
#include "engine/thread/thread.h"

namespace engine {

struct ThreadStepResult {
  int iterations = 0;
  Real residual = 0;
  bool solverFailed = false;
};

class ThreadSolver {
 public:
  // Advances `thread` from time t to t + h. Leaves the thread unchanged when a factorisation
  // fails.
  ThreadStepResult step(Thread& thread, const WorldDef& world, Real t);

 private:
  static constexpr int kNodeDofs = 6;
  static constexpr int kKktBlock = 7;  // a node's dofs and the multiplier of the segment after it

  void assemble(const Thread& thread, const WorldDef& world, Real t);
  bool solveDirect(const Thread& thread, Real h, ThreadStepResult& out);
  bool solveGaussSeidel(const Thread& thread, const SolverSettings& s, Real h, ThreadStepResult& out);
  bool freeVelocity(std::vector<Vec6>& vFree);
  void projectLengths(Thread& thread);

  // Per-step assembly, kept between steps to avoid allocations.
  BlockTridiagonal<kNodeDofs> A_;
  std::vector<Vec6> b_;
  std::vector<Row12> H_;         // length constraint rows
  std::vector<Real> rhs_;        // -stabilization Phi / h, minus prescribed-velocity terms
  Mat12 curvature_;
  std::vector<Real> axialForce_;  // beam axial force per segment [N]
  std::vector<Real> reg_;        // C / h^2, with a small floor for rigid constraints
  std::vector<Vec6> prescribed_;  // velocity of fixed dofs
  std::vector<Eigen::Matrix<Real, 6, 1>> fixedMask_;  // 1 where the dof is prescribed

  BlockTridiagonal<kKktBlock> kkt_;
  std::vector<Eigen::Matrix<Real, kKktBlock, 1>> kktX_;
  std::vector<Vec6> v_, vFree_, tmp_;
  std::vector<Real> mu_;  // h * tension
  MatX W_;
};

}  // namespace engine
