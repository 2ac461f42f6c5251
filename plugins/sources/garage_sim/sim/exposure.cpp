// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/exposure.h"

#include <algorithm>
#include <cmath>

#include "plugins/sources/garage_sim/sim/rng.h"

namespace avm::sim {
namespace {
constexpr int kMeterStep = 32;  // [px]
constexpr double kFlicker = 0.005;
}  // namespace

AutoExposure::AutoExposure(int cameras, const RenderParams& params)
    : params_(params), cameras_(static_cast<size_t>(std::max(0, cameras))) {
  const CounterRng rng(params.seed, RngStream::kExposure);
  for (size_t c = 0; c < cameras_.size(); ++c) {
    cameras_[c].target =
        params.exposure_target * (1.0 + params.exposure_jitter * (2.0 * rng.uniform(0, c) - 1.0));
  }
}

float AutoExposure::update(int camera, uint64_t frame, int64_t stamp_ns, double metered_mean) {
  State& s = cameras_[camera];
  if (s.started && s.frame == frame) {
    return s.gain;
  }
  const double mean = std::max(metered_mean, 1e-6);
  double gain = s.target / mean;
  if (s.started) {
    const double dt = std::max(0.0, static_cast<double>(stamp_ns - s.stamp_ns) * 1e-9);
    const double tau = params_.exposure_time_constant_s;
    const double a = tau > 0.0 ? 1.0 - std::exp(-dt / tau) : 1.0;
    gain = s.gain * std::pow(s.target / (s.gain * mean), a);
  }
  const CounterRng rng(params_.seed, RngStream::kExposure);
  gain *= 1.0 + kFlicker * rng.normal(frame + 1, static_cast<uint64_t>(camera));
  s.gain = static_cast<float>(std::clamp(gain, params_.min_gain, params_.max_gain));
  s.started = true;
  s.frame = frame;
  s.stamp_ns = stamp_ns;
  return s.gain;
}

double meter_camera(const Shader& shader, const CameraFrame& frame, const SimCamera& camera,
                    const CameraTables& tables) {
  const std::vector<CameraBox>& boxes = frame.occluders.boxes();
  std::vector<uint16_t> candidates;
  std::vector<float> values;
  Radiance r;
  for (int v = kMeterStep / 2; v < camera.height; v += kMeterStep) {
    for (int u = kMeterStep / 2; u < camera.width; u += kMeterStep) {
      const size_t i = static_cast<size_t>(v) * camera.width + u;
      if (camera.ray_valid[i] == 0) {
        continue;
      }
      const Eigen::Vector3f d(camera.rays[3 * i], camera.rays[3 * i + 1], camera.rays[3 * i + 2]);
      candidates.clear();
      for (size_t k = 0; k < boxes.size(); ++k) {
        if (boxes[k].cone.everything || boxes[k].cone.axis.dot(d) >= boxes[k].cone.cos_half) {
          candidates.push_back(static_cast<uint16_t>(k));
        }
      }
      shader.shade(frame, d, tables.pixel_angle[i], candidates.data(),
                   static_cast<int>(candidates.size()), true, 2, &r);
      const float lum = Shader::luminance(r.diffuse) + r.specular * shader.light_luminance();
      values.push_back(lum * tables.vignette[i]);
    }
  }
  if (values.empty()) {
    return 0.0;
  }
  // Lamps seen directly would dominate a plain mean: clip samples at 8 × the median.
  std::vector<float> sorted = values;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const float cap = 8.0f * sorted[sorted.size() / 2];
  double sum = 0.0;
  for (const float v : values) {
    sum += std::min(v, cap);
  }
  return sum / static_cast<double>(values.size());
}

}  // namespace avm::sim
