// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Shared by the renderer's tests: the rig of configs/rigs/sim_garage.yaml with its fisheyes
// created through the plugin registry (kannala_brandt, as the garage_sim plugin does), a small
// hand-made garage (slot lines, a dashed lane line, an arrow, zebra stripes, a pillar, a parked
// car, two lamp rows) and vehicle states.
#ifndef AVM_TESTS_PLUGINS_SOURCES_GARAGE_SIM_RENDER_TEST_SUPPORT_H_
#define AVM_TESTS_PLUGINS_SOURCES_GARAGE_SIM_RENDER_TEST_SUPPORT_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "framework/plugin/plugin_registry.h"
#include "plugins/sources/garage_sim/sim/bev_lookup.h"
#include "plugins/sources/garage_sim/sim/sim_camera.h"
#include "plugins/sources/garage_sim/sim/trajectory.h"
#include "plugins/sources/garage_sim/sim/world.h"
#include "tests/support/build_tree_registry.h"

namespace avm::sim::testing {

inline const avm::plugin::PluginRegistry& registry() { return avm::testing::build_tree_registry(); }

// R = Rz(yaw) Ry(pitch) Rx(roll), degrees (configs/rigs/sim_garage.yaml, rig_pose.h).
inline Eigen::Isometry3d pose_rpy_deg(const Eigen::Vector3d& t, double r, double p, double y) {
  constexpr double kDeg = M_PI / 180.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(y * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(p * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(r * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = t;
  return T;
}

struct RigCamera {
  std::string name;
  Eigen::Isometry3d T_base_cam;
};

// The four fisheyes of sim_garage.yaml.
inline std::vector<RigCamera> sim_garage_rig() {
  return {{"front", pose_rpy_deg({3.7, 0.0, 0.8}, -125.0, 0.0, -90.0)},
          {"left", pose_rpy_deg({2.0, 1.0, 1.0}, -135.0, 0.0, 0.0)},
          {"rear", pose_rpy_deg({-1.0, 0.0, 0.9}, -125.0, 0.0, 90.0)},
          {"right", pose_rpy_deg({2.0, -1.0, 1.0}, -135.0, 0.0, 180.0)}};
}

// A kannala_brandt instance with the rig's intrinsics scaled by `scale` (1: 1280×960).
inline std::shared_ptr<avm::plugin::PluginInstance> camera_model(double scale) {
  const auto real = [](double v) { return avm::sdk::ParamValue::Double(v); };
  const avm::sdk::ParamSet params =
      avm::sdk::ParamSet()
          .set("fx", real(330.0 * scale))
          .set("fy", real(330.0 * scale))
          .set("cx", real((639.5 + 0.5) * scale - 0.5))
          .set("cy", real((479.5 + 0.5) * scale - 0.5))
          .set("k1", real(0.02))
          .set("k2", real(-0.005))
          .set("k3", real(0.0))
          .set("k4", real(0.0))
          .set("width", avm::sdk::ParamValue::Int(static_cast<int64_t>(std::lround(1280 * scale))))
          .set("height", avm::sdk::ParamValue::Int(static_cast<int64_t>(std::lround(960 * scale))));
  return std::make_shared<avm::plugin::PluginInstance>(
      registry().create(AVM_FAMILY_CAMERA_MODEL, "kannala_brandt", params));
}

inline avm::sdk::CameraModel client(const avm::plugin::PluginInstance& instance) {
  return instance.client<avm::sdk::CameraModel, avm_camera_model_table>();
}

// The rig's cameras as the renderer sees them, at `scale` of 1280×960.
inline std::vector<SimCamera> sim_cameras(double scale) {
  std::vector<SimCamera> cameras;
  for (const RigCamera& rig : sim_garage_rig()) {
    const std::shared_ptr<avm::plugin::PluginInstance> instance = camera_model(scale);
    const avm::sdk::CameraModel model = client(*instance);
    const avm::sdk::ImageSize size = model.image_size();
    cameras.push_back(make_sim_camera(
        rig.name, rig.T_base_cam, size.width, size.height,
        [model](const double* uv, size_t n, double* rays, uint8_t* valid) {
          model.unproject(uv, n, rays, valid);
        },
        [instance, model](const Eigen::Vector3d& p, Eigen::Vector2d* uv) {
          avm::sdk::Vec2 out{};
          const bool ok = model.project({p.x(), p.y(), p.z()}, &out);
          *uv = Eigen::Vector2d(out[0], out[1]);
          return ok;
        }));
  }
  return cameras;
}

// The BEV at `scale` of the paper's (1: 1354×1632 at 0.010524 m/px).
inline BevGeometry bev_geometry(double scale) {
  BevGeometry g;
  g.width = static_cast<int>(std::lround(1354 * scale));
  g.height = static_cast<int>(std::lround(1632 * scale));
  g.metres_per_pixel = 0.010524 / scale;
  g.base_link_px = {0.5 * g.width - 0.5, 0.5 * g.height - 0.5 + 1.4 / g.metres_per_pixel};
  return g;
}

inline Polygon rect(double x0, double x1, double y0, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

inline Marking marking(MarkingClass cls, PaintColor color, std::vector<Polygon> polygons) {
  Marking m;
  m.cls = cls;
  m.color = color;
  m.polygons = std::move(polygons);
  return m;
}

// A 40 × 30 m garage; the car stands at (15, 15) heading +x (vehicle_at below).
inline World small_garage(bool lamps) {
  World w;
  w.seed = 7;
  w.length_m = 40.0;
  w.width_m = 30.0;
  w.ceiling_height_m = 2.8;
  for (double x = 8.0; x <= 24.0; x += 2.5) {
    w.markings.push_back(marking(MarkingClass::kParkingSlotLine, PaintColor::kWhite,
                                 {rect(x, x + 0.15, 17.6, 22.6), rect(x, x + 0.15, 7.4, 12.4)}));
  }
  w.markings.push_back(marking(MarkingClass::kParkingSlotLine, PaintColor::kWhite,
                               {rect(8.0, 24.15, 17.45, 17.6), rect(8.0, 24.15, 12.4, 12.55)}));
  std::vector<Polygon> dashes;
  for (double x = 4.0; x < 30.0; x += 4.0) {
    dashes.push_back(rect(x, x + 2.0, 16.3, 16.42));
  }
  w.markings.push_back(marking(MarkingClass::kLaneLine, PaintColor::kYellow, dashes));
  // An arrow ahead of the car pointing +x: shaft and head.
  w.markings.push_back(marking(MarkingClass::kArrow, PaintColor::kWhite,
                               {{{21.0, 14.85},
                                 {22.6, 14.85},
                                 {22.6, 14.6},
                                 {23.6, 15.0},
                                 {22.6, 15.4},
                                 {22.6, 15.15},
                                 {21.0, 15.15}}}));
  std::vector<Polygon> zebra;
  for (double y = 13.2; y < 16.8; y += 0.9) {
    zebra.push_back(rect(9.0, 11.0, y, y + 0.45));
  }
  w.markings.push_back(marking(MarkingClass::kZebraCrossing, PaintColor::kWhite, zebra));
  Box pillar;
  pillar.kind = Box::Kind::kPillar;
  pillar.centre = {14.4, 11.8};
  pillar.half_size = {0.3, 0.3};
  pillar.height = 2.8;
  pillar.albedo = 0.35;
  w.boxes.push_back(pillar);
  Box car;
  car.kind = Box::Kind::kParkedCar;
  car.centre = {19.3, 20.1};
  car.yaw = M_PI / 2;
  car.half_size = {2.3, 0.9};
  car.height = 1.5;
  car.albedo = 0.25;
  w.boxes.push_back(car);
  if (lamps) {
    for (double x = 1.0; x < 40.0; x += 3.5) {
      for (const double y : {12.0, 18.5}) {
        Lamp l;
        l.position = {x, y, 2.75};
        l.yaw = 0.0;
        l.length = 1.2;
        w.lamps.push_back(l);
      }
    }
  }
  return w;
}

inline VehicleState vehicle_at(double x, double y, double yaw, int64_t stamp_ns = 0,
                               double pitch = 0.0, double roll = 0.0) {
  VehicleState s;
  s.stamp_ns = stamp_ns;
  s.x = x;
  s.y = y;
  s.yaw = yaw;
  s.pitch = pitch;
  s.roll = roll;
  s.T_world_base = Eigen::Isometry3d::Identity();
  s.T_world_base.translation() = Eigen::Vector3d(x, y, 0.0);
  s.T_world_base.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return s;
}

}  // namespace avm::sim::testing

#endif  // AVM_TESTS_PLUGINS_SOURCES_GARAGE_SIM_RENDER_TEST_SUPPORT_H_
