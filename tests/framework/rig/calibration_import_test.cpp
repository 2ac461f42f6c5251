// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/calibration_import.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "avm/sdk/camera_model.h"
#include "framework/plugin/plugin_registry.h"

namespace avm::rig {
namespace {

using ::testing::ElementsAre;

const std::string kDir = std::string(AVM_TEST_DATA_DIR) + "/calibration/";

double param(const ImportedCamera& c, const std::string& name) {
  for (size_t i = 0; i < c.params.size(); ++i) {
    if (c.params.name(i) == name) return c.params.value(i).as_double();
  }
  ADD_FAILURE() << "no parameter " << name;
  return NAN;
}

std::vector<std::string> names(const ImportedCamera& c) {
  std::vector<std::string> out;
  for (size_t i = 0; i < c.params.size(); ++i) out.push_back(c.params.name(i));
  return out;
}

TEST(CalibrationImport, OpenCvFisheyeWithScaleShiftAndHomography) {
  const ImportedCamera c = import_opencv_fisheye(kDir + "opencv_fisheye_front.yaml");
  EXPECT_EQ(c.model, "kannala_brandt");
  EXPECT_EQ(c.width, 1280);
  EXPECT_EQ(c.height, 960);
  EXPECT_THAT(names(c), ElementsAre("fx", "fy", "cx", "cy", "k1", "k2", "k3", "k4"));
  EXPECT_EQ(param(c, "fx"), 331.25);
  EXPECT_EQ(param(c, "cy"), 478.25);
  EXPECT_EQ(param(c, "k4"), -0.00031);
  ASSERT_TRUE(c.K_undistorted.has_value());
  Eigen::Matrix3d K_u;
  K_u << 331.25 * 0.75, 0, 641.5 - 150.0, 0, 330.75 * 0.8, 478.25 - 100.0, 0, 0, 1;
  // scale_xy and shift_xy are stored as float (dt: f); 0.8f differs from 0.8 by 1.2e-8.
  EXPECT_LT((*c.K_undistorted - K_u).cwiseAbs().maxCoeff(), 1e-5);
  ASSERT_TRUE(c.H_bev_undistorted.has_value());
  EXPECT_EQ((*c.H_bev_undistorted)(0, 2), 986.1);  // row-major, as the file writes it
  EXPECT_EQ((*c.H_bev_undistorted)(2, 1), -0.00271);
}

TEST(CalibrationImport, CamOdoCalMei) {
  const ImportedCamera c = import_camodocal(kDir + "camodocal_mei.yaml");
  EXPECT_EQ(c.model, "mei");
  EXPECT_THAT(names(c), ElementsAre("xi", "k1", "k2", "p1", "p2", "gamma1", "gamma2", "u0", "v0"));
  EXPECT_EQ(param(c, "xi"), 1.4325);
  EXPECT_EQ(param(c, "p2"), -0.00013);
  EXPECT_EQ(param(c, "gamma2"), 711.94);
  EXPECT_FALSE(c.K_undistorted.has_value());
}

TEST(CalibrationImport, CamOdoCalKannalaBrandtRenumbersTheCoefficients) {
  const ImportedCamera c = import_camodocal(kDir + "camodocal_kannala_brandt.yaml");
  EXPECT_EQ(c.model, "kannala_brandt");
  EXPECT_EQ(param(c, "k1"), 0.0518);   // CamOdoCal's k2
  EXPECT_EQ(param(c, "k4"), -0.0003);  // CamOdoCal's k5
  EXPECT_EQ(param(c, "fx"), 329.7);    // mu
  EXPECT_EQ(param(c, "cy"), 480.6);    // v0
}

TEST(CalibrationImport, CamOdoCalPinhole) {
  const ImportedCamera c = import_camodocal(kDir + "camodocal_pinhole.yaml");
  EXPECT_EQ(c.model, "pinhole");
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(param(c, "k1"), -0.281);
  EXPECT_EQ(param(c, "fy"), 499.8);
}

TEST(CalibrationImport, EveryProblemOfAFileAtOnce) {
  const std::string f = kDir + "camodocal_broken.yaml";
  try {
    import_camodocal(f);
    FAIL() << "expected an error";
  } catch (const CalibrationImportError& e) {
    EXPECT_THAT(e.problems(), ElementsAre(f + ": image_height: missing",
                                          f + ": image size: must be positive, got 1280x0",
                                          f + ": mirror_parameters.xi: expected a number",
                                          f + ": distortion_parameters.p2: missing"));
  }
  EXPECT_THROW(import_camodocal(kDir + "absent.yaml"), CalibrationImportError);
}

TEST(CalibrationImport, ExtrinsicsFromAnotherVehicleFrame) {
  // A tool whose vehicle frame has x right, y forward, z up: base_link ← vehicle is a −90°
  // yaw (vehicle x maps to base −y, vehicle y to base x).
  Eigen::Isometry3d T_base_vehicle = Eigen::Isometry3d::Identity();
  T_base_vehicle.linear() =
      Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d T_base_cam =
      T_base_cam_from_vehicle(T_base_vehicle, {1.0, 2.0, 0.9}, Eigen::Quaterniond::Identity());
  // 1 m to the right and 2 m forward in the tool's frame is x = 2, y = -1 in base_link.
  EXPECT_NEAR(T_base_cam.translation().x(), 2.0, 1e-12);
  EXPECT_NEAR(T_base_cam.translation().y(), -1.0, 1e-12);
  EXPECT_NEAR(T_base_cam.translation().z(), 0.9, 1e-12);
  EXPECT_THROW(T_base_cam_from_vehicle(T_base_vehicle, {0, 0, 0}, Eigen::Quaterniond(2, 0, 0, 0)),
               std::invalid_argument);
}

}  // namespace
}  // namespace avm::rig

