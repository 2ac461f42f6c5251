// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Frames of the garage simulator for perception tests and reports: runs the `garage_sim` source
// of a configuration file (with --set style overrides) through the build tree's registry and
// keeps every n-th BEV frame with its fisheye images (when streamed) and its truth images.
//
//   SimFrameOptions o;
//   o.config = std::string(AVM_TEST_DATA_DIR) + "/sim/sim_small.yaml";
//   o.overrides = {"source.params.seed=7", "source.params.max_duration_s=20"};
//   o.every_n = 10;
//   const SimRun run = simulate_frames(o);
//
// The source gets the rig it renders with, so plugins created with `run.true_rig` see the true
// calibration and those created with `run.pipeline_rig` see the dataset's perturbed one.
// Needs AVM_PLUGIN_OUTPUT_DIR (build_tree_registry.h); links avm_config, avm_rig, OpenCV.
#ifndef AVM_TESTS_SUPPORT_SIM_FRAMES_H_
#define AVM_TESTS_SUPPORT_SIM_FRAMES_H_

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "framework/config/config_loader.h"
#include "framework/config/registry_plugin_schemas.h"
#include "framework/rig/rig_loader.h"
#include "framework/rig/sdk_rig.h"
#include "tests/support/build_tree_registry.h"

namespace avm::testing {

struct SimFrameOptions {
  std::string config;                  // a configuration file whose source is garage_sim
  std::vector<std::string> overrides;  // "key.path=value", as --set
  int every_n = 1;                     // keep BEV frames 0, n, 2n, ...
  int max_frames = 1000;               // stop after keeping this many
  int threads = 1;                     // the source's thread budget
};

struct SimFrame {
  int64_t stamp_ns = 0;
  cv::Mat bev;                   // BGR8, with flares
  std::vector<cv::Mat> cameras;  // BGR8 fisheye images in rig order; empty unless streamed
  cv::Mat labels;                // LABEL8 truth (255 = ignore); empty unless truth_images
  cv::Mat flare_free;            // BGR8 truth BEV without flares
  cv::Mat flare_mask;            // GRAY8, 255 = flare
};

struct SimRun {
  std::shared_ptr<const sdk::Rig> true_rig;      // the rig the simulator renders with
  std::shared_ptr<const sdk::Rig> pipeline_rig;  // the source's rig.yaml (calibration errors)
  std::vector<SimFrame> frames;
};

inline cv::Mat mat_of(const avm_image_view& v) {
  const int type = v.format == AVM_PIXEL_BGR8 ? CV_8UC3 : CV_8UC1;
  return cv::Mat(v.height, v.width, type, const_cast<uint8_t*>(v.data),
                 static_cast<size_t>(v.stride_bytes))
      .clone();
}

inline avm_image_view view_of(const cv::Mat& m, avm_pixel_format format, int64_t stamp_ns = 0) {
  avm_image_view v{};
  v.stamp_ns = stamp_ns;
  v.width = m.cols;
  v.height = m.rows;
  v.stride_bytes = static_cast<int32_t>(m.step[0]);
  v.format = format;
  v.data = m.data;
  return v;
}

inline SimRun simulate_frames(const SimFrameOptions& options) {
  const plugin::PluginRegistry& registry = build_tree_registry();
  const config::RegistryPluginSchemas schemas(registry);
  // Only the source runs: the front-end slots are cleared, so a build without those plugins
  // still loads the configuration.
  std::vector<std::string> overrides = {"frontend.stitcher.plugin=\"\"",
                                        "frontend.flare_remover.plugin=\"\"",
                                        "frontend.segmenter={plugin: \"\"}"};
  overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
  const config::LoadedConfig loaded = config::load_config(options.config, overrides, &schemas);
  const config::PluginSlot& slot = loaded.config.source;
  if (slot.plugin != "garage_sim") {
    throw std::invalid_argument(options.config + ": source is '" + slot.plugin +
                                "', not garage_sim");
  }
  std::string true_rig_path;
  for (size_t i = 0; i < slot.params.size(); ++i) {
    if (slot.params.name(i) == "rig") {
      true_rig_path = slot.params.value(i).view().string_value;
    }
  }
  SimRun run;
  run.true_rig = std::make_shared<const sdk::Rig>(
      rig::to_sdk_rig(rig::load_rig(true_rig_path, {}, &schemas).rig));

  plugin::InstanceOptions instance;
  instance.instance_name = "source";
  instance.thread_budget = options.threads;
  const plugin::PluginInstance source =
      registry.create(AVM_FAMILY_SOURCE, slot.plugin, slot.params, instance);
  const auto client = source.client<sdk::Source, avm_source_table>();
  run.pipeline_rig = std::make_shared<const sdk::Rig>(rig::to_sdk_rig(
      rig::load_rig_text(client.rig_yaml(), "<source>/rig.yaml", {}, &schemas).rig));

  int64_t bev_index = -1;
  bool keep = false;
  std::vector<cv::Mat> last_cameras;
  int64_t last_cameras_ns = -1;
  avm_source_event event{};
  while (client.next(&event)) {
    if (event.kind == AVM_SENSOR_CAMERAS) {
      last_cameras.clear();
      for (size_t i = 0; i < event.image_count; ++i) {
        last_cameras.push_back(mat_of(event.images[i]));
      }
      last_cameras_ns = event.stamp_ns;
      if (keep && !run.frames.empty() && run.frames.back().stamp_ns == event.stamp_ns) {
        run.frames.back().cameras = last_cameras;  // the set came after its BEV frame
      }
    } else if (event.kind == AVM_SENSOR_BEV) {
      ++bev_index;
      keep = bev_index % options.every_n == 0;
      if (keep) {
        if (static_cast<int>(run.frames.size()) == options.max_frames) {
          break;
        }
        SimFrame frame;
        frame.stamp_ns = event.stamp_ns;
        frame.bev = mat_of(event.images[0]);
        if (last_cameras_ns == event.stamp_ns) {
          frame.cameras = last_cameras;
        }
        run.frames.push_back(std::move(frame));
      }
    } else if (event.kind == AVM_SENSOR_TRUTH_IMAGES && keep && !run.frames.empty() &&
               run.frames.back().stamp_ns == event.stamp_ns) {
      SimFrame& frame = run.frames.back();
      frame.labels = mat_of(event.images[AVM_TRUTH_LABELS]);
      frame.flare_free = mat_of(event.images[AVM_TRUTH_FLARE_FREE_BEV]);
      frame.flare_mask = mat_of(event.images[AVM_TRUTH_FLARE_MASK]);
    }
  }
  return run;
}

}  // namespace avm::testing

#endif  // AVM_TESTS_SUPPORT_SIM_FRAMES_H_
