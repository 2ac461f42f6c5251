// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/floor_texture.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "plugins/sources/garage_sim/sim/rng.h"

namespace avm::sim {
namespace {

constexpr int kSubRows = 4;
constexpr float kFootprintToTexel = 0.58f;

uint8_t saturate_add(uint8_t a, float b) {
  const float v = static_cast<float>(a) + b * 255.0f + 0.5f;
  return static_cast<uint8_t>(std::min(255.0f, v));
}

// log2(v) to within 0.09 (piecewise linear between powers of two), for mip selection.
float fast_log2(float v) {
  uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  const float exponent = static_cast<float>(static_cast<int>(bits >> 23) - 127);
  const float mantissa = static_cast<float>(bits & 0x7fffff) * (1.0f / 8388608.0f);
  return exponent + mantissa;
}

float smooth(float t) { return t * t * (3.0f - 2.0f * t); }

}  // namespace

FloorTexture::FloorTexture(const World& world, const RenderParams& params)
    : texel_m_(params.texel_m) {
  const double top_tile_m = kTile * texel_m_ * (1 << (kLevels - 1));
  origin_ = static_cast<float>(-top_tile_m);
  for (int l = 0; l < kLevels; ++l) {
    Level& level = levels_[l];
    const double texel = texel_m_ * (1 << l);
    level.texel = static_cast<float>(texel);
    level.inv_texel = static_cast<float>(1.0 / texel);
    const double tile_m = kTile * texel;
    level.nx = static_cast<int>(std::ceil((world.length_m + 2.0 * top_tile_m) / tile_m)) + 1;
    level.ny = static_cast<int>(std::ceil((world.width_m + 2.0 * top_tile_m) / tile_m)) + 1;
    level.index.assign(static_cast<size_t>(level.nx) * level.ny, -1);
  }
  for (int k = 0; k < 2; ++k) {
    occupancy_nx_[k] =
        static_cast<int>(std::ceil((world.length_m + 2.0 * top_tile_m) / kOccupancyCell[k])) + 1;
    occupancy_ny_[k] =
        static_cast<int>(std::ceil((world.width_m + 2.0 * top_tile_m) / kOccupancyCell[k])) + 1;
    occupancy_[k].assign(static_cast<size_t>(occupancy_nx_[k]) * occupancy_ny_[k], 0);
  }
  std::vector<float> row;
  std::vector<double> crossings;
  for (const Marking& marking : world.markings) {
    for (const Polygon& polygon : marking.polygons) {
      rasterize(polygon, marking, &row, &crossings);
      flag_occupancy(polygon);
    }
  }
  for (size_t k = 0; k < classes_.size(); ++k) {
    classes_[k] = coverage_[k] >= 128 ? classes_[k] : 0;
  }
  std::vector<uint8_t>().swap(coverage_);
  finish_level(0);
  for (int l = 1; l < kLevels; ++l) {
    build_mip(l);
    finish_level(l);
  }
  build_albedo(world, params);
}

void FloorTexture::flag_occupancy(const Polygon& polygon) {
  if (polygon.empty()) {
    return;
  }
  Eigen::Vector2d lo = polygon.front(), hi = polygon.front();
  for (const Eigen::Vector2d& p : polygon) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  for (int k = 0; k < 2; ++k) {
    const auto cell = [&](double v, int limit) {
      return std::clamp(static_cast<int>(std::floor((v - origin_) / kOccupancyCell[k])), 0,
                        limit - 1);
    };
    const int i0 = cell(lo.x() - kOccupancyMargin[k], occupancy_nx_[k]);
    const int i1 = cell(hi.x() + kOccupancyMargin[k], occupancy_nx_[k]);
    const int j0 = cell(lo.y() - kOccupancyMargin[k], occupancy_ny_[k]);
    const int j1 = cell(hi.y() + kOccupancyMargin[k], occupancy_ny_[k]);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        occupancy_[k][static_cast<size_t>(j) * occupancy_nx_[k] + i] = 1;
      }
    }
  }
}

