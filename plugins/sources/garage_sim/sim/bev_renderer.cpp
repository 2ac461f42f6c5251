// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/bev_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "plugins/sources/garage_sim/sim/parallel_for.h"

namespace avm::sim {
namespace {
constexpr float kFlareRatio = 0.2f;
constexpr float kConeMargin = 1e-3f;  // [rad]
constexpr float kHullMargin = 0.02f;  // [m] footprints are widened by this (rounding)

// The ground projection of the segments from the camera centre to a block's floor points: the
// convex hull of the centre and the 4 corner floor points. Its possible edges' normals and the
// hull's extent along each (separating-axis test).
struct BlockHull {
  Eigen::Vector2f points[5];
  Eigen::Vector2f normals[8];
  float lo[8], hi[8];
};

// False when a corner ray does not meet the floor at this pose (no hull: keep every box).
bool block_hull(const float* corners, const Eigen::Matrix3f& R_world_cam,
                const Eigen::Vector3f& centre, BlockHull* hull) {
  hull->points[0] = centre.head<2>();
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3f d =
        R_world_cam * Eigen::Vector3f(corners[3 * k], corners[3 * k + 1], corners[3 * k + 2]);
    if (d.z() >= -1e-6f * d.norm()) {
      return false;
    }
    hull->points[k + 1] = centre.head<2>() + (-centre.z() / d.z()) * d.head<2>();
  }
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2f side = hull->points[1 + (k + 1) % 4] - hull->points[1 + k];
    const Eigen::Vector2f spoke = hull->points[1 + k] - hull->points[0];
    hull->normals[k] = Eigen::Vector2f(-side.y(), side.x());
    hull->normals[4 + k] = Eigen::Vector2f(-spoke.y(), spoke.x());
  }
  for (int j = 0; j < 8; ++j) {
    hull->lo[j] = std::numeric_limits<float>::infinity();
    hull->hi[j] = -hull->lo[j];
    for (const Eigen::Vector2f& p : hull->points) {
      const float x = p.dot(hull->normals[j]);
      hull->lo[j] = std::min(hull->lo[j], x);
      hull->hi[j] = std::max(hull->hi[j], x);
    }
  }
  return true;
}

// Whether the rectangle (centre, unit axis, half extents) meets the hull (separating axes).
bool hull_meets(const BlockHull& hull, const Eigen::Vector2f& centre, const Eigen::Vector2f& axis,
                float half_x, float half_y) {
  const Eigen::Vector2f other(-axis.y(), axis.x());
  for (int j = 0; j < 8; ++j) {
    const Eigen::Vector2f& n = hull.normals[j];
    const float c = centre.dot(n);
    const float r = half_x * std::abs(axis.dot(n)) + half_y * std::abs(other.dot(n));
    if (c - r > hull.hi[j] || c + r < hull.lo[j]) {
      return false;
    }
  }
  float lo_x = std::numeric_limits<float>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  for (const Eigen::Vector2f& p : hull.points) {
    const Eigen::Vector2f d = p - centre;
    const float x = d.dot(axis), y = d.dot(other);
    lo_x = std::min(lo_x, x);
    hi_x = std::max(hi_x, x);
    lo_y = std::min(lo_y, y);
    hi_y = std::max(hi_y, y);
  }
  return lo_x <= half_x && hi_x >= -half_x && lo_y <= half_y && hi_y >= -half_y;
}

}  // namespace

