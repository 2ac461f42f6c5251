// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The loop detector core (plugins/loops/core/loop_detector.h) with the real `icp_line` matcher
// (loop_matcher.h), on synthetic revisits (loop_scene.h): a true revisit with 3 m / 4° of drift
// is found and refined; in a repetitive aisle `ordinary` accepts a false loop and `spq` rejects
// the keyframe by its pre-score; a distinctive place qualifies under `spq`; update_poses,
// exclude_recent_submaps, max_candidates, the consistency check, the pre-score and the errors.
// Measured values and seeds are in each test's comment; command (Release):
//   build/loops/tests/loops_test --gtest_filter='LoopDetector*:Prescore*'
#include "plugins/loops/core/loop_detector.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "plugins/loops/core/prescore.h"
#include "tests/plugins/loops/core/loop_matcher.h"
#include "tests/plugins/loops/core/loop_scene.h"

namespace avm::loops {
namespace {

using matchers::compose;
using matchers::planar_of;
using matchers::to_avm_pose;
using testing::pose_error;
using testing::view;

LoopOptions ordinary_options() { return LoopOptions{}; }
LoopOptions spq_options() {
  LoopOptions o;
  o.prequalify = true;
  return o;
}

// The drift of the tests' estimates: 3.0 m and 4° (world = map for the submaps).
Pose2 drifted(const Pose2& truth, double dx = 2.43, double dy = 1.76, double dyaw = 4.0 * kDegree) {
  return {truth.x + dx, truth.y + dy, truth.yaw + dyaw};
}

Pose2 planar(const avm_pose& pose) {
  Pose2 p;
  EXPECT_TRUE(planar_of(pose, &p));
  return p;
}

std::string reason(const avm_loop_candidate& c) { return c.reason; }

class LoopDetectorTest : public ::testing::Test {
 protected:
  LoopDetector make(const LoopOptions& options) {
    LoopDetector d(options, "loop detector 'test'");
    d.set_matcher(testing::matcher_of(matcher_));
    return d;
  }
  // A submap of `scene` built from `start`, added at its true pose.
  testing::SyntheticSubmap add(LoopDetector* d, int64_t id,
                               const std::vector<testing::Stroke>& scene, const Pose2& start,
                               uint64_t seed) {
    testing::SyntheticSubmap s = testing::submap_along(scene, start, seed);
    d->add_submap(id, view(s.points), to_avm_pose(s.T_world_submap, 0.0));
    return s;
  }
  // Later submaps far away, as many as the default exclude_recent_submaps, so that the ones
  // before leave the newest.
  void add_far(LoopDetector* d, int64_t first_id, const testing::SyntheticSubmap& like) {
    for (int64_t k = 0; k < LoopOptions{}.exclude_recent_submaps; ++k) {
      d->add_submap(first_id + k, view(like.points),
                    to_avm_pose({1000.0 * static_cast<double>(k + 1), 500.0, 0.0}, 0.0));
    }
  }

