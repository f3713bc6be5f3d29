#include "engine/solver/thread_solver.h"

#include <algorithm>
#include <cmath>

#include "engine/math/so3.h"
#include "engine/thread/length_constraint.h"

namespace engine {
namespace {

// Rigid constraints keep a compliance floor of this fraction of L / (E A): the KKT matrix stays
// quasi-definite when constraints become dependent (a taut thread between two fixed ends), and
// the stretch it allows is 1e-8 of the real one.
constexpr Real kRigidComplianceFloor = 1e-8;

}  // namespace

void ThreadSolver::assemble(const Thread& thread, const WorldDef& world, Real t) {
  const SolverSettings& s = world.solver;
  const Real h = world.timeStep;
  const Real tNext = t + h;
  const auto& nodes = thread.nodes();
  const int n = thread.nodeCount();
  const int m = thread.segmentCount();

  A_.resize(n);
  b_.assign(n, Vec6::Zero());
  prescribed_.assign(n, Vec6::Zero());
  fixedMask_.assign(n, Vec6::Zero());

  // Inertia and external forces: b = M v + h f_ext.
  const Real massScale = 1 + h * s.dampingMass;
  for (int i = 0; i < n; ++i) {
    const ThreadNode& node = nodes[i];
    const Mat3 R = node.q.toRotationMatrix();
    const Mat3 J = R * node.inertia.asDiagonal() * R.transpose();
    Mat6& D = A_.diag(i);
    D.setZero();
    D.topLeftCorner<3, 3>() = massScale * node.mass * Mat3::Identity();
    D.bottomRightCorner<3, 3>() = massScale * J;
    b_[i].head<3>() = node.mass * (node.v + h * world.gravity);
    b_[i].tail<3>() = J * node.w;
    if (node.fixedPosition) fixedMask_[i].head<3>().setOnes();
    if (node.fixedRotation) fixedMask_[i].tail<3>().setOnes();
  }
  for (const PointLoad& load : thread.loads()) {
    const Real k = load.scale(tNext);
    b_[load.node].head<3>() += h * k * load.force;
    b_[load.node].tail<3>() += h * k * load.torque;
  }
  for (const Drive& drive : thread.drives()) {
    fixedMask_[drive.node].head<3>().setOnes();
    prescribed_[drive.node].head<3>() = (drive.position(tNext) - nodes[drive.node].x) / h;
  }
  for (const Spin& spin : thread.spins()) prescribed_[spin.node].tail<3>() = spin.rate;

  // Elastic forces and stiffness (section 3.2.2), and the length constraint rows (section 3.3).
  const Real stiffnessScale = h * s.dampingStiffness + h * h;
  const bool constrained = thread.lengthConstraint() != LengthConstraintKind::None;
  H_.resize(constrained ? m : 0);
  axialForce_.resize(m);
  rhs_.resize(H_.size());
  reg_.resize(H_.size());
  const Real floor = kRigidComplianceFloor / thread.material().axialStiffness();
  for (int i = 0; i < m; ++i) {
    const NodeFrame n0 = nodes[i].frame(), n1 = nodes[i + 1].frame();
    const ThreadSegment& seg = thread.segments()[i];
    const ElementForces ef = elementForces(seg.beam, n0, n1);
    A_.diag(i).noalias() += stiffnessScale * ef.stiffness.topLeftCorner<6, 6>();
    A_.diag(i + 1).noalias() += stiffnessScale * ef.stiffness.bottomRightCorner<6, 6>();
    A_.lower(i).noalias() = stiffnessScale * ef.stiffness.bottomLeftCorner<6, 6>();
    b_[i].noalias() += h * ef.force.head<6>();
    b_[i + 1].noalias() += h * ef.force.tail<6>();
    axialForce_[i] = ef.axialForce;
    // Geometric stiffness of a taut segment with last step's tension; compression buckles
    // physically and is left out, keeping A positive definite.
    const Real tension = constrained ? seg.tension : ef.axialForce;
    Mat12* curvature = tension > 0 ? &curvature_ : nullptr;
    const LengthConstraintRow row = thread.lengthConstraint() == LengthConstraintKind::Chord
                                        ? chordConstraint(n0, n1, curvature)
                                        : lengthConstraint(n0, n1, seg.beam.restLength, curvature);
    if (curvature) {
      A_.diag(i).noalias() += (h * h * tension) * curvature_.topLeftCorner<6, 6>();
      A_.diag(i + 1).noalias() += (h * h * tension) * curvature_.bottomRightCorner<6, 6>();
      A_.lower(i).noalias() += (h * h * tension) * curvature_.bottomLeftCorner<6, 6>();
    }
    if (!constrained) continue;  // the beam's axial force then carries the tension
    H_[i] = row.H;
    rhs_[i] = -s.stabilization * (row.length - seg.beam.restLength) / h;
    reg_[i] = std::max(seg.compliance, floor * seg.beam.restLength) / (h * h);
  }

  // Prescribed velocities: move their columns to the right-hand sides, then pin the rows.
  for (int j = 0; j < n; ++j) {
    for (int d = 0; d < kNodeDofs; ++d) {
      if (fixedMask_[j](d) == 0) continue;
      const Real value = prescribed_[j](d);
      b_[j] -= A_.diag(j).col(d) * value;
      if (j + 1 < n) b_[j + 1] -= A_.lower(j).col(d) * value;
      if (j > 0) b_[j - 1] -= A_.lower(j - 1).row(d).transpose() * value;
      if (j < static_cast<int>(H_.size())) { rhs_[j] -= H_[j](d) * value; H_[j](d) = 0; }
      if (j > 0 && j - 1 < static_cast<int>(H_.size())) {
        rhs_[j - 1] -= H_[j - 1](6 + d) * value;
        H_[j - 1](6 + d) = 0;
      }
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int d = 0; d < kNodeDofs; ++d) {
      if (fixedMask_[j](d) == 0) continue;
      A_.diag(j).row(d).setZero();
      A_.diag(j).col(d).setZero();
      A_.diag(j)(d, d) = 1;
      if (j + 1 < n) A_.lower(j).col(d).setZero();
      if (j > 0) A_.lower(j - 1).row(d).setZero();
      b_[j](d) = prescribed_[j](d);
    }
  }
}

bool ThreadSolver::prepare(const Thread& thread, const WorldDef& world, Real t, int threadIndex) {
  const SolverSettings& s = world.solver;
  threadIndex_ = threadIndex;
  assemble(thread, world, t);
  const int n = thread.nodeCount();
  const int m = static_cast<int>(H_.size());
  useKkt_ = s.method == ConstraintSolver::Direct && m > 0;
  lengthRows_.clear();
  v0_.resize(n);
  mu0_.assign(m, 0);

  // The free velocity v* = A^-1 b: the base of the Gauss-Seidel solver, and for the constraint
  // work of section 3.5.
  if (!useKkt_ || s.constraintWork) {
    if (!A_.factorize()) return false;
    vFree_ = b_;
    A_.solve(vFree_);
  }
  if (!useKkt_) {
    v0_ = vFree_;
    for (int i = 0; i < m; ++i) {
      LengthRow row;
      row.first = {threadIndex, i, H_[i].head<6>().transpose()};
      row.second = {threadIndex, i + 1, H_[i].tail<6>().transpose()};
      row.rhs = rhs_[i];
      row.reg = reg_[i];
      lengthRows_.push_back(row);
    }
    return true;
  }

  // [A H^T; H -C/h^2] [v; mu] = [b; r] in the interleaved order, mu = -h lambda.
  kkt_.resize(n);
  kktX_.resize(n);
  for (int i = 0; i < n; ++i) {
    auto& D = kkt_.diag(i);
    D.topLeftCorner<6, 6>() = A_.diag(i);
    kktX_[i].head<6>() = b_[i];
    if (i < m) {
      D.block<1, 6>(6, 0) = H_[i].head<6>();
      D.block<6, 1>(0, 6) = H_[i].head<6>().transpose();
      D(6, 6) = -reg_[i];
      kktX_[i](6) = rhs_[i];
    } else {
      // No segment after this node: a decoupled dummy multiplier.
      D.block<1, 6>(6, 0).setZero();
      D.block<6, 1>(0, 6).setZero();
      D(6, 6) = -1;
      kktX_[i](6) = 0;
    }
    if (i + 1 < n) {
      auto& L = kkt_.lower(i);
      L.setZero();
      L.topLeftCorner<6, 6>() = A_.lower(i);
      if (i < m) L.block<6, 1>(0, 6) = H_[i].tail<6>().transpose();
    }
  }
  if (!kkt_.factorize()) return false;
  kkt_.solve(kktX_);
  for (int i = 0; i < n; ++i) v0_[i] = kktX_[i].head<6>();
  for (int i = 0; i < m; ++i) mu0_[i] = kktX_[i](6);
  return true;
}

void ThreadSolver::responses(const std::vector<std::vector<RowEntry>>& columns,
                             std::vector<Eigen::Matrix<Real, 6, Eigen::Dynamic>>& dv, MatX& dmu) {
  const int n = static_cast<int>(v0_.size());
  const int k = static_cast<int>(columns.size());
  const int m = static_cast<int>(mu0_.size());
  dv.resize(n);
  // Impulses on prescribed dofs do not move them: their rows of A are pinned.
  auto masked = [this](const RowEntry& e) { return Vec6(e.J.cwiseProduct(Vec6::Ones() - fixedMask_[e.node])); };
  if (useKkt_) {
    kktMulti_.resize(n);
    for (auto& x : kktMulti_) x.setZero(kKktBlock, k);
    for (int c = 0; c < k; ++c)
      for (const RowEntry& e : columns[c]) kktMulti_[e.node].col(c).head<6>() += masked(e);
    kkt_.solve(kktMulti_);
    dmu.resize(m, k);
    for (int i = 0; i < n; ++i) dv[i] = kktMulti_[i].topRows<6>();
    for (int i = 0; i < m; ++i) dmu.row(i) = kktMulti_[i].row(6);
  } else {
    aMulti_.resize(n);
    for (auto& x : aMulti_) x.setZero(kNodeDofs, k);
    for (int c = 0; c < k; ++c)
      for (const RowEntry& e : columns[c]) aMulti_[e.node].col(c) += masked(e);
    A_.solve(aMulti_);
    for (int i = 0; i < n; ++i) dv[i] = aMulti_[i];
    dmu.resize(0, k);
  }
}

void ThreadSolver::projectLengths(Thread& thread) {
  // Post-stabilisation (Cline and Pai 2003): solves with the KKT matrix,
  // [A H^T; H -C'] [dq; nu] = [0; -Phi(q+)], move the nodes back onto the rigid length
  // constraints in the metric of A without touching the velocities, so the correction adds no
  // energy. Compliant constraints keep their stretch. One solve with the step's factors is enough
  // for ordinary motion; after a violent step (a coiled thread released, a fast pull) H is
  // re-linearised at the corrected nodes and the projection repeated.
  constexpr int kMaxProjections = 4;
  constexpr Real kProjectionTolerance = 1e-7;  // relative length error that needs no second pass
  const int n = thread.nodeCount();
  const int m = static_cast<int>(H_.size());
  auto& nodes = thread.nodes();
  for (int pass = 0; pass < kMaxProjections; ++pass) {
    Real worst = 0;
    for (int i = 0; i < n; ++i) kktX_[i].setZero();
    for (int i = 0; i < m; ++i) {
      if (thread.segments()[i].compliance > 0) continue;
      const Real error = thread.segmentLength(i) - thread.restLength(i);
      worst = std::max(worst, std::abs(error) / thread.restLength(i));
      kktX_[i](6) = -error;
    }
    if (pass > 0 && worst < kProjectionTolerance) return;
    if (pass > 0) {
      // New constraint rows at the corrected configuration, same A.
      for (int i = 0; i < m; ++i) {
        const NodeFrame n0 = nodes[i].frame(), n1 = nodes[i + 1].frame();
        Row12 H = thread.lengthConstraint() == LengthConstraintKind::Chord
                      ? chordConstraint(n0, n1).H
                      : lengthConstraint(n0, n1, thread.restLength(i)).H;
        for (int d = 0; d < kNodeDofs; ++d) {
          if (fixedMask_[i](d) != 0) H(d) = 0;
          if (fixedMask_[i + 1](d) != 0) H(6 + d) = 0;
        }
        kkt_.diag(i).block<1, 6>(6, 0) = H.head<6>();
        kkt_.diag(i).block<6, 1>(0, 6) = H.head<6>().transpose();
        kkt_.lower(i).block<6, 1>(0, 6) = H.tail<6>().transpose();
      }
      if (!kkt_.factorize()) return;
    }
    kkt_.solve(kktX_);
    for (int i = 0; i < n; ++i) {
      nodes[i].x += kktX_[i].head<3>();
      nodes[i].q = (expQuat(kktX_[i].segment<3>(3)) * nodes[i].q).normalized();
    }
  }
}

void ThreadSolver::reprojectLengths(Thread& thread, const WorldDef& world) {
  if (useKkt_ && world.solver.postStabilization) projectLengths(thread);
}

ThreadStepResult ThreadSolver::finish(Thread& thread, const WorldDef& world, const std::vector<Vec6>& dv,
                                      const std::vector<Real>& dmu, const std::vector<Real>& lengthImpulse) {
  const SolverSettings& s = world.solver;
  const Real h = world.timeStep;
  const int n = thread.nodeCount();
  const int m = static_cast<int>(H_.size());
  ThreadStepResult out;

  std::vector<Vec6>& v = v0_;
  if (!dv.empty())
    for (int i = 0; i < n; ++i) v[i] += dv[i];
  std::vector<Real>& mu = mu0_;
  if (useKkt_ && !dmu.empty())
    for (int i = 0; i < m; ++i) mu[i] += dmu[i];
  if (!useKkt_)
    for (int i = 0; i < m; ++i) mu[i] = i < static_cast<int>(lengthImpulse.size()) ? -lengthImpulse[i] : 0;

  // Tension, constraint work (section 3.5) and the residual of the linearised constraints.
  auto& segments = thread.segments();
  for (int i = 0; i < m; ++i) {
    const Real Hv = H_[i].head<6>().dot(v[i]) + H_[i].tail<6>().dot(v[i + 1]);
    out.residual = std::max(out.residual, std::abs(rhs_[i] - (Hv - reg_[i] * mu[i])));
    segments[i].tension = mu[i] / h;
    segments[i].work = 0;
    if (s.constraintWork) {
      const Real HvFree = H_[i].head<6>().dot(vFree_[i]) + H_[i].tail<6>().dot(vFree_[i + 1]);
      segments[i].work = std::abs(mu[i] * (rhs_[i] - HvFree));
    }
  }
  if (m == 0) {
    for (int i = 0; i < thread.segmentCount(); ++i) {
      segments[i].tension = axialForce_[i];
      segments[i].work = 0;
    }
  }

  // Integration, eq. 6: x+ = x + h v+, R+ = exp(h [w+]x) R.
  auto& nodes = thread.nodes();
  for (int i = 0; i < n; ++i) {
    ThreadNode& node = nodes[i];
    node.v = v[i].head<3>();
    node.w = v[i].tail<3>();
    node.x += h * node.v;
    node.q = (expQuat(h * node.w) * node.q).normalized();
    if (s.quasiStatic) node.v.setZero(), node.w.setZero();
  }
  if (useKkt_ && s.postStabilization) projectLengths(thread);
  return out;
}

}  // namespace engine
