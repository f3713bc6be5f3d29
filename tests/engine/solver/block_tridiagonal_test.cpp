#include "engine/solver/block_tridiagonal.h"

#include <gtest/gtest.h>

#include <random>

namespace engine {
namespace {

template <int B>
MatX dense(const BlockTridiagonal<B>& m) {
  const int n = m.size();
  MatX d = MatX::Zero(n * B, n * B);
  for (int i = 0; i < n; ++i) {
    d.block(i * B, i * B, B, B) = m.diag(i);
    if (i + 1 < n) {
      d.block((i + 1) * B, i * B, B, B) = m.lower(i);
      d.block(i * B, (i + 1) * B, B, B) = m.lower(i).transpose();
    }
  }
  return d;
}

// A random quasi-definite system in the thread's interleaved order: six positive "dofs" and one
// negative "multiplier" per block.
TEST(BlockTridiagonal, SolvesQuasiDefiniteSystems) {
  std::mt19937 rng(31);
  std::normal_distribution<Real> g;
  constexpr int B = 7;
  const int n = 50;
  BlockTridiagonal<B> m;
  m.resize(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix<Real, 6, 6> a = Eigen::Matrix<Real, 6, 6>::NullaryExpr([&] { return g(rng); });
    m.diag(i).setZero();
    m.diag(i).topLeftCorner<6, 6>() = a * a.transpose() + 6 * Eigen::Matrix<Real, 6, 6>::Identity();
    for (int k = 0; k < 6; ++k) m.diag(i)(6, k) = m.diag(i)(k, 6) = g(rng);
    m.diag(i)(6, 6) = -1e-6;
    if (i + 1 < n) {
      m.lower(i).setZero();
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) m.lower(i)(r, c) = 0.3 * g(rng);
        m.lower(i)(r, 6) = g(rng);
      }
    }
  }
  std::vector<Eigen::Matrix<Real, B, 1>> x(n), rhs(n);
  VecX r(n * B);
  for (int i = 0; i < n; ++i) {
    rhs[i] = Eigen::Matrix<Real, B, 1>::NullaryExpr([&] { return g(rng); });
    r.segment<B>(i * B) = rhs[i];
  }
  ASSERT_TRUE(m.factorize());
  x = rhs;
  m.solve(x);
  VecX xs(n * B);
  for (int i = 0; i < n; ++i) xs.segment<B>(i * B) = x[i];
  const MatX d = dense(m);
  EXPECT_LT((d * xs - r).norm(), 1e-9 * r.norm() * d.norm());
  std::vector<Eigen::Matrix<Real, B, 1>> y;
  m.multiply(x, y);
  for (int i = 0; i < n; ++i) EXPECT_LT((y[i] - rhs[i]).norm(), 1e-9 * d.norm());
}

TEST(BlockTridiagonal, ReportsSingularMatrices) {
  BlockTridiagonal<2> m;
  m.resize(3);
  for (int i = 0; i < 3; ++i) m.diag(i).setIdentity();
  m.diag(1).setZero();
  EXPECT_FALSE(m.factorize());
}

}  // namespace
}  // namespace engine