  plugin::PluginInstance matcher_ = testing::icp_line_instance();
};

// Seeds 1..5: the distinctive aisle's submap from (-6, 0, 0) (id 1), a keyframe at
// (-1, 0.3 m, 0.05 rad) whose estimate has drifted by (2.43, 1.76) m and 4°.
// Measured (ordinary, defaults): one row each, accepted; refined errors 0.0013-0.0044 m /
// 0.003-0.017° (the brief asks < 5 cm / 0.5°; the bounds are 1.5x the worst); match scores
// 0.853-0.865; coarse scores 0.924-0.932; distance 3.30-3.36 m.
TEST_F(LoopDetectorTest, FindsATrueRevisitWithThreeMetresAndFourDegreesOfDrift) {
  const auto scene = testing::distinctive_aisle();
  double worst_t = 0.0, worst_r = 0.0, worst_score = 1.0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    LoopDetector d = make(ordinary_options());
    const auto submap = add(&d, 1, scene, {-6.0, 0.0, 0.0}, seed);
    add_far(&d, 2, submap);
    const Pose2 T_world_kf{-1.0, 0.3, 0.05};
    const auto keyframe = testing::keyframe_points(scene, T_world_kf, seed + 7);
    const auto rows = d.detect(40, view(keyframe), to_avm_pose(drifted(T_world_kf), 0.0));
    ASSERT_EQ(rows.size(), 1u) << "seed " << seed;
    const avm_loop_candidate& c = rows[0];
    EXPECT_EQ(c.keyframe_id, 40);
    EXPECT_EQ(c.submap_id, 1);
    ASSERT_EQ(c.accepted, 1) << c.reason;
    EXPECT_EQ(reason(c).rfind("accepted: score ", 0), 0u) << c.reason;
    EXPECT_NE(reason(c).find(">= 0.700"), std::string::npos) << c.reason;
    const Pose2 truth = compose(submap.T_world_submap.inverse(), T_world_kf);
    const auto e = pose_error(planar(c.T_submap_keyframe), truth);
    worst_t = std::max(worst_t, e.translation_m);
    worst_r = std::max(worst_r, e.yaw_rad);
    worst_score = std::min(worst_score, c.score);
    EXPECT_GT(c.coarse_score, 0.9);
    EXPECT_EQ(c.keyframe_prescore, -1.0);  // ordinary computes none
    EXPECT_EQ(c.submap_prescore, -1.0);
    const Eigen::Vector2d centre = submap.T_world_submap.apply([&] {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (const avm_point& p : submap.points) {
        sum += Eigen::Vector2d(p.x, p.y);
      }
      return Eigen::Vector2d(sum / static_cast<double>(submap.points.size()));
    }());
    EXPECT_NEAR(c.distance_m, (centre - drifted(T_world_kf).translation()).norm(), 1e-6);
    EXPECT_GT(c.covariance.m[0], 0.0);
    EXPECT_GT(c.covariance.m[35], 0.0);
  }
  EXPECT_LT(worst_t, 0.0066);
  EXPECT_LT(worst_r, 0.026 * kDegree);
  EXPECT_GT(worst_score, 0.824);  // 0.853 - 20 % of (1 - 0.853)
}

// The repetitive aisle (lane lines and slots every 2.5 m, nothing else), its submap from
// (-6, 0, 0), a keyframe back at the submap's start (-6, 0.3 m, 0) with the same 3.0 m / 4°
// drift; seeds 1..5. The keyframe's true view reaches the submap's thinly covered end, while an
// alignment one or two slot pitches along puts it where all ten frames overlap: the coarse
// search locks onto that wrong pitch, the matcher refines it and scores it like a revisit.
// Measured: `ordinary` accepts a loop in 5/5, off by 2.50-5.00 m (one or two pitches), match
// scores 0.916-0.921; `spq` gives one row per keyframe (submap_id -1): lane 0.1 + slot 0.1 =
// prescore 0.200 < 1.000 (the 5 % outliers give 11-18 spurious points of each other class,
// below min_class_points 60). With the ambiguity test on (its default), `ordinary` rejects the
// same candidate: the coarse score one pitch from the best is 0.929-0.932 of 0.930-0.933.
TEST_F(LoopDetectorTest, RepetitiveAisleOrdinaryAcceptsAFalseLoopSpqRejectsTheKeyframe) {
  const auto scene = testing::repetitive_aisle();
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const Pose2 T_world_kf{-6.0, 0.3, 0.0};
    const auto keyframe = testing::keyframe_points(scene, T_world_kf, seed + 7);
    const avm_pose estimate = to_avm_pose(drifted(T_world_kf), 0.0);

    // Without the ambiguity test (the paper's sim. AVP-SLAM): a false loop.
    LoopOptions no_ambiguity = ordinary_options();
    no_ambiguity.max_ambiguity = 1.0;
    LoopDetector ordinary = make(no_ambiguity);
    const auto submap = add(&ordinary, 1, scene, {-6.0, 0.0, 0.0}, seed);
    add_far(&ordinary, 2, submap);
    const auto rows = ordinary.detect(40, view(keyframe), estimate);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].accepted, 1) << "seed " << seed << ": " << rows[0].reason;
    const Pose2 truth = compose(submap.T_world_submap.inverse(), T_world_kf);
    const auto e = pose_error(planar(rows[0].T_submap_keyframe), truth);
    EXPECT_GT(e.translation_m, 2.0) << "seed " << seed << ": a false loop, off by slot pitches";
    const double pitches = e.translation_m / testing::kSlotPitch;
    EXPECT_NEAR(pitches, std::round(pitches), 0.05) << "seed " << seed;
    EXPECT_GT(rows[0].score, 0.7);
    // With it (the default max_ambiguity 0.9): the aisle correlates as well a pitch away.
    LoopDetector careful = make(ordinary_options());
    add(&careful, 1, scene, {-6.0, 0.0, 0.0}, seed);
    add_far(&careful, 2, submap);
    const auto careful_rows = careful.detect(40, view(keyframe), estimate);
    ASSERT_EQ(careful_rows.size(), 1u);
    EXPECT_EQ(careful_rows[0].accepted, 0);
    EXPECT_THAT(reason(careful_rows[0]), ::testing::StartsWith("rejected: ambiguous: "));

    LoopDetector spq = make(spq_options());
    add(&spq, 1, scene, {-6.0, 0.0, 0.0}, seed);
    add_far(&spq, 2, submap);
    const auto spq_rows = spq.detect(40, view(keyframe), estimate);
    ASSERT_EQ(spq_rows.size(), 1u);
    const avm_loop_candidate& c = spq_rows[0];
    EXPECT_EQ(c.keyframe_id, 40);
    EXPECT_EQ(c.submap_id, -1);
    EXPECT_EQ(c.accepted, 0);
    EXPECT_NEAR(c.keyframe_prescore, 0.2, 1e-12);
    EXPECT_EQ(reason(c), "rejected: keyframe prescore 0.200 < 1.000");
    EXPECT_EQ(c.score, -1.0);
    EXPECT_EQ(c.coarse_score, -1.0);
    EXPECT_EQ(c.distance_m, -1.0);
    EXPECT_EQ(c.submap_prescore, -1.0);
  }
}

