// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/mapping/global_mapper.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "framework/mapping/mapper.h"
#include "synthetic_drive.h"

namespace avm::mapping {
namespace {

using testing::position_rmse;
using testing::rectangle_drive;

// Two laps of a 40 × 20 m rectangle, a keyframe a metre, 0.3 mrad of yaw drift per keyframe:
// the tracked trajectory is ~2 m off after a lap.
testing::SyntheticDrive two_laps() { return rectangle_drive(40, 20, 1.0, 3e-4, 2); }

struct Mapped {
  GlobalMapper global;
  int64_t submaps = 0;
};

// Drives the keyframes through a SubMapper into a GlobalMapper, optimizing after every frozen
// submap; with `loops`, every keyframe of the second lap also gets a true loop to submap 0..2
// when it revisits their ground (the first 25 keyframes of the lap).
void drive(const testing::SyntheticDrive& d, bool loops, GlobalMapper* global,
           const SubMapperOptions& submap = {}) {
  SubMapper submapper(submap);
  const size_t lap = d.truth.size() / 2;
  for (size_t i = 0; i < d.keyframes.size(); ++i) {
    global->add_keyframe(d.keyframes[i]);
    submapper.insert(d.keyframes[i]);
    if (i + 1 == d.keyframes.size()) submapper.finish();
    bool changed = false;
    for (FinishedSubmap& s : submapper.take_finished()) {
      global->add_submap(std::move(s));
      changed = true;
    }
    if (loops && i >= lap && i < lap + 20 && global->submaps().count(0) != 0) {
      LoopConstraint loop;
      loop.keyframe_id = static_cast<int64_t>(i);
      loop.submap_id = 0;
      // Submap 0's frame is keyframe 0's true pose (the origin).
      loop.T_submap_keyframe = d.truth[i];
      loop.information = information_of(Eigen::Vector3d(1e-4, 1e-4, 1e-6).asDiagonal());
      global->add_loop(loop);
      changed = true;
    }
    if (changed) global->optimize();
  }
}

// Measured when this test landed (the drive above, deterministic noise;
// build/release/tests/avm_mapping_test): position RMSE over 241 keyframes 1.037 m without
// loops, 0.358 m with the 20 true loops at the start of the second lap (the second lap drifts
// again after them). Bounds: loops at least halve the error, and 0.50 m (1.4x).
TEST(GlobalMapper, TrueLoopsRemoveTheDrift) {
  const testing::SyntheticDrive d = two_laps();
  GlobalMapper without({}), with({});
  drive(d, false, &without);
  drive(d, true, &with);
  const double e_without = position_rmse(d, [&](int64_t id) { return without.T_map_keyframe(id); });
  const double e_with = position_rmse(d, [&](int64_t id) { return with.T_map_keyframe(id); });
  std::printf("position RMSE: without loops %.3f m, with loops %.3f m (%zu keyframes)\n", e_without,
              e_with, d.truth.size());
  EXPECT_GT(e_without, 0.5);  // the drift is real
  EXPECT_LT(e_with, 0.5 * e_without);
  EXPECT_LT(e_with, 0.50);
  EXPECT_EQ(with.loops(), 20);
  // T_map_odom maps the newest keyframe's odom pose onto its optimized estimate.
  const int64_t last = static_cast<int64_t>(d.keyframes.size()) - 1;
  const Pose2d corrected = backend::compose(with.T_map_odom(), d.keyframes.back().T_odom_keyframe);
  EXPECT_NEAR(corrected.x, with.T_map_keyframe(last).x, 1e-9);
  EXPECT_NEAR(corrected.theta, with.T_map_keyframe(last).theta, 1e-9);
}

// Every tracking edge of the drive made degenerate along the keyframe's heading, as a match in
// an aisle of parallel lines: the matcher measures across and yaw, not along.
testing::SyntheticDrive degenerate_along_heading(testing::SyntheticDrive d) {
  for (MappingKeyframe& kf : d.keyframes) {
    if (!kf.tracking) continue;
    Eigen::Matrix3d& information = kf.tracking->information;
    information.row(0).setZero();
    information.col(0).setZero();
    information(0, 0) = 1e-4;
  }
  return d;
}

// Without kinematic constraints ("Add."), a tracking edge's unmeasured direction takes the
// prediction (tracking_information). Measured when this landed (two_laps with every tracking
// edge degenerate along the heading, 20 true loops; build/release/tests/avm_mapping_test
// --gtest_filter='*Degenerate*'): position RMSE 0.427 m with the kinematic data (0.358 m with
// full tracking edges) and 3.036 m with the keyframes' kinematic data removed, where the chain is
// free along every side and the loops pull its start. Bounds 0.60 m (1.4x) and 5x worse.
TEST(GlobalMapper, WithoutAddADegenerateTrackingEdgeTakesThePrediction) {
  const testing::SyntheticDrive d = degenerate_along_heading(two_laps());
  testing::SyntheticDrive bare = d;
  for (MappingKeyframe& kf : bare.keyframes) kf.kinematic.reset();
  GlobalMapperOptions o;
  o.kinematic_constraints = false;
  SubMapperOptions s;
  s.kinematic_constraints = false;
  GlobalMapper filled(o), free(o);
  drive(d, true, &filled, s);
  drive(bare, true, &free, s);
  const double e_filled = position_rmse(d, [&](int64_t id) { return filled.T_map_keyframe(id); });
  const double e_free = position_rmse(d, [&](int64_t id) { return free.T_map_keyframe(id); });
  std::printf("position RMSE without Add.: %.3f m with the prediction, %.3f m without\n", e_filled,
              e_free);
  EXPECT_LT(e_filled, 0.60);
  EXPECT_GT(e_free, 5.0 * e_filled);
}

// Without loops the graph has no cycle that disagrees, so optimization keeps the odometry:
// the first keyframe stays at the origin and map = odom.
TEST(GlobalMapper, WithoutLoopsMapEqualsOdom) {
  const testing::SyntheticDrive d = rectangle_drive(40, 20, 1.0, 3e-4);
  GlobalMapperOptions o;
  o.kinematic_constraints = false;
  SubMapperOptions s;
  s.kinematic_constraints = false;
  GlobalMapper global(o);
  drive(d, false, &global, s);
  EXPECT_NEAR(global.T_map_keyframe(0).x, 0.0, 1e-12);
  for (const int64_t id : {10, 50, 100}) {
    EXPECT_NEAR(global.T_map_keyframe(id).x, d.keyframes[static_cast<size_t>(id)].T_odom_keyframe.x,
                1e-3);
    EXPECT_NEAR(global.T_map_keyframe(id).y, d.keyframes[static_cast<size_t>(id)].T_odom_keyframe.y,
                1e-3);
  }
}

TEST(GlobalMapper, GlobalMapListsEveryNodeAndEdge) {
  const testing::SyntheticDrive d = rectangle_drive(40, 20, 1.0, 3e-4);
  GlobalMapper global({});
  drive(d, false, &global);
  const io::GlobalMap map = global.global_map({{1, "lane_line", 0.1}, {0, "background", 0.0}});
  EXPECT_EQ(map.classes.front().id, 0);  // sorted
  EXPECT_EQ(map.keyframes.size(), d.keyframes.size());
  EXPECT_EQ(map.submaps.size(), global.submaps().size());
  size_t tracking = 0, kinematic = 0, insertion = 0;
  for (const io::MapEdge& e : map.edges) {
    tracking += e.kind == io::MapEdgeKind::kTracking;
    kinematic += e.kind == io::MapEdgeKind::kKinematic;
    insertion += e.kind == io::MapEdgeKind::kInsertion;
    if (e.kind == io::MapEdgeKind::kInsertion) {
      EXPECT_EQ(e.from.kind, io::MapNodeKind::kSubmap);
      EXPECT_EQ(e.to.kind, io::MapNodeKind::kKeyframe);
    }
  }
  EXPECT_EQ(tracking, d.keyframes.size() - 1);
  EXPECT_EQ(kinematic, d.keyframes.size() - 1);
  size_t memberships = 0;
  for (const io::MapKeyframe& kf : map.keyframes) memberships += kf.submap_ids.size();
  EXPECT_EQ(insertion, memberships);
  // After the first half-submap every keyframe is in two submaps.
  EXPECT_EQ(map.keyframes[20].submap_ids.size(), 2U);
}

TEST(GlobalMapper, RejectsUnknownNodesAndOrder) {
  const testing::SyntheticDrive d = rectangle_drive(40, 20, 1.0, 0.0);
  GlobalMapper global({});
  global.add_keyframe(d.keyframes[0]);
  EXPECT_THROW(global.add_keyframe(d.keyframes[0]), std::invalid_argument);
  LoopConstraint loop;
  loop.keyframe_id = 0;
  loop.submap_id = 7;
  EXPECT_THROW(global.add_loop(loop), std::invalid_argument);
  FinishedSubmap s;
  s.id = 0;
  s.keyframe_ids = {0, 1};
  s.T_submap_keyframe = {{}, {}};
  s.insertion_information = {Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  EXPECT_THROW(global.add_submap(s), std::invalid_argument);  // keyframe 1 not added
  GlobalMapperOptions bad;
  bad.loop_loss.scale = 0.0;
  EXPECT_THROW(GlobalMapper{bad}, std::invalid_argument);
}

// The Mapper corrects tracked poses through the newest keyframe at or before their stamp.
TEST(Mapper, CorrectsTrackedPosesThroughTheirKeyframe) {
  const testing::SyntheticDrive d = rectangle_drive(40, 20, 1.0, 3e-4);
  Mapper mapper({});
  for (const MappingKeyframe& kf : d.keyframes) mapper.add_keyframe(kf);
  mapper.finish();
  mapper.finish();  // idempotent
  const MappingStats s = mapper.stats();
  EXPECT_EQ(s.keyframes, static_cast<int64_t>(d.keyframes.size()));
  // 121 keyframes: submaps 0–22 fill during the drive (22 holds 110–119), 23 (115–120)
  // freezes at the end; one optimization per frozen submap.
  EXPECT_EQ(s.submaps, 24);
  EXPECT_EQ(s.optimizations, 24);
  // A pose between keyframes 30 and 31 moves with keyframe 30.
  const MappingKeyframe& kf = d.keyframes[30];
  const Pose2d T_odom_base = backend::compose(kf.T_odom_keyframe, {0.4, 0.0, 0.0});
  const Pose2d corrected = mapper.corrected(kf.stamp_ns + 400'000'000, T_odom_base);
  const Pose2d expected = backend::compose(mapper.global().T_map_keyframe(30), {0.4, 0.0, 0.0});
  EXPECT_NEAR(corrected.x, expected.x, 1e-9);
  EXPECT_NEAR(corrected.y, expected.y, 1e-9);
  EXPECT_THROW(mapper.add_keyframe(d.keyframes.back()), std::invalid_argument);
}

// A loop detector behind the C table that knows the truth: for every keyframe of the second lap
// within 20 m of the origin it accepts a loop to submap 0 at the true pose, and it records the
// calls the Mapper makes. Loops through the Mapper must remove the drift as in the test above.
struct TruthDetector {
  const testing::SyntheticDrive* drive = nullptr;
  std::vector<int64_t> submaps_added;
  int update_calls = 0;
  size_t last_update_count = 0;
};

avm_loop_detector_table truth_table() {
  avm_loop_detector_table t{};
  t.struct_size = sizeof(t);
  t.api_minor = AVM_ABI_MINOR;
  t.add_submap = [](avm_instance* instance, int64_t id, const avm_point_cloud_view*,
                    const avm_pose*, avm_error*) {
    reinterpret_cast<TruthDetector*>(instance)->submaps_added.push_back(id);
    return AVM_OK;
  };
  t.update_poses = [](avm_instance* instance, const int64_t*, const avm_pose*, size_t count,
                      avm_error*) {
    auto* d = reinterpret_cast<TruthDetector*>(instance);
    ++d->update_calls;
    d->last_update_count = count;
    return AVM_OK;
  };
  t.detect = [](avm_instance* instance, int64_t keyframe_id, const avm_point_cloud_view*,
                const avm_pose*, avm_loop_candidate* out, size_t capacity, size_t* count,
                avm_error*) {
    const auto* d = reinterpret_cast<TruthDetector*>(instance);
    const size_t lap = d->drive->truth.size() / 2;
    const Pose2d& truth = d->drive->truth[static_cast<size_t>(keyframe_id)];
    *count = 0;
    if (static_cast<size_t>(keyframe_id) < lap || std::hypot(truth.x, truth.y) > 20.0 ||
        truth.y != 0.0) {
      return AVM_OK;
    }
    if (capacity < 1) {
      *count = 1;
      return AVM_ERROR_CAPACITY;
    }
    avm_loop_candidate c{};
    c.keyframe_id = keyframe_id;
    c.submap_id = 0;  // its frame is keyframe 0's true pose, the origin
    c.T_submap_keyframe.translation[0] = truth.x;
    c.T_submap_keyframe.translation[1] = truth.y;
    c.T_submap_keyframe.rotation_xyzw[2] = std::sin(truth.theta / 2);
    c.T_submap_keyframe.rotation_xyzw[3] = std::cos(truth.theta / 2);
    c.covariance.m[0] = c.covariance.m[7] = 1e-4;
    c.covariance.m[35] = 1e-6;
    c.accepted = 1;
    std::strcpy(c.reason, "accepted: truth");
    out[0] = c;
    *count = 1;
    return AVM_OK;
  };
  return t;
}

TEST(Mapper, AcceptedLoopsFromTheDetectorCloseTheLoop) {
  const testing::SyntheticDrive d = two_laps();
  TruthDetector state;
  state.drive = &d;
  const avm_loop_detector_table table = truth_table();
  sdk::LoopDetector detector(reinterpret_cast<avm_instance*>(&state), &table);
  Mapper with(MapperOptions{}, &detector);
  Mapper without(MapperOptions{});
  for (const MappingKeyframe& kf : d.keyframes) {
    with.add_keyframe(kf);
    without.add_keyframe(kf);
  }
  with.finish();
  without.finish();
  const auto rmse = [&](const Mapper& m) {
    return position_rmse(d, [&](int64_t id) { return m.global().T_map_keyframe(id); });
  };
  std::printf("through the Mapper: without loops %.3f m, with %lld loops %.3f m\n",
              rmse(without), static_cast<long long>(with.stats().loops), rmse(with));
  EXPECT_GT(with.stats().loops, 5);
  EXPECT_EQ(with.stats().loop_candidates, with.stats().loops);
  EXPECT_EQ(static_cast<int64_t>(with.loop_rows().size()), with.stats().loops);
  EXPECT_LT(rmse(with), 0.5 * rmse(without));
  // Every frozen submap went to the detector once, in order, and every optimization was
  // followed by the poses of all frozen submaps.
  ASSERT_EQ(static_cast<int64_t>(state.submaps_added.size()), with.stats().submaps);
  for (size_t i = 0; i < state.submaps_added.size(); ++i) {
    EXPECT_EQ(state.submaps_added[i], static_cast<int64_t>(i));
  }
  EXPECT_EQ(state.update_calls, with.stats().optimizations);
  EXPECT_EQ(state.last_update_count, state.submaps_added.size());
}

// A detector that accepts, for every keyframe, a loop to the newest frozen submap at the
// keyframe's tracked pose: with a query of 20 keyframes and submaps of 10 starting every 5, that
// submap always holds keyframes of the query, so the Mapper must refuse every one.
TEST(Mapper, RefusesALoopToASubmapHoldingKeyframesOfTheQuery) {
  const testing::SyntheticDrive d = two_laps();
  TruthDetector state;
  state.drive = &d;
  avm_loop_detector_table table = truth_table();
  table.detect = [](avm_instance* instance, int64_t keyframe_id, const avm_point_cloud_view*,
                    const avm_pose*, avm_loop_candidate* out, size_t capacity, size_t* count,
                    avm_error*) {
    const auto* seen = reinterpret_cast<TruthDetector*>(instance);
    *count = 0;
    if (seen->submaps_added.empty()) return AVM_OK;
    if (capacity < 1) {
      *count = 1;
      return AVM_ERROR_CAPACITY;
    }
    avm_loop_candidate c{};
    c.keyframe_id = keyframe_id;
    c.submap_id = seen->submaps_added.back();
    c.T_submap_keyframe.rotation_xyzw[3] = 1.0;
    c.covariance.m[0] = c.covariance.m[7] = c.covariance.m[35] = 1e-4;
    c.accepted = 1;
    std::strcpy(c.reason, "accepted: newest");
    out[0] = c;
    *count = 1;
    return AVM_OK;
  };
  sdk::LoopDetector detector(reinterpret_cast<avm_instance*>(&state), &table);
  MapperOptions options;
  options.loop_query_keyframes = 20;
  Mapper mapper(options, &detector);
  for (const MappingKeyframe& kf : d.keyframes) mapper.add_keyframe(kf);
  mapper.finish();
  ASSERT_GT(mapper.stats().loop_candidates, 50);
  EXPECT_EQ(mapper.stats().loops, 0);
  for (const auto& row : mapper.loop_rows()) {
    EXPECT_EQ(row.candidate.accepted, 0);
    EXPECT_THAT(std::string(row.candidate.reason),
                ::testing::MatchesRegex("rejected by the mapper: submap [0-9]+ holds keyframes "
                                        "of the query"));
  }
}

}  // namespace
}  // namespace avm::mapping
