// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// What a camera does to the radiance reaching a pixel: vignetting, exposure gain, sensor noise,
// gamma encoding and 8-bit quantization, BGR order.
//
// value = gain · vignette(pixel) · radiance (linear, 1 = full scale); noise: σ² = shot_noise ·
// value + read_noise² (value: the mean of the three channels), the same standard normal draw
// n(seed, camera, frame, pixel) on the three channels (so BEV pixels that look up one camera pixel
// share its noise, and an image and its flare-free twin have the same noise field); out = round(255
// · clamp(value + σ n)^(1/gamma)) by table. The normal draw is the Irwin–Hall sum of the four
// 16-bit words of SplitMix64(key ⊕ pixel), key = one CounterRng word (RngStream::kPixelNoise,
// frame, camera), scaled to unit variance: one hash per pixel, deterministic, and normal enough
// for sensor noise (tails end at ±3.46 σ).
//
// Vignetting: 1 − vignetting · (θ / 90°)², θ the pixel ray's angle from the optical axis,
// floored at 0.05. pixel_angle: the angular size of a pixel [rad], the geometric mean of the
// angles to its right and lower neighbours' rays (footprints).
//
// Thread-safety: immutable after construction.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_CAMERA_RESPONSE_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_CAMERA_RESPONSE_H_

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "plugins/sources/garage_sim/sim/render_params.h"
#include "plugins/sources/garage_sim/sim/rng.h"
#include "plugins/sources/garage_sim/sim/sim_camera.h"

namespace avm::sim {

// Per-pixel tables of one camera.
struct CameraTables {
  std::vector<float> vignette;     // width · height
  std::vector<float> pixel_angle;  // width · height [rad]
};
CameraTables make_camera_tables(const SimCamera& camera, const RenderParams& params);

class CameraResponse {
 public:
  explicit CameraResponse(const RenderParams& params);

  // The noise key of (frame, camera): one CounterRng word, drawn once per camera image.
  uint64_t noise_key(uint64_t frame, int camera) const {
    return rng_.bits(frame, static_cast<uint64_t>(camera));
  }
  // A unit-variance noise draw for `pixel` of the image keyed `key`: one SplitMix64 hash.
  static float noise(uint64_t key, int pixel) {
    const uint64_t bits = splitmix64(key ^ static_cast<uint32_t>(pixel));
    const float sum = static_cast<float>((bits & 0xffff) + ((bits >> 16) & 0xffff) +
                                         ((bits >> 32) & 0xffff) + (bits >> 48));
    // Four U(0, 1): mean 2, variance 1/3.
    return (sum * (1.0f / 65536.0f) - 2.0f) * 1.7320508f;
  }
  // Encodes linear RGB radiance × scale (gain · vignette) with noise draw n into BGR bytes.
  // σ follows the mean of the three channels (one square root per pixel).
  void encode(const Eigen::Array3f& rgb, float scale, float n, uint8_t* bgr) const {
    const Eigen::Array4f v(rgb[2] * scale, rgb[1] * scale, rgb[0] * scale, 0.0f);
    const float mean = std::max(0.0f, (v[2] + v[1] + v[0]) * (1.0f / 3.0f));
    const float offset = std::sqrt(shot_ * mean + read2_) * n;
    // Clamp, scale and truncate the four lanes at once (the 4th is padding).
    const Eigen::Array4i index =
        ((v + offset).max(0.0f).min(1.0f) * static_cast<float>(kToneSize - 1) + 0.5f).cast<int>();
    bgr[0] = tone_[index[0]];
    bgr[1] = tone_[index[1]];
    bgr[2] = tone_[index[2]];
  }

 private:
  static constexpr int kToneSize = 16384;
  CounterRng rng_;
  float shot_, read2_;
  std::vector<uint8_t> tone_;
};

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_CAMERA_RESPONSE_H_
