// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/rig_schema.h"

#include <string>

#include "framework/rig/bev_geometry.h"
#include "framework/rig/rig.h"

namespace avm::rig {
namespace {

using config::Field;
using config::Presence;
using config::value_field;
using sdk::ParamSpec;

constexpr double kMaxTimeOffset = 1.0;  // [s]

// {translation, rpy_deg} or {matrix}; the loader checks which and that a matrix is rigid.
Field pose_field(std::string name, const std::string& frames, Presence presence) {
  return config::section_field(
      std::move(name), frames + "; {translation, rpy_deg} or {matrix}",
      {value_field(ParamSpec::Array("translation", 1, 3, {0.0, 0.0, 0.0}, "m",
                                    "position of the frame's origin"),
                   Presence::kOptional),
       value_field(ParamSpec::Array("rpy_deg", 1, 3, {0.0, 0.0, 0.0}, "deg",
                                    "fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)"),
                   Presence::kOptional),
       value_field(ParamSpec::Array("matrix", 4, 4, {}, "",
                                    "the transform, 4x4 row-major (rows or 16 values)"),
                   Presence::kOptional)},
      presence);
}

Field time_offset_field() {
  return value_field(
      ParamSpec::Double("time_offset_s", 0.0, "s", "added to the sensor's stamps to give base time")
          .range(-kMaxTimeOffset, kMaxTimeOffset));
}

Field build() {
  const BevGeometry bev;
  return config::section_field(
      "", "a rig",
      {
          value_field(ParamSpec::Int("rig_version", kRigVersion, "",
                                     "version of this file's schema; this build reads 1")
                          .range(kRigVersion, kRigVersion),
                      Presence::kRequired),
          value_field(ParamSpec::String("name", "", "the vehicle or dataset, for messages")),
          config::records_field(
              "cameras", "the cameras, in any order",
              {value_field(ParamSpec::String("name", "", "names the frame <name>_optical"),
                           Presence::kRequired),
               config::plugin_name_field("model", AVM_FAMILY_CAMERA_MODEL,
                                         "the camera_model plugin", false),
               config::plugin_params_field("params", "model",
                                           "the model's parameters; absent ones take the "
                                           "plugin's default"),
               value_field(ParamSpec::Int("width", 0, "px", "image width").range(1, 16384),
                           Presence::kRequired),
               value_field(ParamSpec::Int("height", 0, "px", "image height").range(1, 16384),
                           Presence::kRequired),
               pose_field("T_base_cam",
                          "base_link <- <name>_optical (z along the axis, x right, y down)",
                          Presence::kRequired),
               time_offset_field()},
              "name", {"name"}, 1, "", Presence::kRequired),
          config::section_field(
              "bev", "the bird's-eye view and its virtual camera (DESIGN §5)",
              {value_field(ParamSpec::Int("width_px", bev.width_px, "px", "BEV image width")
                               .range(16, 16384)),
               value_field(ParamSpec::Int("height_px", bev.height_px, "px", "BEV image height")
                               .range(16, 16384)),
               value_field(ParamSpec::Double("metres_per_pixel", bev.metres_per_pixel, "m/px",
                                             "BEV scale m; K = [[1/m, 0, c_u], [0, 1/m, c_v], "
                                             "[0, 0, 1]]")
                               .range(1e-4, 1.0)),
               value_field(ParamSpec::Array("base_link_px", 1, 2, {}, "px",
                                            "pixel (c_u, c_v) of base_link; default: the "
                                            "image centre"),
                           Presence::kOptional)}),
          config::section_field("imu", "the IMU; absent: none",
                                {pose_field("T_base_imu", "base_link <- imu", Presence::kRequired),
                                 time_offset_field()},
                                Presence::kOptional),
          config::section_field(
              "wheels", "wheel odometry; absent: none",
              {value_field(ParamSpec::Array("radii_m", 1, 4, {}, "m",
                                            "front left, front right, rear left, rear right")
                               .range(0.05, 5.0),
                           Presence::kRequired),
               value_field(ParamSpec::Int("ticks_per_revolution", 0, "",
                                          "encoder ticks per wheel revolution")
                               .range(1, 1000000),
                           Presence::kRequired),
               value_field(ParamSpec::Double("front_track_m", 0.0, "m",
                                             "between the front wheels' contact points")
                               .range(0.1, 5.0),
                           Presence::kRequired),
               value_field(ParamSpec::Double("rear_track_m", 0.0, "m",
                                             "between the rear wheels' contact points")
                               .range(0.1, 5.0),
                           Presence::kRequired),
               value_field(ParamSpec::Double("wheelbase_m", 0.0, "m", "front to rear axle")
                               .range(0.1, 10.0),
                           Presence::kRequired),
               time_offset_field()},
              Presence::kOptional),
          pose_field("T_base_vehicle",
                     "base_link <- a tool's vehicle frame, where that is not REP-103",
                     Presence::kOptional),
      });
}

}  // namespace

const config::Field& rig_schema() {
  static const config::Field schema = build();
  return schema;
}

}  // namespace avm::rig
