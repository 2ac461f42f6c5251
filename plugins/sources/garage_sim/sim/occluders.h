// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// What can stand between a camera and the floor: the World's boxes (pillars, walls, parked
// cars), the moving vehicles at the camera's exposure time and the ego car's own body, as
// oriented boxes in that camera's optical frame, with the ray test the renderer needs.
//
// OccluderSet::build keeps the boxes within `range` [m] (ground distance from the camera) and
// transforms them into the optical frame (the ray origin is then 0). The ego body is a box in
// base_link (EgoBody); a camera mounted inside it (front and rear cameras sit in the bumpers)
// sees it with the face nearest to the camera moved 2 cm behind the camera centre, so that the
// body is what the camera looks back at, not a box around it.
//
// Culling: each box has a bounding cone from the camera centre; candidates_for() lists the
// boxes whose cone meets a pixel tile's cone, so a pixel tests only its tile's candidates.
//
// Thread-safety: build() and candidates_for() mutate; intersect() and the accessors are const
// and may be called from many threads once built.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_OCCLUDERS_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_OCCLUDERS_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "plugins/sources/garage_sim/sim/render_params.h"
#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

// The box a moving vehicle occupies at time t_s [s] (ping-pong along its path).
Box moving_vehicle_box(const MovingVehicle& vehicle, double t_s);

// A cone from the camera centre: unit axis, cos and sin of its half-angle.
struct Cone {
  Eigen::Vector3f axis = Eigen::Vector3f::UnitZ();
  float cos_half = 1.0f;
  float sin_half = 0.0f;
  bool everything = false;  // the apex is inside the object: every ray may meet it
};

// An oriented box in a camera's optical frame.
struct CameraBox {
  Eigen::Matrix3f axes;          // rows: the box's unit axes (x, y, z) in the camera frame
  Eigen::Vector3f origin_local;  // the camera centre in box coordinates (centre at 0)
  Eigen::Vector3f half;          // [m] half extents along the axes
  float albedo = 0.3f;
  float height = 1.0f;  // [m] the box's height above the floor
  bool ego = false;
  float distance = 0.0f;  // [m] camera centre to box centre
  float radius = 0.0f;    // [m] bounding sphere
  Cone cone;
};

// Whether two cones from the camera centre share a ray.
inline bool cones_meet(const Cone& a, const Cone& b) {
  if (a.cos_half > 1.0f || b.cos_half > 1.0f) {
    return false;
  }
  if (a.everything || b.everything) {
    return true;
  }
  return a.axis.dot(b.axis) >= a.cos_half * b.cos_half - a.sin_half * b.sin_half;
}

// The entry distance and face of a ray hit.
struct BoxHit {
  float t = 0.0f;  // [m] along the unit ray
  int face = 0;    // 0, 1: sides (local x, y), 2: top (or bottom)
};

// Ray from the camera centre along unit d (camera frame) against one box; false on a miss.
inline bool intersect(const CameraBox& box, const Eigen::Vector3f& d, BoxHit* hit) {
  const Eigen::Vector3f dl = box.axes * d;
  float t_near = 0.0f, t_far = 1e30f;
  int face = -1;
  for (int k = 0; k < 3; ++k) {
    const float o = box.origin_local[k], h = box.half[k];
    if (dl[k] > -1e-9f && dl[k] < 1e-9f) {
      if (o < -h || o > h) {
        return false;
      }
      continue;
    }
    const float inv = 1.0f / dl[k];
    float t0 = (-h - o) * inv, t1 = (h - o) * inv;
    if (t0 > t1) {
      std::swap(t0, t1);
    }
    if (t0 > t_near) {
      t_near = t0;
      face = k;
    }
    t_far = std::min(t_far, t1);
    if (t_near > t_far) {
      return false;
    }
  }
  if (face < 0) {
    return false;  // the camera is inside
  }
  hit->t = t_near;
  hit->face = face;
  return true;
}

// The cone of unit rays `rays` (3 floats each, optical frame) for which `valid` is non-zero,
// widened by `margin_rad`. An empty set gives cos_half = 2, a cone that meets nothing.
Cone ray_cone(const float* rays, const uint8_t* valid, const int* indices, int count,
              float margin_rad);

class OccluderSet {
 public:
  // The boxes near a camera at world pose T_world_cam; T_base_cam the camera's mounting
  // (for the ego body), t_s the time for the moving vehicles [s].
  void build(const World& world, const RenderParams& params, const Eigen::Isometry3d& T_world_cam,
             const Eigen::Isometry3d& T_base_cam, double t_s, double range_m);
  const std::vector<CameraBox>& boxes() const { return boxes_; }
  // Indices of the boxes whose cone meets `cone`, appended to `out`.
  void candidates_for(const Cone& cone, std::vector<uint16_t>* out) const;

 private:
  void add(const Eigen::Isometry3d& T_cam_box, const Eigen::Vector3d& half, double albedo,
           double height, bool ego);
  std::vector<CameraBox> boxes_;
};

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_OCCLUDERS_H_
