// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/avm/lut_stitcher/region_assignment.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace avm::stitch {
namespace {

void check_input(const cv::Mat& image, const sdk::BevGeometry& bev, const std::string& what) {
  if (image.rows != bev.height_px || image.cols != bev.width_px || image.type() != CV_8UC1) {
    throw std::invalid_argument(what + " is " + std::to_string(image.cols) + "x" +
                                std::to_string(image.rows) + " with " +
                                std::to_string(image.channels()) +
                                " channel(s); expected one 8-bit channel of the BEV's size " +
                                std::to_string(bev.width_px) + "x" + std::to_string(bev.height_px));
  }
}

cv::Mat ego_of(const sdk::BevGeometry& bev, const RegionOptions& options,
               const RegionInputs& inputs) {
  if (!inputs.ego_mask.empty()) {
    check_input(inputs.ego_mask, bev, "ego_mask");
    return inputs.ego_mask != 0;
  }
  cv::Mat ego(bev.height_px, bev.width_px, CV_8UC1, cv::Scalar(0));
  const EgoRectangle& r = options.ego;
  if (r.empty()) {
    return ego;
  }
  for (int v = 0; v < bev.height_px; ++v) {
    auto* row = ego.ptr<uint8_t>(v);
    for (int u = 0; u < bev.width_px; ++u) {
      const auto xy = bev.base_from_pixel(u, v);
      const bool inside = xy[0] >= -r.rear_overhang_m && xy[0] <= r.length_m - r.rear_overhang_m &&
                          std::abs(xy[1]) <= 0.5 * r.width_m;
      row[u] = inside ? 255 : 0;
    }
  }
  return ego;
}

// Camera index per sector (front, left, rear, right), -1 where no camera's axis meets the floor.
std::array<int, 4> sector_cameras(const std::vector<CameraMap>& maps) {
  const std::array<Eigen::Vector2d, 4> directions = {
      Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, -1)};
  std::array<int, 4> cameras{-1, -1, -1, -1};
  for (int s = 0; s < 4; ++s) {
    double best = -2.0;
    for (size_t c = 0; c < maps.size(); ++c) {
      if (maps[c].axis_on_floor.squaredNorm() == 0.0) {
        continue;
      }
      const double d = maps[c].axis_on_floor.dot(directions[s]);
      if (d > best) {
        best = d;
        cameras[s] = static_cast<int>(c);
      }
    }
  }
  return cameras;
}

int best_axis_camera(const std::vector<CameraMap>& maps, int v, int u) {
  int best = -1;
  float best_cos = -2.0f;
  for (size_t c = 0; c < maps.size(); ++c) {
    if (maps[c].valid.at<uint8_t>(v, u) != 0 && maps[c].axis_cos.at<float>(v, u) > best_cos) {
      best_cos = maps[c].axis_cos.at<float>(v, u);
      best = static_cast<int>(c);
    }
  }
  return best;
}

void assign_from_weights(const std::vector<CameraMap>& maps, const RegionInputs& inputs,
                         const cv::Mat& ego, Regions* regions) {
  for (int v = 0; v < ego.rows; ++v) {
    for (int u = 0; u < ego.cols; ++u) {
      if (ego.at<uint8_t>(v, u) != 0) {
        regions->owner.at<uint8_t>(v, u) = Regions::kEgo;
        continue;
      }
      int first = -1, second = -1;
      int w_first = 0, w_second = 0;
      for (size_t c = 0; c < maps.size(); ++c) {
        const int w =
            maps[c].valid.at<uint8_t>(v, u) != 0 ? inputs.blend_weights[c].at<uint8_t>(v, u) : 0;
        if (w > w_first) {
          second = first;
          w_second = w_first;
          first = static_cast<int>(c);
          w_first = w;
        } else if (w > w_second) {
          second = static_cast<int>(c);
          w_second = w;
        }
      }
      if (first < 0) {
        continue;
      }
      regions->owner.at<uint8_t>(v, u) = static_cast<uint8_t>(first);
      const int weight = static_cast<int>(std::lround(256.0 * w_first / (w_first + w_second)));
      if (second >= 0 && weight < 256) {
        regions->partner.at<uint8_t>(v, u) = static_cast<uint8_t>(second);
        regions->owner_weight.at<uint16_t>(v, u) = static_cast<uint16_t>(weight);
      }
    }
  }
}

