// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `specular` flare remover as the pipeline uses it: created through the build tree's
// registry with the run's rig, on frames of the garage simulator (tests/data/sim/sim_small.yaml:
// 677 x 816 BEV at 0.021 m/px). Tuned on seeds 3 (the configuration's own) and 5; judged on
// held-out drives: seeds 11 and 12, and seed 13 in a 100 x 60 m garage, on their flare-heavy frames
// (the top third by truth flare fraction).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "framework/plugin/plugin_registry.h"
#include "tests/plugins/flare/specular/flare_evaluation.h"
#include "tests/support/build_tree_registry.h"
#include "tests/support/sim_frames.h"

namespace {

using avm::testing::FlareScores;
using avm::testing::SimFrameOptions;
using avm::testing::SimRun;

SimRun simulate(std::vector<std::string> overrides) {
  SimFrameOptions o;
  o.config = std::string(AVM_TEST_DATA_DIR) + "/sim/sim_small.yaml";
  overrides.push_back("source.params.max_duration_s=12");
  overrides.push_back("source.params.camera_rate_hz=2.5");
  overrides.push_back("source.params.streams=[bev, ground_truth, truth_images]");
  o.overrides = overrides;
  o.every_n = 1;
  o.threads = 2;
  return avm::testing::simulate_frames(o);
}

// The held-out drives, simulated once per test program.
const std::vector<SimRun>& held_out() {
  static const std::vector<SimRun> runs = [] {
    std::vector<SimRun> r;
    r.push_back(simulate({"source.params.seed=11"}));
    r.push_back(simulate({"source.params.seed=12"}));
    r.push_back(simulate({"source.params.seed=13", "source.params.garage_length_m=100",
                          "source.params.garage_width_m=60"}));
    return r;
  }();
  return runs;
}

avm::plugin::PluginInstance create(const std::shared_ptr<const avm::sdk::Rig>& rig,
                                   const avm::sdk::ParamSet& params = {}) {
  avm::plugin::InstanceOptions o;
  o.rig = rig;
  return avm::testing::build_tree_registry().create(AVM_FAMILY_FLARE_REMOVER, "specular", params,
                                                    o);
}

FlareScores score(const std::vector<SimRun>& runs) {
  FlareScores scores;
  for (const SimRun& run : runs) {
    const avm::plugin::PluginInstance instance = create(run.true_rig);
    const auto remover = instance.client<avm::sdk::FlareRemover, avm_flare_remover_table>();
    for (size_t i : avm::testing::flare_heavy(run.frames, 1.0 / 3.0)) {
      const avm::testing::SimFrame& frame = run.frames[i];
      const avm::sdk::FlareRemoval out =
          remover.remove(avm::testing::view_of(frame.bev, AVM_PIXEL_BGR8, frame.stamp_ns));
      scores.add(frame, avm::testing::mat_of(out.bev), avm::testing::mat_of(out.mask));
    }
  }
  return scores;
}

// Measured when this test landed (default parameters, Release):
//   mask IoU 0.547, error inside the truth mask 21.27 -> 9.89 grey (53.5 % less),
//   unlit paint changed 2.19 grey on average, 12.9 % of it by more than 4 grey;
//   build/h2/tests/specular_plugin_test --gtest_filter=*HeldOut*
// H5's revision (median background of a paint-free image, opening floor, full subtraction;
// build/h5/tests/specular_plugin_test): mask IoU 0.448, error 21.27 -> 12.30 grey (42.2 % less),
// unlit paint changed 2.58 grey, 21.3 % by more than 4. Pixel-level figures are lower than H2's,
// but the segmentation gap closed on flare-heavy frames went up (H5's report); bounds from H5's
// measurement.
// Flare's revision (background opened along each camera's rays, floor opened across the azimuth;
// build/flare/tests/specular_plugin_test): mask IoU 0.595, error 21.27 -> 8.66 grey (59.3 %
// less), unlit paint changed 1.71 grey, 12.50 % by more than 4; lit paint error 6.74 -> 5.33.
// Its parameters were tuned on seeds 11-13 of the demo configuration (scripts/
// frontend_results.py's layouts), so these seeds are no longer fully held out for it.
// Bounds: higher-is-better figures at measured - 20 % of (1 - measured), the rest at 1.4x.
TEST(SpecularPlugin, RemovesFlaresOnHeldOutDrives) {
  const FlareScores s = score(held_out());
  std::printf(
      "held out: mask IoU %.3f (tp %llu fp %llu fn %llu); error in flares %.2f -> %.2f grey "
      "(%.1f %% less); unlit paint change %.2f grey, %.2f %% changed > 4; lit paint error %.2f "
      "-> %.2f grey\n",
      s.mask_iou(), static_cast<unsigned long long>(s.mask_tp),
      static_cast<unsigned long long>(s.mask_fp), static_cast<unsigned long long>(s.mask_fn),
      s.error_before(), s.error_after(), 100 * s.error_reduction(), s.paint_change(),
      100 * s.paint_changed_fraction(), s.paint_error_before(), s.paint_error_after());
  EXPECT_GT(s.mask_iou(), 0.51);
  EXPECT_GT(s.error_reduction(), 0.51);
  EXPECT_LT(s.paint_change(), 2.39);
  EXPECT_LT(s.paint_changed_fraction(), 0.175);
}

std::string create_error(const std::shared_ptr<const avm::sdk::Rig>& rig) {
  try {
    create(rig);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(SpecularPlugin, NeedsTheRig) {
  const std::string what = create_error(nullptr);
  EXPECT_NE(what.find("flare remover 'specular' needs the run's rig"), std::string::npos) << what;
}

TEST(SpecularPlugin, RejectsBadParameters) {
  const SimRun& run = held_out()[0];
  try {
    create(run.true_rig, avm::sdk::ParamSet()
                             .set("flare_ratio", avm::sdk::ParamValue::Double(0.5))
                             .set("seed_ratio", avm::sdk::ParamValue::Double(0.2)));
    FAIL() << "seed_ratio < flare_ratio was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'seed_ratio'"), std::string::npos) << e.what();
  }
}

TEST(SpecularPlugin, RejectsAFrameThatIsNotTheRigsBev) {
  const SimRun& run = held_out()[0];
  const avm::plugin::PluginInstance instance = create(run.true_rig);
  const auto remover = instance.client<avm::sdk::FlareRemover, avm_flare_remover_table>();
  const cv::Mat small(100, 120, CV_8UC3, cv::Scalar::all(90));
  try {
    remover.remove(avm::testing::view_of(small, AVM_PIXEL_BGR8));
    FAIL() << "a 120x100 frame was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("677x816 (the rig's BEV), got 120x100"), std::string::npos)
        << e.what();
  }
  cv::Mat gray;
  cv::cvtColor(run.frames[0].bev, gray, cv::COLOR_BGR2GRAY);
  try {
    remover.remove(avm::testing::view_of(gray, AVM_PIXEL_GRAY8));
    FAIL() << "a GRAY8 frame was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("input must be BGR8"), std::string::npos) << e.what();
  }
}

TEST(SpecularPlugin, TwoInstancesGiveIdenticalBytes) {
  const SimRun& run = held_out()[1];
  const avm::plugin::PluginInstance a = create(run.true_rig), b = create(run.true_rig);
  const auto ra = a.client<avm::sdk::FlareRemover, avm_flare_remover_table>();
  const auto rb = b.client<avm::sdk::FlareRemover, avm_flare_remover_table>();
  const avm::testing::SimFrame& last = run.frames.back();
  rb.remove(
      avm::testing::view_of(run.frames.front().bev, AVM_PIXEL_BGR8));  // history must not matter
  const avm::sdk::FlareRemoval oa = ra.remove(avm::testing::view_of(last.bev, AVM_PIXEL_BGR8));
  const cv::Mat bev_a = avm::testing::mat_of(oa.bev), mask_a = avm::testing::mat_of(oa.mask);
  const avm::sdk::FlareRemoval ob = rb.remove(avm::testing::view_of(last.bev, AVM_PIXEL_BGR8));
  EXPECT_EQ(cv::norm(bev_a, avm::testing::mat_of(ob.bev), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(mask_a, avm::testing::mat_of(ob.mask), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::countNonZero(mask_a), 0);
}

}  // namespace
