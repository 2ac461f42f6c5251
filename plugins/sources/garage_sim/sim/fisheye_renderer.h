// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Full fisheye images: every pixel's ray (SimCamera::rays, from the camera-model plugin) is
// cast from the camera centre at the ACTUAL vehicle state of its exposure stamp into the world
// (occluders, floor, ceiling; the ego body is seen where it is in view) and shaded (Shader).
// Anti-aliasing of the floor: footprint-filtered texture sampling — the paint coverage is
// integrated over each pixel's footprint on the floor (mip pyramid; up to 4 taps, slices of the
// pixel, where the footprint is elongated), not point-sampled. The specular field is evaluated on a
// grid of fisheye_specular_step_px and interpolated; pixels without a ray are black.
//
// Output: BGR8 width × height (caller's cv::Mat, reallocated only if size or type differ).
// Thread-safety: render() mutates per-frame buffers: one caller at a time; it uses up to
// `threads` threads and its output is byte-identical for any thread count.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_FISHEYE_RENDERER_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_FISHEYE_RENDERER_H_

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "plugins/sources/garage_sim/sim/camera_response.h"
#include "plugins/sources/garage_sim/sim/exposure.h"
#include "plugins/sources/garage_sim/sim/shading.h"
#include "plugins/sources/garage_sim/sim/sim_camera.h"
#include "plugins/sources/garage_sim/sim/trajectory.h"

namespace avm::sim {

class FisheyeRenderer {
 public:
  // `shader` must outlive the renderer.
  FisheyeRenderer(const Shader& shader, std::vector<SimCamera> cameras, int threads);

  // Camera `camera`'s image of frame `frame`, the vehicle at `state` (the camera's exposure
  // stamp); its exposure is metered and updated through `exposure`.
  void render(int camera, const VehicleState& state, uint64_t frame, AutoExposure* exposure,
              cv::Mat* bgr);

  const std::vector<SimCamera>& cameras() const { return cameras_; }
  void set_threads(int threads) { threads_ = threads; }

 private:
  static constexpr int kTile = 16;
  struct PerCamera {
    CameraTables tables;
    int tiles_x = 0, tiles_y = 0;
    std::vector<Cone> tile_cones;
    int grid_x = 0, grid_y = 0;
    // Specular grid interpolation per column and row: node index and weight of the next.
    std::vector<int32_t> node_col, node_row;
    std::vector<float> node_tx, node_ty;
  };
  const Shader* shader_;
  std::vector<SimCamera> cameras_;
  int threads_;
  int step_;
  CameraResponse response_;
  std::vector<PerCamera> per_camera_;
  // Per frame.
  CameraFrame frame_;
  std::vector<int32_t> tile_offsets_;
  std::vector<uint16_t> tile_items_;
  std::vector<float> node_specular_;
};

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_FISHEYE_RENDERER_H_
