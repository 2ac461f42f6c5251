// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `classical` plugin's glue: created through the build tree's registry, with and without
// a rig; wrong formats, sizes and parameters are refused with messages naming the cause; two
// instances give byte-identical labels; the label image is the input's size with 255 where
// the BEV is unseen.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>

#include "avm/sdk/sdk.h"
#include "tests/support/build_tree_registry.h"
#include "tests/support/sim_frames.h"

namespace {

using avm::sdk::ParamSet;
using avm::sdk::ParamValue;
using ::testing::HasSubstr;

std::shared_ptr<const avm::sdk::Rig> small_rig() {
  auto rig = std::make_shared<avm::sdk::Rig>();
  rig->bev.width_px = 320;
  rig->bev.height_px = 400;
  rig->bev.metres_per_pixel = 0.04;
  rig->bev.base_link_px = {160.0, 230.0};
  return rig;
}

avm::plugin::PluginInstance create(const ParamSet& params,
                                   std::shared_ptr<const avm::sdk::Rig> rig = nullptr) {
  avm::plugin::InstanceOptions o;
  o.rig = std::move(rig);
  return avm::testing::build_tree_registry().create(AVM_FAMILY_SEGMENTER, "classical", params, o);
}

// A grey floor with a zebra of 0.45 m stripes at 0.04 m/px, a black ego rectangle.
cv::Mat zebra_bev() {
  cv::Mat bev(400, 320, CV_8UC3, cv::Scalar::all(100));
  for (int k = 0; k < 5; ++k) {
    const int u = 60 + static_cast<int>(k * 0.9 / 0.04);
    cv::rectangle(bev, cv::Rect(u, 40, static_cast<int>(0.45 / 0.04), static_cast<int>(3.0 / 0.04)),
                  cv::Scalar::all(150), cv::FILLED);
  }
  bev(cv::Rect(130, 180, 60, 120)).setTo(cv::Scalar::all(0));
  return bev;
}

TEST(ClassicalSegmenterPlugin, LabelsTheRigsBev) {
  const auto instance = create(ParamSet(), small_rig());
  const auto segmenter = instance.client<avm::sdk::Segmenter, avm_segmenter_table>();
  const cv::Mat bev = zebra_bev();
  const avm_image_view out = segmenter.segment(avm::testing::view_of(bev, AVM_PIXEL_BGR8, 42));
  EXPECT_EQ(out.format, AVM_PIXEL_LABEL8);
  EXPECT_EQ(out.width, 320);
  EXPECT_EQ(out.height, 400);
  EXPECT_EQ(out.stamp_ns, 42);
  const cv::Mat labels = avm::testing::mat_of(out);
  EXPECT_EQ(cv::countNonZero(labels == 255), 60 * 120);
  EXPECT_GT(cv::countNonZero(labels == 3), 0.8 * 5 * 11 * 75);
}

TEST(ClassicalSegmenterPlugin, TwoInstancesGiveIdenticalLabels) {
  const auto a = create(ParamSet(), small_rig());
  const auto b = create(ParamSet(), small_rig());
  const cv::Mat bev = zebra_bev();
  const cv::Mat la =
      avm::testing::mat_of(a.client<avm::sdk::Segmenter, avm_segmenter_table>().segment(
          avm::testing::view_of(bev, AVM_PIXEL_BGR8)));
  const cv::Mat lb =
      avm::testing::mat_of(b.client<avm::sdk::Segmenter, avm_segmenter_table>().segment(
          avm::testing::view_of(bev, AVM_PIXEL_BGR8)));
  EXPECT_EQ(cv::countNonZero(la != lb), 0);
}

TEST(ClassicalSegmenterPlugin, WithoutRigUsesTheMetresPerPixelParameter) {
  // The same zebra at 0.04 m/px: right with the parameter, not with the default 0.0105 m/px
  // (then the stripes look 12 cm wide and 0.8 m long: no zebra).
  const cv::Mat bev = zebra_bev();
  const auto right = create(ParamSet().set("metres_per_pixel", ParamValue::Double(0.04)));
  const auto wrong = create(ParamSet());
  const cv::Mat l_right =
      avm::testing::mat_of(right.client<avm::sdk::Segmenter, avm_segmenter_table>().segment(
          avm::testing::view_of(bev, AVM_PIXEL_BGR8)));
  const cv::Mat l_wrong =
      avm::testing::mat_of(wrong.client<avm::sdk::Segmenter, avm_segmenter_table>().segment(
          avm::testing::view_of(bev, AVM_PIXEL_BGR8)));
  EXPECT_GT(cv::countNonZero(l_right == 3), 0.8 * 5 * 11 * 75);
  EXPECT_EQ(cv::countNonZero(l_wrong == 3), 0);
}

TEST(ClassicalSegmenterPlugin, RefusesOtherFormatsAndSizes) {
  const auto instance = create(ParamSet(), small_rig());
  const auto segmenter = instance.client<avm::sdk::Segmenter, avm_segmenter_table>();
  const cv::Mat grey(400, 320, CV_8UC1, cv::Scalar(100));
  EXPECT_EQ(segmenter.segment(avm::testing::view_of(grey, AVM_PIXEL_GRAY8)).format,
            AVM_PIXEL_LABEL8);  // a grey BEV (a GRAY8 stitcher's) is segmented as it is
  try {
    segmenter.segment(avm::testing::view_of(grey, AVM_PIXEL_LABEL8));
    FAIL() << "accepted LABEL8";
  } catch (const avm::sdk::Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("segmenter 'classical': input must be BGR8 or GRAY8"));
  }
  const cv::Mat other(200, 320, CV_8UC3, cv::Scalar::all(100));
  try {
    segmenter.segment(avm::testing::view_of(other, AVM_PIXEL_BGR8));
    FAIL() << "accepted a BEV of another size";
  } catch (const avm::sdk::Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("input 320x200 is not the rig's BEV 320x400"));
  }
}

TEST(ClassicalSegmenterPlugin, BadParametersNameTheKey) {
  try {
    create(ParamSet().set("scale", ParamValue::Double(2.0)));
    FAIL() << "accepted scale 2";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("scale"));
  }
  try {
    create(ParamSet().set("slot_pitch_min_m", ParamValue::Double(5.0)));
    FAIL() << "accepted slot_pitch_min_m > slot_pitch_max_m";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("parameter 'slot_pitch_max_m': expected > slot_pitch_min_m"));
  }
}

}  // namespace
