// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Options of the semantic ICP matchers (semantic_icp.h): plain data, every field with its
// default and unit; validate_icp_options() returns every problem, each naming the plugin
// parameter key it comes from. Lengths are on the floor [m], angles [rad].
#ifndef AVM_PLUGINS_MATCHERS_CORE_ICP_OPTIONS_H_
#define AVM_PLUGINS_MATCHERS_CORE_ICP_OPTIONS_H_

#include <array>
#include <string>
#include <vector>

namespace avm::matchers {

// The residual the solver minimises (semantic_icp.h gives both).
enum class IcpVariant { kPointToPoint, kPointToLine };

// ρ(r) of the residual norm r with scale k (IRLS weight w(r) = ρ'(r) / r):
//   Huber   ρ = r²/2 (r ≤ k), k·r − k²/2 (r > k)      w = min(1, k / r)
//   Cauchy  ρ = k²/2 · log(1 + (r/k)²)                 w = 1 / (1 + (r/k)²)
enum class RobustLoss { kHuber, kCauchy };

// Class ids 0 (background) and 255 (ignore) never take part (DESIGN.md §5).
constexpr int kBackgroundClass = 0;
constexpr int kIgnoreClass = 255;

// The score's match distance, fixed by the ABI (avm_match_result::score) [m].
constexpr double kScoreMatchDistance = 0.1;

struct IcpOptions {
  IcpVariant variant = IcpVariant::kPointToLine;

  // Gauss–Newton iterations at most (each re-associates); defaults_for() gives point-to-point
  // 60, as it converges linearly along densely sampled lines (its nearest points slide).
  int max_iterations = 30;
  // Coarse-to-fine correspondence gate [m]: iteration k accepts a source point's nearest
  // same-class target point within d_k = max(min, max · decay^k). The wide first gate pulls
  // in a guess that is off by up to ~half of it (the fusion mode's prediction drifts by a few
  // decimetres between frames); the tight final gate keeps the neighbouring parallel line (slot
  // separators 2.5 m apart, lane edges) and paint absent from the map out of the estimate.
  double max_correspondence_distance_m = 1.0;
  double min_correspondence_distance_m = 0.3;
  double correspondence_distance_decay = 0.7;  // in (0, 1]
  // Converged once the gate is at its minimum and an update moves less than both [m], [rad].
  double translation_tolerance_m = 1e-4;
  double rotation_tolerance_rad = 1e-5;

  RobustLoss robust_loss = RobustLoss::kHuber;
  double robust_scale_m = 0.1;  // k above [m]

  // The target's local line at each point: PCA of its same-class neighbours within this radius
  // [m]; the neighbourhood is a line when λ_min / λ_max ≤ line_max_eigen_ratio, else the point
  // is a blob (an arrow head, a line end, an isolated dot) and matched point-to-point.
  // A 0.15 m stripe seen over 0.8 m has λ_min / λ_max ≈ (0.15² / 12) / (0.8² / 12) ≈ 0.035.
  // A wider radius averages more noise out of the normals (the corridor's along-line
  // eigenvalue: ~0.003 at 0.4 m, ~0.035 at 0.3 m in semantic_icp_test.cpp), a narrower one
  // models junctions and arrow corners better (NEES 1.23 -> 1.18 x dof).
  double line_radius_m = 0.4;
  double line_max_eigen_ratio = 0.1;

  // Rotation is scaled by this length in the information whose eigenvalues are reported and
  // thresholded: the state (x, y, L·rz) is then all metres [m].
  double characteristic_length_m = 1.0;
  // A direction of that scaled information, per unit weight (semantic_icp.h: 1 when every
  // residual constrains it fully), with eigenvalue below this is degenerate: the pose keeps the
  // guess along it. In semantic_icp_test.cpp the corridor's (three parallel lines) along-line
  // eigenvalue is 0.003 (normal noise only), the garage scenes' smallest 0.42.
  double degeneracy_threshold = 0.05;
  // The reported covariance is σ̂² Λ⁻¹ times this factor (semantic_icp.h), calibrated by the
  // NEES of semantic_icp_test.cpp (noisy source, exact target, 100 seeds): defaults_for() gives
  // point-to-line 1.2 (mean NEES 3.70 unscaled: the local-line model is approximate at
  // junctions and arrow corners) and point-to-point 1.5 (4.67 unscaled: its estimate also fits
  // the along-line sliding of its nearest points and is less efficient than Λ says).
  double covariance_scale = 1.2;

  // Source points, target points and final inlier correspondences, each at least this many
  // (classes 1..254, weight > 0); fewer gives a non-converged result with the reason.
  int min_points = 30;

  // The score's footprint: a target point is inside the source's footprint when some
  // transformed source point (any class 1..254) lies within this distance [m].
  double overlap_radius_m = 0.5;
  // Class weights of the score, indexed by class id (default 1 for classes 1..5, 0 else); a
  // class of weight 0 does not count in the score (it is still matched).
  std::array<double, 256> class_weights = default_class_weights();

  static std::array<double, 256> default_class_weights() {
    std::array<double, 256> w{};
    for (int c = 1; c <= 5; ++c) {
      w[c] = 1.0;
    }
    return w;
  }
};

// The defaults of `variant`'s plugin.
inline IcpOptions defaults_for(IcpVariant variant) {
  IcpOptions o;
  o.variant = variant;
  o.max_iterations = variant == IcpVariant::kPointToPoint ? 60 : 30;
  o.covariance_scale = variant == IcpVariant::kPointToPoint ? 1.5 : 1.2;
  return o;
}

// Every problem with `options`, each naming its parameter key; empty when valid.
std::vector<std::string> validate_icp_options(const IcpOptions& options);

// Throws std::invalid_argument with every problem of validate_icp_options() joined by "; ".
void check_icp_options(const IcpOptions& options);

// The class weights from rows (class_id, weight), as the `class_weights` parameter gives them:
// ids integers in 1..254, each once; weights finite and ≥ 0, not all 0. Appends its problems to
// *problems and leaves *out unchanged when there is one.
void class_weights_from_rows(const std::vector<double>& rows_x2, std::array<double, 256>* out,
                             std::vector<std::string>* problems);

}  // namespace avm::matchers

#endif  // AVM_PLUGINS_MATCHERS_CORE_ICP_OPTIONS_H_
