// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/avm/lut_stitcher/camera_map.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace avm::stitch {
namespace {

// Turns one BEV row of optical-frame points (or rays) into fisheye pixels and fills the row.
void project_row(const CameraGeometry& camera, int row, std::vector<double>& p_cam,
                 std::vector<uint8_t>& inside, std::vector<double>& uv, std::vector<uint8_t>& valid,
                 CameraMap* map) {
  const size_t n = inside.size();
  camera.project(p_cam.data(), n, uv.data(), valid.data());
  auto* coords = map->coords.ptr<cv::Vec2f>(row);
  auto* valid_row = map->valid.ptr<uint8_t>(row);
  auto* cos_row = map->axis_cos.ptr<float>(row);
  const double max_x = camera.width - 1.0;
  const double max_y = camera.height - 1.0;
  for (size_t i = 0; i < n; ++i) {
    const double x = uv[2 * i];
    const double y = uv[2 * i + 1];
    const bool ok = inside[i] != 0 && valid[i] != 0 && std::isfinite(x) && std::isfinite(y) &&
                    x >= 0.0 && y >= 0.0 && x <= max_x && y <= max_y;
    coords[i] = ok ? cv::Vec2f(static_cast<float>(x), static_cast<float>(y)) : cv::Vec2f(0, 0);
    valid_row[i] = ok ? 255 : 0;
    const Eigen::Vector3d p(p_cam[3 * i], p_cam[3 * i + 1], p_cam[3 * i + 2]);
    const double norm = p.norm();
    cos_row[i] = ok && norm > 0.0 ? static_cast<float>(p.z() / norm) : -1.0f;
  }
}

// The BEV pixel of a homogeneous BEV point, when it is on the floor side (sign * w > 0).
bool dehomogenize(const Eigen::Vector3d& b, double sign, Eigen::Vector2d* px) {
  if (!(sign * b.z() > 1e-12)) {
    return false;
  }
  *px = b.head<2>() / b.z();
  return true;
}

}  // namespace

CameraMap compute_camera_map(const CameraGeometry& camera, const sdk::BevGeometry& bev) {
  if (camera.width <= 1 || camera.height <= 1) {
    throw std::invalid_argument("camera '" + camera.name + "': image size " +
                                std::to_string(camera.width) + "x" + std::to_string(camera.height) +
                                " is too small");
  }
  if (!camera.project) {
    throw std::invalid_argument("camera '" + camera.name + "': no camera model");
  }
  const int w = bev.width_px;
  const int h = bev.height_px;
  CameraMap map;
  map.coords.create(h, w, CV_32FC2);
  map.valid.create(h, w, CV_8UC1);
  map.axis_cos.create(h, w, CV_32FC1);
  std::vector<double> p_cam(3 * static_cast<size_t>(w));
  std::vector<double> uv(2 * static_cast<size_t>(w));
  std::vector<uint8_t> inside(static_cast<size_t>(w));
  std::vector<uint8_t> valid(static_cast<size_t>(w));

  if (!camera.homography) {
    const Eigen::Isometry3d T_cam_base = camera.T_base_cam.inverse();
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const auto xy = bev.base_from_pixel(u, v);
        const Eigen::Vector3d p = T_cam_base * Eigen::Vector3d(xy[0], xy[1], 0.0);
        std::copy(p.data(), p.data() + 3, p_cam.begin() + 3 * static_cast<ptrdiff_t>(u));
        inside[u] = 1;
      }
      project_row(camera, v, p_cam, inside, uv, valid, &map);
    }
    const Eigen::Vector2d axis = camera.T_base_cam.linear().col(2).head<2>();
    if (camera.T_base_cam.linear()(2, 2) < 0.0 && axis.norm() > 1e-9) {
      map.axis_on_floor = axis.normalized();
    }
    return map;
  }

  const UndistortedHomography& hom = *camera.homography;
  const std::string what = "camera '" + camera.name + "': ";
  if (hom.width <= 0 || hom.height <= 0) {
    throw std::invalid_argument(what + "undistorted image size must be positive");
  }
  Eigen::FullPivLU<Eigen::Matrix3d> lu_h(hom.H_bev_undistorted);
  Eigen::FullPivLU<Eigen::Matrix3d> lu_k(hom.K_undistorted);
  if (!lu_h.isInvertible() || !lu_k.isInvertible()) {
    throw std::invalid_argument(what + (lu_h.isInvertible() ? "K_u" : "H") + " is singular");
  }
  const Eigen::Matrix3d H_inv = lu_h.inverse();
  const Eigen::Matrix3d K_inv = lu_k.inverse();
  const Eigen::Vector3d bottom_centre(hom.K_undistorted(0, 2), hom.height - 1.0, 1.0);
  const double sign = (hom.H_bev_undistorted * bottom_centre).z() >= 0.0 ? 1.0 : -1.0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      Eigen::Vector3d q = sign * (H_inv * Eigen::Vector3d(u, v, 1.0));
      bool ok = q.z() > 1e-12;
      if (ok) {
        q /= q.z();
        ok =
            q.x() >= -0.5 && q.y() >= -0.5 && q.x() <= hom.width - 0.5 && q.y() <= hom.height - 0.5;
      }
      const Eigen::Vector3d ray = K_inv * q;
      std::copy(ray.data(), ray.data() + 3, p_cam.begin() + 3 * static_cast<ptrdiff_t>(u));
      inside[u] = ok ? 1 : 0;
    }
    project_row(camera, v, p_cam, inside, uv, valid, &map);
  }
  // The axis on the floor: from the floor point of a ray just below the axis to the axis's own.
  Eigen::Vector2d on_axis, below_axis;
  const Eigen::Vector3d b_axis =
      hom.H_bev_undistorted * hom.K_undistorted * Eigen::Vector3d(0, 0, 1);
  const Eigen::Vector3d b_below =
      hom.H_bev_undistorted * hom.K_undistorted * Eigen::Vector3d(0, 0.05, 1);
  if (dehomogenize(b_axis, sign, &on_axis) && dehomogenize(b_below, sign, &below_axis)) {
    const Eigen::Vector2d d_px = on_axis - below_axis;   // (du, dv)
    const Eigen::Vector2d d_base(-d_px.y(), -d_px.x());  // u = c_u - y/m, v = c_v - x/m
    if (d_base.norm() > 1e-12) {
      map.axis_on_floor = d_base.normalized();
    }
  }
  return map;
}

}  // namespace avm::stitch
