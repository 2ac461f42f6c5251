// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The stitcher's core built from an sdk::Rig with the build tree's camera-model plugins, as the
// plugin builds it, so tests can read the core's lookup table, regions and gains.
#ifndef AVM_TESTS_PLUGINS_AVM_LUT_STITCHER_RIG_STITCHER_H_
#define AVM_TESTS_PLUGINS_AVM_LUT_STITCHER_RIG_STITCHER_H_

#include <memory>
#include <vector>

#include "avm/sdk/sdk.h"
#include "framework/config/registry_plugin_schemas.h"
#include "framework/rig/rig_loader.h"
#include "framework/rig/sdk_rig.h"
#include "plugins/avm/lut_stitcher/lut_stitcher.h"
#include "tests/support/build_tree_registry.h"

namespace avm::testing {

struct RigStitcher {
  std::vector<plugin::PluginInstance> models;
  std::unique_ptr<stitch::LutStitcher> stitcher;
};

// A rig.yaml as the plugin sees it, e.g. AVM_TEST_DATA_DIR "/sim/sim_garage_small_rig.yaml".
inline sdk::Rig load_test_rig(const std::string& path) {
  const config::RegistryPluginSchemas schemas(build_tree_registry());
  return rig::to_sdk_rig(rig::load_rig(path, {}, &schemas).rig);
}

inline Eigen::Isometry3d isometry_of(const avm_pose& pose) {
  const Eigen::Quaterniond q(pose.rotation_xyzw[3], pose.rotation_xyzw[0], pose.rotation_xyzw[1],
                             pose.rotation_xyzw[2]);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.translation[0], pose.translation[1], pose.translation[2]);
  return T;
}

// The rig's cameras as the core's geometry (configuration (b); set .homography for (a)).
inline std::vector<stitch::CameraGeometry> rig_cameras(
    const sdk::Rig& rig, std::vector<plugin::PluginInstance>* models) {
  std::vector<stitch::CameraGeometry> cameras;
  for (const sdk::RigCamera& rc : rig.cameras) {
    models->push_back(
        build_tree_registry().create(AVM_FAMILY_CAMERA_MODEL, rc.model, rc.model_params));
    const auto model = models->back().client<sdk::CameraModel, avm_camera_model_table>();
    stitch::CameraGeometry g;
    g.name = rc.name;
    g.width = rc.width;
    g.height = rc.height;
    g.project = [model](const double* p, size_t n, double* uv, uint8_t* valid) {
      model.project(p, n, uv, valid);
    };
    g.T_base_cam = isometry_of(rc.T_base_cam);
    cameras.push_back(std::move(g));
  }
  return cameras;
}

inline RigStitcher make_rig_stitcher(const sdk::Rig& rig, const stitch::StitcherOptions& options) {
  RigStitcher out;
  std::vector<stitch::CameraGeometry> cameras = rig_cameras(rig, &out.models);
  out.stitcher = std::make_unique<stitch::LutStitcher>(std::move(cameras), rig.bev, options);
  return out;
}

}  // namespace avm::testing

#endif  // AVM_TESTS_PLUGINS_AVM_LUT_STITCHER_RIG_STITCHER_H_
