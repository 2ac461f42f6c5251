// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// `avm-slam simulate` end to end with test_sensor_source: the dataset folder, byte-identical
// output for any thread count, --max-frames, the disk-space refusal, the output-folder rules,
// and the `dataset` source plugin reading the result back through `avm-slam run`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "command_runner.h"

namespace avm::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kConfig = std::string(AVM_TEST_DATA_DIR) + "/config/simulate_small.yaml";
const std::string kPlugins = " --plugin-dir " + std::string(AVM_TEST_PLUGIN_DIR) + "/runtime";

std::string out_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "avm_simulate_" + name;
  fs::remove_all(d);
  return d;
}

CommandResult simulate(const std::string& out, const std::string& extra = "") {
  return run_avm_slam("simulate --config " + kConfig + kPlugins + " --out " + out + " " + extra);
}

std::map<std::string, std::string> files_of(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) {
      files[fs::relative(e.path(), dir).string()] = slurp(e.path().string());
    }
  }
  return files;
}

size_t rows(const std::string& file) {
  std::istringstream in(slurp(file));
  size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    n += line.empty() || line[0] == '#' ? 0 : 1;
  }
  return n;
}

TEST(SimulateCommand, WritesTheDatasetAndItsPreview) {
  const std::string dir = out_dir("basic");
  const CommandResult r = simulate(dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("estimate: about "));
  EXPECT_THAT(r.out, HasSubstr("11 frames; 201 imu, 51 wheels, 11 cameras, 11 bev, "
                               "51 ground_truth, 11 truth_images;"));
  const std::string yaml = slurp(dir + "/dataset.yaml");
  EXPECT_THAT(yaml, HasSubstr("generator: \"avm-slam simulate "));
  EXPECT_THAT(yaml, HasSubstr("seed: 5\n"));
  EXPECT_THAT(yaml, HasSubstr("cameras: [\"cam0\", \"cam1\", \"cam2\", \"cam3\"]\n"));
  EXPECT_EQ(rows(dir + "/cameras.csv"), 1u + 11u);
  EXPECT_EQ(rows(dir + "/truth/trajectory.tum"), 51u);
  EXPECT_EQ(rows(dir + "/truth/image_poses.tum"), 11u);
  EXPECT_TRUE(fs::exists(dir + "/truth/vector_map.json"));
  EXPECT_TRUE(fs::exists(dir + "/truth/extra/revisits.csv"));
  // Camera k exposes k × 250 µs after the trigger.
  EXPECT_THAT(slurp(dir + "/cameras.csv"),
              HasSubstr("\n1000000000,1000000000,1000250000,1000500000,1000750000\n"));
  const std::string preview = slurp(dir + "/preview.png");
  ASSERT_GT(preview.size(), 8u);
  EXPECT_EQ(preview.substr(1, 3), "PNG");
  EXPECT_FALSE(fs::exists(dir + "/dataset.incomplete"));
}

// Same seed and config → byte-identical output for any thread count (no wall-clock values).
TEST(SimulateCommand, OutputIsByteIdenticalForAnyThreadCount) {
  const std::string a = out_dir("threads_1"), b = out_dir("threads_3");
  ASSERT_EQ(simulate(a, "--name same").exit_code, 0);
  ASSERT_EQ(simulate(b, "--name same --threads 3").exit_code, 0);
  const auto files = files_of(a);
  EXPECT_EQ(files.size(), 11u * (4 + 1 + 3) + 12u);
  EXPECT_EQ(files, files_of(b));
}