int32_t FloorTexture::tile_at(int level, int ti, int tj) const {
  const Level& lv = levels_[level];
  if (ti < 0 || tj < 0 || ti >= lv.nx || tj >= lv.ny) {
    return -1;
  }
  return lv.index[static_cast<size_t>(tj) * lv.nx + ti];
}

int32_t FloorTexture::ensure_tile(int level, int ti, int tj) {
  Level& lv = levels_[level];
  int32_t& slot = lv.index[static_cast<size_t>(tj) * lv.nx + ti];
  if (slot < 0) {
    slot = static_cast<int32_t>(lv.tiles++);
    lv.data.resize(lv.tiles * kTileBytes, 0);
    if (level == 0) {
      classes_.resize(lv.tiles * kTile * kTile, 0);
      coverage_.resize(lv.tiles * kTile * kTile, 0);
    }
  }
  return slot;
}

// Exact coverage along x, kSubRows samples along y, per texel row; see the header.
void FloorTexture::rasterize(const Polygon& polygon, const Marking& marking,
                             std::vector<float>* row, std::vector<double>* crossings) {
  if (polygon.size() < 3) {
    return;
  }
  const Level& lv = levels_[0];
  const double inv = 1.0 / texel_m_;
  double min_x = 1e300, max_x = -1e300, min_y = 1e300, max_y = -1e300;
  for (const Eigen::Vector2d& p : polygon) {
    min_x = std::min(min_x, (p.x() - origin_) * inv);
    max_x = std::max(max_x, (p.x() - origin_) * inv);
    min_y = std::min(min_y, (p.y() - origin_) * inv);
    max_y = std::max(max_y, (p.y() - origin_) * inv);
  }
  const int limit_x = lv.nx * kTile - 1, limit_y = lv.ny * kTile - 1;
  const int i0 = std::max(0, static_cast<int>(std::floor(min_x)));
  const int i1 = std::min(limit_x, static_cast<int>(std::floor(max_x)));
  const int j0 = std::max(0, static_cast<int>(std::floor(min_y)));
  const int j1 = std::min(limit_y, static_cast<int>(std::floor(max_y)));
  if (i0 > i1 || j0 > j1) {
    return;
  }
  const int channel = marking.color == PaintColor::kYellow ? 1 : 0;
  const float paint = static_cast<float>(std::clamp(marking.paint, 0.0, 1.0));
  const size_t n = polygon.size();
  row->assign(static_cast<size_t>(i1 - i0 + 1), 0.0f);
  for (int j = j0; j <= j1; ++j) {
    std::fill(row->begin(), row->end(), 0.0f);
    for (int s = 0; s < kSubRows; ++s) {
      const double y = j + (s + 0.5) / kSubRows;
      crossings->clear();
      for (size_t k = 0; k < n; ++k) {
        const double ax = (polygon[k].x() - origin_) * inv, ay = (polygon[k].y() - origin_) * inv;
        const Eigen::Vector2d& b = polygon[(k + 1) % n];
        const double bx = (b.x() - origin_) * inv, by = (b.y() - origin_) * inv;
        if ((ay <= y) != (by <= y)) {
          crossings->push_back(ax + (y - ay) * (bx - ax) / (by - ay));
        }
      }
      std::sort(crossings->begin(), crossings->end());
      for (size_t k = 0; k + 1 < crossings->size(); k += 2) {
        const double xa = std::max<double>((*crossings)[k], i0);
        const double xb = std::min<double>((*crossings)[k + 1], i1 + 1);
        for (int i = static_cast<int>(std::floor(xa)); i < xb && i <= i1; ++i) {
          const double overlap = std::min<double>(xb, i + 1) - std::max<double>(xa, i);
          if (overlap > 0.0) {
            (*row)[i - i0] += static_cast<float>(overlap / kSubRows);
          }
        }
      }
    }
    for (int i = i0; i <= i1; ++i) {
      const float cov = std::min(1.0f, (*row)[i - i0]);
      if (cov <= 0.0f) {
        continue;
      }
      const int32_t tile = ensure_tile(0, i >> 4, j >> 4);
      const int li = i & 15, lj = j & 15;
      uint8_t* texel = &levels_[0].data[tile * kTileBytes + (lj * kStride + li) * 2];
      texel[channel] = saturate_add(texel[channel], cov * paint);
      const size_t c = static_cast<size_t>(tile) * kTile * kTile + lj * kTile + li;
      if (cov >= 0.5f || coverage_[c] == 0) {
        classes_[c] = static_cast<uint8_t>(marking.cls);
      }
      coverage_[c] = saturate_add(coverage_[c], cov);
    }
  }
}

