#pragma once
// Symmetric block-tridiagonal systems, factored in O(n) by block LDL^T without pivoting.
// Works for symmetric positive definite matrices and for symmetric quasi-definite ones
// ([A H^T; H -C] with A, C positive definite, in any interleaved order; Vanderbei 1995), which is
// what the thread's free motion and its length constraints form together.

#include <cmath>
#include <vector>

#include "engine/math/types.h"

namespace engine {

template <int B>
class BlockTridiagonal {
 public:
  using Block = Eigen::Matrix<Real, B, B>;
  using Vec = Eigen::Matrix<Real, B, 1>;

  void resize(int blocks) {
    diag_.assign(blocks, Block::Zero());
    lower_.assign(blocks > 0 ? blocks - 1 : 0, Block::Zero());
  }
  int size() const { return static_cast<int>(diag_.size()); }
  Block& diag(int i) { return diag_[i]; }
  Block& lower(int i) { return lower_[i]; }  ///< block (i+1, i); block (i, i+1) is its transpose
  const Block& diag(int i) const { return diag_[i]; }
  const Block& lower(int i) const { return lower_[i]; }

  // Factors the matrix; false when a pivot is zero or not finite (the matrix is then singular or
  // not quasi-definite, and solve() must not be called).
  bool factorize() {
    const int n = size();
    factors_.resize(n);
    coupling_.resize(lower_.size());
    for (int i = 0; i < n; ++i) {
      Block s = diag_[i];
      // lazyProduct: a fixed-size loop, not the blocked GEMM path Eigen picks for B >= 7.
      if (i > 0) s.noalias() -= lower_[i - 1].lazyProduct(coupling_[i - 1]);
      if (!factorBlock(s, factors_[i])) return false;
      if (i + 1 < n) {
        coupling_[i] = lower_[i].transpose();
        solveBlock(factors_[i], coupling_[i]);
      }
    }
    return true;
  }

  // Solves in place; x holds the right-hand side on entry, one B-row block per entry (a vector,
  // or a matrix of B rows for several right-hand sides at once).
  template <typename Rhs>
  void solve(std::vector<Rhs>& x) const {
    const int n = size();
    for (int i = 1; i < n; ++i) x[i].noalias() -= coupling_[i - 1].transpose() * x[i - 1];
    for (int i = 0; i < n; ++i) solveBlock(factors_[i], x[i]);
    for (int i = n - 2; i >= 0; --i) x[i].noalias() -= coupling_[i] * x[i + 1];
  }

  // y = M x, for residual checks.
  void multiply(const std::vector<Vec>& x, std::vector<Vec>& y) const {
    const int n = size();
    y.resize(n);
    for (int i = 0; i < n; ++i) {
      y[i].noalias() = diag_[i] * x[i];
      if (i > 0) y[i].noalias() += lower_[i - 1] * x[i - 1];
      if (i + 1 < n) y[i].noalias() += lower_[i].transpose() * x[i + 1];
    }
  }

 private:
  // Dense LDL^T of one block, unit lower triangle below the diagonal of `f`, D on its diagonal.
  static bool factorBlock(const Block& s, Block& f) {
    f = s;
    for (int j = 0; j < B; ++j) {
      Real d = f(j, j);
      for (int k = 0; k < j; ++k) d -= f(j, k) * f(j, k) * f(k, k);
      if (!std::isfinite(d) || d == 0) return false;
      f(j, j) = d;
      for (int i = j + 1; i < B; ++i) {
        Real v = f(i, j);
        for (int k = 0; k < j; ++k) v -= f(i, k) * f(j, k) * f(k, k);
        f(i, j) = v / d;
      }
    }
    return true;
  }

  template <typename Rhs>
  static void solveBlock(const Block& f, Rhs& x) {
    for (int c = 0; c < x.cols(); ++c) {
      if (x.col(c).isZero(0)) continue;  // e.g. the multiplier column of the thread's KKT blocks
      for (int i = 1; i < B; ++i)
        for (int k = 0; k < i; ++k) x(i, c) -= f(i, k) * x(k, c);
      for (int i = 0; i < B; ++i) x(i, c) /= f(i, i);
      for (int i = B - 2; i >= 0; --i)
        for (int k = i + 1; k < B; ++k) x(i, c) -= f(k, i) * x(k, c);
    }
  }

  std::vector<Block> diag_, lower_;
  std::vector<Block> factors_;   // LDL^T of the Schur complements S_i
  std::vector<Block> coupling_;  // S_i^-1 L_i^T
};

}  // namespace engine
