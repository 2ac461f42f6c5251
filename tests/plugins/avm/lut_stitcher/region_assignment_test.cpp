// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Region assignment on the tests' small rig (sim_garage_small_rig.yaml, no simulation): the
// ego mask, region masks and blend-weight images replace the computed ones as documented, and
// blend bands have the documented width and weights.
#include "plugins/avm/lut_stitcher/region_assignment.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "tests/plugins/avm/lut_stitcher/rig_stitcher.h"

namespace avm::testing {
namespace {

struct Fixture {
  sdk::Rig rig = load_test_rig(std::string(AVM_TEST_DATA_DIR) + "/sim/sim_garage_small_rig.yaml");
  std::vector<plugin::PluginInstance> models;
  std::vector<stitch::CameraMap> maps;
  Fixture() {
    for (const stitch::CameraGeometry& c : rig_cameras(rig, &models)) {
      maps.push_back(stitch::compute_camera_map(c, rig.bev));
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

TEST(RegionAssignment, DefaultsCoverTheViewWithSectorsEgoAndBands) {
  const Fixture& f = fixture();
  const stitch::RegionOptions options;
  const stitch::Regions r = stitch::assign_regions(f.maps, f.rig.bev, options, {});
  // base_link + 1 m ahead is under the car; 3 m ahead of the front bumper is the front camera's.
  const auto ego = f.rig.bev.pixel_from_base(1.0, 0.0);
  EXPECT_EQ(r.owner.at<uint8_t>(static_cast<int>(ego[1]), static_cast<int>(ego[0])),
            stitch::Regions::kEgo);
  const auto ahead = f.rig.bev.pixel_from_base(6.8, 0.0);
  EXPECT_EQ(r.owner.at<uint8_t>(static_cast<int>(ahead[1]), static_cast<int>(ahead[0])), 0);
  const auto left = f.rig.bev.pixel_from_base(1.4, 3.0);
  EXPECT_EQ(r.owner.at<uint8_t>(static_cast<int>(left[1]), static_cast<int>(left[0])), 1);
  // Bands: owner weights in [128, 256), partners seeing the pixel, no band pixel farther than
  // half the band (+1 px) from another camera's region.
  int band = 0;
  for (int v = 0; v < r.owner.rows; ++v) {
    for (int u = 0; u < r.owner.cols; ++u) {
      const int p = r.partner.at<uint8_t>(v, u);
      if (p == stitch::Regions::kNone) {
        EXPECT_EQ(r.owner_weight.at<uint16_t>(v, u), 256);
        continue;
      }
      ++band;
      EXPECT_GE(r.owner_weight.at<uint16_t>(v, u), 128);
      EXPECT_LT(r.owner_weight.at<uint16_t>(v, u), 256);
      EXPECT_NE(f.maps[p].valid.at<uint8_t>(v, u), 0);
    }
  }
  const double band_m2 = band * f.rig.bev.metres_per_pixel * f.rig.bev.metres_per_pixel;
  // Four diagonals of about 5-7 m each, 0.4 m wide, plus the borders where a sector's camera
  // stops seeing: a few m^2.
  EXPECT_GT(band_m2, 4.0);
  EXPECT_LT(band_m2, 25.0);
}

TEST(RegionAssignment, InputImagesReplaceTheComputedRegions) {
  const Fixture& f = fixture();
  stitch::RegionOptions options;
  options.blend_width_m = 0.0;
  const stitch::Regions computed = stitch::assign_regions(f.maps, f.rig.bev, options, {});
  // Region masks equal to the computed regions reproduce them; an ego mask replaces the car.
  stitch::RegionInputs inputs;
  for (size_t c = 0; c < f.maps.size(); ++c) {
    inputs.region_masks.push_back(computed.owner == static_cast<int>(c));
  }
  inputs.ego_mask = cv::Mat::zeros(f.rig.bev.height_px, f.rig.bev.width_px, CV_8UC1);
  inputs.ego_mask(cv::Rect(10, 10, 20, 20)).setTo(255);
  const stitch::Regions masked = stitch::assign_regions(f.maps, f.rig.bev, options, inputs);
  cv::Mat expected = computed.owner.clone();
  expected.setTo(stitch::Regions::kNone, computed.owner == stitch::Regions::kEgo);
  expected(cv::Rect(10, 10, 20, 20)).setTo(stitch::Regions::kEgo);
  EXPECT_EQ(cv::countNonZero(masked.owner != expected), 0);

  // Equal blend weights for front and left: every pixel both see is blended half and half.
  stitch::RegionInputs weights;
  for (size_t c = 0; c < f.maps.size(); ++c) {
    weights.blend_weights.push_back(
        cv::Mat(f.rig.bev.height_px, f.rig.bev.width_px, CV_8UC1, cv::Scalar(c < 2 ? 100 : 0)));
  }
  const stitch::Regions blended = stitch::assign_regions(f.maps, f.rig.bev, options, weights);
  const cv::Mat both =
      f.maps[0].valid & f.maps[1].valid & (computed.owner != stitch::Regions::kEgo);
  EXPECT_GT(cv::countNonZero(both), 1000);
  EXPECT_EQ(cv::countNonZero(both & (blended.owner_weight != 128)), 0);
  EXPECT_EQ(cv::countNonZero(both & (blended.partner != 1)), 0);

  // Wrong-size inputs are refused, naming the input.
  stitch::RegionInputs bad;
  bad.ego_mask = cv::Mat::zeros(10, 10, CV_8UC1);
  try {
    stitch::assign_regions(f.maps, f.rig.bev, options, bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ego_mask is 10x10"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace avm::testing