// Allocates the neighbours a tile's padding must be read from, then fills every padding.
void FloorTexture::finish_level(int level) {
  Level& lv = levels_[level];
  const auto nonzero = [&](int32_t tile, int li, int lj) {
    const uint8_t* t = &lv.data[tile * kTileBytes + (lj * kStride + li) * 2];
    return t[0] != 0 || t[1] != 0;
  };
  for (int tj = 0; tj < lv.ny; ++tj) {
    for (int ti = 0; ti < lv.nx; ++ti) {
      const int32_t tile = tile_at(level, ti, tj);
      if (tile < 0) {
        continue;
      }
      bool column = false, row = false;
      for (int k = 0; k < kTile; ++k) {
        column = column || nonzero(tile, 0, k);
        row = row || nonzero(tile, k, 0);
      }
      if (column && ti > 0) {
        ensure_tile(level, ti - 1, tj);
      }
      if (row && tj > 0) {
        ensure_tile(level, ti, tj - 1);
      }
      if (nonzero(tile, 0, 0) && ti > 0 && tj > 0) {
        ensure_tile(level, ti - 1, tj - 1);
      }
    }
  }
  const auto copy = [&](int32_t to, int li, int lj, int32_t from, int fi, int fj) {
    uint8_t* t = &lv.data[to * kTileBytes + (lj * kStride + li) * 2];
    if (from < 0) {
      t[0] = t[1] = 0;
      return;
    }
    const uint8_t* f = &lv.data[from * kTileBytes + (fj * kStride + fi) * 2];
    t[0] = f[0];
    t[1] = f[1];
  };
  for (int tj = 0; tj < lv.ny; ++tj) {
    for (int ti = 0; ti < lv.nx; ++ti) {
      const int32_t tile = tile_at(level, ti, tj);
      if (tile < 0) {
        continue;
      }
      const int32_t right = tile_at(level, ti + 1, tj), below = tile_at(level, ti, tj + 1);
      for (int k = 0; k < kTile; ++k) {
        copy(tile, kTile, k, right, 0, k);
        copy(tile, k, kTile, below, k, 0);
      }
      copy(tile, kTile, kTile, tile_at(level, ti + 1, tj + 1), 0, 0);
    }
  }
}

void FloorTexture::build_mip(int level) {
  const Level& child = levels_[level - 1];
  for (int tj = 0; tj < child.ny; ++tj) {
    for (int ti = 0; ti < child.nx; ++ti) {
      if (tile_at(level - 1, ti, tj) >= 0) {
        ensure_tile(level, ti >> 1, tj >> 1);
      }
    }
  }
  Level& lv = levels_[level];
  for (int tj = 0; tj < lv.ny; ++tj) {
    for (int ti = 0; ti < lv.nx; ++ti) {
      const int32_t tile = tile_at(level, ti, tj);
      if (tile < 0) {
        continue;
      }
      for (int b = 0; b < 2; ++b) {
        for (int a = 0; a < 2; ++a) {
          const int32_t c = tile_at(level - 1, 2 * ti + a, 2 * tj + b);
          if (c < 0) {
            continue;
          }
          for (int cj = 0; cj < kTile; cj += 2) {
            for (int ci = 0; ci < kTile; ci += 2) {
              const uint8_t* s = &levels_[level - 1].data[c * kTileBytes + (cj * kStride + ci) * 2];
              uint8_t* d =
                  &lv.data[tile * kTileBytes + ((b * 8 + cj / 2) * kStride + a * 8 + ci / 2) * 2];
              for (int ch = 0; ch < 2; ++ch) {
                const int sum = s[ch] + s[2 + ch] + s[2 * kStride + ch] + s[2 * kStride + 2 + ch];
                d[ch] = static_cast<uint8_t>((sum + 2) / 4);
              }
            }
          }
        }
      }
    }
  }
}

