#include "engine/solver/gauss_seidel.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
          if (!(p.W(i, i) > 0)) {  // nothing can move at this contact (all its dofs prescribed)
            lambda.segment<3>(i).setZero();
            i += 2;
            break;
          }
          lambda(i) = std::max<Real>(0, lambda(i) + (p.target(i) - velocity(i)) / p.W(i, i));
          // Friction of this contact: a 2x2 block solve for zero sliding, then the disk.
          const Eigen::Matrix<Real, 2, 2> Wt = p.W.block<2, 2>(i + 1, i + 1);
          const Eigen::Matrix<Real, 2, 1> vt(velocity(i + 1), velocity(i + 2));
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

// Box QP min 1/2 x^T W x + c^T x, lo <= x <= hi, by primal-dual active sets; returns iterations.
int solveBoxQp(const MatX& W, const VecX& c, const VecX& lo, const VecX& hi, VecX& x, int maxIterations) {
  const int n = static_cast<int>(c.size());
  std::vector<signed char> state(n, 2), previous(n, 3);  // -1 at lo, +1 at hi, 0 free
  std::vector<int> freeRows, fixedRows;
  int it = 0;
  for (; it < maxIterations; ++it) {
    const VecX g = W * x + c;
    for (int i = 0; i < n; ++i) {
      const Real trial = x(i) - g(i) / W(i, i);
      state[i] = trial <= lo(i) ? -1 : trial >= hi(i) ? 1 : 0;
    }
    if (state == previous) break;
    previous = state;
    freeRows.clear();
    fixedRows.clear();
    for (int i = 0; i < n; ++i) {
      if (state[i] == 0) {
        freeRows.push_back(i);
      } else {
        x(i) = state[i] < 0 ? lo(i) : hi(i);
        fixedRows.push_back(i);
      }
    }
    const int f = static_cast<int>(freeRows.size());
    if (f == 0) continue;
    MatX Wff(f, f);
    VecX rhs(f);
    for (int a = 0; a < f; ++a) {
      rhs(a) = -c(freeRows[a]);
      for (int j : fixedRows) rhs(a) -= W(freeRows[a], j) * x(j);
      for (int b = 0; b < f; ++b) Wff(a, b) = W(freeRows[a], freeRows[b]);
    }
    // Coincident contacts make W singular: a relative floor keeps the solve defined.
    Wff.diagonal().array() += 1e-12 * Wff.diagonal().maxCoeff();
    const VecX xf = Wff.ldlt().solve(rhs);
    for (int a = 0; a < f; ++a) x(freeRows[a]) = xf(a);
  }
  return it;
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
    if ((lambda - before).cwiseAbs().maxCoeff() <= 1e-9 * (lambda.cwiseAbs().maxCoeff() + 1e-300)) break;
  }
  // The disk instead of the pyramid, and the last round-off, by Gauss-Seidel from there.
  const ConstraintSolution polish = solveProjectedGaussSeidel(p, 10, tolerance, lambda);
  out.iterations += polish.iterations;
  out.residual = polish.residual;
  return out;
}

}  // namespace engine
