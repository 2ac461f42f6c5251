// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// `avm-slam run` end to end with the runtime test plugins: the run directory, determinism
// across reruns and thread counts, initialization failures, configuration errors and the
// effective configuration's round trip.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "command_runner.h"

namespace avm::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kPlugins = std::string(AVM_TEST_PLUGIN_DIR) + "/runtime";

// A configuration running test_sensor_source into test_fusion_mode; `extra` is appended.
std::string write_config(const std::string& name, const std::string& source_params,
                         const std::string& mode, const std::string& extra = "") {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << "config_version: 1\n"
                      << "plugin_dirs: [" << kPlugins << "]\n"
                      << "rig: {file: " << AVM_SOURCE_DIR << "/configs/rigs/sim_garage.yaml}\n"
                      << "source: {plugin: test_sensor_source, params: {" << source_params << "}}\n"
                      << "fusion: {plugin: test_fusion_mode, params: {mode: " << mode << "}}\n"
                      << extra;
  return path;
}

std::string run_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + name;
  fs::remove_all(d);
  return d;
}

// Every file of a run directory but timing.json, by relative path.
std::map<std::string, std::string> deterministic_files(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel != "timing.json") files[rel] = slurp(e.path().string());
  }
  return files;
}

TEST(RunCommand, WritesTheRunDirectory) {
  const std::string config = write_config("run_basic.yaml", "duration_s: 5", "imu_wheel");
  const std::string dir = run_dir("run_basic");
  const CommandResult r = run_avm_slam("run --config " + config + " --run-dir " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"manifest.json", "config.yaml", "rig.yaml", "trajectory.tum",
                        "summary.json", "timing.json", "truth/trajectory.tum"}) {
    EXPECT_TRUE(fs::exists(fs::path(dir) / f)) << f;
  }
  const auto summary = nlohmann::json::parse(slurp(dir + "/summary.json"));
  EXPECT_EQ(summary["status"], "ok");
  EXPECT_EQ(summary["images"], 51);  // 5 s at 10 Hz, both ends
  EXPECT_EQ(summary["poses"], 51);
  EXPECT_EQ(summary["initialization"]["required"], "imu, wheels");
  EXPECT_THAT(r.out, HasSubstr("frames: 51 images, 51 poses (initialized at t=1.000000000 s)"));
  EXPECT_THAT(r.out, HasSubstr("accuracy: ATE (SE(2)-aligned) RMSE "));
  EXPECT_THAT(r.out, HasSubstr("avm-slam run: stages not run: stitching"));
}

// DESIGN.md §5: identical output files for the same input and config, whatever the thread
// count; only timing.json may differ.
TEST(RunCommand, OfflineRunsAreByteIdenticalAcrossRerunsAndThreadCounts) {
  const std::string config =
      write_config("run_determinism.yaml",
                   "duration_s: 8, duplicate_stamp_every: 7, camera_delay_s: 0.06", "imu_wheel");
  const std::string a = run_dir("run_det_a"), b = run_dir("run_det_b"), c = run_dir("run_det_c");
  ASSERT_EQ(run_avm_slam("run --config " + config + " --run-dir " + a).exit_code, 0);
  ASSERT_EQ(run_avm_slam("run --config " + config + " --run-dir " + b).exit_code, 0);
  ASSERT_EQ(run_avm_slam("run --config " + config + " --run-dir " + c + " --threads 2").exit_code,
            0);
  const auto files_a = deterministic_files(a);
  ASSERT_EQ(files_a.size(), 6u);
  EXPECT_EQ(files_a, deterministic_files(b));
  EXPECT_EQ(files_a, deterministic_files(c));
  const auto summary = nlohmann::json::parse(files_a.at("summary.json"));
  EXPECT_GT(summary["sensors"]["imu"]["dropped_not_increasing"].get<int>(), 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(c + "/timing.json"))["threads"], 2);
}

