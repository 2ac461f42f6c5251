// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Semantic extraction (paper Eq. 3 and 4; DESIGN.md §5): a labelled BEV image → points on the
// floor in base_link.
//
// Each labelled pixel (u, v) is back-projected through the virtual BEV camera, which looks
// straight down from z_c = 1 m with K = [[1/m, 0, c_u], [0, 1/m, c_v], [0, 0, 1]]:
//   Eq. 3   p_c = z_c · K⁻¹ · [u, v, 1]ᵀ,       z_c = 1 m
//   Eq. 4   p_v = T_vc · p_c,                   T_vc = BevGeometry::T_base_bev()
// so that p_v = (c_v - v) m, (c_u - u) m, 0) for the rig's BEV geometry. Only every
// `pixel_stride`-th pixel in u and v is visited (from pixel (0, 0)); background (0), the
// ignore label (255) and ids ≥ the class count are skipped. Beyond `max_points` the points are
// thinned evenly (the i-th kept point is the ⌊i·n/max⌋-th found), so the cloud keeps its
// spatial spread. The points' z is 0 and their weight 1.
//
// Not thread-safe per instance (it reuses its buffer); distinct instances are independent.
#ifndef AVM_FRAMEWORK_FRONTEND_SEMANTIC_EXTRACTOR_H_
#define AVM_FRAMEWORK_FRONTEND_SEMANTIC_EXTRACTOR_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "avm/sdk/abi.h"
#include "framework/rig/bev_geometry.h"

namespace avm::frontend {

struct ExtractionParams {
  int pixel_stride = 2;    // [px] ≥ 1
  int max_points = 20000;  // ≥ 1
  int class_count = 6;     // ids 1..class_count-1 are markings; 2..255
};

class SemanticExtractor {
 public:
  // Throws std::invalid_argument naming the parameter when one is out of range.
  SemanticExtractor(const rig::BevGeometry& bev, const ExtractionParams& params);

  // The points of one LABEL8 image of the BEV's size, stamped with its stamp; a view into this
  // object, valid until the next call. Throws std::invalid_argument when the image is not
  // LABEL8 or not the BEV's size. With `exclude` (a GRAY8 image of the same size, e.g. the
  // flare remover's mask), pixels where it is non-zero give no point.
  avm_point_cloud_view extract(const avm_image_view& labels,
                               const avm_image_view* exclude = nullptr);

  // Eq. 3-4 for one pixel: the floor point in base_link [m].
  Eigen::Vector3d base_point(double u, double v) const;

  const ExtractionParams& params() const { return params_; }

 private:
  rig::BevGeometry bev_;
  ExtractionParams params_;
  Eigen::Matrix3d K_inv_;          // the BEV camera's K⁻¹
  Eigen::Matrix3d R_base_bev_;     // T_base_bev's rotation ...
  Eigen::Vector3d t_base_bev_;     // ... and translation
  std::vector<avm_point> found_;   // every labelled pixel visited
  std::vector<avm_point> points_;  // the returned cloud
};

}  // namespace avm::frontend

#endif  // AVM_FRAMEWORK_FRONTEND_SEMANTIC_EXTRACTOR_H_
