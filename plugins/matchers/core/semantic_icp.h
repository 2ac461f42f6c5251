// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Frame-to-submap semantic ICP in SE(2) (the paper's semantic matcher; DESIGN.md §5: points on
// the floor, z ignored). Registers a source cloud (one BEV frame, in base_link) to a target
// (a local map, SemanticTarget) from an initial guess T_target_source, and reports the pose,
// its covariance, degeneracy and the match score (match_score.h).
//
// Correspondences are class-aware: a source point of class c is associated with its nearest
// target point of class c (KD-tree per class) within the gate d_k (IcpOptions: coarse-to-fine);
// classes 0 and 255 never take part.
//
// Residuals, with p = R s + t the source point s moved into the target frame by T and the
// matched target point q with its local line (centroid c, normal n; semantic_target.h):
//   point-to-point (`icp_point`):  r = p − q                          (2 rows)
//   point-to-line  (`icp_line`):   r = nᵀ (p − c)   if q is on a line  (1 row)
//                                  r = p − q        if q is a blob      (2 rows)
// Point-to-line (Chen & Medioni 1992; Censi 2008 PLICP) suits painted markings: they are
// lines sampled densely, and a source point's nearest target point is not the same physical
// point — the distance along the line is not an error, only the distance across it is. The
// local line from a PCA of the same-class neighbourhood (rather than the next point alone)
// averages the target's noise and spans the stripe's width, so the residual is measured to
// the stripe's centre line. Both rows share the Jacobian, right perturbation δ = (x, y, rz):
//   ∂p/∂δ = R · [I₂ | J s],  J = [[0, −1], [1, 0]]     (planar_pose.h: T ⊞ δ)
// Each iteration solves the IRLS Gauss–Newton system H δ = −g, H = Σ w AᵀA, g = Σ w Aᵀ r, with
// w = (source point weight) · (robust weight of ‖r‖, icp_options.h), then T ← T ⊞ δ.
//
// Information, degeneracy and covariance (both variants alike). The information of the pose
// is that of the point-to-line rows above (blobs: both rows), with the same weights:
//   Λ = Σ w aᵀa.
// For point-to-line this is the solver's own Gauss–Newton Hessian. For point-to-point it is
// not: the Hessian of point-to-point residuals has Σ w I₂ as its translation block whatever
// the geometry, because it treats the nearest point as a fixed measurement; along a densely
// sampled line that correspondence slides with the source and carries no information (Censi
// 2007, "An accurate closed-form estimate of ICP's covariance"; Bonnabel et al. 2016 show the
// point-to-point Hessian overstates it). Using Λ makes the corridor's along-line direction
// visible to both variants.
//   Scaling: eigen-analysis is on Λ̄_s = S⁻¹ Λ S⁻¹ / W, S = diag(1, 1, L), L =
//   characteristic_length_m, W = Σ w over the correspondences: the state is (x, y, L·rz), all
//   metres (a yaw of 1/L rad moves a point at distance L by 1 m), and the information is per
//   unit weight, so it is dimensionless and independent of the point count. A translation
//   direction u has u ᵀ Λ̄_s u = the weighted mean of (nᵢ·u)² over the correspondences (blobs:
//   1): 1 when every residual constrains it fully, ~0 along parallel lines (their normals'
//   noise only). Degeneracy is a property of the geometry; the counts are min_points' concern.
//   min_eigenvalue / min_eigenvector are Λ̄_s's smallest eigenpair (vector in (x, y, L·rz),
//   unit, sign such that its largest-magnitude component is positive).
//   Solution remapping (Zhang, Kaess & Singh 2016): eigenvectors of Λ̄_s with eigenvalue below
//   degeneracy_threshold span the degenerate subspace; each update is solved only in the
//   complement (δ_s = B y with B the other eigenvectors, (Bᵀ H_s B) y = −Bᵀ g_s), so the pose
//   never moves along a degenerate direction and keeps the guess there (planar_pose.h: the
//   translation then changes exactly along R·B's translation part).
//   Covariance: Σ = κ σ̂² Λ⁻¹ with σ̂² = Σ w r² / (m − 3) over the m point-to-line rows of
//   the final inliers (reduced chi-square: the residual variance is not known a priori and
//   includes the extraction's quantisation) and κ = covariance_scale (1.2 point-to-line, 1.5
//   point-to-point: the NEES calibration of icp_options.h). Λ⁻¹ is taken through the
//   eigen-decomposition of Λ̄_s (Λ_s = W Λ̄_s; eigenvalues floored at 1e-9). Along a degenerate
//   direction, where the pose kept the guess and nothing was measured, the variance is
//   kUnmeasuredVariance (10⁴ in the scaled coordinates), so that a consumer fusing the result
//   keeps its own prediction there. The target is treated as exact (a local map averages many
//   frames); semantic_icp_test.cpp measures NEES with a noisy source against an exact target,
//   and the factor by which equal target noise inflates it.
//
// Results: converged (tolerances met at the finest gate before max_iterations), iterations
// (updates applied), rmse [m] of the minimised residual over the final inliers (‖r‖ per
// correspondence), inlier_ratio = final inliers / source points of classes 1..254 with weight
// > 0. A registration that cannot run (too few source, target or inlier points) returns the
// guess with converged = false, covariance diag(10⁴) and `failure` saying why.
// Not thread-safe per instance (reused buffers); distinct instances are independent.
#ifndef AVM_PLUGINS_MATCHERS_CORE_SEMANTIC_ICP_H_
#define AVM_PLUGINS_MATCHERS_CORE_SEMANTIC_ICP_H_

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "plugins/matchers/core/icp_options.h"
#include "plugins/matchers/core/match_score.h"
#include "plugins/matchers/core/planar_pose.h"
#include "plugins/matchers/core/semantic_target.h"