void assign_bands(const std::vector<CameraMap>& maps, const sdk::BevGeometry& bev,
                  double blend_width_m, Regions* regions) {
  const double half_px = 0.5 * blend_width_m / bev.metres_per_pixel;
  std::vector<cv::Mat> distance(maps.size());
  for (size_t c = 0; c < maps.size(); ++c) {
    const cv::Mat outside = regions->owner != static_cast<int>(c);
    cv::distanceTransform(outside, distance[c], cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  }
  for (int v = 0; v < bev.height_px; ++v) {
    for (int u = 0; u < bev.width_px; ++u) {
      const int a = regions->owner.at<uint8_t>(v, u);
      if (a >= static_cast<int>(maps.size())) {
        continue;
      }
      int partner = -1;
      double nearest = half_px;
      for (size_t b = 0; b < maps.size(); ++b) {
        if (static_cast<int>(b) == a || maps[b].valid.at<uint8_t>(v, u) == 0) {
          continue;
        }
        const double d = distance[b].at<float>(v, u) - 0.5;  // to the border between the regions
        if (d < nearest) {
          nearest = d;
          partner = static_cast<int>(b);
        }
      }
      if (partner < 0) {
        continue;
      }
      const double w = 0.5 + 0.5 * std::max(0.0, nearest) / half_px;
      const int weight = static_cast<int>(std::lround(256.0 * w));
      if (weight < 256) {
        regions->partner.at<uint8_t>(v, u) = static_cast<uint8_t>(partner);
        regions->owner_weight.at<uint16_t>(v, u) = static_cast<uint16_t>(weight);
      }
    }
  }
}

}  // namespace

std::vector<std::string> validate_region_options(const RegionOptions& options) {
  std::vector<std::string> problems;
  if (!(options.blend_width_m >= 0.0) || !std::isfinite(options.blend_width_m)) {
    problems.push_back("parameter 'blend_width_m': must be >= 0");
  }
  if (options.ego.length_m < 0.0 || options.ego.width_m < 0.0) {
    problems.push_back("parameters 'ego_length_m', 'ego_width_m': must be >= 0");
  }
  if (options.rule == RegionRule::kSectors && options.ego.empty()) {
    problems.push_back(
        "parameter 'region_rule': 'sectors' needs the ego rectangle (ego_length_m > 0 and "
        "ego_width_m > 0) for its diagonals; use 'axis_angle'");
  }
  return problems;
}

Regions assign_regions(const std::vector<CameraMap>& maps, const sdk::BevGeometry& bev,
                       const RegionOptions& options, const RegionInputs& inputs) {
  if (maps.empty() || maps.size() >= Regions::kEgo) {
    throw std::invalid_argument("a stitcher needs 1 to 253 cameras, got " +
                                std::to_string(maps.size()));
  }
  const auto check_list = [&](const std::vector<cv::Mat>& list, const std::string& what) {
    if (!list.empty() && list.size() != maps.size()) {
      throw std::invalid_argument(what + ": " + std::to_string(list.size()) + " images for " +
                                  std::to_string(maps.size()) + " cameras");
    }
    for (size_t c = 0; c < list.size(); ++c) {
      check_input(list[c], bev, what + " of camera " + std::to_string(c));
    }
  };
  check_list(inputs.region_masks, "region mask");
  check_list(inputs.blend_weights, "blend weights");

  Regions regions;
  regions.owner.create(bev.height_px, bev.width_px, CV_8UC1);
  regions.owner.setTo(Regions::kNone);
  regions.partner.create(bev.height_px, bev.width_px, CV_8UC1);
  regions.partner.setTo(Regions::kNone);
  regions.owner_weight.create(bev.height_px, bev.width_px, CV_16UC1);
  regions.owner_weight.setTo(256);
  const cv::Mat ego = ego_of(bev, options, inputs);
  if (!inputs.blend_weights.empty()) {
    assign_from_weights(maps, inputs, ego, &regions);
    return regions;
  }

  const std::array<int, 4> sectors = sector_cameras(maps);
  const double hl = 0.5 * options.ego.length_m;
  const double hw = 0.5 * options.ego.width_m;
  const double x_centre = hl - options.ego.rear_overhang_m;
  for (int v = 0; v < bev.height_px; ++v) {
    for (int u = 0; u < bev.width_px; ++u) {
      if (ego.at<uint8_t>(v, u) != 0) {
        regions.owner.at<uint8_t>(v, u) = Regions::kEgo;
        continue;
      }
      int owner = -1;
      if (!inputs.region_masks.empty()) {
        for (size_t c = 0; c < maps.size() && owner < 0; ++c) {
          if (inputs.region_masks[c].at<uint8_t>(v, u) != 0 && maps[c].valid.at<uint8_t>(v, u)) {
            owner = static_cast<int>(c);
          }
        }
      } else {
        if (options.rule == RegionRule::kSectors) {
          const auto xy = bev.base_from_pixel(u, v);
          const double dx = xy[0] - x_centre;
          const double dy = xy[1];
          const int sector =
              std::abs(dx) * hw >= std::abs(dy) * hl ? (dx >= 0 ? 0 : 2) : (dy >= 0 ? 1 : 3);
          const int c = sectors[sector];
          if (c >= 0 && maps[c].valid.at<uint8_t>(v, u) != 0) {
            owner = c;
          }
        }
        if (owner < 0) {
          owner = best_axis_camera(maps, v, u);
        }
      }
      if (owner >= 0) {
        regions.owner.at<uint8_t>(v, u) = static_cast<uint8_t>(owner);
      }
    }
  }
  if (options.blend_width_m > 0.0) {
    assign_bands(maps, bev, options.blend_width_m, &regions);
  }
  return regions;
}

}  // namespace avm::stitch
