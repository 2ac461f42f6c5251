// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Tracking in `odom` (issue 7, DESIGN §1): for each perception frame at stamp t with semantic
// points in base_link,
//
//   guess   = T_odom_base(t_prev) · (P(t_prev)⁻¹ · P(t))      P: the fusion mode's prediction,
//                                                            P(t_prev) read after its correction
//   T(t)    = matcher(points → local map, guess)             when the match converged
//           = guess                                          otherwise (too few points, no map,
//                                                            no matcher, not converged)
//
// and a converged match is fed back to the fusion mode (correct(), loosely coupled) with the
// matcher's covariance. The local map is the points of the last `local_map_keyframes`
// keyframes, moved into `odom` by their tracked poses and handed to the matcher (set_target)
// whenever a keyframe joins it. A degenerate match (an aisle of parallel lines) keeps the
// guess along the degenerate direction inside the matcher, so the along-line motion is the
// prediction's. Keyframes come from the keyframe filter (keyframe_filter.h).
//
// Calibration: the matcher's covariance is multiplied by match_covariance_scale (κ_t, 30)
// before anything uses it, in its measured directions (eigenvalues below
// kUnmeasuredMatchVariance; the products capped there). A matcher's covariance is calibrated against an exact target
// (docs/frontend.md: icp_line's NEES 3.08 for 3 dof); the local map is itself built from
// tracked, noisy frames, so frame-to-map matches scatter far more. κ_t = 30 puts the median d²
// (below) of the 1 km drives' matches at 2.2–3.0 against the imu_wheel prediction, where a
// consistent 3-dof estimate gives 2.37.
//
// Gating: a converged match is compared with the prediction before it corrects the fusion
// mode. With δ = Log(guess⁻¹ · T_match) over (x, y, yaw) and S = P_guess + R_match (both right
// perturbations, planar blocks), d² = δᵀ S⁻¹ δ. When d² > match_gate, R_match is multiplied by
// d² / match_gate before correct() and before the keyframe edge takes it, so the match moves the
// estimate by no more than a match at the gate would (a robust, Huber-like update): a wrong
// local minimum of the matcher (an aisle of look-alike lines) pulls the pose by millimetres
// instead of metres. Along a degenerate direction R_match is huge, so δ there costs nothing.
// The gate (300, set before κ_t existed, when the median d² was about 34) now only catches
// gross failures such as a wrong local minimum metres away (docs/frontend.md).
//
// The frame's points and the local map are voxel-filtered per class (voxel_filter below) before
// matching, so the matcher's cost does not grow with the BEV resolution.
//
// Planar: the matcher works in (x, y, yaw). Plain class; one thread; the fusion mode and the
// matcher are borrowed clients.
#ifndef AVM_FRAMEWORK_FRONTEND_TRACKER_H_
#define AVM_FRAMEWORK_FRONTEND_TRACKER_H_

#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/estimation_families.h"
#include "framework/frontend/keyframe_filter.h"

namespace avm::frontend {

// A match variance this large marks a direction the matcher did not measure (icp_line's value
// for a degenerate one): match_covariance_scale leaves it, and a tracking edge caps at it.
inline constexpr double kUnmeasuredMatchVariance = 1e4;

struct TrackerOptions {
  KeyframeFilterOptions keyframe;
  int local_map_keyframes = 10;  // keyframes whose points form the matcher's target
  int min_match_points = 30;     // fewer semantic points in a frame: the guess stands
  double voxel_m = 0.1;          // [m] per-class voxel filter of the frame and the local map
  double match_gate = 300.0;     // d² beyond which a match's covariance is inflated; 0 = off
  double match_covariance_scale = 30.0;  // κ_t: factor on the matcher's covariance, > 0
};

std::vector<std::string> validate(const TrackerOptions& options);

struct TrackedFrame {
  int64_t stamp_ns = 0;
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();  // tracked
  Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();        // the prediction it started from
  bool matched = false;                                           // a converged match set the pose
  bool attempted = false;                                         // the matcher ran
  avm_match_result match{};                                       // valid when attempted
  // When matched: the squared Mahalanobis distance of the match from the guess, and the factor
  // (≥ 1) its covariance was multiplied by before it corrected the fusion mode (the gate).
  double mahalanobis2 = 0.0;
  double match_inflation = 1.0;
  // The fusion mode's covariance at stamp_ns: after the match's correction when matched, else
  // the prediction's (right perturbation, avm_covariance).
  avm_covariance covariance{};
  KeyframeDecision keyframe;
  int64_t keyframe_id = -1;  // ≥ 0 when this frame became a keyframe
};

struct Keyframe {
  int64_t id = 0;
  int64_t stamp_ns = 0;
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
  KeyframeReason reason = KeyframeReason::kNone;
  double difference = 0.0;
  std::vector<avm_point> points;  // in base_link, voxel-filtered
  size_t point_count = 0;         // points.size() when taken
};

struct TrackingStats {
  int64_t frames = 0;
  int64_t attempted = 0;
  int64_t matched = 0;
  int64_t degenerate = 0;
  int64_t gated = 0;  // converged matches the gate down-weighted
  int64_t keyframes = 0;
  double mean_score = 0.0;  // over converged matches
};

// One point per occupied (voxel, class) cell: the centroid of its points (z and weight averaged
// too), in ascending cell order, so the output does not depend on the input order of points in
// different cells. Points of class 0 and 255 are dropped. voxel_m ≤ 0 copies the input.
std::vector<avm_point> voxel_filter(const avm_point* points, size_t count, double voxel_m);

class Tracker {
 public:
  // `matcher` may be null (tracking is then the fusion prediction, with keyframes). Throws
  // std::invalid_argument for invalid options.
  Tracker(const TrackerOptions& options, const sdk::FusionMode* fusion, const sdk::Matcher* matcher,
          const Footprint& footprint);

  const TrackedFrame& track(int64_t stamp_ns, const avm_point_cloud_view& points);

  const std::deque<Keyframe>& local_keyframes() const { return local_; }
  const TrackingStats& stats() const { return stats_; }

 private:
  void rebuild_local_map();

  TrackerOptions options_;
  const sdk::FusionMode* fusion_;
  const sdk::Matcher* matcher_;
  KeyframeFilter filter_;
  std::deque<Keyframe> local_;
  std::vector<avm_point> local_map_;                  // in odom, voxel-filtered
  std::vector<avm_point> source_;                     // the current frame, voxel-filtered
  std::optional<Eigen::Isometry3d> last_prediction_;  // P(t_prev), after correction
  TrackedFrame last_;
  int64_t next_keyframe_id_ = 0;
  double score_sum_ = 0.0;
  TrackingStats stats_;
};

}  // namespace avm::frontend

#endif  // AVM_FRAMEWORK_FRONTEND_TRACKER_H_