// The ambiguity test compares the second peak with max_ambiguity × the best, whatever
// min_coarse_score is: a candidate whose best coarse score barely clears min_coarse_score
// (the first keyframe to see a submap's edge, on the 1 km drive) is as ambiguous as any other.
// The repetitive aisle of the test above, `ordinary`, min_coarse_score just below the best
// coarse score, so that the second peak (0.998 of the best) lies under it. Before the fix the
// second search stopped at min_coarse_score and the false loop was accepted in 5 of 5 seeds.
TEST_F(LoopDetectorTest, AmbiguityDoesNotStopAtMinCoarseScore) {
  const auto scene = testing::repetitive_aisle();
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const Pose2 T_world_kf{-6.0, 0.3, 0.0};
    const auto keyframe = testing::keyframe_points(scene, T_world_kf, seed + 7);
    const avm_pose estimate = to_avm_pose(drifted(T_world_kf), 0.0);
    LoopDetector first = make(ordinary_options());
    const auto submap = add(&first, 1, scene, {-6.0, 0.0, 0.0}, seed);
    add_far(&first, 2, submap);
    const auto rows = first.detect(40, view(keyframe), estimate);
    ASSERT_EQ(rows.size(), 1u);
    ASSERT_GT(rows[0].coarse_score, 0.5) << rows[0].reason;

    LoopOptions o = ordinary_options();
    o.min_coarse_score = rows[0].coarse_score - 1e-4;
    LoopDetector d = make(o);
    add(&d, 1, scene, {-6.0, 0.0, 0.0}, seed);
    add_far(&d, 2, submap);
    const auto edge_rows = d.detect(40, view(keyframe), estimate);
    ASSERT_EQ(edge_rows.size(), 1u);
    EXPECT_EQ(edge_rows[0].accepted, 0) << "seed " << seed;
    EXPECT_THAT(reason(edge_rows[0]), ::testing::StartsWith("rejected: ambiguous: "))
        << "seed " << seed;
    double second = 0.0, apart = 0.0, best = 0.0;
    ASSERT_EQ(
        std::sscanf(edge_rows[0].reason, "rejected: ambiguous: %lf at %lf m from the best %lf",
                    &second, &apart, &best),
        3)
        << edge_rows[0].reason;
    EXPECT_LT(second, o.min_coarse_score) << "seed " << seed << ": the peak under the floor";
    EXPECT_GE(second, 0.9 * best);
  }
}

// The distinctive aisle at the submap's middle (x = -1) and at its start (x = -6, where the
// repetitive aisle misleads `ordinary`), seeds 1..3, `spq` with defaults: the arrows and the
// zebra crossing qualify keyframe and submap, and the true pose wins at both.
// Measured: keyframe and submap prescores 2.200 (lane 0.1, slot 0.1, zebra 1, arrow 1; the
// stop line is out of view), all accepted; errors at most 0.0049 m / 0.018°; scores
// 0.853-0.871.
TEST_F(LoopDetectorTest, DistinctivePlaceQualifiesUnderSpqAndIsAccepted) {
  const auto scene = testing::distinctive_aisle();
  double worst_t = 0.0, worst_r = 0.0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    for (const double x : {-1.0, -6.0}) {
      LoopDetector d = make(spq_options());
      const auto submap = add(&d, 1, scene, {-6.0, 0.0, 0.0}, seed);
      add_far(&d, 2, submap);
      const Pose2 T_world_kf{x, 0.3, 0.05};
      const auto keyframe = testing::keyframe_points(scene, T_world_kf, seed + 7);
      const auto rows = d.detect(40, view(keyframe), to_avm_pose(drifted(T_world_kf), 0.0));
      ASSERT_EQ(rows.size(), 1u);
      const avm_loop_candidate& c = rows[0];
      EXPECT_EQ(c.accepted, 1) << "seed " << seed << " x " << x << ": " << c.reason;
      EXPECT_NEAR(c.keyframe_prescore, 2.2, 1e-9);
      EXPECT_NEAR(c.submap_prescore, 2.2, 1e-9);
      EXPECT_GT(c.score, 0.824);
      const auto e = pose_error(planar(c.T_submap_keyframe),
                                compose(submap.T_world_submap.inverse(), T_world_kf));
      worst_t = std::max(worst_t, e.translation_m);
      worst_r = std::max(worst_r, e.yaw_rad);
    }
  }
  EXPECT_LT(worst_t, 0.0074);
  EXPECT_LT(worst_r, 0.027 * kDegree);
}

