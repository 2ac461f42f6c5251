// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The perception chain with the test segmenter (tests/plugins/test_segmenter.cpp: pixels
// brighter than `threshold` become `class_id`).
#include "framework/frontend/perception.h"

#include <gtest/gtest.h>

#include <string>

namespace avm::frontend {
namespace {

const plugin::PluginRegistry& test_registry() {
  static const plugin::PluginRegistry registry = [] {
    plugin::DiscoveryOptions o;
    o.plugin_dirs = {std::string(AVM_TEST_PLUGIN_DIR) + "/good"};
    o.use_environment = o.use_executable_dir = o.use_install_prefix = false;
    return plugin::PluginRegistry::discover(o);
  }();
  return registry;
}

config::FrontendOptions threshold_segmenter(int class_id) {
  config::FrontendOptions f;
  f.segmenter.plugin = "test_threshold_segmenter";
  f.segmenter.params.set("class_id", sdk::ParamValue::Int(class_id));
  f.extraction.pixel_stride = 1;
  return f;
}

rig::Rig small_rig() {
  rig::Rig r;
  r.bev = rig::BevGeometry{40, 60, 0.05, {20.0, 30.0}};
  return r;
}

TEST(ChooseInput, CamerasNeedAStitcherAndBevFramesSkipIt) {
  config::FrontendOptions f = threshold_segmenter(1);
  EXPECT_EQ(choose_input(f, AVM_SENSOR_BEV | AVM_SENSOR_CAMERAS), PerceptionInput::kBev);
  f.stitcher.plugin = "lut_stitcher";
  EXPECT_EQ(choose_input(f, AVM_SENSOR_BEV | AVM_SENSOR_CAMERAS), PerceptionInput::kCameras);
  EXPECT_EQ(choose_input(f, AVM_SENSOR_BEV), PerceptionInput::kBev);
  f.stitcher.plugin = "";
  try {
    choose_input(f, AVM_SENSOR_CAMERAS | AVM_SENSOR_IMU);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("frontend.stitcher"), std::string::npos) << e.what();
  }
  EXPECT_THROW(choose_input(f, AVM_SENSOR_IMU), std::invalid_argument);
  f.segmenter.plugin = "";
  EXPECT_EQ(choose_input(f, AVM_SENSOR_IMU), PerceptionInput::kNone);
}

TEST(Perception, BevFrameBecomesLabelsAndBaseLinkPoints) {
  const rig::Rig r = small_rig();
  Perception perception(test_registry(), threshold_segmenter(3), 6, r, PerceptionInput::kBev, {});
  sdk::Image bev(40, 60, AVM_PIXEL_BGR8);
  bev.set_stamp_ns(5'000'000'000);
  // One bright pixel 1 m ahead of base_link: v = 30 - 1 / 0.05 = 10, u = 20.
  for (int k = 0; k < 3; ++k) {
    bev.row(10)[20 * 3 + k] = 250;
  }
  const PerceptionFrame& frame = perception.from_bev(bev.view());
  EXPECT_EQ(frame.stamp_ns, 5'000'000'000);
  EXPECT_EQ(frame.labels.format, AVM_PIXEL_LABEL8);
  EXPECT_EQ(frame.flare_mask.data, nullptr);  // no flare remover configured
  ASSERT_EQ(frame.points.count, 1u);
  EXPECT_EQ(frame.points.points[0].class_id, 3);
  EXPECT_NEAR(frame.points.points[0].x, 1.0, 1e-6);
  EXPECT_NEAR(frame.points.points[0].y, 0.0, 1e-6);
  EXPECT_EQ(perception.frames(), 1);
  EXPECT_EQ(perception.timing()["input"], "bev");
}

TEST(Perception, AWrongSizedBevFrameIsAClearError) {
  Perception perception(test_registry(), threshold_segmenter(1), 6, small_rig(),
                        PerceptionInput::kBev, {});
  const sdk::Image bev(41, 60, AVM_PIXEL_BGR8);
  try {
    perception.from_bev(bev.view());
    FAIL() << "expected an error";
  } catch (const sdk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("41x60, the rig's BEV 40x60"), std::string::npos)
        << e.what();
  }
}

TEST(Perception, AnUnknownPluginIsNamed) {
  config::FrontendOptions f = threshold_segmenter(1);
  f.flare_remover.plugin = "no_such_remover";
  try {
    Perception(test_registry(), f, 6, small_rig(), PerceptionInput::kBev, {});
    FAIL() << "expected an error";
  } catch (const sdk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_remover"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace avm::frontend