TEST(RunCommand, WheelOnlyRunsWithoutAnyImu) {
  const std::string config =
      write_config("run_wheel.yaml", "duration_s: 3, provide_imu: false", "wheel");
  const std::string dir = run_dir("run_wheel");
  const CommandResult r = run_avm_slam("run --config " + config + " --run-dir " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(dir + "/summary.json"));
  EXPECT_EQ(summary["initialization"]["required"], "wheels");
  EXPECT_FALSE(summary["sensors"].contains("imu"));
  EXPECT_EQ(summary["poses"], 31);
}

TEST(RunCommand, AMissingSensorFailsNamingItAndRecordsTheFailure) {
  const std::string config = write_config("run_missing.yaml", "provide_wheels: false", "imu_wheel",
                                          "init: {timeout_s: 2.0}\n");
  const std::string dir = run_dir("run_missing");
  const CommandResult r = run_avm_slam("run --config " + config + " --run-dir " + dir);
  EXPECT_EQ(r.exit_code, 1);
  const std::string message =
      "initialization failed: fusion mode 'test_fusion_mode' needs imu, wheels; no data from "
      "wheels by t=3.000000000 s (2.0 s of data time after the first image at t=1.000000000 s)";
  EXPECT_THAT(r.err, HasSubstr("avm-slam run: " + message));
  const auto summary = nlohmann::json::parse(slurp(dir + "/summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(summary["error"], message);
}

TEST(RunCommand, StrictMakesAnOutOfOrderSampleFatal) {
  const std::string config =
      write_config("run_strict.yaml", "duration_s: 3, duplicate_stamp_every: 7", "imu_wheel");
  const CommandResult r =
      run_avm_slam("run --config " + config + " --run-dir " + run_dir("run_strict") + " --strict");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr(": dropped sample at "));
  EXPECT_THAT(r.err, HasSubstr(": not after the previous "));
}

TEST(RunCommand, ConfigurationErrorsListEveryProblemAndExitTwo) {
  const std::string config =
      write_config("run_bad.yaml", "duration_s: -1, rate: 3", "sideways", "init: {timeout: 1}\n");
  const CommandResult r = run_avm_slam("run --config " + config);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, config +
                       ":4:59: source.params.duration_s: expected double in [0.001, 86400] [s], "
                       "got -1\n" +
                       config +
                       ":4:63: source.params.rate: unknown parameter \"rate\" of source "
                       "plugin \"test_sensor_source\"; known: t0_s, duration_s, speed_mps, "
                       "yaw_rate_rps, imu_rate_hz, wheel_rate_hz, camera_rate_hz, "
                       "camera_count, image_width, image_height, wheel_radius_m, track_m, "
                       "wheelbase_m, ticks_per_rev, provide_imu, provide_wheels, imu_start_s, "
                       "wheels_start_s, camera_delay_s, duplicate_stamp_every, bev, bev_width, "
                       "bev_height, truth_images, truth_rate_hz, camera_stagger_us, rig, truth_files\n" +
                       config +
                       ":5:51: fusion.params.mode: expected enum {wheel, imu, imu_wheel}, "
                       "got \"sideways\"\n" +
                       config +
                       ":6:8: init.timeout: unknown key \"timeout\"; did you mean "
                       "\"timeout_s\"?\n");
  const CommandResult bad_set = run_avm_slam("run --set init.timeout_s=abc");
  EXPECT_EQ(bad_set.exit_code, 2);
  EXPECT_THAT(bad_set.err, HasSubstr("--set init.timeout_s=abc: expected double"));
}

TEST(RunCommand, PrintedConfigurationReproducesItself) {
  const std::string config = write_config("run_print.yaml", "duration_s: 4", "wheel");
  const CommandResult first = run_avm_slam("run --config " + config + " --print-config");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string printed = ::testing::TempDir() + "run_printed.yaml";
  std::ofstream(printed) << first.out;
  const CommandResult second = run_avm_slam("run --config " + printed + " --print-config");
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(first.out, second.out);
  EXPECT_THAT(first.out, HasSubstr("duration_s: 4"));
}

}  // namespace
}  // namespace avm::testing
