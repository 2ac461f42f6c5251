// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/backend/pose_graph_3d.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>

#include <cmath>
#include <map>

#include "framework/backend/ceres_solve.h"
#include "framework/backend/se_sync_objective.h"

namespace avm::backend {
namespace {

template <typename T>
using Vector3T = Eigen::Matrix<T, 3, 1>;
template <typename T>
using QuaternionT = Eigen::Quaternion<T>;

// r = U e with UᵀU = Ω. e is computed exactly as g2o's toVectorMQT of Z⁻¹ (X_from⁻¹ X_to).
class Chi2Residual3d {
 public:
  Chi2Residual3d(const Pose3d& T_from_to, const Eigen::Matrix<double, 6, 6>& information)
      : z_inverse_(inverse(T_from_to)), sqrt_information_(information.llt().matrixU()) {}

  template <typename T>
  bool operator()(const T* t_from, const T* q_from, const T* t_to, const T* q_to,
                  T* residual) const {
    const Eigen::Map<const Vector3T<T>> p_a(t_from);
    const Eigen::Map<const QuaternionT<T>> q_a(q_from);
    const Eigen::Map<const Vector3T<T>> p_b(t_to);
    const Eigen::Map<const QuaternionT<T>> q_b(q_to);
    const QuaternionT<T> q_a_inverse = q_a.conjugate();
    const QuaternionT<T> q_ab = q_a_inverse * q_b;
    const Vector3T<T> p_ab = q_a_inverse * (p_b - p_a);
    const QuaternionT<T> q_z_inverse = z_inverse_.q.cast<T>();
    QuaternionT<T> q_delta = q_z_inverse * q_ab;
    const Vector3T<T> p_delta = q_z_inverse * p_ab + z_inverse_.t.cast<T>();
    Eigen::Matrix<T, 6, 1> e;
    e.template head<3>() = p_delta;
    // The inputs are unit (the manifold keeps them so); g2o normalizes, which is the identity
    // here, and flips the sign so that w ≥ 0.
    const T sign = q_delta.w() < T(0) ? T(-1) : T(1);
    e.template tail<3>() = sign * q_delta.vec();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r = sqrt_information_.cast<T>() * e;
    return true;
  }

 private:
  Pose3d z_inverse_;
  Eigen::Matrix<double, 6, 6> sqrt_information_;
};

// SE-Sync's F term: √τ (t_to − t_from − R_from t_Z) and √κ vec(R_to − R_from R_Z).
class SeSyncResidual3d {
 public:
  SeSyncResidual3d(const Pose3d& T_from_to, const SeSyncWeights& weights)
      : z_(T_from_to), sqrt_tau_(std::sqrt(weights.tau)), sqrt_kappa_(std::sqrt(weights.kappa)) {}

  template <typename T>
  bool operator()(const T* t_from, const T* q_from, const T* t_to, const T* q_to,
                  T* residual) const {
    const Eigen::Map<const Vector3T<T>> p_a(t_from);
    const Eigen::Map<const QuaternionT<T>> q_a(q_from);
    const Eigen::Map<const Vector3T<T>> p_b(t_to);
    const Eigen::Map<const QuaternionT<T>> q_b(q_to);
    const Eigen::Matrix<T, 3, 3> R_a = q_a.toRotationMatrix();
    const Eigen::Matrix<T, 3, 3> R_b = q_b.toRotationMatrix();
    Eigen::Map<Vector3T<T>> r_t(residual);
    r_t = T(sqrt_tau_) * (p_b - p_a - R_a * z_.t.cast<T>());
    const Eigen::Matrix<T, 3, 3> dR = R_b - R_a * z_.q.toRotationMatrix().cast<T>();
    for (int k = 0; k < 9; ++k) {
      residual[3 + k] = T(sqrt_kappa_) * dR(k % 3, k / 3);
    }
    return true;
  }

 private:
  Pose3d z_;
  double sqrt_tau_;
  double sqrt_kappa_;
};

}  // namespace

Pose3d compose(const Pose3d& a, const Pose3d& b) {
  Pose3d c;
  c.t = a.t + a.q * b.t;
  c.q = (a.q * b.q).normalized();
  return c;
}

Pose3d inverse(const Pose3d& a) {
  Pose3d c;
  c.q = a.q.conjugate();
  c.t = -(c.q * a.t);
  return c;
}

Vector6d edge_error(const Edge3d& edge, const Pose3d& T_world_from, const Pose3d& T_world_to) {
  const Pose3d delta = compose(inverse(edge.T_from_to), compose(inverse(T_world_from), T_world_to));
  Vector6d e;
  e.head<3>() = delta.t;
  e.tail<3>() = delta.q.w() < 0.0 ? Eigen::Vector3d(-delta.q.vec()) : delta.q.vec();
  return e;
}

template <>
SolveReport PoseGraph3d::solve(const SolveOptions& options) {
  check_solve_options(options);
  const double initial_chi2 = chi2();
  if (edges_.empty()) {
    SolveReport report;
    report.termination = "NO_EDGES: nothing to optimize";
    report.converged = true;
    return report;
  }
  // Ceres works on copies (t, q normalized); the map's values are written back after the solve.
  struct State {
    Eigen::Vector3d t;
    Eigen::Vector4d q;  // x, y, z, w (Eigen's storage order)
  };
  std::map<NodeId, State> state;
  for (const auto& [id, pose] : nodes_) {
    state[id] = State{pose.t, pose.q.normalized().coeffs()};
  }
  ceres::Problem problem;
  for (const Edge3d& edge : edges_) {
    ceres::CostFunction* cost = nullptr;
    if (options.objective == Objective::kSeSync) {
      cost = new ceres::AutoDiffCostFunction<SeSyncResidual3d, 12, 3, 4, 3, 4>(
          new SeSyncResidual3d(edge.T_from_to, se_sync_weights(edge.information)));
    } else {
      cost = new ceres::AutoDiffCostFunction<Chi2Residual3d, 6, 3, 4, 3, 4>(
          new Chi2Residual3d(edge.T_from_to, edge.information));
    }
    State& from = state.at(edge.from);
    State& to = state.at(edge.to);
    problem.AddResidualBlock(cost, make_loss_function(edge.loss), from.t.data(), from.q.data(),
                             to.t.data(), to.q.data());
  }
  for (auto& [id, s] : state) {
    if (problem.HasParameterBlock(s.q.data())) {
      problem.SetManifold(s.q.data(), new ceres::EigenQuaternionManifold);
    }
  }
  for (const NodeId id : gauge_nodes()) {
    State& s = state.at(id);
    if (problem.HasParameterBlock(s.t.data())) {
      problem.SetParameterBlockConstant(s.t.data());
      problem.SetParameterBlockConstant(s.q.data());
    }
  }
  SolveReport report = solve_problem(options, &problem);
  for (auto& [id, pose] : nodes_) {
    const State& s = state.at(id);
    pose.t = s.t;
    pose.q = Eigen::Quaterniond(s.q).normalized();
  }
  report.initial_chi2 = initial_chi2;
  report.final_chi2 = chi2();
  return report;
}

}  // namespace avm::backend