// The match score at defaults, the distinctive aisle's submap from (-6, 0, 0); keyframes at
// x = -3.7 + 1.3 k (k = 1..5, seed k), estimates drifted 3.0 m / 4°:
//   other places: the corridor scene (three long lines) and another garage (lanes at ±3.6 m,
//     slots every 2.7 m). Measured scores 0.492-0.597 and 0.319-0.375 (one of those not
//     converged): all rejected;
//   revisits with 5 % and 15 % outliers. Measured 0.850-0.861 and 0.847-0.862: accepted.
TEST_F(LoopDetectorTest, MinScoreSeparatesOtherPlacesFromRevisits) {
  const auto scene = testing::distinctive_aisle();
  const auto submap = testing::submap_along(scene, {-6.0, 0.0, 0.0}, 1);
  std::vector<testing::Stroke> other_garage;
  for (const double side : {-1.0, 1.0}) {
    other_garage.push_back({1, {-40.0, 3.6 * side}, {40.0, 3.6 * side}, 0.15});
    for (double x = -40.0; x <= 40.0; x += 2.7) {
      other_garage.push_back({2, {x, 3.9 * side}, {x, 8.9 * side}, 0.12});
    }
  }
  const std::vector<testing::Stroke> corridor = matchers::testing::corridor_scene();
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const Pose2 T_world_kf{-3.7 + 1.3 * static_cast<double>(seed), 0.3, 0.05};
    const std::vector<std::vector<avm_point>> others{
        testing::keyframe_points(corridor, T_world_kf, seed),
        testing::keyframe_points(other_garage, T_world_kf, seed)};
    const std::vector<std::vector<avm_point>> revisits{
        testing::keyframe_points(scene, T_world_kf, seed),
        testing::keyframe_points(scene, T_world_kf, seed, 0.15)};
    for (int k = 0; k < 4; ++k) {
      LoopDetector d = make(ordinary_options());
      d.add_submap(1, view(submap.points), to_avm_pose(submap.T_world_submap, 0.0));
      add_far(&d, 2, submap);
      const auto& keyframe = k < 2 ? others[static_cast<size_t>(k)] : revisits[k - 2u];
      const auto rows = d.detect(40, view(keyframe), to_avm_pose(drifted(T_world_kf), 0.0));
      ASSERT_EQ(rows.size(), 1u);
      if (k < 2) {
        EXPECT_EQ(rows[0].accepted, 0) << "seed " << seed << " other place " << k;
        EXPECT_LT(rows[0].score, 0.7) << rows[0].reason;
      } else {
        EXPECT_EQ(rows[0].accepted, 1) << "seed " << seed << ": " << rows[0].reason;
      }
    }
  }
}

// The revisit of FindsATrueRevisit...: the overlap gate sits between the degeneracy test and
// the score, reports the match's overlap (avm_match_result::overlap_points) and the limit, and
// 0 (the default) turns it off. Measured (seeds 1..3): overlap 20 548-20 582 submap points (the
// synthetic submap is not voxel-filtered), accepted at 1500.
TEST_F(LoopDetectorTest, MinOverlapPointsGatesTheMatch) {
  const auto scene = testing::distinctive_aisle();
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const Pose2 T_world_kf{-1.0, 0.3, 0.05};
    const auto keyframe = testing::keyframe_points(scene, T_world_kf, seed + 7);
    for (const int min_overlap : {0, 1500, 1000000}) {
      LoopOptions o = ordinary_options();
      o.min_overlap_points = min_overlap;
      LoopDetector d = make(o);
      const auto submap = add(&d, 1, scene, {-6.0, 0.0, 0.0}, seed);
      add_far(&d, 2, submap);
      const auto rows = d.detect(40, view(keyframe), to_avm_pose(drifted(T_world_kf), 0.0));
      ASSERT_EQ(rows.size(), 1u);
      std::printf("seed %llu, min_overlap_points %d: %s\n", static_cast<unsigned long long>(seed),
                  min_overlap, rows[0].reason);
      if (min_overlap < 1000000) {
        EXPECT_EQ(rows[0].accepted, 1) << "seed " << seed << ": " << rows[0].reason;
        continue;
      }
      EXPECT_EQ(rows[0].accepted, 0);
      EXPECT_GT(rows[0].score, 0.7);  // the match itself is good
      int overlap = -1;
      ASSERT_EQ(std::sscanf(rows[0].reason, "rejected: overlap %d < 1000000 points", &overlap), 1)
          << rows[0].reason;
      EXPECT_GE(overlap, 1500);
    }
  }
}