BevRenderer::BevRenderer(const Shader& shader, std::vector<SimCamera> cameras,
                         const BevGeometry& geometry, int threads)
    : shader_(&shader),
      cameras_(std::move(cameras)),
      geometry_(geometry),
      threads_(std::max(1, threads)),
      lut_(build_bev_lookup(cameras_, geometry, shader.params())),
      response_(shader.params()) {
  const size_t n_cam = cameras_.size();
  for (const SimCamera& camera : cameras_) {
    tables_.push_back(make_camera_tables(camera, shader.params()));
  }
  const int w = geometry_.width, h = geometry_.height;
  blocks_x_ = (w + kBlock - 1) / kBlock;
  blocks_y_ = (h + kBlock - 1) / kBlock;
  block_cones_.assign(n_cam, std::vector<Cone>(static_cast<size_t>(blocks_x_) * blocks_y_));
  block_corners_.assign(n_cam, std::vector<float>(12 * static_cast<size_t>(blocks_x_) * blocks_y_));
  reach_m_.assign(n_cam, 0.0f);
  std::vector<int> indices;
  std::vector<uint8_t> owned(static_cast<size_t>(w) * h);
  for (size_t c = 0; c < n_cam; ++c) {
    for (size_t i = 0; i < owned.size(); ++i) {
      owned[i] = lut_.camera[i] == c ? 1 : 0;
    }
    const Eigen::Isometry3d T_cam_base = cameras_[c].T_base_cam.inverse();
    for (int by = 0; by < blocks_y_; ++by) {
      for (int bx = 0; bx < blocks_x_; ++bx) {
        indices.clear();
        for (int v = by * kBlock; v < std::min(h, (by + 1) * kBlock); ++v) {
          for (int u = bx * kBlock; u < std::min(w, (bx + 1) * kBlock); ++u) {
            const int i = v * w + u;
            if (owned[static_cast<size_t>(i)] != 0) {
              indices.push_back(i);
              const double range = (T_cam_base * geometry_.floor_point(u, v)).norm();
              reach_m_[c] = std::max(reach_m_[c], static_cast<float>(range));
            }
          }
        }
        const size_t block = static_cast<size_t>(by) * blocks_x_ + bx;
        block_cones_[c][block] = ray_cone(lut_.ray.data(), owned.data(), indices.data(),
                                          static_cast<int>(indices.size()), kConeMargin);
        const int u0 = bx * kBlock, u1 = std::min(w, (bx + 1) * kBlock) - 1;
        const int v0 = by * kBlock, v1 = std::min(h, (by + 1) * kBlock) - 1;
        const int corner_u[4] = {u0, u1, u1, u0}, corner_v[4] = {v0, v0, v1, v1};
        for (int k = 0; k < 4; ++k) {
          const Eigen::Vector3d p_cam =
              T_cam_base * geometry_.floor_point(corner_u[k], corner_v[k]);
          for (int a = 0; a < 3; ++a) {
            block_corners_[c][12 * block + 3 * k + a] = static_cast<float>(p_cam[a]);
          }
        }
      }
    }
  }
  // Specular grid: node (i, j) at BEV pixel (i · step, j · step).
  step_ = shader.params().bev_specular_step_px;
  grid_x_ = (w - 1) / step_ + 2;
  grid_y_ = (h - 1) / step_ + 2;
  const size_t nodes = static_cast<size_t>(grid_x_) * grid_y_;
  node_needed_.assign(n_cam, std::vector<uint8_t>(nodes, 0));
  node_rays_.assign(n_cam, std::vector<float>(3 * nodes, 0.0f));
  node_specular_.assign(n_cam, std::vector<float>(nodes, 0.0f));
  for (int u = 0; u < w; ++u) {
    node_col_.push_back(u / step_);
    node_tx_.push_back(static_cast<float>(u - (u / step_) * step_) / static_cast<float>(step_));
  }
  for (int v = 0; v < h; ++v) {
    node_row_.push_back(v / step_);
    node_ty_.push_back(static_cast<float>(v - (v / step_) * step_) / static_cast<float>(step_));
  }
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const uint8_t c = lut_.camera[static_cast<size_t>(v) * w + u];
      if (c >= n_cam) {
        continue;
      }
      const size_t node = static_cast<size_t>(v / step_) * grid_x_ + u / step_;
      node_needed_[c][node] = node_needed_[c][node + 1] = 1;
      node_needed_[c][node + grid_x_] = node_needed_[c][node + grid_x_ + 1] = 1;
    }
  }
  for (size_t c = 0; c < n_cam; ++c) {
    const Eigen::Isometry3d T_cam_base = cameras_[c].T_base_cam.inverse();
    for (int j = 0; j < grid_y_; ++j) {
      for (int i = 0; i < grid_x_; ++i) {
        const size_t node = static_cast<size_t>(j) * grid_x_ + i;
        const Eigen::Vector3d p_cam = T_cam_base * geometry_.floor_point(i * step_, j * step_);
        const Eigen::Vector3f ray = p_cam.normalized().cast<float>();
        for (int k = 0; k < 3; ++k) {
          node_rays_[c][3 * node + k] = ray[k];
        }
      }
    }
  }
  // The ego body is rigid with the cameras: where each ray meets it is fixed, so it is tested
  // per pixel by one comparison instead of as an occluder.
  std::vector<OccluderSet> bodies(n_cam);
  const World empty;
  for (size_t c = 0; c < n_cam; ++c) {
    bodies[c].build(empty, shader.params(), cameras_[c].T_base_cam, cameras_[c].T_base_cam, 0.0,
                    1.0);
  }
  pixels_.resize(static_cast<size_t>(w) * h);
  for (size_t i = 0; i < pixels_.size(); ++i) {
    Pixel& p = pixels_[i];
    p.camera = lut_.camera[i];
    p.pixel = lut_.pixel[i];
    for (int k = 0; k < 3; ++k) {
      p.ray[k] = lut_.ray[3 * i + k];
    }
    p.pixel_angle = p.vignette = 0.0f;
    p.ego_t = std::numeric_limits<float>::infinity();
    if (lut_.camera[i] < n_cam) {
      BoxHit hit;
      for (const CameraBox& body : bodies[lut_.camera[i]].boxes()) {
        if (intersect(body, Eigen::Vector3f(p.ray[0], p.ray[1], p.ray[2]), &hit)) {
          p.ego_t = std::min(p.ego_t, hit.t);
        }
      }
      p.pixel_angle = tables_[lut_.camera[i]].pixel_angle[static_cast<size_t>(p.pixel)];
      p.vignette = tables_[lut_.camera[i]].vignette[static_cast<size_t>(p.pixel)];
    }
  }
  const RenderParams& rp = shader.params();
  ego_radiance_ = shader.light_rgb() * static_cast<float>(rp.ego.albedo * rp.ambient / M_PI);
  frames_.resize(n_cam);
  gains_.assign(n_cam, 1.0f);
  noise_keys_.assign(n_cam, 0);
  block_offsets_.assign(n_cam,
                        std::vector<int32_t>(static_cast<size_t>(blocks_x_) * blocks_y_ + 1));
  block_items_.assign(n_cam, {});
}

