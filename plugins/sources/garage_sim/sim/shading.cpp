// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/shading.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace avm::sim {
namespace {

constexpr float kInvPi = static_cast<float>(1.0 / M_PI);
// Lobe cut-off: GGX falls below ~1-2 % of its peak beyond tan θ_h = 3 α.
constexpr float kLobeTanFactor = 3.0f;

}  // namespace

Shader::Shader(const World& world, const RenderParams& params)
    : world_(&world),
      params_(params),
      texture_(world, params),
      lighting_(world, params),
      light_(params.light_rgb.cast<float>().array()),
      white_(params.white_rgb.cast<float>().array() * static_cast<float>(params.paint_albedo)),
      yellow_(params.yellow_rgb.cast<float>().array() * static_cast<float>(params.paint_albedo)) {
  const float alpha = static_cast<float>(params.floor_roughness);
  alpha2_ = alpha * alpha;
  tan_cut_ = kLobeTanFactor * alpha;
}

void Shader::prepare(const SimCamera& camera, const VehicleState& state, CameraFrame* frame,
                     double occluder_range_m) const {
  frame->T_world_cam = state.T_world_base * camera.T_base_cam;
  frame->R_world_cam = frame->T_world_cam.linear().cast<float>();
  frame->centre = frame->T_world_cam.translation().cast<float>();
  const double range = occluder_range_m < 0.0 ? params_.occluder_range_m : occluder_range_m;
  frame->occluders.build(*world_, params_, frame->T_world_cam, camera.T_base_cam,
                         static_cast<double>(state.stamp_ns) * 1e-9, range);
  frame->lamps.clear();
  lighting_.lamps_near(frame->centre.x(), frame->centre.y(),
                       static_cast<float>(params_.lamp_range_m), &frame->lamps);
}

bool Shader::floor_point(const CameraFrame& frame, const Eigen::Vector3f& d_cam,
                         Eigen::Vector3f* p_world) const {
  const Eigen::Vector3f d = frame.R_world_cam * d_cam;
  if (d.z() >= -1e-6f) {
    return false;
  }
  const float t = -frame.centre.z() / d.z();
  if (t > params_.max_ray_m) {
    return false;
  }
  *p_world = frame.centre + t * d;
  return true;
}

float Shader::floor_specular(const CameraFrame& frame, const Eigen::Vector3f& p) const {
  Eigen::Vector3f v = frame.centre - p;
  v.normalize();
  const float nv = std::max(v.z(), 1e-3f);
  const float alpha = static_cast<float>(params_.floor_roughness);
  const float k = 0.5f * alpha;
  const float g_v = nv / (nv * (1.0f - k) + k);
  const float f0 = static_cast<float>(params_.fresnel_f0);
  const std::vector<LampSamples>& lamps = lighting_.lamps();
  const std::vector<Eigen::Vector3f>& samples = lighting_.samples();
  float sum = 0.0f;
  for (const int index : frame.lamps) {
    const LampSamples& lamp = lamps[index];
    Eigen::Vector3f l = lamp.centre - p;
    const float dl = l.norm();
    l /= dl;
    const Eigen::Vector3f h = v + l;
    const float hz2 = h.z() * h.z(), h2 = h.squaredNorm();
    // tan²θ_h ≤ limit²: the lobe, widened by the tube's angular half-length (first order).
    const float limit = tan_cut_ + 1.5f * (lamp.half_length / dl) * (1.0f + tan_cut_ * tan_cut_);
    if (h2 - hz2 > limit * limit * hz2) {
      continue;
    }
    for (int s = lamp.first; s < lamp.first + lamp.count; ++s) {
      Eigen::Vector3f ls = samples[s] - p;
      const float d2 = ls.squaredNorm();
      ls /= std::sqrt(d2);
      const Eigen::Vector3f hs = (v + ls).normalized();
      const float nh = hs.z(), vh = std::max(0.0f, v.dot(hs)), nl = ls.z();
      if (nh <= 0.0f || nl <= 0.0f) {
        continue;
      }
      const float q = nh * nh * (alpha2_ - 1.0f) + 1.0f;
      const float distribution = alpha2_ * kInvPi / (q * q);
      const float m = 1.0f - vh, m2 = m * m;
      const float fresnel = f0 + (1.0f - f0) * m2 * m2 * m;
      const float g_l = nl / (nl * (1.0f - k) + k);
      // L = D F G / (4 nl nv) · E_l with E_l = I cos_lamp nl / d², cos_lamp = nl here.
      sum += distribution * fresnel * g_v * g_l * lamp.intensity * nl / (4.0f * nv * d2);
    }
  }
  return sum;
}

