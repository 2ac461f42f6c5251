// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The keyframe filter of the tracking front-end (issue 7). A frame becomes a keyframe when it
// shows enough floor markings the last keyframe does not:
//
//   difference = |C_f \ C_k| / |C_f|,
//
// C_f the set of occupied class-aware cells (cell_size_m, default 10 cm; key = (⌊x/s⌋, ⌊y/s⌋,
// class)) of the frame's semantic points moved into the last keyframe's base_link by the
// tracked relative pose T_k_f = T_odom_k⁻¹·T_odom_f, and C_k the keyframe's own cells. Points of
// class 0 (background) and 255 (ignore) do not count. When the frame or the keyframe has fewer
// than min_points points, the marking cells say nothing and the BEV footprint (the rectangle
// the BEV covers, in base_link) is compared instead: difference = the fraction of the frame's
// footprint outside the keyframe's, from a 32 × 32 grid of sample points. The difference is
// then "new floor", so bare floor still yields keyframes as the vehicle moves.
//
// A keyframe is taken when difference > min_difference, or, whatever the difference, after
// translation > max_translation_m, rotation > max_rotation_deg or data time > max_interval_s
// (0 = off) since the last keyframe. The first frame is always a keyframe. An unregistered pixel
// difference is not this measure: the cells are compared in one frame, after the motion.
//
// Plain class; one thread. Planar: x, y and yaw of the poses are used (z, roll, pitch ignored).
#ifndef AVM_FRAMEWORK_FRONTEND_KEYFRAME_FILTER_H_
#define AVM_FRAMEWORK_FRONTEND_KEYFRAME_FILTER_H_

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "framework/rig/bev_geometry.h"

namespace avm::frontend {

struct KeyframeFilterOptions {
  double min_difference = 0.5;    // fraction of the frame's cells new to the last keyframe
  double cell_size_m = 0.1;       // [m] class-aware occupancy cell
  int min_points = 50;            // fewer semantic points: compare BEV footprints instead
  double max_translation_m = 5.0;  // [m] fallback
  double max_rotation_deg = 30.0;  // [deg] fallback
  double max_interval_s = 5.0;     // [s] data time fallback; 0 = off
};

// Every problem with the options, one message each ("frontend.keyframe.<key>: ...").
std::vector<std::string> validate(const KeyframeFilterOptions& options);

// The axis-aligned rectangle in base_link the BEV image covers [m].
struct Footprint {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  bool empty() const { return x_max <= x_min || y_max <= y_min; }
};

// The planar part (x, y, yaw) of T, and its yaw: estimation is SE(2) (DESIGN §5).
Eigen::Isometry3d planar_part(const Eigen::Isometry3d& T);
double planar_yaw(const Eigen::Isometry3d& T);

// The key of the class-aware floor cell holding (x, y) [m] for class `class_id`, with cells of
// 1 / inverse_cell_m metres: (⌊x/s⌋, ⌊y/s⌋, class) packed so that keys sort by x cell, y cell,
// class. False for a non-finite point or one thousands of km away (no cell).
bool class_cell_key(double x, double y, uint8_t class_id, double inverse_cell_m, uint64_t* key);

// The rectangle the BEV image covers, from its pixel edges.
Footprint bev_footprint(const rig::BevGeometry& bev);

enum class KeyframeReason { kNone, kFirst, kDifference, kTranslation, kRotation, kInterval };
const char* keyframe_reason_name(KeyframeReason reason);

struct KeyframeDecision {
  bool keyframe = false;
  KeyframeReason reason = KeyframeReason::kNone;
  double difference = 0.0;  // the measure above, whichever way it was taken
  bool footprint = false;   // true: from the BEV footprints (too few points)
};

class KeyframeFilter {
 public:
  // Throws std::invalid_argument naming the first invalid option.
  KeyframeFilter(const KeyframeFilterOptions& options, const Footprint& footprint);

  // Decides for the frame at `stamp_ns` with tracked pose T_odom_base and semantic points in
  // base_link; a keyframe becomes the reference for the following frames.
  KeyframeDecision consider(int64_t stamp_ns, const Eigen::Isometry3d& T_odom_base,
                            const avm_point* points, size_t count);

  // The measure alone, against the current keyframe (1 when there is none).
  KeyframeDecision measure(const Eigen::Isometry3d& T_odom_base, const avm_point* points,
                           size_t count) const;

 private:
  std::vector<uint64_t> cells(const Eigen::Isometry3d& T_k_f, const avm_point* points,
                              size_t count) const;
  double footprint_difference(const Eigen::Isometry3d& T_k_f) const;

  KeyframeFilterOptions options_;
  Footprint footprint_;
  bool has_keyframe_ = false;
  int64_t keyframe_stamp_ns_ = 0;
  Eigen::Isometry3d T_odom_keyframe_ = Eigen::Isometry3d::Identity();
  std::vector<uint64_t> keyframe_cells_;  // sorted, unique
  size_t keyframe_points_ = 0;
};

}  // namespace avm::frontend

#endif  // AVM_FRAMEWORK_FRONTEND_KEYFRAME_FILTER_H_