namespace avm::rig {
namespace {

// The imported parameters are what the in-tree camera-model plugins declare: each file gives
// a camera that the plugin accepts and that projects a point ahead of it into its image.
TEST(CalibrationImport, ImportedCamerasAreAcceptedByTheirPlugins) {
  plugin::DiscoveryOptions o;
  o.plugin_dirs = {AVM_PLUGIN_OUTPUT_DIR};
  o.use_environment = o.use_executable_dir = o.use_install_prefix = false;
  o.probe_in_child = false;
  const plugin::PluginRegistry registry = plugin::PluginRegistry::discover(o);
  const std::vector<ImportedCamera> cameras = {
      import_opencv_fisheye(kDir + "opencv_fisheye_front.yaml"),
      import_camodocal(kDir + "camodocal_mei.yaml"),
      import_camodocal(kDir + "camodocal_kannala_brandt.yaml"),
      import_camodocal(kDir + "camodocal_pinhole.yaml")};
  for (const ImportedCamera& c : cameras) {
    SCOPED_TRACE(c.model);
    if (registry.find(AVM_FAMILY_CAMERA_MODEL, c.model) == nullptr) {
      ADD_FAILURE() << "plugin " << c.model << " not built";
      continue;
    }
    sdk::ParamSet params = c.params;
    params.set("width", sdk::ParamValue::Int(c.width));
    params.set("height", sdk::ParamValue::Int(c.height));
    const plugin::PluginInstance instance =
        registry.create(AVM_FAMILY_CAMERA_MODEL, c.model, params);
    const auto model = instance.client<sdk::CameraModel, avm_camera_model_table>();
    EXPECT_EQ(model.image_size().width, c.width);
    sdk::Vec2 uv{};
    ASSERT_TRUE(model.project({0.1, -0.05, 1.0}, &uv));
    EXPECT_GT(uv[0], 0.0);
    EXPECT_LT(uv[0], c.width);
    EXPECT_GT(uv[1], 0.0);
    EXPECT_LT(uv[1], c.height);
  }
}

}  // namespace
}  // namespace avm::rig
