// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/dds/messages.h"

#include <cmath>
#include <stdexcept>

#include "avm_slam_msgs.h"
#include "framework/config/dds_names.h"
#include "geometry_msgs.h"
#include "nav_msgs.h"
#include "sensor_msgs.h"
#include "tf2_msgs.h"

namespace avm::dds {

const char* topic_short_name(Topic topic) {
  switch (topic) {
    case Topic::kPose:
      return "pose";
    case Topic::kOdometry:
      return "odom";
    case Topic::kTf:
      return "tf";
    case Topic::kStatus:
      return "status";
    case Topic::kMap:
      return "map";
  }
  return "?";
}

Topic parse_topic(const std::string& name) {
  for (const Topic t : kTopics) {
    if (name == topic_short_name(t)) return t;
  }
  throw std::invalid_argument("unknown topic '" + name +
                              "': one of pose, odom, tf, status, map");
}

std::string normalize_prefix(const std::string& prefix) {
  return config::normalize_topic_prefix(prefix);
}

std::string topic_name(const std::string& prefix, Topic topic) {
  if (topic == Topic::kTf) {
    return "rt/tf";
  }
  return "rt/" + normalize_prefix(prefix) + topic_short_name(topic);
}

const dds_topic_descriptor_t* topic_descriptor(Topic topic) {
  switch (topic) {
    case Topic::kPose:
      return &geometry_msgs_msg_dds__PoseStamped__desc;
    case Topic::kOdometry:
      return &nav_msgs_msg_dds__Odometry__desc;
    case Topic::kTf:
      return &tf2_msgs_msg_dds__TFMessage__desc;
    case Topic::kStatus:
      return &avm_slam_msgs_msg_dds__Status__desc;
    case Topic::kMap:
      return &sensor_msgs_msg_dds__PointCloud2__desc;
  }
  return nullptr;
}

bool topic_transient_local(Topic topic) {
  return topic == Topic::kStatus || topic == Topic::kMap;
}

bool same_state(const StatusSample& a, const StatusSample& b) {
  return a.initialized == b.initialized && a.waiting_for == b.waiting_for &&
         a.fusion_mode == b.fusion_mode && a.tracking_state == b.tracking_state &&
         a.keyframes == b.keyframes && a.submaps == b.submaps && a.loops == b.loops &&
         a.optimizations == b.optimizations && a.dropped_samples == b.dropped_samples &&
         a.refused_samples == b.refused_samples;
}

namespace {

// Zero (or negative) variances become kUnobservedVariance, their rows and columns 0.
Matrix6d marked(Matrix6d c) {
  for (int i = 0; i < 6; ++i) {
    if (!(c(i, i) > 0.0)) {
      c.row(i).setZero();
      c.col(i).setZero();
      c(i, i) = kUnobservedVariance;
    }
  }
  return c;
}

Covariance row_major(const Matrix6d& c) {
  Covariance out{};
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < 6; ++k) out[static_cast<size_t>(6 * r + k)] = c(r, k);
  }
  return out;
}

}  // namespace

Covariance fill_unobserved(const Matrix6d& covariance) { return row_major(marked(covariance)); }

Covariance ros_pose_covariance(const Matrix6d& right_perturbation, const Eigen::Matrix3d& R) {
  // An unobserved variance stays unobserved through the rotation: mark it before mixing.
  Matrix6d J = Matrix6d::Zero();
  J.topLeftCorner<3, 3>() = R;
  J.bottomRightCorner<3, 3>() = R;
  Matrix6d rotated = J * marked(right_perturbation) * J.transpose();
  // A planar pose (R about z) keeps unobserved z, roll and pitch apart from x, y and yaw:
  // set what rounding left of the marker back to exactly the marker.
  for (int i = 0; i < 6; ++i) {
    if (right_perturbation(i, i) <= 0.0 &&
        std::abs(rotated(i, i) - kUnobservedVariance) < 1e-3 * kUnobservedVariance) {
      rotated.row(i).setZero();
      rotated.col(i).setZero();
      rotated(i, i) = kUnobservedVariance;
    }
  }
  return row_major(rotated);
}

bool valid_pose(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  return t.allFinite() && q.coeffs().allFinite() && std::abs(q.norm() - 1.0) <= 1e-6;
}

bool valid_frame(const FrameSample& s) {
  const auto finite = [](const Covariance& c) {
    for (const double v : c) {
      if (!std::isfinite(v)) return false;
    }
    return true;
  };
  const Eigen::Isometry3d T_map_base = s.T_map_odom * s.T_odom_base;
  // The quaternions that go on the wire, unnormalized: a rotation block that is not a rotation
  // gives a non-unit one.
  for (const Eigen::Isometry3d* T : {&s.T_odom_base, &s.T_map_odom, &T_map_base}) {
    if (!valid_pose(T->translation(), Eigen::Quaterniond(T->linear()))) return false;
  }
  return finite(s.pose_covariance) && finite(s.twist_covariance) && s.twist.allFinite();
}

RosTime ros_time(int64_t stamp_ns) {
  int64_t sec = stamp_ns / 1000000000;
  int64_t rem = stamp_ns % 1000000000;
  if (rem < 0) {
    rem += 1000000000;
    --sec;
  }
  return {static_cast<int32_t>(sec), static_cast<uint32_t>(rem)};
}

int64_t stamp_ns(int32_t sec, uint32_t nanosec) {
  return static_cast<int64_t>(sec) * 1000000000 + static_cast<int64_t>(nanosec);
}

}  // namespace avm::dds
