// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Per-camera auto-exposure: each camera's gain moves towards the one that brings the mean
// linear value of its valid pixels to its target, with a first-order lag, frame by frame,
// causally (a frame's gain depends only on this and earlier frames). Targets differ slightly
// per camera (exposure_jitter, drawn from RngStream::kExposure), so the AVM stitch shows seams
// as real ones do; each frame adds a 0.5 % flicker.
//
//   g_0 = target / m_0,   g_k = g_{k-1} · (target / (g_{k-1} m_k))^a,   a = 1 − exp(−Δt / τ),
// clamped to [min_gain, max_gain]; m_k the metered mean (meter_camera) of frame k, Δt the time
// since the camera's previous frame.
//
// update() is idempotent per (camera, frame): a second call for the same frame (the fisheye and
// the BEV renderer both meter it) returns the stored gain. Not thread-safe: one caller.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_EXPOSURE_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_EXPOSURE_H_

#include <cstdint>
#include <vector>

#include "plugins/sources/garage_sim/sim/camera_response.h"
#include "plugins/sources/garage_sim/sim/render_params.h"
#include "plugins/sources/garage_sim/sim/shading.h"
#include "plugins/sources/garage_sim/sim/sim_camera.h"

namespace avm::sim {

class AutoExposure {
 public:
  AutoExposure(int cameras, const RenderParams& params);
  // The gain of camera `camera` for frame `frame` exposed at stamp_ns, given its metered mean.
  float update(int camera, uint64_t frame, int64_t stamp_ns, double metered_mean);
  float gain(int camera) const { return cameras_[camera].gain; }
  double target(int camera) const { return cameras_[camera].target; }

 private:
  struct State {
    bool started = false;
    uint64_t frame = 0;
    int64_t stamp_ns = 0;
    float gain = 1.0f;
    double target = 0.0;
  };
  RenderParams params_;
  std::vector<State> cameras_;
};

// The mean vignetted linear luminance (before gain) over every 32nd pixel (both directions)
// of the camera's valid region, each sample clipped at 8 × their median (lamps seen directly
// must not set the exposure), at `frame` (prepared by Shader::prepare).
double meter_camera(const Shader& shader, const CameraFrame& frame, const SimCamera& camera,
                    const CameraTables& tables);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_EXPOSURE_H_
