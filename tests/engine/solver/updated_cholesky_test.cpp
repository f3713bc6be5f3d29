#include "engine/solver/updated_cholesky.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace engine {
namespace {

// Random joins and leaves against a fresh factorisation of the same rows, on a rank-deficient W
// (as coincident contacts make it), so that the floor carries the singular directions.
TEST(UpdatedCholesky, MatchesFreshFactorisationThroughJoinsAndLeaves) {
  const int n = 40;
  std::mt19937 rng(7);
  std::normal_distribution<Real> normal;
  MatX B(n, n / 2);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n / 2; ++j) B(i, j) = normal(rng);
  const MatX W = B * B.transpose();  // rank n/2
  const Real floor = 1e-8 * W.diagonal().maxCoeff();
  UpdatedCholesky factor(W, floor);
  std::vector<char> in(n, 0);
  Real worst = 0;
  for (int step = 0; step < 400; ++step) {
    const int i = std::uniform_int_distribution<int>(0, n - 1)(rng);
    if (in[i]) factor.remove(i);
    else factor.add(i);
    in[i] = !in[i];
    const std::vector<int>& rows = factor.rows();
    const int f = static_cast<int>(rows.size());
    if (f == 0) continue;
    MatX Wff(f, f);
    VecX b(f);
    for (int a = 0; a < f; ++a) {
      b(a) = normal(rng);
      for (int c = 0; c < f; ++c) Wff(a, c) = W(rows[a], rows[c]);
    }
    Wff.diagonal().array() += floor;
    VecX x = b;
    factor.solve(x);
    // Residual relative to the right-hand side: the floor bounds the condition number by 1e8.
    worst = std::max(worst, (Wff * x - b).norm() / b.norm());
  }
  std::printf("updated Cholesky: worst relative residual %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace engine