// A qualified keyframe against an unqualified submap (the repetitive aisle's): one row, the
// submap's prescore and why, no matching, and it does not use up max_candidates.
TEST_F(LoopDetectorTest, SpqReportsAnUnqualifiedSubmapWithoutMatchingIt) {
  LoopOptions o = spq_options();
  o.max_candidates = 1;
  LoopDetector d = make(o);
  const auto plain = add(&d, 1, testing::repetitive_aisle(), {-6.0, 0.0, 0.0}, 1);
  const auto rich = add(&d, 2, testing::distinctive_aisle(), {-6.0, -1.0, 0.0}, 1);
  add_far(&d, 3, plain);
  const Pose2 T_world_kf{-1.0, 0.3, 0.05};
  const auto keyframe = testing::keyframe_points(testing::distinctive_aisle(), T_world_kf, 8);
  const auto rows = d.detect(40, view(keyframe), to_avm_pose(drifted(T_world_kf), 0.0));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].submap_id, 1);  // nearer (submap 2 lies 1 m further off), not qualified
  EXPECT_EQ(reason(rows[0]), "rejected: submap prescore 0.200 < 1.000");
  EXPECT_EQ(rows[0].score, -1.0);
  EXPECT_EQ(rows[0].coarse_score, -1.0);
  EXPECT_GT(rows[0].distance_m, 0.0);
  EXPECT_EQ(rows[1].submap_id, 2);  // still matched: max_candidates counts matched submaps
  EXPECT_EQ(rows[1].accepted, 1) << rows[1].reason;
  EXPECT_LE(rows[0].distance_m, rows[1].distance_m);
}

// Submap 1 near the keyframe, 2 and 3 far: moved 30 m away by update_poses it is no longer
// tried; moved back, it is tried (and accepted) again.
TEST_F(LoopDetectorTest, UpdatePosesMovesTheCandidateSet) {
  const auto scene = testing::distinctive_aisle();
  LoopDetector d = make(ordinary_options());
  const auto submap = add(&d, 1, scene, {-6.0, 0.0, 0.0}, 1);
  add_far(&d, 2, submap);
  const Pose2 T_world_kf{-1.0, 0.3, 0.05};
  const auto keyframe = testing::keyframe_points(scene, T_world_kf, 8);
  const avm_pose estimate = to_avm_pose(drifted(T_world_kf), 0.0);
  ASSERT_EQ(d.detect(40, view(keyframe), estimate).size(), 1u);

  const std::vector<int64_t> ids{1};
  const std::vector<avm_pose> away{to_avm_pose({24.0, 18.0, 0.0}, 0.0)};
  d.update_poses(ids.data(), away.data(), 1);
  EXPECT_TRUE(d.detect(41, view(keyframe), estimate).empty());

  const std::vector<avm_pose> back{to_avm_pose(submap.T_world_submap, 0.0)};
  d.update_poses(ids.data(), back.data(), 1);
  const auto rows = d.detect(42, view(keyframe), estimate);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].accepted, 1) << rows[0].reason;
}

