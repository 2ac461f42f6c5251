// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/bev_lookup.h"

#include <algorithm>
#include <cmath>

#include "plugins/sources/garage_sim/sim/occluders.h"

namespace avm::sim {

std::vector<std::string> validate_bev_geometry(const BevGeometry& g) {
  std::vector<std::string> problems;
  if (g.width < 16 || g.width > 8192) {
    problems.push_back("bev.width_px: must be in [16, 8192]");
  }
  if (g.height < 16 || g.height > 8192) {
    problems.push_back("bev.height_px: must be in [16, 8192]");
  }
  if (!(g.metres_per_pixel > 0.001 && g.metres_per_pixel < 1.0)) {
    problems.push_back("bev.metres_per_pixel: must be in (0.001, 1)");
  }
  return problems;
}

namespace {

struct Candidate {
  bool ok = false;
  int pixel = -1;
  Eigen::Vector3f ray = Eigen::Vector3f::Zero();
  double theta = 0.0;
};

}  // namespace

BevLookup build_bev_lookup(const std::vector<SimCamera>& cameras, const BevGeometry& geometry,
                           const RenderParams& params) {
  BevLookup lut;
  lut.width = geometry.width;
  lut.height = geometry.height;
  const size_t n = static_cast<size_t>(lut.width) * lut.height;
  lut.camera.assign(n, BevLookup::kNone);
  lut.pixel.assign(n, -1);
  lut.ray.assign(3 * n, 0.0f);
  const EgoBody& ego = params.ego;
  // Ego body per camera at the nominal pose (an empty world: only the body).
  std::vector<OccluderSet> bodies(cameras.size());
  const World empty;
  for (size_t c = 0; c < cameras.size(); ++c) {
    bodies[c].build(empty, params, cameras[c].T_base_cam, cameras[c].T_base_cam, 0.0, 1.0);
  }
  // Sector owners.
  const double sector_azimuth[4] = {0.0, M_PI / 2, M_PI, -M_PI / 2};
  lut.sector_camera.assign(4, -1);
  for (int s = 0; s < 4; ++s) {
    double best = 1e30;
    for (size_t c = 0; c < cameras.size(); ++c) {
      const Eigen::Vector3d axis = cameras[c].T_base_cam.linear().col(2);
      if (axis.head<2>().norm() < 1e-6) {
        continue;
      }
      const double az = std::atan2(axis.y(), axis.x());
      const double diff = std::abs(std::remainder(az - sector_azimuth[s], 2.0 * M_PI));
      if (diff < best) {
        best = diff;
        lut.sector_camera[s] = static_cast<int>(c);
      }
    }
  }
  const double centre_x = 0.5 * (ego.min_x_m + ego.max_x_m);
  const double half_length = 0.5 * (ego.max_x_m - ego.min_x_m);
  const auto evaluate = [&](size_t c, const Eigen::Vector3d& p_base) {
    Candidate cand;
    const SimCamera& cam = cameras[c];
    const Eigen::Vector3d p_cam = cam.T_base_cam.inverse() * p_base;
    Eigen::Vector2d uv;
    if (!cam.project || !cam.project(p_cam, &uv)) {
      return cand;
    }
    const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
    if (u < 0 || v < 0 || u >= cam.width || v >= cam.height) {
      return cand;
    }
    const int pixel = v * cam.width + u;
    if (cam.ray_valid[static_cast<size_t>(pixel)] == 0) {
      return cand;
    }
    const double range = p_cam.norm();
    cand.ray = (p_cam / range).cast<float>();
    BoxHit hit;
    for (const CameraBox& body : bodies[c].boxes()) {
      if (intersect(body, cand.ray, &hit) && hit.t < range) {
        return cand;
      }
    }
    cand.ok = true;
    cand.pixel = pixel;
    cand.theta = std::acos(std::clamp(p_cam.z() / range, -1.0, 1.0));
    return cand;
  };
  for (int v = 0; v < lut.height; ++v) {
    for (int u = 0; u < lut.width; ++u) {
      const size_t i = static_cast<size_t>(v) * lut.width + u;
      const Eigen::Vector3d p = geometry.floor_point(u, v);
      const double dx = p.x() - centre_x, dy = p.y();
      if (ego.enabled && std::abs(dx) <= half_length && std::abs(dy) <= ego.half_width_m) {
        lut.camera[i] = BevLookup::kEgo;
        continue;
      }
      int sector;
      if (std::abs(dy) * half_length <= std::abs(dx) * ego.half_width_m) {
        sector = dx >= 0.0 ? 0 : 2;
      } else {
        sector = dy > 0.0 ? 1 : 3;
      }
      int owner = lut.sector_camera[sector];
      Candidate best;
      if (owner >= 0) {
        best = evaluate(static_cast<size_t>(owner), p);
      }
      if (!best.ok) {
        owner = -1;
        for (size_t c = 0; c < cameras.size(); ++c) {
          if (static_cast<int>(c) == lut.sector_camera[sector]) {
            continue;
          }
          const Candidate cand = evaluate(c, p);
          if (cand.ok && (!best.ok || cand.theta < best.theta)) {
            best = cand;
            owner = static_cast<int>(c);
          }
        }
      }
      if (!best.ok) {
        continue;
      }
      lut.camera[i] = static_cast<uint8_t>(owner);
      lut.pixel[i] = best.pixel;
      lut.ray[3 * i] = best.ray.x();
      lut.ray[3 * i + 1] = best.ray.y();
      lut.ray[3 * i + 2] = best.ray.z();
    }
  }
  return lut;
}

}  // namespace avm::sim
