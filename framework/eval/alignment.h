// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <string_view>

namespace avm::eval {

// Rigid alignment of estimated positions to ground-truth positions (docs/evaluation.md,
// "Alignment"): the T_world_ref minimizing sum_k |p_world_k - T_world_ref * p_ref_k|^2 over
//   kSE3: all rigid transforms (Umeyama 1991 without scale);
//   kSE2: rotations about z and any translation ("4-DoF", x y z yaw): the yaw and x-y
//         translation from the x-y coordinates, z translation = mean z offset;
//   kNone: identity.
// When the rotation is not observable (kSE3: fewer than 3 points or the points collinear, e.g.
// a straight drive; kSE2: fewer than 2 points or all at one x-y position) the result is flagged
// `degenerate` with a reason, and T_world_ref is translation-only: identity rotation, the
// translation that maps the estimate centroid onto the ground-truth centroid.

enum class AlignmentMode { kNone, kSE2, kSE3 };

// "none", "se2", "se3".
std::string_view to_string(AlignmentMode mode);
// Inverse of to_string; throws std::invalid_argument naming the accepted values.
AlignmentMode parse_alignment_mode(std::string_view text);

struct AlignmentOptions {
  AlignmentMode mode = AlignmentMode::kSE3;
  // Point sets whose RMS extent along their principal axis is below this are treated as one
  // point [m].
  double min_spread_m = 1e-6;
  // Point sets whose RMS extent across the principal axis (second principal axis; for kSE2 the
  // x-y plane) is below this fraction of the extent along it are collinear [-]. Used by kSE3
  // only: in the plane, a line fixes the yaw.
  double min_spread_ratio = 0.01;
};

struct Alignment {
  AlignmentMode mode = AlignmentMode::kNone;
  // Maps estimate reference-frame coordinates into the ground-truth world frame.
  Eigen::Isometry3d T_world_ref = Eigen::Isometry3d::Identity();
  // True when the rotation was not observable; T_world_ref is then translation-only.
  bool degenerate = false;
  // Why the alignment is degenerate (empty otherwise), e.g. "estimated positions are collinear
  // (spread 0.000 m across vs 28.868 m along the principal axis)".
  std::string degenerate_reason;
  // Number of point pairs used.
  std::size_t point_count = 0;
};

// Aligns p_ref (3 x N, estimate, column k paired with column k of p_world) to p_world (3 x N,
// ground truth). Throws std::invalid_argument when the sizes differ, N == 0, a value is not
// finite or an option is out of range.
Alignment align_positions(const Eigen::Matrix3Xd& p_world, const Eigen::Matrix3Xd& p_ref,
                         const AlignmentOptions& options = {});

}  // namespace avm::eval