// exclude_recent_submaps (default 4): submap 1 is among the newest four and not tried until four
// more follow it. With 0 it is tried at once.
TEST_F(LoopDetectorTest, ExcludesTheNewestSubmaps) {
  const auto scene = testing::distinctive_aisle();
  const Pose2 T_world_kf{-1.0, 0.3, 0.05};
  const auto keyframe = testing::keyframe_points(scene, T_world_kf, 8);
  const avm_pose estimate = to_avm_pose(drifted(T_world_kf), 0.0);
  LoopDetector d = make(ordinary_options());
  const auto submap = add(&d, 1, scene, {-6.0, 0.0, 0.0}, 1);
  const int excluded = LoopOptions{}.exclude_recent_submaps;
  ASSERT_EQ(excluded, 4);
  for (int k = 0; k < excluded; ++k) {
    EXPECT_TRUE(d.detect(40 + k, view(keyframe), estimate).empty()) << k << " more";
    d.add_submap(2 + k, view(submap.points), to_avm_pose({500.0 * (k + 1), 0.0, 0.0}, 0.0));
  }
  EXPECT_EQ(d.detect(40 + excluded, view(keyframe), estimate).size(), 1u);

  LoopOptions o = ordinary_options();
  o.exclude_recent_submaps = 0;
  LoopDetector all = make(o);
  all.add_submap(1, view(submap.points), to_avm_pose(submap.T_world_submap, 0.0));
  EXPECT_EQ(all.detect(40, view(keyframe), estimate).size(), 1u);
}

// Four copies of the submap at growing distance (and one beyond search_radius_m): at most
// max_candidates (3) rows, nearest first; each accepted once, then "already accepted" for the
// same keyframe id.
TEST_F(LoopDetectorTest, MatchesTheNearestMaxCandidatesOncePerKeyframe) {
  const auto scene = testing::distinctive_aisle();
  LoopDetector d = make(ordinary_options());
  const auto submap = testing::submap_along(scene, {-6.0, 0.0, 0.0}, 1);
  for (int64_t id = 1; id <= 5; ++id) {
    // Shifted along y by 0, 0.05, ... m: all see the keyframe; id 5 is 16 m off, beyond
    // search_radius_m (15).
    const double dy = id == 5 ? 16.0 : 0.05 * static_cast<double>(id - 1);
    d.add_submap(id, view(submap.points), to_avm_pose({-6.0, -dy, 0.0}, 0.0));
  }
  add_far(&d, 6, submap);
  const Pose2 T_world_kf{-1.0, 0.3, 0.05};
  const auto keyframe = testing::keyframe_points(scene, T_world_kf, 8);
  const avm_pose estimate = to_avm_pose(drifted(T_world_kf), 0.0);
  const auto rows = d.detect(40, view(keyframe), estimate);
  ASSERT_EQ(rows.size(), 3u);
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].submap_id, static_cast<int64_t>(i + 1));
    EXPECT_EQ(rows[i].accepted, 1) << rows[i].reason;
    if (i > 0) {
      EXPECT_LT(rows[i - 1].distance_m, rows[i].distance_m);
    }
  }
  const auto again = d.detect(40, view(keyframe), estimate);
  ASSERT_EQ(again.size(), 4u);  // 1-3 already accepted (not counted), then 4 is matched
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(reason(again[i]), "rejected: already accepted");
    EXPECT_EQ(again[i].accepted, 0);
  }
  EXPECT_EQ(again[3].submap_id, 4);
  EXPECT_EQ(again[3].accepted, 1) << again[3].reason;
}