namespace avm::matchers {

// The variance reported for a direction nothing measured [m², rad²].
constexpr double kUnmeasuredVariance = 1e4;

struct IcpResult {
  Pose2 T_target_source;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * kUnmeasuredVariance;  // (x, y, rz)
  bool converged = false;
  int iterations = 0;
  double rmse = 0.0;  // [m]
  double inlier_ratio = 0.0;
  double score = 0.0;
  double min_eigenvalue = 0.0;  // of Λ̄_s (dimensionless, per unit weight)
  Eigen::Vector3d min_eigenvector = Eigen::Vector3d::UnitX();  // in (x, y, L·rz)
  bool degenerate = true;
  int overlap_points = 0;
  int inliers = 0;
  double sigma_m = 0.0;  // σ̂ [m]
  std::string failure;   // why nothing was measured; empty when registered
};

class SemanticIcp {
 public:
  // Throws std::invalid_argument with every problem of the options.
  explicit SemanticIcp(const IcpOptions& options);

  const IcpOptions& options() const { return options_; }

  // Copies the target and builds its KD-trees and local lines (throws std::invalid_argument on
  // a non-finite point; no target is set then).
  void set_target(const avm_point* points, size_t count);
  bool has_target() const { return has_target_; }
  const SemanticTarget& target() const { return target_; }

  // Registers `source` (points in the source frame) from `guess` = T_target_source. Throws
  // std::invalid_argument without a target, on a non-finite guess, or on a source point whose
  // x, y or weight is not finite or whose weight is negative (naming its index).
  IcpResult match(const avm_point* source, size_t count, const Pose2& guess);

 private:
  struct SourcePoint {
    double x, y, w;
    const ClassCloud* cloud;  // null: its class is absent from the target
  };
  struct Correspondence {
    uint32_t source;
    uint32_t target;
  };
  struct NormalEquations {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();     // solver's Σ w AᵀA
    Eigen::Vector3d g = Eigen::Vector3d::Zero();     // solver's Σ w Aᵀ r
    Eigen::Matrix3d info = Eigen::Matrix3d::Zero();  // Λ
    double info_weighted_sq = 0.0;                   // Σ w r² of Λ's rows
    int info_rows = 0;
    double weight_sum = 0.0;   // W = Σ w over correspondences
    double residual_sq = 0.0;  // Σ ‖r‖² of the solver's residuals (unweighted)
  };

  void associate(const Pose2& T, double gate);
  NormalEquations linearize(const Pose2& T) const;
  double robust_weight(double r) const;

  IcpOptions options_;
  SemanticTarget target_;
  bool has_target_ = false;
  MatchScorer scorer_;
  std::vector<SourcePoint> source_;
  std::vector<Correspondence> correspondences_;
};

}  // namespace avm::matchers

#endif  // AVM_PLUGINS_MATCHERS_CORE_SEMANTIC_ICP_H_
