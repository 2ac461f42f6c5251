// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Shading of one camera ray in the garage: radiance = diffuse + specular.
//
// A ray from the camera centre meets, first, an occluder (OccluderSet), the floor (z = 0), the
// ceiling (z = World::ceiling_height_m) or nothing within RenderParams::max_ray_m.
// - Floor: albedo = bare concrete (FloorTexture::albedo) where unpainted, paint_albedo ×
//   white_rgb / yellow_rgb where painted, mixed by the paint amounts integrated over the camera
//   pixel's footprint on the floor (pixel_angle · t across, pixel_angle · t / |d_z| along the
//   ray's ground direction, t the ray length; an elongated footprint as 2 or 4 taps at the
//   floor points of slices of the pixel). Diffuse = light_rgb ⊙ albedo ·
//   (ambient + lamp irradiance) / π. Specular: the glossy floor reflects each lamp sample
//   through an isotropic GGX microfacet lobe (roughness α = floor_roughness, Schlick Fresnel
//   with F0 = fresnel_f0, Smith–Schlick shadowing), seen from the camera centre, weighted by
//   the gloss (floor_gloss on concrete, paint_gloss on paint). Its highlights are long streaks
//   along the line from the camera to the lamp's mirror image. Specular is achromatic (× light
//   colour); it is returned separately so that a flare-free image is the same image without it.
// - Occluders: albedo · (ambient + a fraction of the floor irradiance below), darker low down.
// - Ceiling: dark, with the lamps' tubes bright (Lighting::ceiling_emission).
// Label: the floor point's marking class (FloorTexture::marking_class), 255 off the floor.
//
// The World passed to the constructor must outlive the Shader.
//
// Frames: world (world.h); rays in the camera's optical frame. Thread-safety: Shader is
// immutable after construction; prepare() writes only its output; shade() is const and may be
// called from many threads on the same CameraFrame.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_SHADING_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_SHADING_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "plugins/sources/garage_sim/sim/floor_texture.h"
#include "plugins/sources/garage_sim/sim/lighting.h"
#include "plugins/sources/garage_sim/sim/occluders.h"
#include "plugins/sources/garage_sim/sim/render_params.h"
#include "plugins/sources/garage_sim/sim/sim_camera.h"
#include "plugins/sources/garage_sim/sim/trajectory.h"
#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

constexpr uint8_t kIgnoreLabel = 255;

struct Radiance {
  Eigen::Array3f diffuse = Eigen::Array3f::Zero();  // linear RGB
  float specular = 0.0f;  // achromatic specular radiance (already × gloss); 0 off the floor
  float gloss = 0.0f;     // specular weight at the floor point (0 off the floor)
  uint8_t label = kIgnoreLabel;
  bool floor = false;
};

// One camera at its exposure time.
struct CameraFrame {
  Eigen::Isometry3d T_world_cam = Eigen::Isometry3d::Identity();
  Eigen::Matrix3f R_world_cam = Eigen::Matrix3f::Identity();
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  // [m] world
  OccluderSet occluders;
  std::vector<int> lamps;  // lamps reflected by the floor (within lamp_range_m)
};

class Shader {
 public:
  Shader(const World& world, const RenderParams& params);

  // The camera at vehicle state `state` (its exposure stamp): pose, occluders within
  // `occluder_range_m` (default: RenderParams::occluder_range_m when < 0), lamps.
  void prepare(const SimCamera& camera, const VehicleState& state, CameraFrame* frame,
               double occluder_range_m = -1.0) const;
  // The radiance along unit ray d_cam (optical frame). pixel_angle [rad]: the pixel's angular
  // size (footprint). Only the boxes `candidates[0..count)` are tested. exact_specular: evaluate
  // the specular term here (else 0, and the caller multiplies `gloss` by its own field).
  // floor_taps: at most this many slices (2 or 4) of an elongated footprint are sampled.
  void shade(const CameraFrame& frame, const Eigen::Vector3f& d_cam, float pixel_angle,
             const uint16_t* candidates, int count, bool exact_specular, int floor_taps,
             Radiance* out) const;
  // Where unit ray d_cam meets the floor, ignoring occluders; false if it does not within
  // max_ray_m.
  bool floor_point(const CameraFrame& frame, const Eigen::Vector3f& d_cam,
                   Eigen::Vector3f* p_world) const;
  // Specular radiance of gloss-1 floor at floor point p_world seen from the camera centre.
  float floor_specular(const CameraFrame& frame, const Eigen::Vector3f& p_world) const;

  const World& world() const { return *world_; }
  const RenderParams& params() const { return params_; }
  const FloorTexture& texture() const { return texture_; }
  const Lighting& lighting() const { return lighting_; }
  // Luminance weights (BT.601) applied to linear RGB, and the light's luminance.
  static float luminance(const Eigen::Array3f& rgb) {
    return 0.299f * rgb[0] + 0.587f * rgb[1] + 0.114f * rgb[2];
  }
  float light_luminance() const { return luminance(light_); }
  const Eigen::Array3f& light_rgb() const { return light_; }

 private:
  PaintSample paint_over_pixel(const CameraFrame& frame, const Eigen::Vector3f& d, float t,
                               const Eigen::Vector3f& p, float pixel_angle, int taps) const;

  const World* world_;
  RenderParams params_;
  FloorTexture texture_;
  Lighting lighting_;
  Eigen::Array3f light_, white_, yellow_;
  float alpha2_ = 0.0f, tan_cut_ = 0.0f;
};

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_SHADING_H_
