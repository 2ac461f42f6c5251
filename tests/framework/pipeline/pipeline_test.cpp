// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/io/tum_trajectory.h"
#include "framework/runtime/sensor_event.h"

namespace avm::pipeline {
namespace {

namespace fs = std::filesystem;

const plugin::PluginRegistry& registry() {
  static const plugin::PluginRegistry r = [] {
    plugin::DiscoveryOptions o;
    o.plugin_dirs = {std::string(AVM_TEST_PLUGIN_DIR) + "/runtime",
                     std::string(AVM_TEST_PLUGIN_DIR) + "/good"};
    o.use_environment = o.use_executable_dir = o.use_install_prefix = false;
    o.probe_in_child = false;
    return plugin::PluginRegistry::discover(o);
  }();
  return r;
}

PipelineOptions options(const std::string& mode, sdk::ParamSet source_params = {}) {
  PipelineOptions o;
  o.source.plugin = "test_sensor_source";
  o.source.params = std::move(source_params);
  o.fusion.plugin = "test_fusion_mode";
  o.fusion.params.set("mode", sdk::ParamValue::Enum(mode));
  o.stages_not_run = {"stitching (no plugin configured)"};
  return o;
}

io::RunDirectory fresh_run(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / name;
  fs::remove_all(p);
  return io::RunDirectory::create(p);
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Pipeline, PredictsAPoseAtEveryImageAndRecordsTheTruthApart) {
  const io::RunDirectory run = fresh_run("pipeline_basic");
  const RunReport r = run_pipeline(
      registry(),
      options("imu_wheel", sdk::ParamSet().set("duration_s", sdk::ParamValue::Double(4))), run);
  EXPECT_EQ(r.images, 41);
  EXPECT_EQ(r.poses, 41);
  EXPECT_EQ(r.truth_poses, 41);
  ASSERT_TRUE(r.initialized_at_ns.has_value());
  EXPECT_EQ(*r.initialized_at_ns, 1'000'000'000);
  const auto estimate = io::read_tum_trajectory(run.path() / "trajectory.tum");
  const auto truth = io::read_tum_trajectory(run.path() / "truth/trajectory.tum");
  ASSERT_EQ(estimate.size(), truth.size());
  // Dead reckoning on noise-free synthetic sensors: sub-millimetre over 8 m
  // (measured 0.23 mm at the end, tests/framework/runtime/offline_executor_test.cpp).
  EXPECT_LT((estimate.back().p_ref_body - truth.back().p_ref_body).norm(), 2e-3);
  EXPECT_EQ(r.timing["threads"], 1);
  EXPECT_EQ(r.timing["mode"], "offline");
}

TEST(Pipeline, ImagesBeforeInitializationGetNoPose) {
  const io::RunDirectory run = fresh_run("pipeline_late_wheels");
  const RunReport r =
      run_pipeline(registry(),
                   options("imu_wheel", sdk::ParamSet()
                                            .set("duration_s", sdk::ParamValue::Double(4))
                                            .set("wheels_start_s", sdk::ParamValue::Double(2))),
                   run);
  ASSERT_TRUE(r.initialized_at_ns.has_value());
  EXPECT_EQ(*r.initialized_at_ns, 3'000'000'000);  // first wheel sample: t0 + 2 s
  EXPECT_EQ(r.images, 41);
  EXPECT_EQ(r.poses, 21);  // images at 3.0 ... 5.0 s
  const auto estimate = io::read_tum_trajectory(run.path() / "trajectory.tum");
  EXPECT_EQ(estimate.front().stamp_ns, 3'000'000'000);
}

TEST(Pipeline, OutputDoesNotDependOnTheThreadBudget) {
  const io::RunDirectory one = fresh_run("pipeline_threads_1");
  const io::RunDirectory two = fresh_run("pipeline_threads_2");
  PipelineOptions o =
      options("imu_wheel", sdk::ParamSet()
                               .set("duration_s", sdk::ParamValue::Double(5))
                               .set("camera_delay_s", sdk::ParamValue::Double(0.06)));
  run_pipeline(registry(), o, one);
  o.threads = 2;
  run_pipeline(registry(), o, two);
  for (const char* f : {"trajectory.tum", "truth/trajectory.tum", "summary.json"}) {
    EXPECT_EQ(read(one.path() / f), read(two.path() / f)) << f;
  }
}

TEST(Pipeline, AFailedRunLeavesASummarySayingWhy) {
  const io::RunDirectory run = fresh_run("pipeline_failed");
  PipelineOptions o =
      options("imu_wheel", sdk::ParamSet().set("provide_imu", sdk::ParamValue::Bool(false)));
  o.init.timeout_s = 1.0;
  EXPECT_THROW(run_pipeline(registry(), o, run), runtime::InitializationError);
  const std::string summary = read(run.path() / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("no data from imu by t=2.000000000 s"), std::string::npos) << summary;
  EXPECT_FALSE(fs::exists(run.path() / "trajectory.tum"));
}

TEST(Pipeline, PerceptionSamplesLabelsAndTheirTruthIntoTheRunDirectory) {
  const io::RunDirectory run = fresh_run("pipeline_perception");
  PipelineOptions o = options("imu_wheel", sdk::ParamSet()
                                               .set("duration_s", sdk::ParamValue::Double(2))
                                               .set("bev", sdk::ParamValue::Bool(true))
                                               .set("truth_images", sdk::ParamValue::Bool(true)));
  o.rig = rig::Rig{};
  o.rig->bev = rig::BevGeometry{24, 20, 0.1, {12.0, 10.0}};  // the source's default BEV size
  o.frontend.segmenter.plugin = "test_threshold_segmenter";
  o.frontend.extraction.pixel_stride = 1;
  o.save_label_images_every = 5;
  const RunReport r = run_pipeline(registry(), o, run);
  // 21 BEV frames (10 Hz over 2 s, both ends): frames 0, 5, 10, 15, 20 are sampled.
  EXPECT_EQ(r.perception_input, "bev");
  EXPECT_EQ(r.perception_frames, 21);
  EXPECT_EQ(r.label_images, 5);
  EXPECT_GT(r.mean_points, 0.0);
  int labels = 0, truth = 0;
  for (const auto& e : fs::directory_iterator(run.path() / "labels")) labels += e.is_regular_file();
  for (const auto& e : fs::directory_iterator(run.path() / "truth/labels")) {
    truth += e.is_regular_file();
  }
  EXPECT_EQ(labels, 5);
  EXPECT_EQ(truth, 5);
  EXPECT_TRUE(fs::exists(run.path() / "truth/flare_mask"));
  EXPECT_NE(read(run.path() / "summary.json").find("\"label_images\": 5"), std::string::npos);
  // With a fusion mode, the perception frames are tracked (prediction only: no matcher): one
  // tracked pose per frame after initialization, the first of them a keyframe.
  ASSERT_TRUE(r.tracking.is_object());
  EXPECT_EQ(r.tracking["matched"].get<int64_t>(), 0);
  EXPECT_EQ(r.poses, r.tracking["frames"].get<int64_t>());
  EXPECT_GT(r.poses, 10);
  EXPECT_GE(r.keyframes, 1);
  EXPECT_EQ(io::read_tum_trajectory(run.path() / "trajectory.tum").size(),
            static_cast<size_t>(r.poses));
  EXPECT_EQ(io::read_tum_trajectory(run.path() / "keyframes.tum").size(),
            static_cast<size_t>(r.keyframes));
  EXPECT_NE(read(run.path() / "keyframes.csv").find(",first,"), std::string::npos);
  EXPECT_NE(read(run.path() / "tracking.csv").find("stamp,attempted,matched"), std::string::npos);
}

TEST(Pipeline, AMatcherWithoutAFusionModeIsRefused) {
  const io::RunDirectory run = fresh_run("pipeline_matcher_alone");
  PipelineOptions o = options("wheel");
  o.fusion.plugin = "";
  o.frontend.matcher.plugin = "icp_point";
  try {
    run_pipeline(registry(), o, run);
    FAIL() << "expected an error";
  } catch (const sdk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("frontend.matcher 'icp_point' needs a fusion mode"),
              std::string::npos)
        << e.what();
  }
}

TEST(Pipeline, UnknownPluginsAreNamed) {
  const io::RunDirectory run = fresh_run("pipeline_unknown");
  PipelineOptions o = options("wheel");
  o.source.plugin = "garage_sim";
  try {
    run_pipeline(registry(), o, run);
    FAIL() << "expected an error";
  } catch (const sdk::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "no source plugin named 'garage_sim' (available: test_sensor_source)");
  }
}

}  // namespace
}  // namespace avm::pipeline
