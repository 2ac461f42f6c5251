// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/fisheye_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plugins/sources/garage_sim/sim/parallel_for.h"

namespace avm::sim {

FisheyeRenderer::FisheyeRenderer(const Shader& shader, std::vector<SimCamera> cameras, int threads)
    : shader_(&shader),
      cameras_(std::move(cameras)),
      threads_(std::max(1, threads)),
      step_(shader.params().fisheye_specular_step_px),
      response_(shader.params()) {
  std::vector<int> indices;
  for (const SimCamera& camera : cameras_) {
    PerCamera pc;
    pc.tables = make_camera_tables(camera, shader.params());
    pc.tiles_x = (camera.width + kTile - 1) / kTile;
    pc.tiles_y = (camera.height + kTile - 1) / kTile;
    for (int ty = 0; ty < pc.tiles_y; ++ty) {
      for (int tx = 0; tx < pc.tiles_x; ++tx) {
        indices.clear();
        for (int v = ty * kTile; v < std::min(camera.height, (ty + 1) * kTile); ++v) {
          for (int u = tx * kTile; u < std::min(camera.width, (tx + 1) * kTile); ++u) {
            indices.push_back(v * camera.width + u);
          }
        }
        pc.tile_cones.push_back(ray_cone(camera.rays.data(), camera.ray_valid.data(),
                                         indices.data(), static_cast<int>(indices.size()), 1e-3f));
      }
    }
    pc.grid_x = (camera.width - 1) / step_ + 2;
    pc.grid_y = (camera.height - 1) / step_ + 2;
    for (int u = 0; u < camera.width; ++u) {
      pc.node_col.push_back(u / step_);
      pc.node_tx.push_back(static_cast<float>(u - (u / step_) * step_) / static_cast<float>(step_));
    }
    for (int v = 0; v < camera.height; ++v) {
      pc.node_row.push_back(v / step_);
      pc.node_ty.push_back(static_cast<float>(v - (v / step_) * step_) / static_cast<float>(step_));
    }
    per_camera_.push_back(std::move(pc));
  }
}

void FisheyeRenderer::render(int camera, const VehicleState& state, uint64_t frame,
                             AutoExposure* exposure, cv::Mat* bgr) {
  const SimCamera& cam = cameras_.at(static_cast<size_t>(camera));
  const PerCamera& pc = per_camera_[static_cast<size_t>(camera)];
  shader_->prepare(cam, state, &frame_);
  const double mean = meter_camera(*shader_, frame_, cam, pc.tables);
  const float gain = exposure->update(camera, frame, state.stamp_ns, mean);
  // Occluder candidates per tile: the boxes whose cone meets the tile's. Where every ray of the
  // tile's cone points down, each meets the floor within t_max, and boxes that begin beyond it
  // cannot stand before the floor.
  tile_offsets_.resize(pc.tile_cones.size() + 1);
  tile_items_.clear();
  const std::vector<CameraBox>& boxes = frame_.occluders.boxes();
  for (size_t t = 0; t < pc.tile_cones.size(); ++t) {
    tile_offsets_[t] = static_cast<int32_t>(tile_items_.size());
    const Cone& cone = pc.tile_cones[t];
    float t_max = std::numeric_limits<float>::infinity();
    if (!cone.everything && cone.cos_half <= 1.0f) {
      const float z = std::clamp(frame_.R_world_cam.row(2).dot(cone.axis), -1.0f, 1.0f);
      const float z_max = z * cone.cos_half + std::sqrt(1.0f - z * z) * cone.sin_half;
      if (z_max < -1e-3f) {
        t_max = frame_.centre.z() / -z_max;
      }
    }
    for (size_t k = 0; k < boxes.size(); ++k) {
      if (boxes[k].distance - boxes[k].radius <= t_max && cones_meet(cone, boxes[k].cone)) {
        tile_items_.push_back(static_cast<uint16_t>(k));
      }
    }
  }
  tile_offsets_.back() = static_cast<int32_t>(tile_items_.size());
  // Specular field on the node grid (node (i, j) at pixel (i · step, j · step), clamped).
  node_specular_.assign(static_cast<size_t>(pc.grid_x) * pc.grid_y, 0.0f);
  parallel_for(pc.grid_y, 4, threads_, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      const int v = std::min(cam.height - 1, j * step_);
      for (int i = 0; i < pc.grid_x; ++i) {
        const int u = std::min(cam.width - 1, i * step_);
        const size_t p = static_cast<size_t>(v) * cam.width + u;
        Eigen::Vector3f floor;
        if (cam.ray_valid[p] != 0 &&
            shader_->floor_point(
                frame_, Eigen::Vector3f(cam.rays[3 * p], cam.rays[3 * p + 1], cam.rays[3 * p + 2]),
                &floor)) {
          node_specular_[static_cast<size_t>(j) * pc.grid_x + i] =
              shader_->floor_specular(frame_, floor);
        }
      }
    }
  });
  bgr->create(cam.height, cam.width, CV_8UC3);
  const Eigen::Array3f& light = shader_->light_rgb();
  const uint64_t noise_key = response_.noise_key(frame, camera);
  parallel_for(cam.height, 8, threads_, [&](int v0, int v1) {
    Radiance r;
    for (int v = v0; v < v1; ++v) {
      uint8_t* row = bgr->ptr<uint8_t>(v);
      const int j = pc.node_row[static_cast<size_t>(v)];
      const float ty = pc.node_ty[static_cast<size_t>(v)];
      for (int u = 0; u < cam.width; ++u) {
        const size_t p = static_cast<size_t>(v) * cam.width + u;
        if (cam.ray_valid[p] == 0) {
          row[3 * u] = row[3 * u + 1] = row[3 * u + 2] = 0;
          continue;
        }
        const int tile = (v / kTile) * pc.tiles_x + u / kTile;
        const int32_t first = tile_offsets_[tile];
        shader_->shade(frame_,
                       Eigen::Vector3f(cam.rays[3 * p], cam.rays[3 * p + 1], cam.rays[3 * p + 2]),
                       pc.tables.pixel_angle[p], tile_items_.data() + first,
                       tile_offsets_[tile + 1] - first, false, 4, &r);
        Eigen::Array3f rgb = r.diffuse;
        if (r.floor && r.gloss > 0.0f) {
          const int i = pc.node_col[static_cast<size_t>(u)];
          const float tx = pc.node_tx[static_cast<size_t>(u)];
          const float* s = &node_specular_[static_cast<size_t>(j) * pc.grid_x + i];
          const float spec = (1 - ty) * ((1 - tx) * s[0] + tx * s[1]) +
                             ty * ((1 - tx) * s[pc.grid_x] + tx * s[pc.grid_x + 1]);
          rgb += light * (r.gloss * spec);
        }
        response_.encode(rgb, gain * pc.tables.vignette[p],
                         CameraResponse::noise(noise_key, static_cast<int>(p)), row + 3 * u);
      }
    }
  });
}

}  // namespace avm::sim
