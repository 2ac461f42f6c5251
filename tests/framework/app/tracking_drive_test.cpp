// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Tracking and mapping end to end (issues 7 and 9): `avm-slam run` on the ~150 m test drive
// (tests/data/sim/sim_tracking.yaml: flare removal, segmentation, imu_wheel refined by icp_line,
// submaps and the global graph) against the same fusion mode without a matcher; the one-line
// YAML swaps of fusion modes, matchers and back-end options, including a wheel-only run with no
// IMU stream at all; and byte-identical outputs whatever the thread count.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "command_runner.h"
#include "framework/eval/run_accuracy.h"
#include "framework/eval/run_loops.h"
#include "framework/io/map_file.h"

namespace avm::testing {
namespace {

using ::testing::HasSubstr;

const std::string kConfig = std::string(AVM_TEST_DATA_DIR) + "/sim/sim_tracking.yaml";
const std::string kPlugins = " --plugin-dir " + std::string(AVM_PLUGIN_OUTPUT_DIR);

struct DriveRun {
  std::string dir;
  CommandResult command;
  eval::RunAccuracy accuracy;
};

DriveRun run(const std::string& name, const std::string& sets) {
  const std::string dir = ::testing::TempDir() + "tracking_" + name;
  DriveRun r;
  r.dir = dir;
  r.command = run_avm_slam("run --config " + kConfig + kPlugins + " --threads 2 --run-dir " + dir +
                           " " + sets);
  if (r.command.exit_code == 0) r.accuracy = eval::evaluate_run_accuracy(dir);
  return r;
}

double rpe_10m(const eval::RunAccuracy& a) { return a.rpe.segments.at(0).translation_rmse_m; }

// Measured when this test landed (seed 7, the config above, 136.4 m of path;
// `build/release/tests/avm_tracking_drive_test`, 2 threads):
//   imu_wheel + icp_line: ATE 0.546 m, RPE/10 m 0.143 m, end-point drift 0.60 %;
//   imu_wheel alone:      ATE 1.607 m, RPE/10 m 0.305 m, end-point drift 1.38 %.
// Re-measured at 58e7a2f (after d6678a7 unified the keyframe and voxel cell keys): tracked ATE
// 0.628 m, RPE/10 m 0.158 m, drift 0.59 %; the bounds (1.27 x, 1.33 x of those) stand.
// Bounds: about 1.47 x the first tracked figures; tracking must also beat the prediction alone.
constexpr double kAteBound = 0.80;  // [m]
constexpr double kRpeBound = 0.21;  // [m]
TEST(TrackingDrive, MatchingBeatsThePredictionAlone) {
  const DriveRun tracked = run("icp_line", "");
  ASSERT_EQ(tracked.command.exit_code, 0) << tracked.command.err;
  const DriveRun predicted = run("prediction", "--set frontend.matcher.plugin=");
  ASSERT_EQ(predicted.command.exit_code, 0) << predicted.command.err;
  ASSERT_FALSE(tracked.accuracy.not_evaluated) << *tracked.accuracy.not_evaluated;
  ASSERT_FALSE(predicted.accuracy.not_evaluated) << *predicted.accuracy.not_evaluated;
  EXPECT_THAT(tracked.command.out, HasSubstr("matched by icp_line"));
  EXPECT_GT(tracked.accuracy.drift.path_length_m, 120.0);
  const auto& t = tracked.accuracy;
  const auto& p = predicted.accuracy;
  std::printf("tracked:   ATE %.3f m, RPE/10 m %.3f m, drift %.2f %% of %.1f m\n",
              t.ate_se2.translation_m.rmse, rpe_10m(t), t.drift.drift_percent,
              t.drift.path_length_m);
  std::printf("predicted: ATE %.3f m, RPE/10 m %.3f m, drift %.2f %% of %.1f m\n",
              p.ate_se2.translation_m.rmse, rpe_10m(p), p.drift.drift_percent,
              p.drift.path_length_m);
  EXPECT_LT(t.ate_se2.translation_m.rmse, kAteBound);
  EXPECT_LT(rpe_10m(t), kRpeBound);
  EXPECT_LT(t.ate_se2.translation_m.rmse, p.ate_se2.translation_m.rmse);
  EXPECT_LT(rpe_10m(t), rpe_10m(p));

  // timing.json times every frame of the front-end (scripts/frontend_benchmark.py reads it).
  std::ifstream timing_file(tracked.dir + "/timing.json");
  const nlohmann::json timing = nlohmann::json::parse(timing_file);
  const int64_t frames = timing["perception"]["frames"].get<int64_t>();
  EXPECT_GT(frames, 500);
  for (const nlohmann::json& stage :
       {timing["frontend"], timing["tracking"], timing["perception"]["segmentation"],
        timing["perception"]["flare_removal"], timing["perception"]["chain"]}) {
    EXPECT_EQ(stage["frames"].get<int64_t>(), frames) << stage;
    EXPECT_GT(stage["median_ms"].get<double>(), 0.0) << stage;
    EXPECT_LE(stage["median_ms"].get<double>(), stage["p90_ms"].get<double>()) << stage;
    EXPECT_LE(stage["p90_ms"].get<double>(), stage["max_ms"].get<double>()) << stage;
  }
  EXPECT_EQ(timing["perception"]["stitch"]["frames"], 0);  // BEV input
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Measured when the back-end landed (seed 7, the config above, no loop detector;
// `build/release/tests/avm_tracking_drive_test`): 155 keyframes in 31 submaps, trajectory_map.tum
// ATE 0.591 m (the tracked odom trajectory's: 0.628 m). Bound about 1.45x.
constexpr double kMapAteBound = 0.85;  // [m]
TEST(TrackingDrive, MapsTheDriveIntoSubmapsAndAMapFile) {
  const DriveRun r = run("mapping",
                         "--set backend.loop_detector.plugin=spq --set output.save_mapping_input=true"
                         " --set output.save_perception=true");
  ASSERT_EQ(r.command.exit_code, 0) << r.command.err;
  EXPECT_THAT(r.command.out, HasSubstr(" submaps, "));
  EXPECT_THAT(r.command.out, HasSubstr("\nloops: "));
  const nlohmann::json summary = nlohmann::json::parse(slurp(r.dir + "/summary.json"));
  const nlohmann::json& m = summary["mapping"];
  EXPECT_GT(m["submaps"].get<int64_t>(), 20);
  EXPECT_EQ(m["keyframes"], summary["tracking"]["keyframes"]);
  // One optimization per frozen submap and one per keyframe with accepted loops.
  EXPECT_GE(m["optimizations"].get<int64_t>(), m["submaps"].get<int64_t>());
  EXPECT_EQ(m["kinematic_constraints"], true);
  EXPECT_EQ(m["loop_detector"], true);
  // The loop report: one row per candidate spq tried, with its reason.
  const std::string loops = slurp(r.dir + "/loops.csv");
  EXPECT_THAT(loops, HasSubstr("keyframe,stamp,submap,accepted,distance_m,"));
  EXPECT_THAT(loops, HasSubstr("rejected: keyframe prescore"));
  EXPECT_GT(m["loop_candidates"].get<int64_t>(), 20);
  EXPECT_EQ(static_cast<int64_t>(std::count(loops.begin(), loops.end(), '\n')) - 2,
            m["loop_candidates"].get<int64_t>());
  const eval::RunAccuracy in_map = eval::evaluate_run_accuracy(r.dir, "trajectory_map.tum");
  ASSERT_FALSE(in_map.not_evaluated) << *in_map.not_evaluated;
  std::printf("map: ATE %.3f m over %zu poses\n", in_map.ate_se2.translation_m.rmse,
              in_map.ate_se2.matched);
  EXPECT_LT(in_map.ate_se2.translation_m.rmse, kMapAteBound);
  // The map file: loading gives the run's keyframes and submaps; saving again gives its bytes.
  const io::GlobalMap map = io::load_map(r.dir + "/map.avmmap");
  EXPECT_EQ(static_cast<int64_t>(map.keyframes.size()), m["keyframes"].get<int64_t>());
  EXPECT_EQ(static_cast<int64_t>(map.submaps.size()), m["submaps"].get<int64_t>());
  EXPECT_EQ(map.classes.size(), 6U);
  const std::vector<uint8_t> bytes = io::serialize_map(map);
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), slurp(r.dir + "/map.avmmap"));
  const std::string png = slurp(r.dir + "/map.png");
  ASSERT_GT(png.size(), 8U);
  EXPECT_EQ(png.substr(1, 3), "PNG");

  // Replaying the recorded back-end input gives the run's back-end outputs, byte for byte.
  const std::string replay = ::testing::TempDir() + "tracking_mapping_replay";
  const CommandResult map_command =
      run_avm_slam("map --from " + r.dir + kPlugins + " --run-dir " + replay);
  ASSERT_EQ(map_command.exit_code, 0) << map_command.err;
  EXPECT_THAT(map_command.out, HasSubstr("\nloops: "));
  for (const char* file : {"map.avmmap", "loops.csv", "trajectory_map.tum", "map.png"}) {
    EXPECT_EQ(slurp(replay + "/" + file), slurp(r.dir + "/" + file)) << file;
  }
  // Another detector, or none, is one --set: the recorded detector's parameters are dropped.
  const CommandResult ordinary = run_avm_slam("map --from " + r.dir + kPlugins + " --run-dir " +
                                              replay + " --set backend.loop_detector.plugin=ordinary");
  ASSERT_EQ(ordinary.exit_code, 0) << ordinary.err;
  EXPECT_THAT(ordinary.out, HasSubstr("\nloops: "));
  const CommandResult none = run_avm_slam("map --from " + r.dir + kPlugins + " --run-dir " +
                                          replay + " --set backend.loop_detector.plugin=");
  ASSERT_EQ(none.exit_code, 0) << none.err;
  EXPECT_THAT(none.out, ::testing::Not(HasSubstr("\nloops: ")));
  EXPECT_FALSE(std::filesystem::exists(replay + "/loops.csv"));
  // The perception cache replays the drive exactly without perceiving it again, and refuses a
  // source that differs from the recorded one or still streams images.
  const std::string cached = ::testing::TempDir() + "tracking_mapping_cached";
  const std::string from_cache = "run --config " + kConfig + kPlugins + " --threads 2" +
                                 " --set backend.loop_detector.plugin=spq" +
                                 " --set frontend.perception_cache=" + r.dir + "/perception.avmpc";
  const std::string no_images = " --set 'source.params.streams=[imu, wheels, ground_truth]'";
  const CommandResult replayed = run_avm_slam(from_cache + no_images + " --run-dir " + cached);
  ASSERT_EQ(replayed.exit_code, 0) << replayed.err;
  EXPECT_THAT(replayed.out, HasSubstr("frames replayed from " + r.dir + "/perception.avmpc"));
  for (const char* file : {"trajectory.tum", "tracking.csv", "keyframes.csv", "map.avmmap",
                           "loops.csv", "trajectory_map.tum"}) {
    EXPECT_EQ(slurp(cached + "/" + file), slurp(r.dir + "/" + file)) << file;
  }
  const CommandResult other_seed =
      run_avm_slam(from_cache + no_images + " --set source.params.seed=8 --run-dir " + cached);
  EXPECT_EQ(other_seed.exit_code, 1);  // found when the run starts: summary.json records it
  EXPECT_THAT(other_seed.err, HasSubstr("seed: the cache was recorded with seed=7, this run's "
                                        "source has seed=8"));
  const CommandResult with_images = run_avm_slam(from_cache + " --run-dir " + cached);
  EXPECT_EQ(with_images.exit_code, 1);
  EXPECT_THAT(with_images.err, HasSubstr("the source must stream no images"));

  // A replay needs a recorded run, and never overwrites its input.
  EXPECT_EQ(run_avm_slam("map --from " + replay + " --run-dir " + r.dir + "_x").exit_code, 1);
  EXPECT_EQ(run_avm_slam("map --from " + r.dir + " --run-dir " + r.dir).exit_code, 2);
  EXPECT_EQ(run_avm_slam("map --from " + ::testing::TempDir()).exit_code, 2);
}

// `avm-slam eval` on a finished run (framework/app/eval_command.h): from the run directory and
// the truth alone it gives the figures the run printed, writes eval.json and the three plots,
// takes the truth from anywhere with --truth, and refuses a missing truth or run naming it.
void expect_eval_reproduces_the_run(const std::string& dir, const eval::RunAccuracy& in_map,
                                    const eval::RunLoopEvaluation& loops) {
  const CommandResult e = run_avm_slam("eval --run " + dir);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_THAT(e.out, HasSubstr("trajectory (map): ATE (SE(2)-aligned) RMSE "));
  EXPECT_THAT(e.out, HasSubstr("\nmap (surveyed points, Table II): MAE "));
  EXPECT_THAT(e.out, HasSubstr("\nmap (dense, vs marking map): precision "));
  EXPECT_THAT(e.out, HasSubstr("\nframes per second (median): "));
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/eval/eval.json"));
  EXPECT_DOUBLE_EQ(j["trajectory"]["map"]["ate_se2"]["rmse_m"].get<double>(),
                   in_map.ate_se2.translation_m.rmse);
  EXPECT_DOUBLE_EQ(j["trajectory"]["map"]["drift"]["percent"].get<double>(),
                   in_map.drift.drift_percent);
  EXPECT_EQ(j["loops"]["accepted"].get<size_t>(), loops.truth.accepted);
  EXPECT_DOUBLE_EQ(j["loops"]["recall"].get<double>(), loops.truth.recall);
  EXPECT_GT(j["surveyed_points"]["points"].size(), 10U);
  EXPECT_GT(j["dense_map"]["overall"]["map_points"].get<size_t>(), 10000U);
  EXPECT_GT(j["stages"]["perception.segmentation"]["median_fps"].get<double>(), 0.0);
  for (const char* png : {"trajectory.png", "error_along_path.png", "map_over_truth.png"}) {
    const std::string bytes = slurp(dir + "/eval/" + png);
    ASSERT_GT(bytes.size(), 10000U) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
  }
  // The truth moved elsewhere: the same figures with --truth, a clear error without.
  const std::string truth = dir + "_truth";
  std::filesystem::remove_all(truth);
  std::filesystem::rename(dir + "/truth", truth);
  const CommandResult elsewhere =
      run_avm_slam("eval --run " + dir + " --truth " + truth + " --out " + dir + "/eval2 --no-plots");
  ASSERT_EQ(elsewhere.exit_code, 0) << elsewhere.err;
  nlohmann::json again = nlohmann::json::parse(slurp(dir + "/eval2/eval.json"));
  EXPECT_EQ(again["trajectory"], j["trajectory"]);
  EXPECT_EQ(again["dense_map"], j["dense_map"]);
  EXPECT_FALSE(std::filesystem::exists(dir + "/eval2/trajectory.png"));
  const CommandResult no_truth = run_avm_slam("eval --run " + dir);
  EXPECT_EQ(no_truth.exit_code, 2);
  EXPECT_THAT(no_truth.err, HasSubstr(dir + "/truth: no such truth directory"));
  std::filesystem::rename(truth, dir + "/truth");
  const CommandResult no_run = run_avm_slam("eval --run " + dir + "/eval");
  EXPECT_EQ(no_run.exit_code, 2);
  EXPECT_THAT(no_run.err, HasSubstr("not a run directory (no manifest.json)"));
}

// The ~300 m drive of the built-in default (configs/default.yaml: a garage loop with a revisit,
// spq loop closure) on the small rig, for time. Measured again when the loop query grew to 20
// keyframes (exclude_recent_submaps 4) and recall began to count only loops to submaps 50 m of
// path behind (seed 1, `build/release/tests/avm_tracking_drive_test
// --gtest_filter='*ThreeHundred*'`): 107 loops accepted, 101 true: precision 0.944, recall 0.867
// (39 of 45 revisiting keyframes); map ATE 0.351 m. Before (query 10): precision 0.905, recall
// 0.911 (some of it matches with submaps just behind), map ATE 0.352 m against 0.584 m tracked;
// when the test landed: precision 0.936, recall 0.857, map ATE 0.592 m against 3.184 m tracked.
// Bounds: ATE 1.35 x; precision and recall measured - 20 % of (1 - measured).
constexpr double kLoopDriveAteBound = 0.475;       // [m]
constexpr double kLoopDrivePrecisionBound = 0.933;
constexpr double kLoopDriveRecallBound = 0.840;
TEST(TrackingDrive, ThreeHundredMetreLoopDriveHoldsMapAccuracyAndLoopPrecision) {
  const std::string dir = ::testing::TempDir() + "loop_drive";
  const CommandResult r = run_avm_slam(
      "run" + kPlugins + " --threads 2 --run-dir " + dir +
      " --set source.params.rig=rigs/sim_garage_small.yaml"
      " --set 'source.params.streams=[bev, imu, wheels, ground_truth]'"
      " --set output.save_label_images_every=0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const eval::RunAccuracy in_map = eval::evaluate_run_accuracy(dir, "trajectory_map.tum");
  ASSERT_FALSE(in_map.not_evaluated) << *in_map.not_evaluated;
  const eval::RunLoopEvaluation loops = eval::evaluate_run_loops(dir);
  std::printf("300 m drive: map ATE %.3f m over %.1f m; %s\n", in_map.ate_se2.translation_m.rmse,
              in_map.drift.path_length_m, eval::to_string(loops).c_str());
  EXPECT_GT(in_map.drift.path_length_m, 250.0);
  EXPECT_LT(in_map.ate_se2.translation_m.rmse, kLoopDriveAteBound);
  EXPECT_GT(loops.truth.accepted, 20U);
  EXPECT_GT(loops.truth.precision, kLoopDrivePrecisionBound);
  EXPECT_GT(loops.truth.recall, kLoopDriveRecallBound);
  // Not a terminal: a progress line every 10 s of wall time, before the summary.
  EXPECT_THAT(r.out, HasSubstr("progress: "));
  EXPECT_THAT(r.out, HasSubstr(" frames/s, about "));
  EXPECT_THAT(r.out, HasSubstr("\naccuracy (dense map): precision "));
  expect_eval_reproduces_the_run(dir, in_map, loops);
  // The dense map against the marking map, measured when the metric landed (same run):
  // precision 0.209, recall 0.172, Chamfer 0.566 m. Bounds: Chamfer 1.33 x, precision and
  // recall measured - 20 % of (1 - measured).
  const nlohmann::json dense =
      nlohmann::json::parse(slurp(dir + "/eval/eval.json"))["dense_map"]["overall"];
  EXPECT_LT(dense["chamfer_m"].get<double>(), 0.75);
  EXPECT_GT(dense["precision"].get<double>(), 0.051);
  EXPECT_GT(dense["recall"].get<double>(), 0.006);
}

// Real-time mode (issue 9): the back-end runs on its own thread, so tracking only queues a
// keyframe. A 25 s stretch of the drive at twice real time, spq loop detection on: the map holds
// every keyframe, keyframes arrived while the back-end was still busy with earlier ones (the
// two ran at once), and the tracking thread's longest hand-over is a small fraction of the
// back-end's longest keyframe (measured: see the printout; the ratio bound is 0.1). Keyframes
// are taken at a 5 % new-cell difference instead of 50 %, so that they arrive faster than the
// back-end's slower steps (a finished submap) take: with the default, after the coarse loop
// search got faster, only 0–1 of 61 keyframes arrived while the back-end was busy.
TEST(TrackingDrive, RealTimeTrackingNeverWaitsOnTheBackEnd) {
  const DriveRun r = run("realtime", "--set source.params.max_duration_s=25 "
                                     "--set runtime.mode=realtime --set runtime.realtime_rate=2 "
                                     "--set backend.loop_detector.plugin=spq "
                                     "--set frontend.keyframe.min_difference=0.05");
  ASSERT_EQ(r.command.exit_code, 0) << r.command.err;
  const nlohmann::json summary = nlohmann::json::parse(slurp(r.dir + "/summary.json"));
  const nlohmann::json& m = summary["mapping"];
  EXPECT_EQ(m["asynchronous"], true);
  EXPECT_EQ(m["keyframes"], summary["tracking"]["keyframes"]);
  EXPECT_GT(m["arrived_while_busy"].get<int64_t>(), 0);
  const io::GlobalMap map = io::load_map(r.dir + "/map.avmmap");
  EXPECT_EQ(static_cast<int64_t>(map.keyframes.size()), m["keyframes"].get<int64_t>());
  const nlohmann::json timing = nlohmann::json::parse(slurp(r.dir + "/timing.json"));
  const nlohmann::json& t = timing["mapping"];
  const double enqueue_max = t["enqueue"]["max_ms"].get<double>();
  const double backend_max = t["max_ms"].get<double>();
  std::printf("real time: %lld keyframes, %lld arrived while busy, queue max %lld; enqueue max "
              "%.3f ms, back-end max %.3f ms per keyframe\n",
              static_cast<long long>(m["keyframes"].get<int64_t>()),
              static_cast<long long>(m["arrived_while_busy"].get<int64_t>()),
              static_cast<long long>(m["max_queue"].get<int64_t>()), enqueue_max, backend_max);
  EXPECT_LT(enqueue_max, 0.1 * backend_max);
}

TEST(TrackingDrive, BackEndOptionsSwapInOneLine) {
  const std::string short_drive = "--set source.params.max_duration_s=12 ";
  const DriveRun off = run("backend_off", short_drive + "--set backend.enabled=false");
  ASSERT_EQ(off.command.exit_code, 0) << off.command.err;
  EXPECT_FALSE(std::filesystem::exists(off.dir + "/map.avmmap"));
  EXPECT_THAT(off.command.out, HasSubstr("submaps (backend.enabled: false)"));
  const DriveRun no_kinematic =
      run("no_kinematic", short_drive + "--set backend.kinematic_constraints=false");
  ASSERT_EQ(no_kinematic.command.exit_code, 0) << no_kinematic.command.err;
  const nlohmann::json summary = nlohmann::json::parse(slurp(no_kinematic.dir + "/summary.json"));
  EXPECT_EQ(summary["mapping"]["kinematic_constraints"], false);
  const DriveRun se3 = run("se3", short_drive + "--set backend.pose_graph.mode=se3");
  EXPECT_NE(se3.command.exit_code, 0);
  EXPECT_THAT(se3.command.err, HasSubstr("backend.pose_graph.mode: se3"));
  // ordinary instead of spq: one line.
  const DriveRun ordinary =
      run("ordinary", short_drive + "--set backend.loop_detector.plugin=ordinary");
  ASSERT_EQ(ordinary.command.exit_code, 0) << ordinary.command.err;
  EXPECT_TRUE(std::filesystem::exists(ordinary.dir + "/loops.csv"));
  // The SPQ weights have one home, the class table; a loop detector needs a matcher.
  const DriveRun weights = run("weights", short_drive +
                                              "--set backend.loop_detector.plugin=spq "
                                              "--set 'backend.loop_detector.params.class_weights="
                                              "[[1, 0.5]]'");
  EXPECT_NE(weights.command.exit_code, 0);
  EXPECT_THAT(weights.command.err, HasSubstr("set classes[].spq_weight instead"));
  const DriveRun no_matcher = run("no_matcher", short_drive +
                                                    "--set backend.loop_detector.plugin=spq "
                                                    "--set frontend.matcher.plugin=");
  EXPECT_NE(no_matcher.command.exit_code, 0);
  EXPECT_THAT(no_matcher.command.err, HasSubstr("matches through the matcher plugin"));
}

// DESIGN.md §5 with the real plugins, tracking and mapping: every output file but timing.json
// is the same whatever the thread count.
TEST(TrackingDrive, OutputsAreIdenticalAcrossThreadCounts) {
  const std::string dir_1 = ::testing::TempDir() + "determinism_1";
  const std::string dir_2 = ::testing::TempDir() + "determinism_2";
  const std::string sets = " --set source.params.max_duration_s=20";
  ASSERT_EQ(
      run_avm_slam("run --config " + kConfig + kPlugins + " --threads 1 --run-dir " + dir_1 + sets)
          .exit_code,
      0);
  ASSERT_EQ(
      run_avm_slam("run --config " + kConfig + kPlugins + " --threads 2 --run-dir " + dir_2 + sets)
          .exit_code,
      0);
  int compared = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir_1)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = std::filesystem::relative(e.path(), dir_1).string();
    if (rel == "timing.json") continue;
    EXPECT_EQ(slurp(e.path().string()), slurp(dir_2 + "/" + rel)) << rel;
    ++compared;
  }
  EXPECT_GE(compared, 10);
}

TEST(TrackingDrive, FusionModesAndMatchersSwapInOneLine) {
  const std::string short_drive = "--set source.params.max_duration_s=12 ";
  const DriveRun point = run("icp_point", short_drive + "--set frontend.matcher.plugin=icp_point");
  ASSERT_EQ(point.command.exit_code, 0) << point.command.err;
  EXPECT_THAT(point.command.out, HasSubstr("matched by icp_point"));
  // Wheels only, and the IMU stream absent from the source: the mode needs only the wheels.
  const DriveRun wheel =
      run("wheel", short_drive +
                       "--set fusion.plugin=wheel "
                       "--set 'source.params.streams=[bev, wheels, ground_truth]'");
  ASSERT_EQ(wheel.command.exit_code, 0) << wheel.command.err;
  EXPECT_THAT(wheel.command.out, HasSubstr("needs wheels)"));
  EXPECT_THAT(wheel.command.out, HasSubstr("matched by icp_line"));
  EXPECT_THAT(wheel.command.out, ::testing::Not(HasSubstr("imu:")));
  // The IMU alone: initialized from gravity at the standstill the drive starts with.
  const DriveRun imu = run("imu", short_drive + "--set fusion.plugin=imu");
  ASSERT_EQ(imu.command.exit_code, 0) << imu.command.err;
  EXPECT_THAT(imu.command.out, HasSubstr("matched by icp_line"));
}

// Every shipped configuration validates against the built plugins (`--print-config` runs the
// full check), so a renamed key or plugin cannot leave one behind. Loop detectors come with the
// back-end: a configuration naming one is only allowed to fail on that.
TEST(TrackingDrive, EveryShippedConfigurationValidates) {
  int checked = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(AVM_SOURCE_DIR) + "/configs")) {
    if (entry.path().extension() != ".yaml") continue;
    const CommandResult r =
        run_avm_slam("run --config " + entry.path().string() + kPlugins + " --print-config");
    if (r.exit_code != 0 && r.err.find("unknown loop_detector plugin") != std::string::npos) {
      continue;
    }
    EXPECT_EQ(r.exit_code, 0) << entry.path() << ": " << r.err;
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

}  // namespace
}  // namespace avm::testing
