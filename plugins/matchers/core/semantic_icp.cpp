// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/matchers/core/semantic_icp.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace avm::matchers {
namespace {

// Eigenvalues of Λ̄_s below this are floored when inverting (semantic_icp.h).
constexpr double kMinInformation = 1e-9;

std::string count_text(size_t n) { return std::to_string(n); }

// The eigen-decomposition of the scaled information, smallest first.
struct ScaledInformation {
  Eigen::Vector3d values;
  Eigen::Matrix3d vectors;  // columns
};

ScaledInformation decompose(const Eigen::Matrix3d& info, double L) {
  const Eigen::Vector3d s_inv(1.0, 1.0, 1.0 / L);
  const Eigen::Matrix3d scaled = s_inv.asDiagonal() * info * s_inv.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (scaled + scaled.transpose()));
  return {eig.eigenvalues(), eig.eigenvectors()};
}

Eigen::Vector3d canonical_sign(Eigen::Vector3d v) {
  Eigen::Index largest = 0;
  v.cwiseAbs().maxCoeff(&largest);
  return v(largest) < 0.0 ? Eigen::Vector3d(-v) : v;
}

}  // namespace

SemanticIcp::SemanticIcp(const IcpOptions& options) : options_(options) {
  check_icp_options(options_);
}

void SemanticIcp::set_target(const avm_point* points, size_t count) {
  has_target_ = false;
  target_.build(points, count, options_.line_radius_m, options_.line_max_eigen_ratio);
  has_target_ = true;
}

double SemanticIcp::robust_weight(double r) const {
  const double k = options_.robust_scale_m;
  if (options_.robust_loss == RobustLoss::kHuber) {
    return r <= k ? 1.0 : k / r;
  }
  const double u = r / k;
  return 1.0 / (1.0 + u * u);
}

void SemanticIcp::associate(const Pose2& T, double gate) {
  correspondences_.clear();
  const Eigen::Matrix2d R = T.rotation();
  const double gate2 = gate * gate;
  for (size_t i = 0; i < source_.size(); ++i) {
    const SourcePoint& s = source_[i];
    if (s.cloud == nullptr) {
      continue;
    }
    const double px = R(0, 0) * s.x + R(0, 1) * s.y + T.x;
    const double py = R(1, 0) * s.x + R(1, 1) * s.y + T.y;
    double d2 = 0.0;
    const long j = s.cloud->nearest(px, py, gate2, &d2);
    if (j >= 0) {
      correspondences_.push_back({static_cast<uint32_t>(i), static_cast<uint32_t>(j)});
    }
  }
}

SemanticIcp::NormalEquations SemanticIcp::linearize(const Pose2& T) const {
  NormalEquations eq;
  const Eigen::Matrix2d R = T.rotation();
  const bool point_to_line = options_.variant == IcpVariant::kPointToLine;
  for (const Correspondence& c : correspondences_) {
    const SourcePoint& s = source_[c.source];
    const ClassCloud& cloud = *s.cloud;
    const LocalLine& line = cloud.line(c.target);
    const Eigen::Vector2d p = R * Eigen::Vector2d(s.x, s.y) + T.translation();
    // A = ∂p/∂δ = R · [I | J s].
    Eigen::Matrix<double, 2, 3> A;
    A.leftCols<2>() = R;
    A.col(2) = R * Eigen::Vector2d(-s.y, s.x);
    const Eigen::Vector2d r_point = p - Eigen::Vector2d(cloud.x(c.target), cloud.y(c.target));
    if (line.is_line()) {
      const Eigen::Vector2d n(line.nx, line.ny);
      const double r_line = n.dot(p - Eigen::Vector2d(line.cx, line.cy));
      const Eigen::RowVector3d a = n.transpose() * A;
      const double r_opt = point_to_line ? std::fabs(r_line) : r_point.norm();
      const double w = s.w * robust_weight(r_opt);
      eq.info.noalias() += w * a.transpose() * a;
      eq.info_weighted_sq += w * r_line * r_line;
      eq.info_rows += 1;
      eq.weight_sum += w;
      eq.residual_sq += r_opt * r_opt;
      if (point_to_line) {
        eq.H.noalias() += w * a.transpose() * a;
        eq.g.noalias() += w * a.transpose() * r_line;
      } else {
        eq.H.noalias() += w * A.transpose() * A;
        eq.g.noalias() += w * A.transpose() * r_point;
      }
    } else {
      const double r_norm = r_point.norm();
      const double w = s.w * robust_weight(r_norm);
      const Eigen::Matrix3d AtA = A.transpose() * A;
      eq.info.noalias() += w * AtA;
      eq.info_weighted_sq += w * r_point.squaredNorm();
      eq.info_rows += 2;
      eq.weight_sum += w;
      eq.residual_sq += r_point.squaredNorm();
      eq.H.noalias() += w * AtA;
      eq.g.noalias() += w * A.transpose() * r_point;
    }
  }
  return eq;
}

