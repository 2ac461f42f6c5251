// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/alignment.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <utility>

namespace avm::eval {
namespace {

std::string FormatMetres(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3f", value);
  return buffer;
}

// RMS extent of the centred points along their principal axes [m], largest first: the singular
// values of the centred D x N matrix over sqrt(N), i.e. the square roots of the eigenvalues of
// the D x D covariance (a fixed-size solver: an SVD of the D x N matrix costs a minute to
// compile).
template <int D>
Eigen::Matrix<double, D, 1> PrincipalSpreads(const Eigen::Matrix<double, D, Eigen::Dynamic>& p) {
  const Eigen::Matrix<double, D, 1> centroid = p.rowwise().mean();
  const Eigen::Matrix<double, D, Eigen::Dynamic> centred = p.colwise() - centroid;
  const Eigen::Matrix<double, D, D> covariance =
      centred * centred.transpose() / static_cast<double>(p.cols());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> solver(covariance,
                                                                          Eigen::EigenvaluesOnly);
  Eigen::Matrix<double, D, 1> spreads;
  for (int i = 0; i < D; ++i) {  // eigenvalues ascend; spreads descend
    spreads(i) = std::sqrt(std::max(0.0, solver.eigenvalues()(D - 1 - i)));
  }
  return spreads;
}

// Why rotation is not observable from `p` (empty when it is): all points at one place, or, when
// `need_two_axes`, all on one line.
template <int D>
std::string RotationObservability(const Eigen::Matrix<double, D, Eigen::Dynamic>& p,
                                  const std::string& name, bool need_two_axes,
                                  const AlignmentOptions& options) {
  const Eigen::Matrix<double, D, 1> spread = PrincipalSpreads<D>(p);
  if (spread(0) < options.min_spread_m) {
    return name + " positions coincide (spread " + FormatMetres(spread(0)) + " m)";
  }
  if (need_two_axes && spread(1) < options.min_spread_ratio * spread(0)) {
    return name + " positions are collinear (spread " + FormatMetres(spread(1)) + " m across vs " +
           FormatMetres(spread(0)) + " m along the principal axis)";
  }
  return {};
}

Alignment TranslationOnly(const Eigen::Matrix3Xd& p_world, const Eigen::Matrix3Xd& p_ref,
                          Alignment alignment, std::string reason) {
  alignment.T_world_ref = Eigen::Isometry3d::Identity();
  alignment.T_world_ref.translation() = p_world.rowwise().mean() - p_ref.rowwise().mean();
  alignment.degenerate = true;
  alignment.degenerate_reason = std::move(reason);
  return alignment;
}

Alignment AlignSE3(const Eigen::Matrix3Xd& p_world, const Eigen::Matrix3Xd& p_ref,
                   const AlignmentOptions& options, Alignment alignment) {
  const auto n = p_world.cols();
  if (n < 3) {
    return TranslationOnly(p_world, p_ref, alignment,
                           std::to_string(n) +
                               " point pair(s); SE(3) alignment needs at least 3 "
                               "non-collinear");
  }
  for (const auto& [points, name] :
       {std::pair{&p_ref, "estimated"}, std::pair{&p_world, "ground-truth"}}) {
    std::string why = RotationObservability<3>(*points, name, true, options);
    if (!why.empty()) {
      return TranslationOnly(p_world, p_ref, alignment, std::move(why));
    }
  }
  // Umeyama (1991), eq. 40-42 with c = 1: R = U S V^T from the cross-covariance
  // Sigma = 1/N sum (p_world - mean)(p_ref - mean)^T, S = diag(1, 1, det(U) det(V)).
  alignment.T_world_ref.matrix() = Eigen::umeyama(p_ref, p_world, false);
  return alignment;
}

Alignment AlignSE2(const Eigen::Matrix3Xd& p_world, const Eigen::Matrix3Xd& p_ref,
                   const AlignmentOptions& options, Alignment alignment) {
  const auto n = p_world.cols();
  if (n < 2) {
    return TranslationOnly(p_world, p_ref, alignment,
                           std::to_string(n) +
                               " point pair; SE(2) alignment needs at least 2 at "
                               "distinct x-y positions");
  }
  const Eigen::Matrix2Xd xy_world = p_world.topRows<2>();
  const Eigen::Matrix2Xd xy_ref = p_ref.topRows<2>();
  for (const auto& [points, name] :
       {std::pair{&xy_ref, "estimated x-y"}, std::pair{&xy_world, "ground-truth x-y"}}) {
    std::string why = RotationObservability<2>(*points, name, false, options);
    if (!why.empty()) {
      return TranslationOnly(p_world, p_ref, alignment, std::move(why));
    }
  }
  // Planar Procrustes: the yaw maximizing sum a_k . R(yaw) b_k over centred x-y points a (world)
  // and b (ref) is atan2(sum b x a, sum b . a); z decouples, its optimum is the mean offset.
  const Eigen::Vector3d mean_world = p_world.rowwise().mean();
  const Eigen::Vector3d mean_ref = p_ref.rowwise().mean();
  double dot = 0.0;
  double cross = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector2d a = p_world.col(k).head<2>() - mean_world.head<2>();
    const Eigen::Vector2d b = p_ref.col(k).head<2>() - mean_ref.head<2>();
    dot += b.dot(a);
    cross += b.x() * a.y() - b.y() * a.x();
  }
  const double yaw = std::atan2(cross, dot);
  alignment.T_world_ref = Eigen::Isometry3d::Identity();
  alignment.T_world_ref.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
  alignment.T_world_ref.translation() = mean_world - alignment.T_world_ref.linear() * mean_ref;
  return alignment;
}

}  // namespace

