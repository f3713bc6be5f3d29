#pragma once
// Cholesky factor L L^T = W_FF + floor I of the rows F of a symmetric positive semi-definite W,
// kept up to date as single rows join or leave F (Golub and Van Loan, 6.5.4): O(|F|^2) per change
// instead of O(|F|^3) for a fresh factorisation, which is what an active set method needs.

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/math/types.h"

namespace engine {

class UpdatedCholesky {
 public:
  // Starts empty on W (kept by reference: it must outlive this object and not change).
  UpdatedCholesky(const MatX& W, Real floor) : W_(W), floor_(floor), L_(MatX::Zero(W.rows(), W.rows())) {}

  const std::vector<int>& rows() const { return rows_; }

  // Appends row i of W to F.
  void add(int i) {
    const int f = static_cast<int>(rows_.size());
    VecX l(f);
    for (int a = 0; a < f; ++a) l(a) = W_(rows_[a], i);
    if (f > 0) L_.topLeftCorner(f, f).triangularView<Eigen::Lower>().solveInPlace(l);
    const Real d2 = W_(i, i) + floor_ - l.squaredNorm();
    L_.row(f).head(f) = l.transpose();
    L_(f, f) = std::sqrt(std::max(d2, floor_));  // round-off on a singular W
    rows_.push_back(i);
  }

  // Removes row i of W from F: drops its row of L, then Givens rotations on column pairs bring the
  // rows below back to lower triangular form (L G G^T L^T = L L^T).
  void remove(int i) {
    const int f = static_cast<int>(rows_.size());
    const int p = static_cast<int>(std::find(rows_.begin(), rows_.end(), i) - rows_.begin());
    for (int r = p; r + 1 < f; ++r) L_.row(r).head(f) = L_.row(r + 1).head(f);
    L_.row(f - 1).head(f).setZero();
    for (int j = p; j + 1 < f; ++j) {
      const Real a = L_(j, j), b = L_(j, j + 1);
      const Real r = std::hypot(a, b);
      if (r == 0) continue;
      const Real c = a / r, s = b / r;
      for (int k = j; k + 1 < f; ++k) {
        const Real u = L_(k, j), v = L_(k, j + 1);
        L_(k, j) = c * u + s * v;
        L_(k, j + 1) = -s * u + c * v;
      }
    }
    L_.col(f - 1).head(f).setZero();
    rows_.erase(rows_.begin() + p);
  }

  // Solves (W_FF + floor I) x = b in place, b ordered as rows().
  void solve(VecX& b) const {
    const int f = static_cast<int>(rows_.size());
    if (f == 0) return;
    const auto L = L_.topLeftCorner(f, f).triangularView<Eigen::Lower>();
    L.solveInPlace(b);
    L.transpose().solveInPlace(b);
  }

 private:
  const MatX& W_;
  Real floor_;
  MatX L_;  // rows and columns [0, |F|) hold the factor
  std::vector<int> rows_;
};

}  // namespace engine