void FloorTexture::bilinear(int level, float x, float y, PaintSample* out, float weight) const {
  const Level& lv = levels_[level];
  const float fx = (x - origin_) * lv.inv_texel - 0.5f;
  const float fy = (y - origin_) * lv.inv_texel - 0.5f;
  if (!(fx >= 0.0f && fy >= 0.0f)) {
    return;
  }
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const int ti = i >> 4, tj = j >> 4;
  if (ti >= lv.nx || tj >= lv.ny) {
    return;
  }
  const int32_t tile = lv.index[static_cast<size_t>(tj) * lv.nx + ti];
  if (tile < 0) {
    return;
  }
  const float tx = fx - static_cast<float>(i), ty = fy - static_cast<float>(j);
  const uint8_t* p = &lv.data[tile * kTileBytes + (((j & 15) * kStride) + (i & 15)) * 2];
  const float w00 = (1.0f - tx) * (1.0f - ty), w10 = tx * (1.0f - ty);
  const float w01 = (1.0f - tx) * ty, w11 = tx * ty;
  constexpr int kRow = 2 * kStride;
  const float scale = weight * (1.0f / 255.0f);
  out->white += scale * (w00 * p[0] + w10 * p[2] + w01 * p[kRow] + w11 * p[kRow + 2]);
  out->yellow += scale * (w00 * p[1] + w10 * p[3] + w01 * p[kRow + 1] + w11 * p[kRow + 3]);
}

PaintSample FloorTexture::sample(float x, float y, float footprint_m) const {
  return sample_footprint(x, y, footprint_for(footprint_m));
}

FloorTexture::Footprint FloorTexture::footprint_for(float footprint_m) const {
  // A level's texels of size s, box-averaged then read bilinearly, blur with σ = s / 2; a
  // pixel's box footprint f has σ = f / √12: s = 0.58 f gives the pixel's own blur.
  Footprint f;
  f.fine = footprint_m <= kFineFootprint;
  const float lod = fast_log2(kFootprintToTexel * std::clamp(footprint_m, 1e-6f, kMaxFootprint) *
                              levels_[0].inv_texel);
  if (lod <= 0.0f) {
    f.level = 0;
    f.weight = 0.0f;
  } else if (lod >= kLevels - 1) {
    f.level = kLevels - 1;
    f.weight = 0.0f;
  } else {
    f.level = static_cast<int>(lod);
    f.weight = lod - static_cast<float>(f.level);
  }
  return f;
}

PaintSample FloorTexture::sample_footprint(float x, float y, const Footprint& f) const {
  PaintSample out;
  if (!near_paint(x, y, f.fine)) {
    return out;
  }
  if (f.weight == 0.0f) {
    bilinear(f.level, x, y, &out, 1.0f);
  } else {
    bilinear(f.level, x, y, &out, 1.0f - f.weight);
    bilinear(f.level + 1, x, y, &out, f.weight);
  }
  return out;
}

uint8_t FloorTexture::marking_class(float x, float y) const {
  const Level& lv = levels_[0];
  const float fx = (x - origin_) * lv.inv_texel, fy = (y - origin_) * lv.inv_texel;
  if (!(fx >= 0.0f && fy >= 0.0f)) {
    return 0;
  }
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const int32_t tile = tile_at(0, i >> 4, j >> 4);
  if (tile < 0) {
    return 0;
  }
  return classes_[static_cast<size_t>(tile) * kTile * kTile + (j & 15) * kTile + (i & 15)];
}

