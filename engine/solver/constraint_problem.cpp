#include "engine/solver/constraint_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/solver/updated_cholesky.h"

namespace engine {
namespace {

Real residualOf(const ConstraintProblem& p, const VecX& lambda) {
  const VecX v = p.base + p.W * lambda;
  Real r = 0;
  for (int i = 0; i < v.size(); ++i) {
    if (p.kind[i] == RowKind::Bilateral) r = std::max(r, std::abs(p.target(i) - v(i) - p.reg(i) * lambda(i)));
    // An active contact holds its target exactly; an inactive one must not be violated.
    if (p.kind[i] == RowKind::Normal) r = std::max(r, lambda(i) > 0 ? std::abs(p.target(i) - v(i)) : p.target(i) - v(i));
  }
  return r;
}

}  // namespace

ConstraintSolution solveProjectedGaussSeidel(const ConstraintProblem& p, int maxIterations, Real tolerance,
                                             VecX& lambda) {
  const int n = static_cast<int>(p.base.size());
  ConstraintSolution out;
  auto velocity = [&](int i) { return p.base(i) + p.W.row(i).dot(lambda); };
  Real residual = residualOf(p, lambda);
  // At least one sweep: a warm start must be checked against this step's contacts.
  while (out.iterations < maxIterations && (out.iterations == 0 || residual > tolerance)) {
    for (int i = 0; i < n; ++i) {
      switch (p.kind[i]) {
        case RowKind::Bilateral:
          lambda(i) += (p.target(i) - velocity(i) - p.reg(i) * lambda(i)) / (p.W(i, i) + p.reg(i));
          break;
        case RowKind::Normal: {
          const bool rubs = i + 2 < n && p.kind[i + 1] == RowKind::Tangent;
          if (!(p.W(i, i) > 0)) {  // nothing can move at this contact (all its dofs prescribed)
            lambda.segment(i, rubs ? 3 : 1).setZero();
            i += rubs ? 2 : 0;
            break;
          }
          lambda(i) = std::max<Real>(0, lambda(i) + (p.target(i) - velocity(i)) / p.W(i, i));
          if (!rubs) break;  // a frictionless row on its own
          // Friction of this contact: a 2x2 block solve for zero sliding, then the disk.
          const Eigen::Matrix<Real, 2, 2> Wt = p.W.block<2, 2>(i + 1, i + 1);
          // Sliding relative to the target: a moving surface's own tangential velocity.
          const Eigen::Matrix<Real, 2, 1> vt(velocity(i + 1) - p.target(i + 1), velocity(i + 2) - p.target(i + 2));
          Eigen::Matrix<Real, 2, 1> lt = lambda.segment<2>(i + 1);
          if (Wt.determinant() > 1e-12 * Wt.squaredNorm()) lt -= Wt.inverse() * vt;
          const Real limit = p.friction[i] * lambda(i);
          if (lt.norm() > limit) lt *= limit / lt.norm();
          lambda.segment<2>(i + 1) = lt;
          i += 2;
          break;
        }
        case RowKind::Tangent:
          break;  // solved with its normal row
      }
    }
    ++out.iterations;
    residual = residualOf(p, lambda);
  }
  out.residual = residual;
  return out;
}

namespace {

// Box QP min 1/2 x^T W x + c^T x, lo <= x <= hi (W positive semi-definite), by the primal
// active set method (Nocedal and Wright, 16.5): every iterate is feasible and the objective never
// rises, so it cannot cycle; each iteration solves the free rows exactly. Returns iterations.
int solveBoxQp(const MatX& W, const VecX& c, const VecX& lo, const VecX& hi, VecX& x, int maxIterations) {
  const int n = static_cast<int>(c.size());
  // -1: held at lo, +1: held at hi, 0: free. Start from the warm start's own bounds.
  std::vector<signed char> state(n, 0);
  for (int i = 0; i < n; ++i) {
    x(i) = std::clamp(x(i), lo(i), hi(i));
    if (x(i) <= lo(i)) state[i] = -1;
    else if (x(i) >= hi(i)) state[i] = 1;
  }
  const Real floor = 1e-10 * W.diagonal().maxCoeff();  // coincident contacts make W singular
  UpdatedCholesky factor(W, floor);
  // W x_H, the held rows' pull, kept up to date as rows are held or freed (O(n) each).
  VecX pull = VecX::Zero(n);
  for (int i = 0; i < n; ++i) {
    if (state[i] == 0) factor.add(i);
    else pull += W.col(i) * x(i);
  }
  int it = 0;
  for (; it < maxIterations; ++it) {
    const std::vector<int>& freeRows = factor.rows();
    const int f = static_cast<int>(freeRows.size());
    VecX target = x;
    if (f > 0) {
      VecX rhs(f);
      for (int a = 0; a < f; ++a) rhs(a) = -c(freeRows[a]) - pull(freeRows[a]);
      factor.solve(rhs);
      for (int a = 0; a < f; ++a) target(freeRows[a]) = rhs(a);
    }
    // Walk towards the free optimum until a bound blocks.
    Real alpha = 1;
    int blocking = -1;
    for (int i : freeRows) {
      const Real d = target(i) - x(i);
      if (target(i) < lo(i) && d < 0) {
        const Real a = (lo(i) - x(i)) / d;
        if (a < alpha) alpha = a, blocking = i;
      } else if (target(i) > hi(i) && d > 0) {
        const Real a = (hi(i) - x(i)) / d;
        if (a < alpha) alpha = a, blocking = i;
      }
    }
    for (int i : freeRows) x(i) += alpha * (target(i) - x(i));
    if (blocking >= 0) {
      x(blocking) = target(blocking) < lo(blocking) ? lo(blocking) : hi(blocking);
      state[blocking] = target(blocking) < lo(blocking) ? -1 : 1;
      factor.remove(blocking);
      pull += W.col(blocking) * x(blocking);
      continue;
    }
    // At the free optimum: release the held row whose multiplier has the wrong sign most.
    const VecX g = W * x + c;
    int release = -1;
    Real worst = 0;
    for (int i = 0; i < n; ++i) {
      if (state[i] == 0 || lo(i) == hi(i)) continue;
      const Real violation = (state[i] < 0 ? -g(i) : g(i)) / W(i, i);
      if (violation > worst) worst = violation, release = i;
    }
    if (release < 0 || worst <= 1e-14 * (x.cwiseAbs().maxCoeff() + 1e-300)) break;
    state[release] = 0;
    factor.add(release);
    pull -= W.col(release) * x(release);
  }
  return it + 1;
}

}  // namespace

ConstraintSolution solveActiveSet(const ConstraintProblem& p, int maxIterations, Real tolerance, VecX& lambda) {
  const int n = static_cast<int>(p.base.size());
  const Real inf = std::numeric_limits<Real>::infinity();
  MatX W = p.W;
  VecX c = p.base - p.target;
  for (int i = 0; i < n; ++i)
    if (p.kind[i] == RowKind::Bilateral) W(i, i) += p.reg(i);
  VecX lo(n), hi(n);
  ConstraintSolution out;
  // Rows that nothing can move (all their dofs prescribed) carry no impulse.
  for (int i = 0; i < n; ++i)
    if (!(W(i, i) > 0)) W(i, i) = 1, c(i) = 0;
  for (int outer = 0; outer < 8; ++outer) {
    for (int i = 0; i < n; ++i) {
      switch (p.kind[i]) {
        case RowKind::Bilateral: lo(i) = -inf, hi(i) = inf; break;
        case RowKind::Normal: lo(i) = 0, hi(i) = inf; break;
        case RowKind::Tangent: {
          int normal = i - 1;
          while (p.kind[normal] != RowKind::Normal) --normal;
          const Real limit = p.friction[normal] * std::max<Real>(0, lambda(normal));
          lo(i) = -limit, hi(i) = limit;
          break;
        }
      }
    }
    const VecX before = lambda;
    lambda = lambda.cwiseMax(lo).cwiseMin(hi);
    out.iterations += solveBoxQp(W, c, lo, hi, lambda, maxIterations);
    // Friction bounds settled: what is left is for the Gauss-Seidel polish below.
    if ((lambda - before).cwiseAbs().maxCoeff() <= 1e-6 * (lambda.cwiseAbs().maxCoeff() + 1e-300)) break;
  }
  // The disk instead of the pyramid, and the last round-off, by Gauss-Seidel from there; kept
  // only where it helps: on a badly conditioned W a few sweeps can undo the exact normal solve.
  const VecX exact = lambda;
  const Real exactResidual = residualOf(p, lambda);
  const ConstraintSolution polish = solveProjectedGaussSeidel(p, 10, tolerance, lambda);
  out.iterations += polish.iterations;
  out.residual = polish.residual;
  if (polish.residual > exactResidual) lambda = exact, out.residual = exactResidual;
  return out;
}

}  // namespace engine
