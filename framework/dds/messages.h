// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// What avm-slam publishes (docs/dds.md), as plain C++ values, and their ROS 2 wire types
// (sdk/idl/, compiled by idlc):
//   rt/<prefix>pose    geometry_msgs/PoseStamped  T_map_base of base_link, every frame
//   rt/<prefix>odom    nav_msgs/Odometry          T_odom_base with covariance, twist in base_link
//   rt/tf              tf2_msgs/TFMessage         map → odom (and odom → base_link, optional)
//   rt/<prefix>status  avm_slam_msgs/Status       on change and at 1 Hz, transient-local
//   rt/<prefix>map     sensor_msgs/PointCloud2    the global map after each optimization,
//                                                 transient-local
// Covariances on the wire follow ROS: row-major 6×6 over (x, y, z, rot x, rot y, rot z), both
// in the header's frame for the pose and in child_frame_id for the twist. A variance the
// estimator does not observe (the planar back-end's z, roll, pitch) is kUnobservedVariance
// with its row and column zero, never 0.
#ifndef AVM_FRAMEWORK_DDS_MESSAGES_H_
#define AVM_FRAMEWORK_DDS_MESSAGES_H_

#include <dds/dds.h>

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace avm::dds {

constexpr double kUnobservedVariance = 1e6;  // [m²] or [rad²]: "not observed"

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Covariance = std::array<double, 36>;  // ROS layout, row-major

enum class Topic { kPose, kOdometry, kTf, kStatus, kMap };
constexpr Topic kTopics[] = {Topic::kPose, Topic::kOdometry, Topic::kTf, Topic::kStatus,
                             Topic::kMap};

// "pose", "odom", "tf", "status", "map"; parse_topic() throws std::invalid_argument listing
// the names for anything else.
const char* topic_short_name(Topic topic);
Topic parse_topic(const std::string& name);
// The DDS topic: "rt/tf" for kTf (tf2 listens there exactly), else "rt/" + prefix + name.
// `prefix` is normalized by normalize_prefix().
std::string topic_name(const std::string& prefix, Topic topic);
// config::normalize_topic_prefix(): "avm_slam" → "avm_slam/"; throws std::invalid_argument
// for a prefix that is not a ROS 2 name.
std::string normalize_prefix(const std::string& prefix);
const dds_topic_descriptor_t* topic_descriptor(Topic topic);
bool topic_transient_local(Topic topic);  // status and map

// One frame's outputs: pose, odometry and tf are all made from it.
struct FrameSample {
  int64_t stamp_ns = 0;
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_map_odom = Eigen::Isometry3d::Identity();
  Covariance pose_covariance{};   // of T_odom_base, ROS layout in odom (ros_pose_covariance)
  Vector6d twist = Vector6d::Zero();  // (vx, vy, vz, wx, wy, wz) in base_link
  Covariance twist_covariance{};  // ROS layout, in base_link
};

struct StatusSample {
  int64_t stamp_ns = 0;
  bool initialized = false;
  std::string waiting_for;     // sensors still missing, before initialization
  std::string fusion_mode;
  std::string tracking_state;  // "waiting", "tracking", "predicting" or "finished"
  uint32_t frames = 0;
  uint32_t keyframes = 0;
  uint32_t submaps = 0;
  uint32_t loops = 0;
  uint32_t optimizations = 0;
  int64_t last_optimization_stamp_ns = 0;
  double last_optimization_s = 0.0;
  // The publisher's counters, filled by it when it writes the sample.
  uint64_t published_samples = 0;
  uint64_t dropped_samples = 0;
  uint64_t refused_samples = 0;
};
// Equal in everything that makes a status "changed": not the stamp or the frame count.
bool same_state(const StatusSample& a, const StatusSample& b);

struct CloudPoint {
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
  uint8_t class_id = 0;
};
// PointCloud2 in `map`: fields x, y, z (float32) and class_id (uint8), 16 bytes a point,
// little-endian, one row.
struct MapCloud {
  int64_t stamp_ns = 0;
  std::vector<CloudPoint> points;
};
constexpr uint32_t kCloudPointStep = 16;

// A right-perturbation covariance (T = T̂·Exp(δ), δ = (ρ, φ), the SDK's convention) of a pose
// with rotation R, as ROS wants it: position and rotation errors in the parent frame
// (blockdiag(R, R)·Σ·blockdiag(R, R)ᵀ), then unobserved variances filled (fill_unobserved).
Covariance ros_pose_covariance(const Matrix6d& right_perturbation, const Eigen::Matrix3d& R);
// Zero (or negative) diagonal entries become kUnobservedVariance, their rows and columns 0.
Covariance fill_unobserved(const Matrix6d& covariance);

// Finite translation and a unit quaternion (|‖q‖ − 1| ≤ 1e-6).
bool valid_pose(const Eigen::Vector3d& t, const Eigen::Quaterniond& q);
// Every pose of the sample valid and every covariance and twist entry finite.
bool valid_frame(const FrameSample& s);

// ROS time: sec = floor(stamp / 1 s), nanosec in [0, 1e9).
struct RosTime {
  int32_t sec = 0;
  uint32_t nanosec = 0;
};
RosTime ros_time(int64_t stamp_ns);
int64_t stamp_ns(int32_t sec, uint32_t nanosec);

}  // namespace avm::dds

#endif  // AVM_FRAMEWORK_DDS_MESSAGES_H_