void FloorTexture::build_albedo(const World& world, const RenderParams& params) {
  cell_ = static_cast<float>(params.albedo_cell_m);
  inv_cell_ = 1.0f / cell_;
  constexpr float kMargin = 4.0f;
  albedo_origin_ = -kMargin;
  albedo_nx_ = static_cast<int>(std::ceil((world.length_m + 2 * kMargin) * inv_cell_)) + 1;
  albedo_ny_ = static_cast<int>(std::ceil((world.width_m + 2 * kMargin) * inv_cell_)) + 1;
  albedo_.assign(static_cast<size_t>(albedo_nx_) * albedo_ny_, 1.0f);
  const CounterRng rng(world.seed, RngStream::kFloorStains);
  struct Octave {
    float scale_m, amplitude;
  };
  const Octave octaves[] = {{3.0f, 0.5f}, {1.0f, 0.3f}, {0.35f, 0.2f}};
  std::vector<float> lattice;
  for (int o = 0; o < 3; ++o) {
    const float scale = octaves[o].scale_m;
    const int lx = static_cast<int>(std::ceil(albedo_nx_ * cell_ / scale)) + 2;
    const int ly = static_cast<int>(std::ceil(albedo_ny_ * cell_ / scale)) + 2;
    lattice.resize(static_cast<size_t>(lx) * ly);
    for (int b = 0; b < ly; ++b) {
      for (int a = 0; a < lx; ++a) {
        lattice[static_cast<size_t>(b) * lx + a] =
            static_cast<float>(2.0 * rng.uniform(o, static_cast<uint64_t>(b) * lx + a) - 1.0);
      }
    }
    for (int j = 0; j < albedo_ny_; ++j) {
      const float gy = (static_cast<float>(j) * cell_) / scale;
      const int b = static_cast<int>(gy);
      const float ty = smooth(gy - static_cast<float>(b));
      for (int i = 0; i < albedo_nx_; ++i) {
        const float gx = (static_cast<float>(i) * cell_) / scale;
        const int a = static_cast<int>(gx);
        const float tx = smooth(gx - static_cast<float>(a));
        const float* l0 = &lattice[static_cast<size_t>(b) * lx + a];
        const float* l1 = l0 + lx;
        const float v =
            (1 - ty) * ((1 - tx) * l0[0] + tx * l0[1]) + ty * ((1 - tx) * l1[0] + tx * l1[1]);
        albedo_[static_cast<size_t>(j) * albedo_nx_ + i] +=
            static_cast<float>(params.floor_albedo_variation) * octaves[o].amplitude * v;
      }
    }
  }
  for (float& a : albedo_) {
    a *= static_cast<float>(params.floor_albedo);
  }
}

float FloorTexture::albedo(float x, float y) const {
  const float fx =
      std::clamp((x - albedo_origin_) * inv_cell_, 0.0f, static_cast<float>(albedo_nx_ - 2));
  const float fy =
      std::clamp((y - albedo_origin_) * inv_cell_, 0.0f, static_cast<float>(albedo_ny_ - 2));
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const float tx = fx - static_cast<float>(i), ty = fy - static_cast<float>(j);
  const float* p = &albedo_[static_cast<size_t>(j) * albedo_nx_ + i];
  return (1 - ty) * ((1 - tx) * p[0] + tx * p[1]) +
         ty * ((1 - tx) * p[albedo_nx_] + tx * p[albedo_nx_ + 1]);
}

size_t FloorTexture::memory_bytes() const {
  size_t bytes = classes_.size() + albedo_.size() * sizeof(float);
  for (const Level& lv : levels_) {
    bytes += lv.data.size() + lv.index.size() * sizeof(int32_t);
  }
  return bytes;
}

}  // namespace avm::sim
