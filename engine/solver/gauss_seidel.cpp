#include "engine/solver/gauss_seidel.h"

#include <algorithm>
#include <cmath>

namespace engine {
namespace {

Real residualOf(const ConstraintProblem& p, const VecX& lambda) {
  const VecX v = p.base + p.W * lambda;
  Real r = 0;
  for (int i = 0; i < v.size(); ++i) {
    if (p.kind[i] == RowKind::Bilateral) r = std::max(r, std::abs(p.target(i) - v(i) - p.reg(i) * lambda(i)));
    if (p.kind[i] == RowKind::Normal) r = std::max(r, p.target(i) - v(i));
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
  while (out.iterations < maxIterations && residual > tolerance) {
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

}  // namespace engine