// The consistency check on the long aisle (arrows and zebra near x = 0, slots only beyond):
// submap A from (-6, 0, 0), submap B from (34, 0, 0), two far ones after.
//   keyframe 100 at (-1, 0.3, 0.05), drifted 3.0 m / 4°: the first loop, kept (correction C);
//   the optimizer then moves the newest submaps by C (update_poses), so keyframe 101's estimate
//   carries almost no drift: its loop to A agrees with C carried through that update, kept;
//   keyframe 102 at B's start, drifted like 100 was: the slots mislead it by a pitch (as in
//   the repetitive test), so it disagrees with the kept loops by metres: rejected.
// Without the check (ordinary defaults) 102's false loop is accepted.
TEST_F(LoopDetectorTest, ConsistencyCheckRejectsALoopThatContradictsTheLastKeptOne) {
  const auto scene = testing::long_aisle();
  const auto keyframe_a = testing::keyframe_points(scene, {-1.0, 0.3, 0.05}, 8);
  const auto keyframe_a2 = testing::keyframe_points(scene, {0.0, 0.3, 0.05}, 9);
  const auto keyframe_b = testing::keyframe_points(scene, {34.0, 0.3, 0.0}, 10);
  for (const bool check : {true, false}) {
    LoopOptions o = ordinary_options();
    o.consistency_check = check;
    o.max_ambiguity = 1.0;  // the false loop below is a repeated pitch: the check alone judges it
    LoopDetector d = make(o);
    const auto a = add(&d, 1, scene, {-6.0, 0.0, 0.0}, 1);
    add(&d, 2, scene, {34.0, 0.0, 0.0}, 2);
    add_far(&d, 3, a);

    const auto first =
        d.detect(100, view(keyframe_a), to_avm_pose(drifted({-1.0, 0.3, 0.05}), 0.0));
    ASSERT_EQ(first.size(), 1u);
    ASSERT_EQ(first[0].accepted, 1) << first[0].reason;
    // C = T_loop · T_map_k⁻¹, applied by the optimizer to the newest submaps.
    const Pose2 C = compose(compose(a.T_world_submap, planar(first[0].T_submap_keyframe)),
                            drifted({-1.0, 0.3, 0.05}).inverse());
    std::vector<int64_t> ids;  // add_far's submaps, at its poses
    std::vector<avm_pose> moved;
    for (int64_t k = 0; k < LoopOptions{}.exclude_recent_submaps; ++k) {
      ids.push_back(3 + k);
      moved.push_back(
          to_avm_pose(compose(C, Pose2{1000.0 * static_cast<double>(k + 1), 500.0, 0.0}), 0.0));
    }
    d.update_poses(ids.data(), moved.data(), ids.size());

    const Pose2 estimate_a2 = compose(C, drifted({0.0, 0.3, 0.05}, 2.45, 1.78));
    const auto second = d.detect(101, view(keyframe_a2), to_avm_pose(estimate_a2, 0.0));
    ASSERT_EQ(second.size(), 1u);
    EXPECT_EQ(second[0].accepted, 1) << second[0].reason;

    const auto third = d.detect(102, view(keyframe_b), to_avm_pose(drifted({34.0, 0.3, 0.0}), 0.0));
    ASSERT_EQ(third.size(), 1u);
    EXPECT_EQ(third[0].submap_id, 2);
    const auto e = pose_error(planar(third[0].T_submap_keyframe),
                              compose(Pose2{34.0, 0.0, 0.0}.inverse(), Pose2{34.0, 0.3, 0.0}));
    EXPECT_GT(e.translation_m, 2.0) << "the slots must mislead the match for this test";
    if (check) {
      EXPECT_EQ(third[0].accepted, 0);
      EXPECT_EQ(reason(third[0]).rfind("rejected: inconsistent with loop 101->1 (", 0), 0u)
          << third[0].reason;
    } else {
      EXPECT_EQ(third[0].accepted, 1) << third[0].reason;
    }
  }
}

TEST(Prescore, SumsTheWeightsOfTheClassesPresent) {
  const LoopOptions o = spq_options();
  ClassCounts n{};
  EXPECT_EQ(prescore(n, o.class_weights, o.min_class_points), 0.0);
  n[1] = 5000;
  n[2] = 9000;
  EXPECT_NEAR(prescore(n, o.class_weights, o.min_class_points), 0.2, 1e-12);  // lines only
  n[4] = 59;  // below min_class_points: absent
  EXPECT_NEAR(prescore(n, o.class_weights, o.min_class_points), 0.2, 1e-12);
  n[4] = 60;
  EXPECT_NEAR(prescore(n, o.class_weights, o.min_class_points), 1.2, 1e-12);
  n[3] = 60;
  n[5] = 60;
  EXPECT_NEAR(prescore(n, o.class_weights, o.min_class_points), 2.7, 1e-12);
  n[0] = n[255] = 100000;  // background and ignore never count
  n[7] = 100;              // a class without a weight adds 0
  EXPECT_NEAR(prescore(n, o.class_weights, o.min_class_points), 2.7, 1e-12);
  const std::vector<avm_point> points =
      testing::keyframe_points(testing::distinctive_aisle(), {-1.0, 0.3, 0.05}, 8);
  const ClassCounts counted = count_classes(points.data(), points.size());
  int64_t total = 0;
  for (const int64_t c : counted) {
    total += c;
  }
  EXPECT_EQ(total, static_cast<int64_t>(points.size()));
}

// Class counts of keyframes (5 % outliers, seeds 1..20) that set min_class_points' default:
// measured, the spurious points of a class the place lacks: at most 25; the arrows and the
// zebra in view: at least 288. 60 is 2.4x the noise and about a fifth of a marking in view.
TEST(Prescore, MinClassPointsSeparatesNoiseFromAMarking) {
  int64_t worst_noise = 0;
  int64_t weakest_marking = 1 << 30;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const auto rep = testing::keyframe_points(testing::repetitive_aisle(), {-1.0, 0.3, 0.0}, seed);
    const ClassCounts n = count_classes(rep.data(), rep.size());
    worst_noise = std::max({worst_noise, n[3], n[4], n[5]});
    const auto rich =
        testing::keyframe_points(testing::distinctive_aisle(), {-1.0, 0.3, 0.05}, seed);
    const ClassCounts m = count_classes(rich.data(), rich.size());
    weakest_marking = std::min({weakest_marking, m[3], m[4]});
  }
  const LoopOptions o;
  EXPECT_LT(worst_noise * 2, o.min_class_points);
  EXPECT_GT(weakest_marking, 3 * o.min_class_points);
}

