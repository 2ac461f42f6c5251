// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/lighting.h"

#include <algorithm>
#include <cmath>

namespace avm::sim {
namespace {
constexpr float kIrradianceRange = 15.0f;  // [m]
}

Lighting::Lighting(const World& world, const RenderParams& params)
    : lamp_width_(static_cast<float>(params.lamp_width_m)) {
  const int n = params.lamp_samples;
  for (const Lamp& lamp : world.lamps) {
    LampSamples l;
    l.centre = lamp.position.cast<float>();
    l.half_length = static_cast<float>(0.5 * lamp.length);
    l.cos_yaw = static_cast<float>(std::cos(lamp.yaw));
    l.sin_yaw = static_cast<float>(std::sin(lamp.yaw));
    l.intensity = static_cast<float>(params.lamp_intensity * lamp.intensity / n);
    l.first = static_cast<int>(samples_.size());
    l.count = n;
    for (int k = 0; k < n; ++k) {
      const float f = n == 1 ? 0.0f : (static_cast<float>(k) / (n - 1) - 0.5f) * 2.0f;
      // Samples at the centres of n equal parts of the tube.
      const float s = f * l.half_length * (n - 1) / n;
      samples_.push_back(l.centre + Eigen::Vector3f(s * l.cos_yaw, s * l.sin_yaw, 0.0f));
    }
    lamps_.push_back(l);
    emission_.push_back(static_cast<float>(params.lamp_emission * lamp.intensity));
  }
  // Lamp grid over the lamps' bounding box.
  float min_x = 0.0f, min_y = 0.0f, max_x = 1.0f, max_y = 1.0f;
  for (const LampSamples& l : lamps_) {
    min_x = std::min(min_x, l.centre.x());
    min_y = std::min(min_y, l.centre.y());
    max_x = std::max(max_x, l.centre.x());
    max_y = std::max(max_y, l.centre.y());
  }
  grid_origin_x_ = min_x;
  grid_origin_y_ = min_y;
  grid_nx_ = static_cast<int>((max_x - min_x) / grid_cell_) + 1;
  grid_ny_ = static_cast<int>((max_y - min_y) / grid_cell_) + 1;
  std::vector<int> cell_of(lamps_.size());
  grid_start_.assign(static_cast<size_t>(grid_nx_) * grid_ny_ + 1, 0);
  for (size_t k = 0; k < lamps_.size(); ++k) {
    const int cx = static_cast<int>((lamps_[k].centre.x() - min_x) / grid_cell_);
    const int cy = static_cast<int>((lamps_[k].centre.y() - min_y) / grid_cell_);
    cell_of[k] = cy * grid_nx_ + cx;
    ++grid_start_[cell_of[k] + 1];
  }
  for (size_t c = 1; c < grid_start_.size(); ++c) {
    grid_start_[c] += grid_start_[c - 1];
  }
  grid_items_.resize(lamps_.size());
  std::vector<int> fill(grid_start_.begin(), grid_start_.end() - 1);
  for (size_t k = 0; k < lamps_.size(); ++k) {
    grid_items_[fill[cell_of[k]]++] = static_cast<int>(k);
  }
  // Irradiance map.
  map_nx_ = static_cast<int>(std::ceil((world.length_m - 2 * map_origin_) / map_cell_)) + 2;
  map_ny_ = static_cast<int>(std::ceil((world.width_m - 2 * map_origin_) / map_cell_)) + 2;
  map_.assign(static_cast<size_t>(map_nx_) * map_ny_, 0.0f);
  std::vector<int> near;
  for (int j = 0; j < map_ny_; ++j) {
    for (int i = 0; i < map_nx_; ++i) {
      const float x = map_origin_ + i * map_cell_, y = map_origin_ + j * map_cell_;
      near.clear();
      lamps_near(x, y, kIrradianceRange, &near);
      float e = 0.0f;
      for (const int k : near) {
        const LampSamples& l = lamps_[k];
        for (int s = l.first; s < l.first + l.count; ++s) {
          const Eigen::Vector3f& p = samples_[s];
          const float dx = p.x() - x, dy = p.y() - y, h = p.z();
          const float d2 = dx * dx + dy * dy + h * h;
          e += l.intensity * h * h / (d2 * d2);
        }
      }
      map_[static_cast<size_t>(j) * map_nx_ + i] = e;
    }
  }
}

float Lighting::floor_irradiance(float x, float y) const {
  // map_cell_ is a power of two: × its inverse is exact.
  const float fx = std::clamp((x - map_origin_) * kInvMapCell, 0.0f, map_nx_ - 1.001f);
  const float fy = std::clamp((y - map_origin_) * kInvMapCell, 0.0f, map_ny_ - 1.001f);
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const float tx = fx - static_cast<float>(i), ty = fy - static_cast<float>(j);
  const float* p = &map_[static_cast<size_t>(j) * map_nx_ + i];
  return (1 - ty) * ((1 - tx) * p[0] + tx * p[1]) +
         ty * ((1 - tx) * p[map_nx_] + tx * p[map_nx_ + 1]);
}

void Lighting::lamps_near(float x, float y, float radius, std::vector<int>* out) const {
  if (lamps_.empty()) {
    return;
  }
  const size_t first = out->size();
  const int i0 =
      std::max(0, static_cast<int>(std::floor((x - radius - grid_origin_x_) / grid_cell_)));
  const int i1 = std::min(grid_nx_ - 1,
                          static_cast<int>(std::floor((x + radius - grid_origin_x_) / grid_cell_)));
  const int j0 =
      std::max(0, static_cast<int>(std::floor((y - radius - grid_origin_y_) / grid_cell_)));
  const int j1 = std::min(grid_ny_ - 1,
                          static_cast<int>(std::floor((y + radius - grid_origin_y_) / grid_cell_)));
  const float r2 = radius * radius;
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const int c = j * grid_nx_ + i;
      for (int k = grid_start_[c]; k < grid_start_[c + 1]; ++k) {
        const LampSamples& l = lamps_[grid_items_[k]];
        const float dx = l.centre.x() - x, dy = l.centre.y() - y;
        if (dx * dx + dy * dy <= r2) {
          out->push_back(grid_items_[k]);
        }
      }
    }
  }
  std::sort(out->begin() + static_cast<std::ptrdiff_t>(first), out->end());
}

float Lighting::ceiling_emission(float x, float y) const {
  if (lamps_.empty()) {
    return 0.0f;
  }
  const int i = static_cast<int>(std::floor((x - grid_origin_x_) / grid_cell_));
  const int j = static_cast<int>(std::floor((y - grid_origin_y_) / grid_cell_));
  for (int b = std::max(0, j - 1); b <= std::min(grid_ny_ - 1, j + 1); ++b) {
    for (int a = std::max(0, i - 1); a <= std::min(grid_nx_ - 1, i + 1); ++a) {
      const int c = b * grid_nx_ + a;
      for (int k = grid_start_[c]; k < grid_start_[c + 1]; ++k) {
        const LampSamples& l = lamps_[grid_items_[k]];
        const float dx = x - l.centre.x(), dy = y - l.centre.y();
        const float along = dx * l.cos_yaw + dy * l.sin_yaw;
        const float across = -dx * l.sin_yaw + dy * l.cos_yaw;
        if (std::abs(along) <= l.half_length && std::abs(across) <= 0.5f * lamp_width_) {
          return emission_[grid_items_[k]];
        }
      }
    }
  }
  return 0.0f;
}

}  // namespace avm::sim
