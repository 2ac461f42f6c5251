// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// What the mapping back-end receives per keyframe (MappingKeyframe) and the planar relative
// constraints it builds its graphs from (paper Fig. 4): the tracking constraint between
// consecutive keyframes (their relative tracked pose with the matcher's covariance) and the
// kinematic one (the fusion mode's pre-integration: wheel Δp, gyro ΔR, with its covariance).
//
// Planar (DESIGN.md §5): a pose is (x, y, θ) [m, m, rad]; covariances and information matrices
// are 3×3 in the order (x, y, θ), the pose-graph error's (framework/backend/pose_graph_2d.h),
// for the right perturbation T = T̂ ⊞ δ — the SDK's convention for the (x, y, rz) block of a
// 6×6 avm_covariance, so the block is taken as it is.
//
// Every covariance gets a floor (kMinSigmaM, kMinSigmaRad added in quadrature) before it is
// inverted: matchers report covariances of 1e-6 m² on a dense floor, which would make one
// edge outweigh every other by orders of magnitude and the graph numerically stiff.
#ifndef AVM_FRAMEWORK_MAPPING_CONSTRAINTS_H_
#define AVM_FRAMEWORK_MAPPING_CONSTRAINTS_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "framework/backend/pose_graph_2d.h"

namespace avm::mapping {

using backend::Pose2d;

inline constexpr double kMinSigmaM = 0.01;                  // [m] covariance floor, translation
inline constexpr double kMinSigmaRad = 0.1 * M_PI / 180.0;  // [rad] covariance floor, yaw
// Information given to a direction the sensors did not observe (the `imu` mode's translation):
// the edge must stay positive definite, and this weighs 1000 m of standard deviation.
inline constexpr double kUnobservedInformation = 1e-6;  // [1/m², 1/rad²]

// A tracking edge's direction with less information than this was not measured by the matcher
// (its variance was set to frontend::kUnmeasuredMatchVariance, 1e4, along a degenerate match);
// σ > 10 m or 10 rad is no measurement either way.
inline constexpr double kUnmeasuredTrackingInformation = 1e-2;  // [1/m², 1/rad²]

// T_from_to with its information matrix (3×3, (x, y, θ), symmetric positive definite).
struct RelativeConstraint {
  Pose2d T_from_to;
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
};

// A keyframe as the back-end gets it, in id order. The constraints relate the previous keyframe
// (from) to this one (to); both are absent for the first keyframe.
struct MappingKeyframe {
  int64_t id = 0;
  int64_t stamp_ns = 0;
  Pose2d T_odom_keyframe;         // tracked
  std::vector<avm_point> points;  // in base_link (the tracker's voxel-filtered frame)
  std::optional<RelativeConstraint> tracking;
  std::optional<RelativeConstraint> kinematic;
};

// Throws std::invalid_argument with every problem, "; "-separated, when there is one (the
// options validation of the mapping classes).
void throw_if_invalid(const std::vector<std::string>& problems);

// The planar part of an SE(3) pose: (x, y) and the yaw atan2(R10, R00).
Pose2d planar_pose(const Eigen::Isometry3d& T);
Eigen::Isometry3d isometry_of(const Pose2d& T);

// Appends `points` moved by T (p' = R(θ) p + t, z, weight and class kept) to `out`: how a
// keyframe's points enter a submap frame or another keyframe's frame.
void append_transformed(const std::vector<avm_point>& points, const Pose2d& T,
                        std::vector<avm_point>* out);

// (Σ + diag(kMinSigmaM², kMinSigmaM², kMinSigmaRad²))⁻¹, symmetrized. Throws
// std::invalid_argument when Σ has a non-finite entry or is not positive semi-definite.
Eigen::Matrix3d information_of(const Eigen::Matrix3d& covariance);

// The tracking constraint between two keyframes: T_odom_from⁻¹ T_odom_to with `covariance`
// (the matcher's for the keyframe `to`, or the prediction's when its frame was not matched).
RelativeConstraint tracking_constraint(const Pose2d& T_odom_from, const Pose2d& T_odom_to,
                                       const Eigen::Matrix3d& covariance);

// The information of the keyframe's tracking edge in the local and global graphs. With
// kinematic constraints (backend.kinematic_constraints, the paper's "Add.") it is the tracking
// constraint's own: the kinematic edge carries the prediction. Without them, the eigen-directions
// of the tracking information below kUnmeasuredTrackingInformation also get the kinematic
// information projected onto them, Ω = Ω_t + P Ω_k P (P the projector onto those directions):
// along a degenerate match (an aisle of parallel lines) the tracked pose is the fusion's
// prediction, and without that information the graph has none along the aisle, so loops bend
// the keyframe chain freely there. Ω_t when the keyframe has no kinematic constraint.
Eigen::Matrix3d tracking_information(const MappingKeyframe& keyframe, bool kinematic_constraints);

// The kinematic constraint of a pre-integration: its planar T_from_to and covariance; a part
// the sensors did not observe (avm_preintegration::observed) gets kUnobservedInformation, and
// nullopt when neither translation nor rotation was observed.
std::optional<RelativeConstraint> kinematic_constraint(const avm_preintegration& preintegration);

// First-order covariance of T_a_c = T_a_b ∘ T_b_c from those of its parts (right perturbations,
// independent): Σ_ac = Ad(T_b_c⁻¹) Σ_ab Ad(T_b_c⁻¹)ᵀ + Σ_bc, with the SE(2) adjoint
// Ad(T) = [[R, (t_y, −t_x)ᵀ], [0, 0, 1]].
Eigen::Matrix3d compose_covariance(const Eigen::Matrix3d& covariance_ab, const Pose2d& T_b_c,
                                   const Eigen::Matrix3d& covariance_bc);

}  // namespace avm::mapping

#endif  // AVM_FRAMEWORK_MAPPING_CONSTRAINTS_H_