IcpResult SemanticIcp::match(const avm_point* source, size_t count, const Pose2& guess) {
  if (!has_target_) {
    throw std::invalid_argument("match: no target set (call set_target first)");
  }
  if (!guess.finite()) {
    throw std::invalid_argument("match: the initial guess T_target_source is not finite");
  }
  if (count > 0 && source == nullptr) {
    throw std::invalid_argument("source: " + count_text(count) + " points but no data");
  }
  source_.clear();
  for (size_t i = 0; i < count; ++i) {
    const avm_point& p = source[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.weight) || p.weight < 0) {
      throw std::invalid_argument("source point " + count_text(i) +
                                  ": x, y or weight is not finite, or the weight is negative");
    }
    if (p.class_id != kBackgroundClass && p.class_id != kIgnoreClass && p.weight > 0.0f) {
      source_.push_back({p.x, p.y, p.weight, target_.cloud(p.class_id)});
    }
  }

  IcpResult out;
  out.T_target_source = guess;
  const size_t min_points = static_cast<size_t>(options_.min_points);
  if (source_.size() < min_points) {
    out.failure = "the source has " + count_text(source_.size()) +
                  " points of classes 1..254 with weight > 0, fewer than min_points " +
                  count_text(min_points);
    return out;
  }
  if (target_.point_count() < min_points) {
    out.failure = "the target has " + count_text(target_.point_count()) +
                  " points of classes 1..254, fewer than min_points " + count_text(min_points);
    return out;
  }

  const double L = options_.characteristic_length_m;
  const Eigen::Vector3d s_inv(1.0, 1.0, 1.0 / L);
  Pose2 T = guess;
  double gate = options_.max_correspondence_distance_m;
  for (int k = 0; k < options_.max_iterations; ++k) {
    associate(T, gate);
    if (correspondences_.size() < min_points) {
      out.failure = count_text(correspondences_.size()) + " correspondences within " +
                    std::to_string(gate) + " m at iteration " + std::to_string(k) +
                    ", fewer than min_points " + count_text(min_points);
      out.iterations = k;
      return out;
    }
    const NormalEquations eq = linearize(T);
    // Solve in the complement of the degenerate subspace of Λ_s (scaled coordinates).
    if (!(eq.weight_sum > 0.0)) {
      out.failure = "every correspondence has weight 0 at iteration " + std::to_string(k);
      out.iterations = k;
      return out;
    }
    const ScaledInformation si = decompose(eq.info / eq.weight_sum, L);
    int kept = 0;
    Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 3; ++i) {
      if (!(si.values(i) < options_.degeneracy_threshold)) {
        B.col(kept++) = si.vectors.col(i);
      }
    }
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();
    if (kept > 0) {
      const Eigen::MatrixXd Bk = B.leftCols(kept);
      const Eigen::Matrix3d H_s = s_inv.asDiagonal() * eq.H * s_inv.asDiagonal();
      const Eigen::Vector3d g_s = s_inv.asDiagonal() * eq.g;
      const Eigen::MatrixXd reduced = Bk.transpose() * H_s * Bk;
      const Eigen::VectorXd y = reduced.ldlt().solve(-(Bk.transpose() * g_s));
      const Eigen::Vector3d delta_s = Bk * y;
      delta = s_inv.asDiagonal() * delta_s;
    }
    if (!delta.allFinite()) {
      out.failure = "the Gauss-Newton step is not finite at iteration " + std::to_string(k);
      out.iterations = k;
      return out;
    }
    T = T.retract(delta);
    out.iterations = k + 1;
    const bool finest = !(gate > options_.min_correspondence_distance_m);
    if (finest && delta.head<2>().norm() < options_.translation_tolerance_m &&
        std::fabs(delta.z()) < options_.rotation_tolerance_rad) {
      out.converged = true;
      break;
    }
    gate = std::max(options_.min_correspondence_distance_m,
                    gate * options_.correspondence_distance_decay);
  }

  // Statistics, information and covariance at the final pose and finest gate.
  associate(T, options_.min_correspondence_distance_m);
  if (correspondences_.size() < min_points) {
    out.converged = false;
    out.failure = count_text(correspondences_.size()) + " inliers at the final pose, fewer " +
                  "than min_points " + count_text(min_points);
    return out;
  }
  const NormalEquations eq = linearize(T);
  if (!(eq.weight_sum > 0.0)) {
    out.converged = false;
    out.failure = "every inlier has weight 0 at the final pose";
    return out;
  }
  const ScaledInformation si = decompose(eq.info / eq.weight_sum, L);
  const double sigma2 = eq.info_weighted_sq / std::max(1, eq.info_rows - 3);
  // Measured directions: σ̂² / λ; degenerate ones (the guess kept): unmeasured.
  Eigen::Matrix3d cov_s = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d v = si.vectors.col(i);
    const double variance = si.values(i) < options_.degeneracy_threshold
                                ? kUnmeasuredVariance
                                : options_.covariance_scale * sigma2 /
                                      (eq.weight_sum * std::max(si.values(i), kMinInformation));
    cov_s.noalias() += variance * v * v.transpose();
  }
  out.T_target_source = T;
  out.covariance = s_inv.asDiagonal() * cov_s * s_inv.asDiagonal();
  out.covariance = 0.5 * (out.covariance + out.covariance.transpose()).eval();
  out.inliers = static_cast<int>(correspondences_.size());
  out.rmse = std::sqrt(eq.residual_sq / static_cast<double>(correspondences_.size()));
  out.inlier_ratio =
      static_cast<double>(correspondences_.size()) / static_cast<double>(source_.size());
  out.sigma_m = std::sqrt(sigma2);
  out.min_eigenvalue = si.values(0);
  out.min_eigenvector = canonical_sign(si.vectors.col(0));
  out.degenerate = si.values(0) < options_.degeneracy_threshold;
  const ScoreResult score =
      scorer_.score(target_, source, count, T, options_.overlap_radius_m, options_.class_weights);
  out.score = score.score;
  out.overlap_points = score.overlap_points;
  return out;
}

}  // namespace avm::matchers
