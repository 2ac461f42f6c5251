// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/backend/pose_graph_2d.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/problem.h>

#include <cmath>
#include <memory>

#include "framework/backend/ceres_solve.h"
#include "framework/backend/se_sync_objective.h"

namespace avm::backend {
namespace {

// r = U e with UᵀU = Ω, so ‖r‖² = eᵀΩe. The angle is wrapped through atan2, which keeps the
// residual smooth away from ±π.
class Chi2Residual2d {
 public:
  Chi2Residual2d(const Pose2d& T_from_to, const Eigen::Matrix3d& information)
      : z_(T_from_to), sqrt_information_(information.llt().matrixU()) {}

  template <typename T>
  bool operator()(const T* from, const T* to, T* residual) const {
    using std::cos;
    using std::sin;
    const T c = cos(from[2]);
    const T s = sin(from[2]);
    const T dx = to[0] - from[0];
    const T dy = to[1] - from[1];
    // t of X_from⁻¹ X_to, minus t_Z, then rotated into Z's frame.
    const T ux = c * dx + s * dy - z_.x;
    const T uy = -s * dx + c * dy - z_.y;
    const double cz = std::cos(z_.theta);
    const double sz = std::sin(z_.theta);
    const T d = to[2] - from[2] - z_.theta;
    Eigen::Matrix<T, 3, 1> e(cz * ux + sz * uy, -sz * ux + cz * uy, atan2(sin(d), cos(d)));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residual);
    r = sqrt_information_.cast<T>() * e;
    return true;
  }

 private:
  Pose2d z_;
  Eigen::Matrix3d sqrt_information_;
};

// SE-Sync's F term: √τ (t_to − t_from − R_from t_Z) and √κ vec(R_to − R_from R_Z), whose 2×2
// difference has two distinct entries, each appearing twice (hence √(2κ)).
class SeSyncResidual2d {
 public:
  SeSyncResidual2d(const Pose2d& T_from_to, const SeSyncWeights& weights)
      : z_(T_from_to),
        sqrt_tau_(std::sqrt(weights.tau)),
        sqrt_2kappa_(std::sqrt(2 * weights.kappa)) {}

  template <typename T>
  bool operator()(const T* from, const T* to, T* residual) const {
    using std::cos;
    using std::sin;
    const T c = cos(from[2]);
    const T s = sin(from[2]);
    residual[0] = sqrt_tau_ * (to[0] - from[0] - (c * z_.x - s * z_.y));
    residual[1] = sqrt_tau_ * (to[1] - from[1] - (s * z_.x + c * z_.y));
    const T predicted = from[2] + z_.theta;
    residual[2] = sqrt_2kappa_ * (cos(to[2]) - cos(predicted));
    residual[3] = sqrt_2kappa_ * (sin(to[2]) - sin(predicted));
    return true;
  }

 private:
  Pose2d z_;
  double sqrt_tau_;
  double sqrt_2kappa_;
};

}  // namespace

double wrap_angle(double theta) {
  double wrapped = std::remainder(theta, 2.0 * M_PI);  // [−π, π]
  if (wrapped <= -M_PI) {
    wrapped += 2.0 * M_PI;
  }
  return wrapped;
}

Pose2d compose(const Pose2d& a, const Pose2d& b) {
  const double c = std::cos(a.theta);
  const double s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrap_angle(a.theta + b.theta)};
}

Pose2d inverse(const Pose2d& a) {
  const double c = std::cos(a.theta);
  const double s = std::sin(a.theta);
  return {-(c * a.x + s * a.y), s * a.x - c * a.y, wrap_angle(-a.theta)};
}

Eigen::Vector3d edge_error(const Edge2d& edge, const Pose2d& T_world_from,
                           const Pose2d& T_world_to) {
  const Pose2d delta = compose(inverse(edge.T_from_to), compose(inverse(T_world_from), T_world_to));
  return {delta.x, delta.y, wrap_angle(delta.theta)};
}

template <>
SolveReport PoseGraph2d::solve(const SolveOptions& options) {
  check_solve_options(options);
  const double initial_chi2 = chi2();
  if (edges_.empty()) {
    SolveReport report;
    report.termination = "NO_EDGES: nothing to optimize";
    report.converged = true;
    return report;
  }
  // Ceres works on (x, y, θ) copies; the map's values are written back after the solve.
  std::map<NodeId, Eigen::Vector3d> state;
  for (const auto& [id, pose] : nodes_) {
    state[id] = Eigen::Vector3d(pose.x, pose.y, pose.theta);
  }
  ceres::Problem problem;
  for (const Edge2d& edge : edges_) {
    ceres::CostFunction* cost = nullptr;
    if (options.objective == Objective::kSeSync) {
      cost = new ceres::AutoDiffCostFunction<SeSyncResidual2d, 4, 3, 3>(
          new SeSyncResidual2d(edge.T_from_to, se_sync_weights(edge.information)));
    } else {
      cost = new ceres::AutoDiffCostFunction<Chi2Residual2d, 3, 3, 3>(
          new Chi2Residual2d(edge.T_from_to, edge.information));
    }
    problem.AddResidualBlock(cost, make_loss_function(edge.loss), state.at(edge.from).data(),
                             state.at(edge.to).data());
  }
  for (const NodeId id : gauge_nodes()) {
    if (problem.HasParameterBlock(state.at(id).data())) {
      problem.SetParameterBlockConstant(state.at(id).data());
    }
  }
  SolveReport report = solve_problem(options, &problem);
  for (auto& [id, pose] : nodes_) {
    const Eigen::Vector3d& v = state.at(id);
    pose = Pose2d{v.x(), v.y(), wrap_angle(v.z())};
  }
  report.initial_chi2 = initial_chi2;
  report.final_chi2 = chi2();
  return report;
}

}  // namespace avm::backend
