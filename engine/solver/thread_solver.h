#pragma once
// One backward Euler step of a thread, linearised once (Jourdes 2022, eq. 2-6; DESIGN.md), in
// three phases so that contacts between threads can be solved between them:
//   prepare:   A = M + h D + h^2 K, b = M v + h f; for the direct solver the length constraints
//              H v + C/h^2 (h lambda) = -Phi/h join A in one block-tridiagonal KKT system,
//              factored and solved for the contact-free motion v0;
//   responses: velocity (and multiplier) responses K^-1 J^T to impulses along constraint rows J
//              (contacts; for the Gauss-Seidel solver also the length rows), from the factors;
//   finish:    v = v0 + dv, tensions, integration (eq. 6), post-stabilisation.

#include <vector>

#include "engine/solver/block_tridiagonal.h"
#include "engine/solver/settings.h"
#include "engine/thread/thread.h"

namespace engine {

// One node's part of a constraint row: J v = sum over entries of J . [v_node; w_node].
struct RowEntry {
  int thread = 0;
  int node = 0;
  Vec6 J = Vec6::Zero();
};

// A length constraint row for the world's Gauss-Seidel: H v + reg lambda = rhs (lambda = -h T).
struct LengthRow {
  RowEntry first, second;
  Real rhs = 0;
  Real reg = 0;
};

struct ThreadStepResult {
  Real residual = 0;  ///< max |H v - C' mu - r| of the length constraints [m/s]
};

class ThreadSolver {
 public:
  // False when a factorisation met a zero or non-finite pivot; the thread must then be left as
  // it is for this step.
  bool prepare(const Thread& thread, const WorldDef& world, Real t, int threadIndex);

  // Length rows left to the world's Gauss-Seidel (the paper's solver); empty for the direct one.
  const std::vector<LengthRow>& lengthRows() const { return lengthRows_; }
  // The contact-free velocity v0 of a node, [v; w].
  const Vec6& freeVelocity(int node) const { return v0_[node]; }
  // v0 . J for one row entry on this thread.
  Real baseVelocity(const RowEntry& e) const { return e.J.dot(v0_[e.node]); }

  // Responses to unit impulses along `columns` (each a list of this thread's row entries):
  // velocity blocks dv[node] (6 x K) and length multiplier changes dmu (m x K).
  void responses(const std::vector<std::vector<RowEntry>>& columns,
                 std::vector<Eigen::Matrix<Real, 6, Eigen::Dynamic>>& dv, MatX& dmu);

  // Completes the step with corrections dv (per node) and dmu (per segment) from the impulses,
  // or none (empty vectors). For the Gauss-Seidel solver `lengthImpulse` holds the length rows'
  // solved lambda.
  ThreadStepResult finish(Thread& thread, const WorldDef& world, const std::vector<Vec6>& dv,
                          const std::vector<Real>& dmu, const std::vector<Real>& lengthImpulse);
  // The length post-stabilisation of finish again, after something else moved the nodes.
  void reprojectLengths(Thread& thread, const WorldDef& world);

 private:
  static constexpr int kNodeDofs = 6;
  static constexpr int kKktBlock = 7;  // a node's dofs and the multiplier of the segment after it

  void assemble(const Thread& thread, const WorldDef& world, Real t);
  void projectLengths(Thread& thread);

  bool useKkt_ = true;
  int threadIndex_ = 0;

  // Per-step assembly, kept between steps to avoid allocations.
  BlockTridiagonal<kNodeDofs> A_;
  std::vector<Vec6> b_;
  std::vector<Row12> H_;         // length constraint rows
  std::vector<Real> rhs_;        // -stabilization Phi / h, minus prescribed-velocity terms
  Mat12 curvature_;
  std::vector<Real> axialForce_;  // beam axial force per segment [N]
  std::vector<Real> reg_;        // C / h^2, with a small floor for rigid constraints
  std::vector<Vec6> prescribed_;  // velocity of fixed dofs
  std::vector<Vec6> fixedMask_;   // 1 where the dof is prescribed
  std::vector<LengthRow> lengthRows_;

  BlockTridiagonal<kKktBlock> kkt_;
  std::vector<Eigen::Matrix<Real, kKktBlock, 1>> kktX_;
  std::vector<Eigen::Matrix<Real, kKktBlock, Eigen::Dynamic>> kktMulti_;
  std::vector<Eigen::Matrix<Real, kNodeDofs, Eigen::Dynamic>> aMulti_;
  std::vector<Vec6> v0_, vFree_;
  std::vector<Real> mu0_;  // h * tension of the contact-free solution
};

}  // namespace engine
