// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Configuration (a), per-camera Eq. 1 homographies, gives the same lookup table as
// configuration (b), the camera models with T_base_cam, when H is computed from the same
// extrinsics; the homography file is read back exactly, and bad files are refused with the file,
// line and key named.
#include "plugins/avm/lut_stitcher/homography_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "tests/plugins/avm/lut_stitcher/rig_stitcher.h"

namespace avm::testing {
namespace {

sdk::Rig small_rig() {
  return load_test_rig(std::string(AVM_TEST_DATA_DIR) + "/sim/sim_garage_small_rig.yaml");
}

// H = A (K_u [r1 r2 t])^-1 with T_cam_base = [R | t] and A the floor -> BEV map (DESIGN §5).
stitch::UndistortedHomography homography_of(const sdk::RigCamera& camera,
                                            const sdk::BevGeometry& bev) {
  const Eigen::Isometry3d T_cam_base = isometry_of(camera.T_base_cam).inverse();
  stitch::UndistortedHomography h;
  h.width = 3 * camera.width;
  h.height = 3 * camera.height;
  h.K_undistorted << 0.15 * camera.width, 0, h.width / 2.0 - 0.5, 0, 0.15 * camera.width,
      h.height / 2.0 - 0.5, 0, 0, 1;
  Eigen::Matrix3d Rt;
  Rt << T_cam_base.linear().col(0), T_cam_base.linear().col(1), T_cam_base.translation();
  const double m = bev.metres_per_pixel;
  Eigen::Matrix3d A;
  A << 0, -1 / m, bev.base_link_px[0], -1 / m, 0, bev.base_link_px[1], 0, 0, 1;
  h.H_bev_undistorted = A * (h.K_undistorted * Rt).inverse();
  h.H_bev_undistorted /= h.H_bev_undistorted(2, 2);
  return h;
}

std::string temp_file(const std::string& name, const std::string& text) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("avm_lut_stitcher_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(HomographyFile, ConfigurationsAAndBGiveTheSameTable) {
  const sdk::Rig rig = small_rig();
  std::vector<std::string> names;
  std::vector<stitch::UndistortedHomography> hs;
  for (const sdk::RigCamera& c : rig.cameras) {
    names.push_back(c.name);
    hs.push_back(homography_of(c, rig.bev));
  }
  const std::string path = temp_file("homographies.yaml", stitch::homography_file_text(names, hs));
  const std::vector<stitch::UndistortedHomography> read = stitch::read_homography_file(path, names);
  ASSERT_EQ(read.size(), 4u);
  EXPECT_EQ(read[2].H_bev_undistorted, hs[2].H_bev_undistorted);  // 17 digits: exact

  std::vector<plugin::PluginInstance> models;
  std::vector<stitch::CameraGeometry> b_cameras = rig_cameras(rig, &models);
  std::vector<stitch::CameraGeometry> a_cameras = b_cameras;
  for (size_t i = 0; i < a_cameras.size(); ++i) {
    a_cameras[i].homography = read[i];
    a_cameras[i].T_base_cam = Eigen::Isometry3d::Identity();  // (a) must not use it
  }
  stitch::StitcherOptions options;
  options.regions.rule = stitch::RegionRule::kAxisAngle;
  const stitch::LutStitcher a(a_cameras, rig.bev, options);
  const stitch::LutStitcher b(b_cameras, rig.bev, options);
  for (size_t c = 0; c < 4; ++c) {
    const stitch::CameraMap& ma = a.camera_maps()[c];
    const stitch::CameraMap& mb = b.camera_maps()[c];
    double max_diff = 0.0;
    int both = 0;
    for (int v = 0; v < rig.bev.height_px; ++v) {
      for (int u = 0; u < rig.bev.width_px; ++u) {
        if (ma.valid.at<uint8_t>(v, u) && mb.valid.at<uint8_t>(v, u)) {
          ++both;
          max_diff = std::max(
              max_diff, cv::norm(ma.coords.at<cv::Vec2f>(v, u) - mb.coords.at<cv::Vec2f>(v, u)));
        }
      }
    }
    const int valid_b = cv::countNonZero(mb.valid);
    std::cout << "RESULT stitcher_config_a_vs_b camera=" << names[c] << " pixels=" << both
              << " of_b=" << valid_b << " max_diff_px=" << max_diff << "\n";
    EXPECT_LT(max_diff, 1e-3) << names[c];
    // A pinhole undistorted image (here +-84 deg) cannot hold a fisheye's whole view: measured
    // 66-74 % of (b)'s pixels (sim_garage_small_rig.yaml, K_u f = 0.15 w, 3w x 3h).
    EXPECT_GT(both, 0.6 * valid_b) << names[c];
    EXPECT_NEAR(ma.axis_on_floor.dot(mb.axis_on_floor), 1.0, 1e-9) << names[c];
  }
}

std::string read_error(const std::string& text, const std::vector<std::string>& names) {
  try {
    stitch::read_homography_file(temp_file("bad.yaml", text), names);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(HomographyFile, BadFilesNameTheFileLineAndKey) {
  const std::vector<std::string> names = {"front", "rear"};
  const std::string good_cam =
      "    H: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n"
      "    K_u: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n    size: [10, 10]\n";
  EXPECT_EQ(
      read_error("homography_version: 1\ncameras:\n  front:\n" + good_cam + "  rear:\n" + good_cam,
                 names),
      "");
  const std::string missing =
      read_error("homography_version: 1\ncameras:\n  front:\n" + good_cam, names);
  EXPECT_NE(missing.find("bad.yaml:3:3: cameras.rear: missing"), std::string::npos) << missing;
  const std::string bad_h = read_error(
      "homography_version: 1\ncameras:\n  front:\n    H: [1, 2]\n    K_u: [1, 0, 0, 0, 1, 0, 0, 0, "
      "1]\n    size: [10, 10]\n    extra: 1\n  rear:\n" +
          good_cam,
      names);
  EXPECT_NE(bad_h.find("bad.yaml:4:8: cameras.front.H: expected a 3x3 matrix"), std::string::npos)
      << bad_h;
  EXPECT_NE(bad_h.find("cameras.front.extra: unknown key"), std::string::npos) << bad_h;
  EXPECT_NE(read_error("cameras: {}\n", names).find("homography_version: required"),
            std::string::npos);
  EXPECT_NE(read_error("", {"front"}).find("bad.yaml"), std::string::npos);
  try {
    stitch::read_homography_file("/nonexistent/h.yaml", names);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/h.yaml: cannot be read"), std::string::npos);
  }
}

}  // namespace
}  // namespace avm::testing