TEST(SimulateCommand, MaxFramesCutsEveryStreamAtTheLastFrame) {
  const std::string dir = out_dir("max_frames");
  const CommandResult r = simulate(dir, "--max-frames 4 --preview-frame 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(rows(dir + "/cameras.csv"), 1u + 4u);
  EXPECT_EQ(rows(dir + "/imu.csv"), 1u + 61u);  // 1.000 .. 1.300 s at 200 Hz
  EXPECT_THAT(slurp(dir + "/dataset.yaml"), HasSubstr("end_ns: 1300000000\n"));
  EXPECT_TRUE(fs::exists(dir + "/preview.png"));
}

TEST(SimulateCommand, RefusesWhenTheEstimateExceedsTheFreeDisk) {
  const std::string dir = out_dir("too_big");
  // A day at 100 Hz of eight 64×64 cameras and a 256×256 BEV: petabytes.
  const CommandResult r =
      simulate(dir,
               "--set source.params.duration_s=86400 --set source.params.camera_rate_hz=100 "
               "--set source.params.camera_count=8 --set source.params.image_width=64 "
               "--set source.params.image_height=64 --set source.params.bev_width=256 "
               "--set source.params.bev_height=256");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_THAT(r.err, HasSubstr("avm-slam simulate: the dataset would need about "));
  EXPECT_THAT(r.err, HasSubstr("(8640001 frames) but only "));
  EXPECT_THAT(r.err, HasSubstr("write fewer frames with --max-frames N"));
  EXPECT_FALSE(fs::exists(dir));
}

TEST(SimulateCommand, NeverWritesIntoAFolderOfOtherFiles) {
  const std::string dir = out_dir("occupied");
  fs::create_directories(dir);
  std::ofstream(dir + "/thesis.tex") << "mine";
  const CommandResult r = simulate(dir, "--force");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("refusing to write a dataset into " + dir +
                               ": it holds files that are not an avm-slam dataset"));
  EXPECT_EQ(slurp(dir + "/thesis.tex"), "mine");
}

TEST(SimulateCommand, ReplacesAPreviousDatasetOnlyWithForce) {
  const std::string dir = out_dir("previous");
  ASSERT_EQ(simulate(dir, "--name first").exit_code, 0);
  const CommandResult again = simulate(dir);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.err, HasSubstr(dir + " holds a previous dataset 'first' (format_version 1); "
                                         "pass --force to replace it"));
  ASSERT_EQ(simulate(dir, "--force --max-frames 2").exit_code, 0);
  EXPECT_EQ(rows(dir + "/bev.csv"), 1u + 2u);
}

TEST(SimulateCommand, NeedsASourceAndExplainsTheLayoutInHelp) {
  const CommandResult none =
      run_avm_slam("simulate --config " + std::string(AVM_TEST_DATA_DIR) +
                   "/config/no_source.yaml" + kPlugins + " --out " + out_dir("no_source"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_THAT(none.err, HasSubstr("source.plugin is empty"));
  const CommandResult help = run_avm_slam("simulate --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("docs/dataset.md"));
  EXPECT_THAT(help.out, HasSubstr("--max-frames"));
}

// The dataset plugin reads the folder back: a run on it sees the same frames and the same
// ground truth as a run on the source itself.
TEST(SimulateCommand, TheDatasetPluginReadsItBackForARun) {
  const std::string dir = out_dir("read_back");
  // Without BEV frames: the pipeline predicts a pose per image frame, and a camera set and a
  // BEV frame at one stamp would give two poses at that stamp.
  ASSERT_EQ(simulate(dir, "--set source.params.bev=false").exit_code, 0);
  const std::string run_dir = out_dir("read_back_run");
  const std::string config = ::testing::TempDir() + "avm_simulate_read_back.yaml";
  std::ofstream(config) << "config_version: 1\n"
                        << "source: {plugin: dataset, params: {path: " << dir << "}}\n"
                        << "fusion: {plugin: test_fusion_mode, params: {mode: imu_wheel}}\n";
  const CommandResult r = run_avm_slam("run --config " + config + kPlugins + " --plugin-dir " +
                                       AVM_PLUGIN_OUTPUT_DIR + " --run-dir " + run_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("frames: 11 images, 11 poses"));
  EXPECT_EQ(rows(run_dir + "/truth/trajectory.tum"), 51u);
}

}  // namespace
}  // namespace avm::testing
