// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/render_params.h"

namespace avm::sim {
namespace {

struct Checker {
  std::vector<std::string> problems;
  void require(bool ok, const std::string& key, const std::string& what) {
    if (!ok) {
      problems.push_back(key + ": " + what);
    }
  }
};

bool in_unit(const Eigen::Vector3d& v) { return v.minCoeff() >= 0.0 && v.maxCoeff() <= 2.0; }

}  // namespace

std::vector<std::string> validate_render_params(const RenderParams& p) {
  Checker c;
  c.require(p.ambient >= 0.0, "render.ambient", "must be >= 0");
  c.require(p.lamp_intensity >= 0.0, "render.lamp_intensity", "must be >= 0");
  c.require(p.lamp_samples >= 1 && p.lamp_samples <= 16, "render.lamp_samples",
            "must be in [1, 16]");
  c.require(p.lamp_range_m > 0.0, "render.lamp_range_m", "must be > 0");
  c.require(p.lamp_emission >= 0.0, "render.lamp_emission", "must be >= 0");
  c.require(p.lamp_width_m > 0.0, "render.lamp_width_m", "must be > 0");
  c.require(p.ceiling_albedo >= 0.0 && p.ceiling_albedo <= 1.0, "render.ceiling_albedo",
            "must be in [0, 1]");
  c.require(p.floor_albedo > 0.0 && p.floor_albedo <= 1.0, "render.floor_albedo",
            "must be in (0, 1]");
  c.require(p.floor_albedo_variation >= 0.0 && p.floor_albedo_variation < 1.0,
            "render.floor_albedo_variation", "must be in [0, 1)");
  c.require(p.floor_roughness > 0.0 && p.floor_roughness <= 1.0, "render.floor_roughness",
            "must be in (0, 1]");
  c.require(p.floor_gloss >= 0.0, "render.floor_gloss", "must be >= 0");
  c.require(p.paint_gloss >= 0.0, "render.paint_gloss", "must be >= 0");
  c.require(p.fresnel_f0 >= 0.0 && p.fresnel_f0 <= 1.0, "render.fresnel_f0", "must be in [0, 1]");
  c.require(p.paint_albedo > 0.0 && p.paint_albedo <= 1.0, "render.paint_albedo",
            "must be in (0, 1]");
  c.require(in_unit(p.white_rgb), "render.white_rgb", "each component must be in [0, 2]");
  c.require(in_unit(p.yellow_rgb), "render.yellow_rgb", "each component must be in [0, 2]");
  c.require(in_unit(p.light_rgb), "render.light_rgb", "each component must be in [0, 2]");
  c.require(p.texel_m >= 0.002 && p.texel_m <= 0.05, "render.texel_m", "must be in [0.002, 0.05]");
  c.require(p.albedo_cell_m >= 0.02 && p.albedo_cell_m <= 1.0, "render.albedo_cell_m",
            "must be in [0.02, 1]");
  c.require(p.occluder_range_m > 0.0, "render.occluder_range_m", "must be > 0");
  c.require(p.max_ray_m > 1.0, "render.max_ray_m", "must be > 1");
  c.require(p.ego.max_x_m > p.ego.min_x_m, "render.ego.max_x_m", "must be > render.ego.min_x_m");
  c.require(p.ego.half_width_m > 0.0, "render.ego.half_width_m", "must be > 0");
  c.require(p.ego.max_z_m > p.ego.min_z_m && p.ego.min_z_m >= 0.0, "render.ego.max_z_m",
            "must be > render.ego.min_z_m >= 0");
  c.require(p.ego.albedo >= 0.0 && p.ego.albedo <= 1.0, "render.ego.albedo", "must be in [0, 1]");
  c.require(p.vignetting >= 0.0 && p.vignetting < 1.0, "render.vignetting", "must be in [0, 1)");
  c.require(p.read_noise >= 0.0 && p.read_noise < 0.5, "render.read_noise", "must be in [0, 0.5)");
  c.require(p.shot_noise >= 0.0 && p.shot_noise < 0.5, "render.shot_noise", "must be in [0, 0.5)");
  c.require(p.gamma >= 1.0 && p.gamma <= 4.0, "render.gamma", "must be in [1, 4]");
  c.require(p.exposure_target > 0.0 && p.exposure_target < 1.0, "render.exposure_target",
            "must be in (0, 1)");
  c.require(p.exposure_time_constant_s >= 0.0, "render.exposure_time_constant_s", "must be >= 0");
  c.require(p.exposure_jitter >= 0.0 && p.exposure_jitter < 0.5, "render.exposure_jitter",
            "must be in [0, 0.5)");
  c.require(p.min_gain > 0.0 && p.max_gain > p.min_gain, "render.max_gain",
            "must be > render.min_gain > 0");
  c.require(p.bev_specular_step_px >= 1 && p.bev_specular_step_px <= 64,
            "render.bev_specular_step_px", "must be in [1, 64]");
  c.require(p.fisheye_specular_step_px >= 1 && p.fisheye_specular_step_px <= 64,
            "render.fisheye_specular_step_px", "must be in [1, 64]");
  return c.problems;
}

}  // namespace avm::sim
