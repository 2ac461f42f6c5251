// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/camera_response.h"

namespace avm::sim {
namespace {

float ray_angle(const float* a, const float* b) {
  const float dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return std::acos(std::clamp(dot, -1.0f, 1.0f));
}

}  // namespace

CameraTables make_camera_tables(const SimCamera& camera, const RenderParams& params) {
  CameraTables tables;
  const int w = camera.width, h = camera.height;
  const size_t n = static_cast<size_t>(w) * h;
  tables.vignette.assign(n, 0.0f);
  tables.pixel_angle.assign(n, 0.0f);
  const float strength = static_cast<float>(params.vignetting);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * w + u;
      if (camera.ray_valid[i] == 0) {
        continue;
      }
      const float* r = &camera.rays[3 * i];
      const float theta = std::acos(std::clamp(r[2], -1.0f, 1.0f)) / static_cast<float>(M_PI_2);
      tables.vignette[i] = std::max(0.05f, 1.0f - strength * theta * theta);
      // Neighbours towards the image centre side that have rays (either direction works).
      const int du = u + 1 < w && camera.ray_valid[i + 1] != 0 ? 1 : -1;
      const int dv = v + 1 < h && camera.ray_valid[i + w] != 0 ? 1 : -1;
      const int iu = static_cast<int>(i) + du, iv = static_cast<int>(i) + dv * w;
      float au = 0.0f, av = 0.0f;
      if (u + du >= 0 && u + du < w && camera.ray_valid[iu] != 0) {
        au = ray_angle(r, &camera.rays[3 * static_cast<size_t>(iu)]);
      }
      if (v + dv >= 0 && v + dv < h && camera.ray_valid[iv] != 0) {
        av = ray_angle(r, &camera.rays[3 * static_cast<size_t>(iv)]);
      }
      if (au <= 0.0f) {
        au = av;
      }
      if (av <= 0.0f) {
        av = au;
      }
      tables.pixel_angle[i] = std::sqrt(au * av);
    }
  }
  return tables;
}

CameraResponse::CameraResponse(const RenderParams& params)
    : rng_(params.seed, RngStream::kPixelNoise),
      shot_(static_cast<float>(params.shot_noise)),
      read2_(static_cast<float>(params.read_noise * params.read_noise)),
      tone_(kToneSize) {
  for (int i = 0; i < kToneSize; ++i) {
    const double v = static_cast<double>(i) / (kToneSize - 1);
    tone_[i] = static_cast<uint8_t>(
        std::min(255.0, std::floor(255.0 * std::pow(v, 1.0 / params.gamma) + 0.5)));
  }
}

}  // namespace avm::sim
