// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The match score (avm_match_result::score), defined once here because loop detectors
// threshold it.
//
// Given the target points t (classes 1..254), the source points s (classes 1..254, any weight)
// and the pose T = T_target_source:
//   footprint(t)  ⇔  min over s of ‖t − T·s‖ ≤ overlap_radius_m          (any class)
//   matched(t)    ⇔  min over s with class(s) = class(t) of ‖t − T·s‖ ≤ 0.1 m
//   score = Σ_{t ∈ footprint, matched} w_class(t) / Σ_{t ∈ footprint} w_class(t)
// with w the class weights (IcpOptions::class_weights); 0 when the denominator is 0.
// overlap_points counts the target points in the footprint whose class weight is > 0.
// The footprint is the union of discs around the transformed source points, i.e. the floor the
// source saw paint on (BEV frames carry no background points, so bare floor of the source does
// not widen it). Distances are in the target frame [m]; both tests are inclusive.
//
// Exact (no approximation): each test scans the source points of the 3x3 cells around t in a
// uniform grid whose cell is the test's radius. The scorer reuses its buffers between calls; not
// thread-safe per instance.
#ifndef AVM_PLUGINS_MATCHERS_CORE_MATCH_SCORE_H_
#define AVM_PLUGINS_MATCHERS_CORE_MATCH_SCORE_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "avm/sdk/abi.h"
#include "plugins/matchers/core/planar_pose.h"
#include "plugins/matchers/core/semantic_target.h"

namespace avm::matchers {

struct ScoreResult {
  double score = 0.0;
  int overlap_points = 0;
};

class MatchScorer {
 public:
  ScoreResult score(const SemanticTarget& target, const avm_point* source, size_t count,
                    const Pose2& T_target_source, double overlap_radius_m,
                    const std::array<double, 256>& class_weights);

 private:
  // Source points in the target frame, bucketed by cell (sorted by cell key).
  struct Grid {
    double cell = 1.0;
    std::vector<std::pair<uint64_t, uint32_t>> entries;  // (cell key, point index)
    void build(const std::vector<float>& xy, double cell_size);
    // Whether a point within `radius` of (x, y) exists (of class `class_id` unless < 0).
    bool any_within(const std::vector<float>& xy, const std::vector<uint8_t>& classes, double x,
                    double y, double radius, int class_id) const;
  };
  std::vector<float> xy_;  // transformed source points, interleaved [m]
  std::vector<uint8_t> classes_;
  Grid footprint_;
  Grid match_;
};

}  // namespace avm::matchers

#endif  // AVM_PLUGINS_MATCHERS_CORE_MATCH_SCORE_H_
