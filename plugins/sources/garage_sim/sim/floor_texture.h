// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The floor as the renderer samples it: the World's marking polygons rasterized once into a
// sparse tiled paint texture, and the bare concrete's albedo.
//
// Paint: level 0 has texels of RenderParams::texel_m (1 cm) holding the painted amount
// (coverage × Marking::paint) of white and of yellow paint, and the class of the dominant
// marking. Coverage is exact in x and sampled on 4 sub-rows per texel in y (≥ 4×4 supersampling).
// Levels 1..5 (2, 4, 8, 16, 32 texels) average the level below, so that sampling with a
// footprint (the size of a camera pixel on the floor) integrates coverage: the renderer's
// anti-aliasing, and the loss of resolution with distance. Only 16×16-texel tiles touching
// paint are stored (each padded by one texel so bilinear lookups stay inside one tile).
//
// Bare floor: albedo = floor_albedo · (1 + floor_albedo_variation · n(x, y)), n a three-octave
// value noise (3 m, 1 m, 0.35 m) keyed by the world seed (RngStream::kFloorStains), stored on
// an albedo_cell_m grid and interpolated bilinearly.
//
// Coordinates: world frame [m] (world.h). Thread-safety: immutable after construction; every
// const method may be called from any thread.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_FLOOR_TEXTURE_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_FLOOR_TEXTURE_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "plugins/sources/garage_sim/sim/render_params.h"
#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

// Painted amounts in [0, 1]: coverage of the footprint × the paint's reflectance factor.
struct PaintSample {
  float white = 0.0f;
  float yellow = 0.0f;
};

class FloorTexture {
 public:
  static constexpr int kLevels = 6;
  static constexpr int kTile = 16;  // texels per tile side (core; stored 17×17)

  FloorTexture(const World& world, const RenderParams& params);

  // Paint around (x, y) integrated over an isotropic footprint of diameter `footprint_m`
  // (trilinear over the mip levels; level 0 bilinear below one texel). Footprints are clamped
  // to 1.6 m.
  PaintSample sample(float x, float y, float footprint_m) const;
  // sample() in two steps, for several points with one footprint: the mip levels and weights
  // of a footprint, then the sample at a point.
  struct Footprint {
    bool fine = true;     // ≤ kFineFootprint (the fine occupancy grid applies)
    int level = 0;        // first mip level
    float weight = 0.0f;  // of level + 1 (0: level alone)
  };
  Footprint footprint_for(float footprint_m) const;
  PaintSample sample_footprint(float x, float y, const Footprint& footprint) const;
  // The class (MarkingClass as uint8) of the level-0 texel containing (x, y): that of the
  // dominant marking where paint covers ≥ half the texel, else 0.
  uint8_t marking_class(float x, float y) const;
  // False only if no paint lies within `reach_m` of (x, y), which sample() then confirms for any
  // footprint whose reads stay within the reach (a fast test before computing taps).
  bool may_have_paint(float x, float y, float reach_m) const {
    if (reach_m <= kOccupancyMargin[1] - 2.2f * kFineFootprint + 0.03f) {
      return near_paint(x, y, true);
    }
    return reach_m > kOccupancyMargin[0] - 0.4f || near_paint(x, y, false);
  }
  // Bare-floor albedo at (x, y).
  float albedo(float x, float y) const;

  double texel_m() const { return texel_m_; }
  size_t tile_count(int level) const { return levels_[level].tiles; }
  size_t memory_bytes() const;

 private:
  struct Level {
    float texel = 0.0f;          // [m]
    float inv_texel = 0.0f;      // [1/m]
    int nx = 0, ny = 0;          // tiles
    std::vector<int32_t> index;  // ny · nx, −1 = no paint
    std::vector<uint8_t> data;   // tiles · 17 · 17 · 2 (white, yellow interleaved)
    size_t tiles = 0;
  };
  static constexpr int kStride = kTile + 1;
  static constexpr int kTileBytes = kStride * kStride * 2;

  int32_t tile_at(int level, int ti, int tj) const;
  int32_t ensure_tile(int level, int ti, int tj);
  void rasterize(const Polygon& polygon, const Marking& marking, std::vector<float>* row,
                 std::vector<double>* crossings);
  void flag_occupancy(const Polygon& polygon);
  void finish_level(int level);
  void build_mip(int level);
  void bilinear(int level, float x, float y, PaintSample* out, float weight) const;
  void build_albedo(const World& world, const RenderParams& params);
  // Whether paint lies within the coarse (fine = false) or fine occupancy margin of (x, y).
  bool near_paint(float x, float y, bool fine) const {
    const int k = fine ? 1 : 0;
    const float inv = kInvOccupancyCell[k];
    const float fx = (x - origin_) * inv, fy = (y - origin_) * inv;
    if (!(fx >= 0.0f && fy >= 0.0f)) {
      return false;
    }
    const int i = static_cast<int>(fx), j = static_cast<int>(fy);
    return i < occupancy_nx_[k] && j < occupancy_ny_[k] &&
           occupancy_[k][static_cast<size_t>(j) * occupancy_nx_[k] + i] != 0;
  }

  double texel_m_ = 0.01;
  float origin_ = 0.0f;  // [m] world x and y of texel (0, 0)'s corner, every level
  Level levels_[kLevels];
  std::vector<uint8_t> classes_;   // level-0 tiles · 16 · 16
  std::vector<uint8_t> coverage_;  // level-0 tiles · 16 · 16, total coverage (class decision)
  // Cells flagged where paint lies within a margin: sampling elsewhere returns no paint without
  // touching the tiles. Coarse: 1 m cells, 1.5 m margin (any footprint: reads stay within one
  // level-5 texel, 0.32 m); fine: 0.25 m cells, 0.35 m margin, for footprints ≤ 0.15 m (reads
  // stay within 2 · 1.06 footprints: the upper trilinear level, fast_log2's error).
  static constexpr float kOccupancyCell[2] = {1.0f, 0.25f};
  static constexpr float kInvOccupancyCell[2] = {1.0f, 4.0f};
  static constexpr float kOccupancyMargin[2] = {1.5f, 0.35f};
  static constexpr float kFineFootprint = 0.15f;  // [m]
  static constexpr float kMaxFootprint = 1.6f;    // [m] footprints are clamped to this
  int occupancy_nx_[2] = {0, 0}, occupancy_ny_[2] = {0, 0};
  std::vector<uint8_t> occupancy_[2];
  // Bare floor.
  float cell_ = 0.1f, inv_cell_ = 10.0f;
  int albedo_nx_ = 0, albedo_ny_ = 0;
  float albedo_origin_ = 0.0f;
  std::vector<float> albedo_;
};

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_FLOOR_TEXTURE_H_
