// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "framework/eval/alignment.h"
#include "framework/eval/association.h"
#include "framework/eval/error_statistics.h"
#include "framework/io/stamped_pose.h"

namespace avm::eval {

// Absolute trajectory error (docs/evaluation.md, "ATE"): associate by stamp, align the
// estimated positions to the ground-truth positions, then per pair
//   e_k = | p_world_k - T_world_ref * p_ref_k |   [m]
// summarized as RMSE, mean, median and max. Only positions enter; orientation errors are
// measured by RPE.

struct AteOptions {
  AssociationOptions association;
  AlignmentOptions alignment;  // default: SE(3)
};

struct AteResult {
  std::size_t matched = 0;
  std::size_t unmatched_ground_truth = 0;
  std::size_t unmatched_estimate = 0;
  // The alignment applied; check `alignment.degenerate` before quoting the numbers.
  Alignment alignment;
  // Translation error statistics after alignment [m].
  ErrorStatistics translation_m;
  // Per pair, in ground-truth time order: the ground-truth stamp [ns] and e_k [m].
  std::vector<std::int64_t> stamps_ns;
  std::vector<double> errors_m;
};

// ATE of `estimate` against `ground_truth`. Throws std::invalid_argument for invalid input
// (see validate_trajectory) or when no pose pair is associated.
AteResult compute_ate(const std::vector<io::StampedPose>& ground_truth,
                     const std::vector<io::StampedPose>& estimate, const AteOptions& options = {});

// ATE of already associated poses (non-empty).
AteResult compute_ate(const MatchedTrajectory& matched, const AlignmentOptions& options = {});

}  // namespace avm::eval
