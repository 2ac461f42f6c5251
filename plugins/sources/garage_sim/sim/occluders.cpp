// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/occluders.h"

#include <cmath>

namespace avm::sim {

Box moving_vehicle_box(const MovingVehicle& vehicle, double t_s) {
  Box box;
  box.kind = Box::Kind::kParkedCar;
  box.half_size = vehicle.half_size;
  box.height = vehicle.height;
  box.albedo = vehicle.albedo;
  const std::vector<Eigen::Vector2d>& path = vehicle.path;
  if (path.empty()) {
    return box;
  }
  double length = 0.0;
  for (size_t k = 1; k < path.size(); ++k) {
    length += (path[k] - path[k - 1]).norm();
  }
  if (path.size() < 2 || length <= 0.0) {
    box.centre = path.front();
    return box;
  }
  double s = std::fmod(vehicle.speed * (t_s + vehicle.phase_s), 2.0 * length);
  if (s < 0.0) {
    s += 2.0 * length;
  }
  const bool back = s > length;
  if (back) {
    s = 2.0 * length - s;
  }
  for (size_t k = 1; k < path.size(); ++k) {
    const Eigen::Vector2d step = path[k] - path[k - 1];
    const double n = step.norm();
    if (s <= n || k + 1 == path.size()) {
      const double f = n > 0.0 ? std::min(1.0, s / n) : 0.0;
      box.centre = path[k - 1] + f * step;
      box.yaw = std::atan2(step.y(), step.x()) + (back ? M_PI : 0.0);
      return box;
    }
    s -= n;
  }
  return box;
}

Cone ray_cone(const float* rays, const uint8_t* valid, const int* indices, int count,
              float margin_rad) {
  Cone cone;
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  int used = 0;
  for (int k = 0; k < count; ++k) {
    const int i = indices[k];
    if (valid[i] != 0) {
      sum += Eigen::Vector3f(rays[3 * i], rays[3 * i + 1], rays[3 * i + 2]);
      ++used;
    }
  }
  if (used == 0 || sum.norm() < 1e-6f) {
    cone.cos_half = 2.0f;
    return cone;
  }
  cone.axis = sum.normalized();
  float min_dot = 1.0f;
  for (int k = 0; k < count; ++k) {
    const int i = indices[k];
    if (valid[i] != 0) {
      min_dot = std::min(
          min_dot, cone.axis.dot(Eigen::Vector3f(rays[3 * i], rays[3 * i + 1], rays[3 * i + 2])));
    }
  }
  const float half = std::acos(std::clamp(min_dot, -1.0f, 1.0f)) + margin_rad;
  if (half >= static_cast<float>(M_PI) / 2) {
    cone.everything = true;
    return cone;
  }
  cone.cos_half = std::cos(half);
  cone.sin_half = std::sin(half);
  return cone;
}

void OccluderSet::add(const Eigen::Isometry3d& T_cam_box, const Eigen::Vector3d& half,
                      double albedo, double height, bool ego) {
  CameraBox box;
  const Eigen::Matrix3d R_box_cam = T_cam_box.linear().transpose();
  box.axes = R_box_cam.cast<float>();
  box.origin_local = (-(R_box_cam * T_cam_box.translation())).cast<float>();
  box.half = half.cast<float>();
  box.albedo = static_cast<float>(albedo);
  box.height = static_cast<float>(height);
  box.ego = ego;
  const double distance = T_cam_box.translation().norm();
  const double radius = half.norm();
  box.distance = static_cast<float>(distance);
  box.radius = static_cast<float>(radius);
  if (distance <= radius * 1.001) {
    box.cone.everything = true;
  } else {
    box.cone.axis = (T_cam_box.translation() / distance).cast<float>();
    box.cone.sin_half = static_cast<float>(radius / distance);
    box.cone.cos_half = std::sqrt(1.0f - box.cone.sin_half * box.cone.sin_half);
  }
  boxes_.push_back(box);
}

void OccluderSet::build(const World& world, const RenderParams& params,
                        const Eigen::Isometry3d& T_world_cam, const Eigen::Isometry3d& T_base_cam,
                        double t_s, double range_m) {
  boxes_.clear();
  const Eigen::Isometry3d T_cam_world = T_world_cam.inverse();
  const Eigen::Vector2d camera = T_world_cam.translation().head<2>();
  const auto consider = [&](const Box& b) {
    const double reach = range_m + b.half_size.norm();
    if ((b.centre - camera).squaredNorm() > reach * reach || b.height <= 0.0) {
      return;
    }
    Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();
    T_world_box.translation() = Eigen::Vector3d(b.centre.x(), b.centre.y(), 0.5 * b.height);
    T_world_box.linear() = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    add(T_cam_world * T_world_box,
        Eigen::Vector3d(b.half_size.x(), b.half_size.y(), 0.5 * b.height), b.albedo, b.height,
        false);
  };
  for (const Box& b : world.boxes) {
    consider(b);
  }
  for (const MovingVehicle& v : world.moving_vehicles) {
    consider(moving_vehicle_box(v, t_s));
  }
  const EgoBody& e = params.ego;
  if (e.enabled) {
    double lo[3] = {e.min_x_m, -e.half_width_m, e.min_z_m};
    double hi[3] = {e.max_x_m, e.half_width_m, e.max_z_m};
    const Eigen::Vector3d p = T_base_cam.translation();
    constexpr double kInside = 0.05, kBehind = 0.02;
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      inside = inside && p[k] > lo[k] - kInside && p[k] < hi[k] + kInside;
    }
    if (inside) {
      int axis = 0;
      bool upper = true;
      double best = 1e30;
      for (int k = 0; k < 3; ++k) {
        if (hi[k] - p[k] < best) {
          best = hi[k] - p[k];
          axis = k;
          upper = true;
        }
        if (p[k] - lo[k] < best) {
          best = p[k] - lo[k];
          axis = k;
          upper = false;
        }
      }
      (upper ? hi[axis] : lo[axis]) = upper ? p[axis] - kBehind : p[axis] + kBehind;
    }
    Eigen::Isometry3d T_base_box = Eigen::Isometry3d::Identity();
    T_base_box.translation() =
        Eigen::Vector3d(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2]));
    add(T_base_cam.inverse() * T_base_box,
        Eigen::Vector3d(0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1]), 0.5 * (hi[2] - lo[2])),
        e.albedo, e.max_z_m, true);
  }
}

void OccluderSet::candidates_for(const Cone& cone, std::vector<uint16_t>* out) const {
  for (size_t k = 0; k < boxes_.size(); ++k) {
    if (cones_meet(cone, boxes_[k].cone)) {
      out->push_back(static_cast<uint16_t>(k));
    }
  }
}

}  // namespace avm::sim
