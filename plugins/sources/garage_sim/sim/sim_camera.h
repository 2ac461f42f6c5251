// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// A camera as the renderer sees it: its true mounting, its image size, the unit ray of every
// pixel and a projection, both from the camera-model plugin (the renderer knows no model).
//
// Frames: T_base_cam maps the optical frame (z along the axis, x right, y down) into base_link.
// Pixel (u, v) has index v · width + u; (0, 0) is the centre of the top-left pixel.
// `rays` holds width · height unit rays in the optical frame (x, y, z consecutive, float),
// `ray_valid` 1 where the pixel has a ray (inside the model's valid region), else 0.
// `project` maps a point in the optical frame to its pixel; false outside the valid region. It
// is called only while lookup tables are built (never per frame) and from one thread at a time.
//
// Ownership: plain data, copied into each renderer.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_SIM_CAMERA_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_SIM_CAMERA_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace avm::sim {

using ProjectFn = std::function<bool(const Eigen::Vector3d& p_cam, Eigen::Vector2d* uv)>;
// A batch unproject: `count` pixels (u, v pairs) → unit rays (x, y, z triples) and valid flags.
using UnprojectBatchFn =
    std::function<void(const double* uv, size_t count, double* rays, uint8_t* valid)>;

struct SimCamera {
  std::string name;
  Eigen::Isometry3d T_base_cam = Eigen::Isometry3d::Identity();
  int width = 0;                   // [px]
  int height = 0;                  // [px]
  std::vector<float> rays;         // 3 · width · height, unit, optical frame
  std::vector<uint8_t> ray_valid;  // width · height
  ProjectFn project;
};

// A camera with its ray table filled by one call of `unproject` over every pixel centre.
inline SimCamera make_sim_camera(std::string name, const Eigen::Isometry3d& T_base_cam, int width,
                                 int height, const UnprojectBatchFn& unproject, ProjectFn project) {
  SimCamera camera;
  camera.name = std::move(name);
  camera.T_base_cam = T_base_cam;
  camera.width = width;
  camera.height = height;
  camera.project = std::move(project);
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  std::vector<double> uv(2 * n), rays(3 * n);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const size_t i = static_cast<size_t>(v) * width + u;
      uv[2 * i] = u;
      uv[2 * i + 1] = v;
    }
  }
  camera.ray_valid.assign(n, 0);
  unproject(uv.data(), n, rays.data(), camera.ray_valid.data());
  camera.rays.resize(3 * n);
  for (size_t i = 0; i < 3 * n; ++i) {
    camera.rays[i] = static_cast<float>(rays[i]);
  }
  return camera;
}

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_SIM_CAMERA_H_
