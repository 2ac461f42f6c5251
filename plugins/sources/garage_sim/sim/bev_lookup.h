// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The AVM's lookup table, computed once like a real AVM's calibration: from the true rig, a
// flat floor and zero body attitude, every BEV pixel's floor point is assigned to one camera
// and to the camera pixel where it projects.
//
// BEV geometry (DESIGN.md §5): u to the vehicle's right (−y), v to the rear (−x); the floor
// point of pixel (u, v) is p_base = ((c_v − v) m, (c_u − u) m, 0), (c_u, c_v) = base_link_px.
//
// Ownership rule:
// 1. Pixels under the ego body's rectangle (EgoBody x, ±half_width; only when ego.enabled)
//    are the ego region: camera = kEgo.
// 2. The rest is split into four sectors by the diagonals through the rectangle's corners
//    (lines from its centre through its corners): front, left, rear, right. A sector belongs
//    to the camera whose optical axis, projected on the floor, points nearest to the sector's
//    direction (+x, +y, −x, −y in base_link).
// 3. That camera owns the pixel if the floor point projects into its valid region onto a pixel
//    with a ray and its nominal ray is not blocked by the ego body. Otherwise the pixel goes to
//    the camera, among those satisfying 3, that sees it closest to its optical axis; with none,
//    camera = kNone.
// Each owned pixel stores the owner, the nearest camera pixel's index (its noise and
// vignetting) and the unit ray to the floor point in the owner's optical frame (exactly the
// ray through the projected sub-pixel position).
//
// Thread-safety: build_bev_lookup calls each camera's `project` from the calling thread only.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_BEV_LOOKUP_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_BEV_LOOKUP_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "plugins/sources/garage_sim/sim/render_params.h"
#include "plugins/sources/garage_sim/sim/sim_camera.h"

namespace avm::sim {

struct BevGeometry {
  int width = 1354;                            // [px]
  int height = 1632;                           // [px]
  double metres_per_pixel = 0.010524;          // [m/px]
  Eigen::Vector2d base_link_px{676.5, 948.5};  // [px] (c_u, c_v), the pixel of base_link

  Eigen::Vector3d floor_point(double u, double v) const {
    return {(base_link_px.y() - v) * metres_per_pixel, (base_link_px.x() - u) * metres_per_pixel,
            0.0};
  }
  Eigen::Vector2d pixel(const Eigen::Vector2d& p_base) const {
    return {base_link_px.x() - p_base.y() / metres_per_pixel,
            base_link_px.y() - p_base.x() / metres_per_pixel};
  }
};

// Every problem with `g`, messages naming the keys (bev.width_px, …); empty when valid.
std::vector<std::string> validate_bev_geometry(const BevGeometry& g);

struct BevLookup {
  static constexpr uint8_t kEgo = 254;
  static constexpr uint8_t kNone = 255;
  int width = 0, height = 0;
  std::vector<uint8_t> camera;     // width · height: owner index, kEgo or kNone
  std::vector<int32_t> pixel;      // owner's pixel index v · w + u (−1 unowned)
  std::vector<float> ray;          // 3 · width · height, unit, owner's optical frame
  std::vector<int> sector_camera;  // front, left, rear, right → camera index (−1 none)
};

BevLookup build_bev_lookup(const std::vector<SimCamera>& cameras, const BevGeometry& geometry,
                           const RenderParams& params);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_BEV_LOOKUP_H_
