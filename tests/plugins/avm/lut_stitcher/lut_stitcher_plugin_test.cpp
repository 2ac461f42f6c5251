// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The lut_stitcher plugin through the SDK boundary: the rig is required, bad parameters and bad
// images are refused with messages naming the key or the image, and the output is identical
// for thread budgets 1 and 2.
#include <gtest/gtest.h>

#include <cstring>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "tests/support/sim_frames.h"

namespace avm::testing {
namespace {

const SimRun& run() {
  static const SimRun r = [] {
    SimFrameOptions o;
    o.config = std::string(AVM_TEST_DATA_DIR) + "/sim/sim_small.yaml";
    o.every_n = 2;
    o.max_frames = 2;
    o.overrides = {"source.params.max_duration_s=4", "source.params.camera_rate_hz=1"};
    o.threads = 2;
    return simulate_frames(o);
  }();
  return r;
}

plugin::PluginInstance make(const sdk::ParamSet& params, int threads = 1,
                            std::shared_ptr<const sdk::Rig> rig = run().true_rig) {
  plugin::InstanceOptions o;
  o.rig = std::move(rig);
  o.thread_budget = threads;
  return build_tree_registry().create(AVM_FAMILY_STITCHER, "lut_stitcher", params, o);
}

std::string create_error(const sdk::ParamSet& params,
                         std::shared_ptr<const sdk::Rig> rig = run().true_rig) {
  try {
    make(params, 1, std::move(rig));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::vector<avm_image_view> views(const std::vector<cv::Mat>& images) {
  std::vector<avm_image_view> v;
  v.reserve(images.size());
  for (const cv::Mat& m : images) {
    v.push_back(view_of(m, AVM_PIXEL_BGR8));
  }
  return v;
}

std::string stitch_error(const plugin::PluginInstance& inst, const std::vector<avm_image_view>& v) {
  try {
    inst.client<sdk::Stitcher, avm_stitcher_table>().stitch(v.data(), v.size());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(LutStitcherPlugin, NeedsTheRig) {
  EXPECT_NE(create_error({}, nullptr).find("needs the run's rig"), std::string::npos);
}

TEST(LutStitcherPlugin, RefusesBadParameters) {
  sdk::ParamSet no_file;
  no_file.set("geometry", sdk::ParamValue::Enum("homography"));
  EXPECT_NE(create_error(no_file).find("parameter 'homographies'"), std::string::npos);
  sdk::ParamSet no_ego;
  no_ego.set("ego_length_m", sdk::ParamValue::Double(0.0));
  EXPECT_NE(create_error(no_ego).find("region_rule"), std::string::npos);
  sdk::ParamSet bad_mask;
  bad_mask.set("ego_mask", sdk::ParamValue::Path("/nonexistent/ego.png"));
  EXPECT_NE(create_error(bad_mask).find("parameter 'ego_mask'"), std::string::npos);
}

TEST(LutStitcherPlugin, RefusesBadImages) {
  const plugin::PluginInstance inst = make({});
  const std::vector<cv::Mat>& cams = run().frames[0].cameras;
  std::vector<avm_image_view> v = views(cams);
  EXPECT_EQ(stitch_error(inst, v), "");
  std::vector<avm_image_view> three(v.begin(), v.begin() + 3);
  EXPECT_NE(stitch_error(inst, three).find("got 3 images, the rig has 4 cameras"),
            std::string::npos);
  const cv::Mat small(cams[2].rows / 2, cams[2].cols / 2, CV_8UC3, cv::Scalar(0));
  std::vector<avm_image_view> wrong_size = v;
  wrong_size[2] = view_of(small, AVM_PIXEL_BGR8);
  EXPECT_NE(
      stitch_error(inst, wrong_size).find("image 2 ('rear') is 160x120; the rig says 320x240"),
      std::string::npos)
      << stitch_error(inst, wrong_size);
  cv::Mat grey(cams[0].rows, cams[0].cols, CV_8UC1, cv::Scalar(0));
  std::vector<avm_image_view> wrong_format = v;
  wrong_format[0] = view_of(grey, AVM_PIXEL_GRAY8);
  EXPECT_NE(stitch_error(inst, wrong_format).find("image 0 ('front') has pixel format"),
            std::string::npos);
}

TEST(LutStitcherPlugin, IdenticalOutputForThreadBudgetsOneAndTwo) {
  const plugin::PluginInstance one = make({}, 1);
  const plugin::PluginInstance two = make({}, 2);
  for (const SimFrame& f : run().frames) {
    const std::vector<avm_image_view> v = views(f.cameras);
    const cv::Mat a = mat_of(one.client<sdk::Stitcher, avm_stitcher_table>().stitch(v.data(), 4));
    const cv::Mat b = mat_of(two.client<sdk::Stitcher, avm_stitcher_table>().stitch(v.data(), 4));
    ASSERT_EQ(a.size(), f.bev.size());
    EXPECT_EQ(std::memcmp(a.data, b.data, a.total() * a.elemSize()), 0);
    EXPECT_GT(cv::countNonZero(a.reshape(1)), a.total());  // mostly image data
  }
}

}  // namespace
}  // namespace avm::testing