void BevRenderer::prepare_frame(const std::vector<VehicleState>& states, uint64_t frame,
                                AutoExposure* exposure) {
  const size_t n_cam = cameras_.size();
  for (size_t c = 0; c < n_cam; ++c) {
    shader_->prepare(cameras_[c], states[c], &frames_[c]);
    const double mean = meter_camera(*shader_, frames_[c], cameras_[c], tables_[c]);
    gains_[c] = exposure->update(static_cast<int>(c), frame, states[c].stamp_ns, mean);
    noise_keys_[c] = response_.noise_key(frame, static_cast<int>(c));
    // Occluder candidates per block: the boxes that can stand before the BEV floor, whose
    // bounding cone meets the block's rays' cone and whose footprint meets the ground hull of
    // the block's rays up to the floor. The block's floor points at the actual pose are a
    // projective image of its nominal ones, so they lie inside its corners' quad: exact for the
    // flat floor, up to kHullMargin.
    const std::vector<CameraBox>& boxes = frames_[c].occluders.boxes();
    const Eigen::Matrix3f& R = frames_[c].R_world_cam;
    const Eigen::Vector3f& centre = frames_[c].centre;
    near_.clear();
    footprints_.clear();
    for (size_t k = 0; k < boxes.size(); ++k) {
      const CameraBox& box = boxes[k];
      if (!box.ego && box.distance - box.radius <= reach_m_[c]) {
        near_.push_back(static_cast<uint16_t>(k));
        // The box's centre and x axis in the world (axes rows: the box's axes, camera frame).
        const Eigen::Vector3f centre_cam = -(box.axes.transpose() * box.origin_local);
        const Eigen::Vector3f axis = R * box.axes.row(0).transpose();
        footprints_.push_back({(R * centre_cam + centre).head<2>(), axis.head<2>().normalized(),
                               box.half.x() + kHullMargin, box.half.y() + kHullMargin});
      }
    }
    std::vector<uint16_t>& items = block_items_[c];
    std::vector<int32_t>& offsets = block_offsets_[c];
    items.clear();
    BlockHull hull;
    for (size_t b = 0; b < block_cones_[c].size(); ++b) {
      offsets[b] = static_cast<int32_t>(items.size());
      int hull_state = 0;  // 0 not computed, 1 valid, 2 none (keep every cone match)
      for (size_t n = 0; n < near_.size(); ++n) {
        const uint16_t k = near_[n];
        if (!cones_meet(block_cones_[c][b], boxes[k].cone)) {
          continue;
        }
        if (hull_state == 0) {
          hull_state = block_hull(&block_corners_[c][12 * b], R, centre, &hull) ? 1 : 2;
        }
        const Footprint& f = footprints_[n];
        if (hull_state == 1 && !hull_meets(hull, f.centre, f.axis, f.half_x, f.half_y)) {
          continue;
        }
        items.push_back(k);
      }
    }
    offsets.back() = static_cast<int32_t>(items.size());
  }
  // Specular field, node rows of every camera in parallel.
  const int rows = static_cast<int>(n_cam) * grid_y_;
  parallel_for(rows, 4, threads_, [&](int r0, int r1) {
    for (int r = r0; r < r1; ++r) {
      const int c = r / grid_y_, j = r % grid_y_;
      for (int i = 0; i < grid_x_; ++i) {
        const size_t node = static_cast<size_t>(j) * grid_x_ + i;
        float value = 0.0f;
        Eigen::Vector3f p;
        const float* ray = &node_rays_[c][3 * node];
        if (node_needed_[c][node] != 0 &&
            shader_->floor_point(frames_[c], Eigen::Vector3f(ray[0], ray[1], ray[2]), &p)) {
          value = shader_->floor_specular(frames_[c], p);
        }
        node_specular_[c][node] = value;
      }
    }
  });
}

