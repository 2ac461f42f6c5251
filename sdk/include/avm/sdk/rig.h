// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The run's rig as a plugin sees it (docs/rig.md; DESIGN.md §4, §5): an owning C++ copy of the
// avm_rig_view the kernel passes at create (API minor 3), and the way back to a view.
//
// A plugin reads it through PluginContext::rig() (null when the host has none, as in
// `avm-slam plugins --check`): a stitcher takes its cameras and BEV geometry from it, a flare
// remover the cameras' positions in the BEV, a fusion mode T_base_imu and the wheels. Camera
// models are created from `model` and `model_params` through Host::create.
//
// Frames: base_link x forward, y left, z up at the rear-axle centre on the floor; a camera's pose
// is that of its optical frame (z along the axis, x right, y down). Pose::T_a_b maps b into a.
#ifndef AVM_SDK_RIG_H_
#define AVM_SDK_RIG_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/params.h"

namespace avm::sdk {

// The BEV image's virtual camera (DESIGN.md §5): u to the vehicle's right (-y), v to the rear
// (-x), base_link at base_link_px.
struct BevGeometry {
  int32_t width_px = 0;
  int32_t height_px = 0;
  double metres_per_pixel = 0.0;         // [m/px]
  std::array<double, 2> base_link_px{};  // [px]

  // The BEV pixel (u, v) [px] of the floor point (x, y) in base_link [m].
  std::array<double, 2> pixel_from_base(double x, double y) const {
    return {base_link_px[0] - y / metres_per_pixel, base_link_px[1] - x / metres_per_pixel};
  }
  // The floor point (x, y) in base_link [m] seen at BEV pixel (u, v) [px] (paper Eq. 3-4).
  std::array<double, 2> base_from_pixel(double u, double v) const {
    return {(base_link_px[1] - v) * metres_per_pixel, (base_link_px[0] - u) * metres_per_pixel};
  }
};

struct RigCamera {
  std::string name;
  std::string model;      // camera-model plugin
  ParamSet model_params;  // the model's parameters, width and height included
  int32_t width = 0;      // [px]
  int32_t height = 0;     // [px]
  avm_pose T_base_cam{{0, 0, 0}, {0, 0, 0, 1}};  // base_link ← <name>_optical
  double time_offset_s = 0.0;                    // [s]
};

struct RigImu {
  avm_pose T_base_imu{{0, 0, 0}, {0, 0, 0, 1}};
  double time_offset_s = 0.0;  // [s]
};

struct RigWheels {
  std::array<double, 4> radii_m{};  // [m] FL FR RL RR
  int64_t ticks_per_revolution = 0;
  double front_track_m = 0.0;  // [m]
  double rear_track_m = 0.0;   // [m]
  double wheelbase_m = 0.0;    // [m]
  double time_offset_s = 0.0;  // [s]
};

class Rig {
 public:
  std::string name;
  std::vector<RigCamera> cameras;  // rig order: the order of a camera set's images
  BevGeometry bev;
  std::optional<RigImu> imu;
  std::optional<RigWheels> wheels;

  // Index of the camera named `camera_name`, -1 when the rig has none.
  int find_camera(const std::string& camera_name) const {
    for (size_t i = 0; i < cameras.size(); ++i) {
      if (cameras[i].name == camera_name) {
        return static_cast<int>(i);
      }
    }
    return -1;
  }

  // A deep copy of a view (strings and parameters copied).
  static Rig FromView(const avm_rig_view& view) {
    Rig rig;
    rig.name = view.name != nullptr ? view.name : "";
    for (size_t i = 0; i < view.camera_count; ++i) {
      const avm_rig_camera& c = view.cameras[i];
      RigCamera camera;
      camera.name = c.name != nullptr ? c.name : "";
      camera.model = c.model != nullptr ? c.model : "";
      if (c.model_params != nullptr) {
        for (size_t k = 0; k < c.model_params->count; ++k) {
          const avm_param& p = c.model_params->items[k];
          camera.model_params.set(p.name != nullptr ? p.name : "", ParamValue::FromView(p.value));
        }
      }
      camera.width = c.width;
      camera.height = c.height;
      camera.T_base_cam = c.T_base_cam;
      camera.time_offset_s = c.time_offset_s;
      rig.cameras.push_back(std::move(camera));
    }
    rig.bev.width_px = view.bev.width_px;
    rig.bev.height_px = view.bev.height_px;
    rig.bev.metres_per_pixel = view.bev.metres_per_pixel;
    rig.bev.base_link_px = {view.bev.base_link_px[0], view.bev.base_link_px[1]};
    if (view.has_imu != 0) {
      rig.imu = RigImu{view.T_base_imu, view.imu_time_offset_s};
    }
    if (view.has_wheels != 0) {
      RigWheels w;
      for (int i = 0; i < 4; ++i) {
        w.radii_m[i] = view.wheel_radii_m[i];
      }
      w.ticks_per_revolution = view.ticks_per_revolution;
      w.front_track_m = view.front_track_m;
      w.rear_track_m = view.rear_track_m;
      w.wheelbase_m = view.wheelbase_m;
      w.time_offset_s = view.wheels_time_offset_s;
      rig.wheels = w;
    }
    return rig;
  }

  // A view of this rig, valid while it lives and is not modified.
  const avm_rig_view* view() const {
    camera_views_.clear();
    for (const RigCamera& c : cameras) {
      avm_rig_camera v{};
      v.name = c.name.c_str();
      v.model = c.model.c_str();
      v.model_params = c.model_params.view();
      v.width = c.width;
      v.height = c.height;
      v.T_base_cam = c.T_base_cam;
      v.time_offset_s = c.time_offset_s;
      camera_views_.push_back(v);
    }
    view_ = avm_rig_view{};
    view_.struct_size = sizeof view_;
    view_.api_minor = AVM_ABI_MINOR;
    view_.name = name.c_str();
    view_.cameras = camera_views_.empty() ? nullptr : camera_views_.data();
    view_.camera_count = camera_views_.size();
    view_.bev = avm_bev_geometry{bev.width_px,
                                 bev.height_px,
                                 bev.metres_per_pixel,
                                 {bev.base_link_px[0], bev.base_link_px[1]}};
    if (imu) {
      view_.has_imu = 1;
      view_.T_base_imu = imu->T_base_imu;
      view_.imu_time_offset_s = imu->time_offset_s;
    }
    if (wheels) {
      view_.has_wheels = 1;
      for (int i = 0; i < 4; ++i) {
        view_.wheel_radii_m[i] = wheels->radii_m[i];
      }
      view_.ticks_per_revolution = wheels->ticks_per_revolution;
      view_.front_track_m = wheels->front_track_m;
      view_.rear_track_m = wheels->rear_track_m;
      view_.wheelbase_m = wheels->wheelbase_m;
      view_.wheels_time_offset_s = wheels->time_offset_s;
    }
    return &view_;
  }

 private:
  mutable std::vector<avm_rig_camera> camera_views_;
  mutable avm_rig_view view_{};
};

}  // namespace avm::sdk

#endif  // AVM_SDK_RIG_H_