TEST_F(LoopDetectorTest, CallsBeforeSetMatcherAndBadInputAreErrorsNamingThem) {
  const auto error_of = [](auto&& body) -> std::string {
    try {
      body();
    } catch (const sdk::Error& e) {
      EXPECT_EQ(e.status(), AVM_ERROR_INVALID_ARGUMENT) << e.what();
      return e.what();
    }
    return "no error";
  };
  const std::vector<avm_point> points =
      testing::keyframe_points(testing::distinctive_aisle(), {-1.0, 0.3, 0.05}, 8);
  const avm_pose identity = to_avm_pose({}, 0.0);
  LoopDetector fresh(ordinary_options(), "loop detector 'ordinary'");
  EXPECT_EQ(error_of([&] { fresh.detect(1, view(points), identity); }),
            "loop detector 'ordinary': detect before set_matcher (the kernel hands the detector "
            "its matcher first)");
  EXPECT_NE(error_of([&] {
              fresh.add_submap(1, view(points), identity);
            }).find("add_submap before set_matcher"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              fresh.update_poses(nullptr, nullptr, 0);
            }).find("update_poses before set_matcher"),
            std::string::npos);

  LoopDetector d = make(ordinary_options());
  EXPECT_NE(error_of([&] { d.set_matcher(testing::matcher_of(matcher_)); }).find("called twice"),
            std::string::npos);
  d.add_submap(5, view(points), identity);
  EXPECT_EQ(error_of([&] { d.add_submap(5, view(points), identity); }),
            "loop detector 'test': add_submap: submap 5: ids must be ascending, the last one "
            "added is 5");
  std::vector<avm_point> bad = points;
  bad[3].y = std::nanf("");
  EXPECT_EQ(error_of([&] { d.add_submap(6, view(bad), identity); }),
            "loop detector 'test': add_submap: submap 6: point 3 is not finite");
  EXPECT_EQ(error_of([&] { d.detect(7, view(bad), identity); }),
            "loop detector 'test': detect keyframe 7: point 3 is not finite");
  avm_pose not_unit = identity;
  not_unit.rotation_xyzw[3] = 0.5;
  EXPECT_NE(error_of([&] { d.detect(7, view(points), not_unit); }).find("T_map_keyframe"),
            std::string::npos);
  EXPECT_NE(error_of([&] { d.add_submap(8, view(points), not_unit); }).find("T_map_submap"),
            std::string::npos);
  const std::vector<int64_t> unknown{5, 9};
  const std::vector<avm_pose> poses{identity, identity};
  EXPECT_EQ(error_of([&] { d.update_poses(unknown.data(), poses.data(), 2); }),
            "loop detector 'test': update_poses: submap 9: unknown (never added)");
  const std::vector<int64_t> twice{5, 5};
  EXPECT_EQ(error_of([&] { d.update_poses(twice.data(), poses.data(), 2); }),
            "loop detector 'test': update_poses: submap 5: given twice");
}

TEST(LoopOptions, InvalidValuesNameTheirParameter) {
  LoopOptions o;
  o.search_radius_m = 0.0;
  o.max_candidates = 0;
  o.search_window_m = 200.0;
  o.min_score = 1.5;
  o.min_overlap_points = -1;
  o.consistency_rotation_rad = -1.0;
  o.prequalify = true;
  o.class_weights.fill(0.0);
  o.class_weights[4] = 0.5;
  std::string all;
  for (const std::string& p : validate_loop_options(o)) {
    all += p + "\n";
  }
  EXPECT_EQ(all,
            "parameter 'search_radius_m': expected > 0, got 0\n"
            "parameter 'max_candidates': expected >= 1, got 0\n"
            "parameter 'search_window_m': expected at most 1000 cells of coarse_resolution_m "
            "(0.1 m), got 200\n"
            "parameter 'min_overlap_points': expected >= 0, got -1\n"
            "parameter 'min_score': expected in [0, 1], got 1.5\n"
            "parameter 'consistency_rotation_deg': expected > 0, got -57.2958\n"
            "parameter 'class_weights': the weights sum to 0.5 < min_prescore 1, so nothing "
            "could ever qualify\n");
  EXPECT_THROW(LoopDetector(o, "x"), sdk::Error);
  EXPECT_TRUE(validate_loop_options(LoopOptions{}).empty());
}

}  // namespace
}  // namespace avm::loops