std::string_view to_string(AlignmentMode mode) {
  switch (mode) {
    case AlignmentMode::kNone:
      return "none";
    case AlignmentMode::kSE2:
      return "se2";
    case AlignmentMode::kSE3:
      return "se3";
  }
  return "unknown";
}

AlignmentMode parse_alignment_mode(std::string_view text) {
  for (const AlignmentMode mode :
       {AlignmentMode::kNone, AlignmentMode::kSE2, AlignmentMode::kSE3}) {
    if (text == to_string(mode)) {
      return mode;
    }
  }
  throw std::invalid_argument("unknown alignment '" + std::string(text) +
                              "': expected none, se2 or se3");
}

Alignment align_positions(const Eigen::Matrix3Xd& p_world, const Eigen::Matrix3Xd& p_ref,
                          const AlignmentOptions& options) {
  if (p_world.cols() != p_ref.cols()) {
    throw std::invalid_argument("alignment: " + std::to_string(p_world.cols()) +
                                " ground-truth positions but " + std::to_string(p_ref.cols()) +
                                " estimated positions");
  }
  if (p_world.cols() == 0) {
    throw std::invalid_argument("alignment: no position pairs");
  }
  if (!p_world.allFinite() || !p_ref.allFinite()) {
    throw std::invalid_argument("alignment: non-finite position");
  }
  if (!(options.min_spread_m >= 0.0) ||
      !(options.min_spread_ratio >= 0.0 && options.min_spread_ratio < 1.0)) {
    throw std::invalid_argument(
        "alignment: min_spread_m must be >= 0 and min_spread_ratio in [0, 1)");
  }
  Alignment alignment;
  alignment.mode = options.mode;
  alignment.point_count = static_cast<std::size_t>(p_world.cols());
  switch (options.mode) {
    case AlignmentMode::kNone:
      return alignment;
    case AlignmentMode::kSE2:
      return AlignSE2(p_world, p_ref, options, alignment);
    case AlignmentMode::kSE3:
      return AlignSE3(p_world, p_ref, options, alignment);
  }
  throw std::invalid_argument("alignment: unknown mode");
}

}  // namespace avm::eval