void BevRenderer::render_rows(int v0, int v1, BevImages* out) const {
  const int w = geometry_.width;
  const size_t n_cam = cameras_.size();
  const Eigen::Array3f& light = shader_->light_rgb();
  const float light_lum = shader_->light_luminance();
  Radiance r;
  for (int v = v0; v < v1; ++v) {
    uint8_t* bev = out->bev.ptr<uint8_t>(v);
    uint8_t* free = out->flare_free.ptr<uint8_t>(v);
    uint8_t* mask = out->flare_mask.ptr<uint8_t>(v);
    uint8_t* label = out->labels.ptr<uint8_t>(v);
    const int block_row = (v / kBlock) * blocks_x_;
    const float ty = node_ty_[v];
    for (int u = 0; u < w; ++u) {
      const Pixel& px = pixels_[static_cast<size_t>(v) * w + u];
      const int c = px.camera;
      if (c >= static_cast<int>(n_cam)) {
        bev[3 * u] = bev[3 * u + 1] = bev[3 * u + 2] = 0;
        free[3 * u] = free[3 * u + 1] = free[3 * u + 2] = 0;
        mask[u] = 0;
        label[u] = kIgnoreLabel;
        continue;
      }
      const Eigen::Vector3f ray(px.ray[0], px.ray[1], px.ray[2]);
      const float ray_z = frames_[c].R_world_cam.row(2).dot(ray);
      if (px.ego_t < std::numeric_limits<float>::infinity() &&
          (ray_z >= 0.0f || px.ego_t < -frames_[c].centre.z() / ray_z)) {
        // The own car's body: dark, ignored.
        response_.encode(ego_radiance_, gains_[c] * px.vignette,
                         CameraResponse::noise(noise_keys_[c], px.pixel), bev + 3 * u);
        free[3 * u] = bev[3 * u];
        free[3 * u + 1] = bev[3 * u + 1];
        free[3 * u + 2] = bev[3 * u + 2];
        mask[u] = 0;
        label[u] = kIgnoreLabel;
        continue;
      }
      const int block = block_row + u / kBlock;
      const int32_t first = block_offsets_[c][block];
      const int32_t count = block_offsets_[c][block + 1] - first;
      shader_->shade(frames_[c], ray, px.pixel_angle, block_items_[c].data() + first, count, false,
                     2, &r);
      float specular = 0.0f;
      if (r.floor && r.gloss > 0.0f) {
        const float tx = node_tx_[u];
        const float* s =
            &node_specular_[c][static_cast<size_t>(node_row_[v]) * grid_x_ + node_col_[u]];
        specular = r.gloss * ((1 - ty) * ((1 - tx) * s[0] + tx * s[1]) +
                              ty * ((1 - tx) * s[grid_x_] + tx * s[grid_x_ + 1]));
      }
      const float scale = gains_[c] * px.vignette;
      const float noise = CameraResponse::noise(noise_keys_[c], px.pixel);
      response_.encode(r.diffuse, scale, noise, free + 3 * u);
      if (specular > 0.0f) {
        response_.encode(r.diffuse + light * specular, scale, noise, bev + 3 * u);
      } else {
        bev[3 * u] = free[3 * u];
        bev[3 * u + 1] = free[3 * u + 1];
        bev[3 * u + 2] = free[3 * u + 2];
      }
      mask[u] =
          r.floor && specular * light_lum > kFlareRatio * Shader::luminance(r.diffuse) ? 255 : 0;
      label[u] = r.label;
    }
  }
}

void BevRenderer::render(const std::vector<VehicleState>& states, uint64_t frame,
                         AutoExposure* exposure, BevImages* out) {
  if (states.size() != cameras_.size()) {
    throw std::invalid_argument("BevRenderer::render: " + std::to_string(states.size()) +
                                " states for " + std::to_string(cameras_.size()) + " cameras");
  }
  prepare_frame(states, frame, exposure);
  const int w = geometry_.width, h = geometry_.height;
  out->bev.create(h, w, CV_8UC3);
  out->flare_free.create(h, w, CV_8UC3);
  out->flare_mask.create(h, w, CV_8UC1);
  out->labels.create(h, w, CV_8UC1);
  parallel_for(h, 8, threads_, [&](int v0, int v1) { render_rows(v0, v1, out); });
}

}  // namespace avm::sim
