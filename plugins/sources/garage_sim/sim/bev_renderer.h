// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The BEV stream, produced the way an AVM produces it: each BEV pixel's floor point is looked
// up in the camera that owns it (BevLookup, computed once from the true rig on a flat floor),
// and its value is what that camera pixel sees under the ACTUAL vehicle state at the camera's
// exposure stamp (body pitch and roll, moving vehicles at that time): the owner's ray through
// the pixel is cast into the world. So occluders stretch away from the camera, reflections of
// the lamps radiate from it, the floor shifts with the body's attitude, and resolution falls
// off with distance (the texture is integrated over one camera pixel's footprint).
//
// Outputs per frame (caller's cv::Mat, (re)allocated only when size or type differ):
//   bev         BGR8  the AVM image (diffuse + specular, exposure, vignetting, noise)
//   flare_free  BGR8  the same without the specular term (same exposure and noise fields)
//   flare_mask  GRAY8 255 where specular > 0.2 · diffuse (luminance) on floor pixels, else 0
//   labels      LABEL8 the marking class of the floor point hit (0 bare floor); 255 where the
//                      ray hits an occluder or the ego body, outside every camera, the ego
//                      region.
// Ego region and pixels outside every camera are black in bev and flare_free.
//
// Elongated footprints are sampled with 2 taps (the fisheye renderer uses up to 4).
// The specular field is evaluated per camera on a grid of bev_specular_step_px and
// interpolated bilinearly (it is smooth at that scale), multiplied per pixel by the gloss.
//
// Thread-safety: render() mutates internal per-frame buffers: one caller at a time. Internally
// it uses up to `threads` threads; output is byte-identical for any thread count.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_BEV_RENDERER_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_BEV_RENDERER_H_

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "plugins/sources/garage_sim/sim/bev_lookup.h"
#include "plugins/sources/garage_sim/sim/camera_response.h"
#include "plugins/sources/garage_sim/sim/exposure.h"
#include "plugins/sources/garage_sim/sim/shading.h"
#include "plugins/sources/garage_sim/sim/sim_camera.h"
#include "plugins/sources/garage_sim/sim/trajectory.h"

namespace avm::sim {

struct BevImages {
  cv::Mat bev, flare_free, flare_mask, labels;
};

class BevRenderer {
 public:
  // `shader` must outlive the renderer.
  BevRenderer(const Shader& shader, std::vector<SimCamera> cameras, const BevGeometry& geometry,
              int threads);

  // states[c]: the vehicle at camera c's exposure stamp. The exposure of each camera is
  // metered and updated through `exposure` (frame `frame`).
  void render(const std::vector<VehicleState>& states, uint64_t frame, AutoExposure* exposure,
              BevImages* out);

  const BevLookup& lookup() const { return lut_; }
  const BevGeometry& geometry() const { return geometry_; }
  const std::vector<SimCamera>& cameras() const { return cameras_; }
  const std::vector<CameraTables>& tables() const { return tables_; }
  void set_threads(int threads) { threads_ = threads; }

 private:
  void prepare_frame(const std::vector<VehicleState>& states, uint64_t frame,
                     AutoExposure* exposure);
  void render_rows(int v0, int v1, BevImages* out) const;

  static constexpr int kBlock = 16;
  // What the per-frame loop reads of a BEV pixel, packed for sequential access.
  struct Pixel {
    float ray[3];
    float pixel_angle;  // [rad] of the camera pixel (footprint)
    float vignette;
    int32_t pixel;   // camera pixel index (noise)
    int32_t camera;  // owner, or ≥ camera count for none / ego
    float ego_t;     // [m] where the ray meets the ego body (fixed in the camera frame), or ∞
  };
  const Shader* shader_;
  std::vector<SimCamera> cameras_;
  BevGeometry geometry_;
  int threads_;
  BevLookup lut_;
  std::vector<Pixel> pixels_;
  Eigen::Array3f ego_radiance_ = Eigen::Array3f::Zero();
  std::vector<CameraTables> tables_;
  CameraResponse response_;
  int blocks_x_ = 0, blocks_y_ = 0;
  std::vector<std::vector<Cone>> block_cones_;  // [camera][block]
  // [camera] 12 floats per block: rays (optical frame, not unit) to the nominal floor points of
  // the block's corner pixels, in order (u0, v0), (u1, v0), (u1, v1), (u0, v1).
  std::vector<std::vector<float>> block_corners_;
  // Specular grid interpolation per BEV column and row: node index and weight of the next.
  std::vector<int32_t> node_col_, node_row_;
  std::vector<float> node_tx_, node_ty_;
  std::vector<float> reach_m_;  // [camera] farthest owned floor point [m]
  int step_ = 16, grid_x_ = 0, grid_y_ = 0;
  std::vector<std::vector<uint8_t>> node_needed_;  // [camera][node]
  std::vector<std::vector<float>> node_rays_;      // [camera] 3 per node, optical frame
  // Per frame.
  std::vector<CameraFrame> frames_;
  std::vector<float> gains_;
  std::vector<uint64_t> noise_keys_;  // [camera] CameraResponse::noise_key of this frame
  std::vector<std::vector<float>> node_specular_;    // [camera][node]
  std::vector<std::vector<int32_t>> block_offsets_;  // [camera] blocks + 1
  std::vector<std::vector<uint16_t>> block_items_;   // [camera]
  std::vector<uint16_t> near_;
  // A near box's footprint on the floor (world): centre, unit x axis, half extents [m].
  struct Footprint {
    Eigen::Vector2f centre, axis;
    float half_x, half_y;
  };
  std::vector<Footprint> footprints_;  // parallel to near_
};

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_BEV_RENDERER_H_
