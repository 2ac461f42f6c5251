// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/frontend/semantic_extractor.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace avm::frontend {

SemanticExtractor::SemanticExtractor(const rig::BevGeometry& bev, const ExtractionParams& params)
    : bev_(bev), params_(params) {
  if (params.pixel_stride < 1) {
    throw std::invalid_argument("frontend.extraction.pixel_stride: must be >= 1, got " +
                                std::to_string(params.pixel_stride));
  }
  if (params.max_points < 1) {
    throw std::invalid_argument("frontend.extraction.max_points: must be >= 1, got " +
                                std::to_string(params.max_points));
  }
  if (params.class_count < 2 || params.class_count > 255) {
    throw std::invalid_argument("classes: need 2..255 classes, got " +
                                std::to_string(params.class_count));
  }
  K_inv_ = bev.K().inverse();
  const Eigen::Isometry3d T_base_bev = bev.T_base_bev();
  R_base_bev_ = T_base_bev.rotation();
  t_base_bev_ = T_base_bev.translation();
}

Eigen::Vector3d SemanticExtractor::base_point(double u, double v) const {
  constexpr double kZc = 1.0;  // [m] the BEV camera's height
  const Eigen::Vector3d p_c = kZc * (K_inv_ * Eigen::Vector3d(u, v, 1.0));  // Eq. 3
  return R_base_bev_ * p_c + t_base_bev_;                                   // Eq. 4
}

avm_point_cloud_view SemanticExtractor::extract(const avm_image_view& labels,
                                                const avm_image_view* exclude) {
  if (labels.format != AVM_PIXEL_LABEL8) {
    throw std::invalid_argument("semantic extraction: the segmenter's output is not LABEL8");
  }
  if (labels.width != bev_.width_px || labels.height != bev_.height_px) {
    throw std::invalid_argument("semantic extraction: label image is " +
                                std::to_string(labels.width) + "x" + std::to_string(labels.height) +
                                ", the rig's BEV " + std::to_string(bev_.width_px) + "x" +
                                std::to_string(bev_.height_px));
  }
  if (exclude != nullptr &&
      (exclude->format != AVM_PIXEL_GRAY8 || exclude->width != labels.width ||
       exclude->height != labels.height || exclude->data == nullptr)) {
    throw std::invalid_argument("semantic extraction: the exclusion mask is not a GRAY8 image of "
                                "the BEV's size");
  }
  found_.clear();
  const int stride = params_.pixel_stride;
  // The map is affine in (u, v): evaluate Eq. 3-4 once per row and step along u.
  const Eigen::Vector3d du = base_point(1.0, 0.0) - base_point(0.0, 0.0);
  for (int v = 0; v < labels.height; v += stride) {
    const uint8_t* row = labels.data + static_cast<size_t>(v) * labels.stride_bytes;
    const uint8_t* skip =
        exclude != nullptr ? exclude->data + static_cast<size_t>(v) * exclude->stride_bytes
                           : nullptr;
    const Eigen::Vector3d row_start = base_point(0.0, v);
    for (int u = 0; u < labels.width; u += stride) {
      const uint8_t id = row[u];
      if (id == 0 || id >= params_.class_count || (skip != nullptr && skip[u] != 0)) {
        continue;  // background, ignore (255), no class of the table, or excluded
      }
      const Eigen::Vector3d p = row_start + static_cast<double>(u) * du;
      avm_point point{};
      point.x = static_cast<float>(p.x());
      point.y = static_cast<float>(p.y());
      point.z = 0.0f;
      point.weight = 1.0f;
      point.class_id = id;
      found_.push_back(point);
    }
  }
  const size_t n = found_.size();
  const size_t keep = std::min(n, static_cast<size_t>(params_.max_points));
  points_.resize(keep);
  for (size_t i = 0; i < keep; ++i) {
    points_[i] = found_[keep == n ? i : i * n / keep];
  }
  return avm_point_cloud_view{labels.stamp_ns, points_.empty() ? nullptr : points_.data(),
                              points_.size()};
}

}  // namespace avm::frontend
