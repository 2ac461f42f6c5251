// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Loop-closure precision and recall of a finished run directory (docs/evaluation.md, "Loop
// closures of a run"): every row of loops.csv becomes a LoopClosure (keyframe, submap,
// estimated T_submap_keyframe, accepted) judged by loop_truth.h against the ground truth
// (truth/trajectory.tum) at the keyframe's stamp and at its anchor's: the submap keyframe whose
// pose in the submap (its insertion edge in map.avmmap) is nearest to the loop's estimate of
// the keyframe's position. The error from the submap's origin (its first keyframe) is reported
// beside it.
//
// Opportunities, from ground truth alone (no detector option enters): a keyframe is one when
// its true position lies within `max_distance_m` of the true position of a keyframe of some
// submap whose every keyframe is at least `min_path_gap_m` of true travelled path behind it —
// it revisits mapped ground after a detour long enough that a match there is a loop, not
// odometry. Heading does not enter: the BEV sees all around.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "framework/eval/loop_truth.h"
#include "framework/eval/run_files.h"

namespace avm::eval {

struct LoopOpportunityOptions {
  double max_distance_m = 2.0;    // [m]
  double min_path_gap_m = 50.0;   // [m] of true path
};

struct RunLoopEvaluation {
  std::size_t candidates = 0;  // rows of loops.csv with a submap
  std::size_t keyframes = 0;
  std::vector<LoopClosure> loops;  // the candidates, in loops.csv's order; truth.verdicts matches
  // The opportunity keyframes (ids) with their stamps [ns].
  std::map<std::int64_t, std::int64_t> opportunity_stamps;
  LoopTruthResult truth;
  LoopTruthOptions truth_options;
  LoopOpportunityOptions opportunity_options;
};

// Throws std::runtime_error naming the file for a missing or malformed loops.csv, map.avmmap
// or the truth's trajectory.tum, or a keyframe without ground truth within 10 ms.
RunLoopEvaluation evaluate_run_loops(const RunFiles& files,
                                     const LoopOpportunityOptions& opportunities = {},
                                     const LoopTruthOptions& truth = {});

// "12 accepted, 12 true (precision 1.000); recall 0.520 (26 of 50 revisiting keyframes); 3
// true candidates rejected; 40 candidates; 11 accepted true from the submap origins", with
// "n/a" for an undefined ratio.
std::string to_string(const RunLoopEvaluation& evaluation);

// Writes one row per candidate: keyframe,stamp,submap,accepted,score,translation_error_m,
// yaw_error_deg,true,anchor_keyframe,origin_translation_error_m,origin_yaw_error_deg,
// origin_true (docs/evaluation.md). Throws std::runtime_error naming the file when it
// cannot be written.
void write_loop_verdicts(const RunLoopEvaluation& evaluation, const std::filesystem::path& file);

// Writes one row per opportunity keyframe: keyframe,stamp,recalled,candidates,true_candidates
// (recalled: as for recall; true_candidates: candidates whose estimate is true, accepted or not,
// with a submap min_path_gap_m behind). It tells a revisit the detector never tried from one
// whose true match it rejected.
// Throws std::runtime_error naming the file when it cannot be written.
void write_loop_opportunities(const RunLoopEvaluation& evaluation,
                              const std::filesystem::path& file);

}  // namespace avm::eval
