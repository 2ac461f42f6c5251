// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The garage's light: ceiling tube lamps (World::lamps) and a uniform ambient term.
//
// Each tube is `lamp_samples` point emitters spread along its length, emitting downwards with
// intensity ∝ cos(angle from the vertical): a floor point at distance d, height difference h
// below a sample of intensity I receives E = I · h² / d⁴ (cos at the lamp × cos at the floor /
// d²). The lamps' floor irradiance is precomputed on a 0.5 m grid (lamps within 15 m) and
// interpolated bilinearly; specular reflections are evaluated per point by the shader from the
// samples of the lamps returned by lamps_near().
//
// Units: [m] world frame; irradiance and radiance in the renderer's linear units
// (RenderParams::lamp_intensity scales every lamp). Thread-safety: immutable after
// construction; const methods may be called from any thread.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_LIGHTING_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_LIGHTING_H_

#include <Eigen/Core>
#include <vector>

#include "plugins/sources/garage_sim/sim/render_params.h"
#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

struct LampSamples {
  Eigen::Vector3f centre;    // [m] world
  float half_length = 0.0f;  // [m]
  float cos_yaw = 1.0f, sin_yaw = 0.0f;
  float intensity = 0.0f;    // of each sample
  int first = 0, count = 0;  // into Lighting::samples()
};

class Lighting {
 public:
  Lighting(const World& world, const RenderParams& params);

  // Irradiance of the floor at (x, y) from the lamps (ambient excluded).
  float floor_irradiance(float x, float y) const;
  // Indices of the lamps whose centre lies within `radius` [m] (ground distance) of (x, y),
  // appended to `out` in increasing index order.
  void lamps_near(float x, float y, float radius, std::vector<int>* out) const;
  // Radiance of the ceiling seen at (x, y): a lamp's emission inside its tube, else 0.
  float ceiling_emission(float x, float y) const;

  const std::vector<LampSamples>& lamps() const { return lamps_; }
  const std::vector<Eigen::Vector3f>& samples() const { return samples_; }

 private:
  std::vector<LampSamples> lamps_;
  std::vector<Eigen::Vector3f> samples_;
  std::vector<float> emission_;  // per lamp
  float lamp_width_ = 0.12f;
  // Lamp index: a grid of cells holding lamp indices.
  float grid_cell_ = 4.0f, grid_origin_x_ = 0.0f, grid_origin_y_ = 0.0f;
  int grid_nx_ = 0, grid_ny_ = 0;
  std::vector<int> grid_start_, grid_items_;
  // Irradiance map.
  static constexpr float kInvMapCell = 2.0f;
  float map_cell_ = 1.0f / kInvMapCell, map_origin_ = -5.0f;
  int map_nx_ = 0, map_ny_ = 0;
  std::vector<float> map_;
};

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_LIGHTING_H_
