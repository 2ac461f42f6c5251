// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Options of the loop detectors `ordinary` and `spq` (loop_detector.h, docs/loops.md): plain
// data, every field with its default and unit; validate_loop_options() returns every problem,
// each naming the plugin parameter it comes from. Lengths on the floor [m], angles [rad] (the
// plugin parameters ending in _deg are degrees).
//
// Defaults, and where they come from (tests/plugins/loops/core/*_test.cpp measure them):
//   search_radius_m 15: a submap of ~10 keyframes spans ~10-20 m; its centre lies within 10 m
//     of any keyframe that sees it, and 5 m more admits the estimate's drift at a revisit.
//   exclude_recent_submaps 4: the newest finished submaps hold keyframes of the loop query
//     (backend.loop_query_keyframes 20: the keyframe and the 19 before it; submaps of 10
//     keyframes start every 5, so the 4 newest finished ones reach into it). A match there is
//     partly the submap against itself, odometry and not a loop; the mapper refuses any such
//     loop a smaller value lets through.
//   search_window_m 6 / search_window_deg 15: the drift after a long detour that the coarse
//     search must absorb, and no more: every metre of window admits look-alike places of the
//     repetitive garage (aisle pitch 8.5-11.7 m). With the odometry of 2026-12 (3 % drift) the
//     window was 12 m; since imu_wheel learns its wheel scales (about 1 % drift, revisits after
//     250-400 m off by 1-4 m), 6 m raised spq's precision on configs/loop_1km.yaml from
//     0.878 / 0.871 / 0.850 to 0.989 / 0.962 / 0.873 (layouts 1-3, noise seed 1, replays of
//     one recording each) at higher recall (docs/loops.md, "On the 1 km drive").
//   coarse_resolution_m 0.1 / coarse_sigma_m 0.15: the likelihood grid's cell and the width of
//     its Gaussian, about one painted stripe (0.12-0.15 m).
//   min_coarse_score 0.3, min_score 0.7: measured, see the fields.
//   SPQ weights: lane (1) and parking-slot (2) lines are everywhere in a garage (0.1 each: many
//     together never qualify a place), zebra crossings (3) and arrows (4) are rare landmarks
//     (1.0: one qualifies a place at min_prescore 1), other paint (5: stop lines, text) is
//     between (0.5: with lines it still does not qualify alone).
#ifndef AVM_PLUGINS_LOOPS_CORE_LOOP_OPTIONS_H_
#define AVM_PLUGINS_LOOPS_CORE_LOOP_OPTIONS_H_

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace avm::loops {

constexpr double kDegree = M_PI / 180.0;

struct LoopOptions {
  // ---- candidate search ----
  // Finished submaps whose centre (mean of its points, in map) lies within this distance of
  // the keyframe's estimated position are candidates [m].
  double search_radius_m = 15.0;
  // The newest this many finished submaps are never candidates.
  int exclude_recent_submaps = 4;
  // Candidates matched per keyframe at most, nearest first.
  int max_candidates = 3;

  // ---- coarse correlative search (coarse_search.h) ----
  // Half-widths of the window around the guess T_submap_keyframe: ±x, ±y [m] and ±yaw [rad].
  double search_window_m = 6.0;
  double search_window_rad = 15.0 * kDegree;
  // Cell of the per-class likelihood grids [m] and σ of their Gaussian [m].
  double coarse_resolution_m = 0.1;
  double coarse_sigma_m = 0.15;
  // A candidate whose best coarse score (mean likelihood of the keyframe's points, in [0, 1])
  // stays below this is rejected without matching. At a true revisit the score is 0.5-0.9 by
  // overlap; a keyframe against a submap of another place scores below 0.3 unless the place
  // repeats (measured in coarse_search_test.cpp).
  double min_coarse_score = 0.3;
  // Ambiguity: a second coarse search, excluding translations within ambiguity_radius_m of the
  // best, rejects the candidate when it finds a pose scoring at least max_ambiguity × the best
  // — a repeated aisle or slot row correlates as well one pitch away, a revisited place does
  // not. 1 = off (only a tie elsewhere would reject). 0.9 raised spq's precision on
  // configs/loop_1km.yaml from 0.828 to 0.889 (seed 1) and from 0.809 to 0.901 (seed 2) at
  // about the same recall (docs/loops.md). The second pose counts even when it scores below
  // min_coarse_score: a first keyframe at a submap's edge barely clears that floor, and its
  // look-alike one pitch along the aisle scores just under it (over the ablation's nine
  // recordings, false loops 29 -> 17 once the second search stopped at the floor no more).
  double max_ambiguity = 0.9;
  double ambiguity_radius_m = 1.0;

  // ---- acceptance ----
  // The matcher's match score (avm_match_result::score) a converged, non-degenerate match must
  // reach to be a loop. Measured (loop_detector_test.cpp): true revisits 0.85-0.87 (5-15 %
  // outliers); keyframes of other places against the same submap 0.32-0.60; 0.7 lies between.
  // A repetitive aisle's false loops score like revisits (0.92): no threshold separates them.
  double min_score = 0.7;
  // The matcher's overlap (avm_match_result::overlap_points: submap points under the query's
  // footprint) a match must reach to be a loop; 0 = off (the default). A match resting on a few
  // metres of shared paint can score high at a wrong pose. On configs/loop_1km.yaml (layouts
  // 1-3, 20-keyframe queries) true matches had a median overlap of 4000 points, false ones
  // 1030; but 1500 also cut the first loops of each revisit, where the query enters the old
  // map: spq's precision 0.981 / 0.980 / 0.974 → 0.986 / 0.982 / 0.991, recall 0.452 / 0.473 /
  // 0.293 → 0.339 / 0.366 / 0.273, and layout 3's map ATE 0.257 → 0.681 m (docs/loops.md). A
  // knob for precision at the cost of recall, in points of the submaps' voxel grid (0.05 m).
  int min_overlap_points = 0;

  // ---- geometric consistency (off by default, as in the paper's ablation) ----
  // An accepted loop is kept only if the pose of the keyframe it implies agrees with the pose
  // the previous kept loop's correction implies (loop_detector.h gives the test) within these
  // tolerances, when that loop's keyframe is at most consistency_max_keyframe_gap ids back.
  bool consistency_check = false;
  double consistency_translation_m = 0.5;
  double consistency_rotation_rad = 1.5 * kDegree;
  int consistency_max_keyframe_gap = 20;

  // ---- semantic pre-qualification (spq; prescore.h) ----
  bool prequalify = false;
  // Rarity weight per class id; classes absent here (0 background, 255 ignore) weigh 0.
  std::array<double, 256> class_weights = default_class_weights();
  // A class counts as present with at least this many points. Measured on the tests'
  // keyframes (~2.4 k points, 5 % outliers of random classes): a class the place lacks gets at
  // most 25 spurious points, an arrow or a zebra crossing in view at least 288.
  int min_class_points = 60;
  // A keyframe or submap takes part when its pre-score is at least this.
  double min_prescore = 1.0;

  static std::array<double, 256> default_class_weights() {
    std::array<double, 256> w{};
    w[1] = 0.1;  // lane line
    w[2] = 0.1;  // parking-slot line
    w[3] = 1.0;  // zebra crossing
    w[4] = 1.0;  // arrow
    w[5] = 0.5;  // other paint
    return w;
  }
};

// Every problem with `options`, each naming its parameter; empty when valid.
std::vector<std::string> validate_loop_options(const LoopOptions& options);

}  // namespace avm::loops

#endif  // AVM_PLUGINS_LOOPS_CORE_LOOP_OPTIONS_H_