// The pixel's footprint on the floor is about pixel_angle · t across the ray and pixel_angle ·
// t / |d_z| along its ground direction. Where it is elongated (> 1.5 : 1), it is sampled as
// `taps` (2 or 4) slices of the pixel, at the floor points of rays through the slices' centres
// (offset towards and away from the horizon), so that the filter is the pixel's own,
// asymmetric footprint: a footprint symmetric on the floor would shift image centroids at
// grazing views.
PaintSample Shader::paint_over_pixel(const CameraFrame& frame, const Eigen::Vector3f& d, float t,
                                     const Eigen::Vector3f& p, float pixel_angle, int taps) const {
  const float minor = pixel_angle * t;
  const float ground = std::sqrt(d.x() * d.x() + d.y() * d.y());
  const float major = minor / std::max(-d.z(), 1e-3f);
  if (major <= 1.5f * minor || ground < 1e-6f) {
    return texture_.sample(p.x(), p.y(), std::max(major, minor));
  }
  // Taps lie within major / 2 of p, each read within 2.2 tap footprints (≤ major) of its tap.
  if (!texture_.may_have_paint(p.x(), p.y(), 0.5f * major + 2.2f * std::max(minor, major))) {
    return {};
  }
  taps = major > 4.0f * minor && taps >= 4 ? 4 : 2;
  // e: unit, perpendicular to d in its vertical plane, towards the horizon.
  const float s = -d.z() / ground;
  const Eigen::Vector3f e(s * d.x(), s * d.y(), ground);
  Eigen::Vector3f tap[4];
  for (int k = 0; k < taps; ++k) {
    const float offset = ((static_cast<float>(k) + 0.5f) / static_cast<float>(taps) - 0.5f);
    const Eigen::Vector3f dk = d + (offset * pixel_angle) * e;
    const float tk = dk.z() < -1e-6f ? -frame.centre.z() / dk.z() : 4.0f * t;
    tap[k] = frame.centre + std::min(tk, 4.0f * t) * dk;
  }
  const float slice = (tap[taps - 1] - tap[0]).norm() / static_cast<float>(taps - 1);
  const float footprint = std::max(minor, slice);
  const float weight = 1.0f / static_cast<float>(taps);
  const FloorTexture::Footprint levels = texture_.footprint_for(footprint);
  PaintSample sum;
  for (int k = 0; k < taps; ++k) {
    const PaintSample sk = texture_.sample_footprint(tap[k].x(), tap[k].y(), levels);
    sum.white += weight * sk.white;
    sum.yellow += weight * sk.yellow;
  }
  return sum;
}

void Shader::shade(const CameraFrame& frame, const Eigen::Vector3f& d_cam, float pixel_angle,
                   const uint16_t* candidates, int count, bool exact_specular, int floor_taps,
                   Radiance* out) const {
  const Eigen::Vector3f d = frame.R_world_cam * d_cam;
  const float max_ray = static_cast<float>(params_.max_ray_m);
  float t_floor = std::numeric_limits<float>::infinity();
  if (d.z() < -1e-6f) {
    t_floor = -frame.centre.z() / d.z();
  }
  float best = std::min(t_floor, max_ray);
  int hit_box = -1;
  BoxHit hit;
  const std::vector<CameraBox>& boxes = frame.occluders.boxes();
  for (int k = 0; k < count; ++k) {
    if (intersect(boxes[candidates[k]], d_cam, &hit) && hit.t < best) {
      best = hit.t;
      hit_box = candidates[k];
    }
  }
  const float ambient = static_cast<float>(params_.ambient);
  out->specular = 0.0f;
  out->gloss = 0.0f;
  out->label = kIgnoreLabel;
  out->floor = false;
  if (hit_box >= 0) {
    intersect(boxes[hit_box], d_cam, &hit);
    const CameraBox& box = boxes[hit_box];
    const Eigen::Vector3f p = frame.centre + hit.t * d;
    const float e_lamps = lighting_.floor_irradiance(p.x(), p.y());
    const float height = std::clamp(p.z() / std::max(box.height, 0.1f), 0.0f, 1.0f);
    const float e = hit.face == 2 ? ambient + 1.2f * e_lamps
                                  : ambient + 0.45f * e_lamps * (0.4f + 0.6f * height);
    out->diffuse = light_ * (box.albedo * e * kInvPi);
    return;
  }
  if (t_floor <= max_ray) {
    const Eigen::Vector3f p = frame.centre + t_floor * d;
    const PaintSample paint = paint_over_pixel(frame, d, t_floor, p, pixel_angle, floor_taps);
    const float painted = std::min(1.0f, paint.white + paint.yellow);
    const float e = ambient + lighting_.floor_irradiance(p.x(), p.y());
    const Eigen::Array3f albedo =
        Eigen::Array3f::Constant(texture_.albedo(p.x(), p.y()) * (1.0f - painted)) +
        white_ * paint.white + yellow_ * paint.yellow;
    out->diffuse = light_ * albedo * (e * kInvPi);
    out->gloss = static_cast<float>(params_.floor_gloss) * (1.0f - painted) +
                 static_cast<float>(params_.paint_gloss) * painted;
    if (exact_specular && out->gloss > 0.0f) {
      out->specular = out->gloss * floor_specular(frame, p);
    }
    out->label = painted > 0.0f ? texture_.marking_class(p.x(), p.y()) : 0;
    out->floor = true;
    return;
  }
  if (d.z() > 1e-6f) {
    const float t = (static_cast<float>(world_->ceiling_height_m) - frame.centre.z()) / d.z();
    if (t <= max_ray) {
      const Eigen::Vector3f p = frame.centre + t * d;
      const float emission = lighting_.ceiling_emission(p.x(), p.y());
      out->diffuse =
          light_ * (static_cast<float>(params_.ceiling_albedo) * ambient * kInvPi + emission);
      return;
    }
  }
  out->diffuse = light_ * (0.05f * ambient);
}

}  // namespace avm::sim
