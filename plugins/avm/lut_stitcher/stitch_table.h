// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The compiled lookup table: camera maps and regions turned into what the per-frame loop reads.
//
// Each camera has runs (spans) of consecutive BEV pixels that it alone samples; the pixels of
// the blend bands form one list of (two cameras, two samples, a weight). A sample is the
// fisheye pixel's integer top-left neighbour (x0, y0) packed as y0 << 16 | x0 and its
// fractional position in 1/16 px (fx | fy << 4): bilinear weights (16 - fx)(16 - fy), ... sum
// to 256, so the three channels of a pixel are interpolated together in 16-bit lanes of one
// 64-bit integer (no per-channel loop). Rounding to 1/16 px moves a sample by at most 1/32 px.
// The four neighbours are always inside the image (x0 <= w - 2, y0 <= h - 2).
//
// Rows are split into `threads` equal blocks; every block's share of each list is precomputed,
// so the per-frame loops allocate nothing and a pixel's value never depends on the split.
#ifndef AVM_PLUGINS_AVM_LUT_STITCHER_STITCH_TABLE_H_
#define AVM_PLUGINS_AVM_LUT_STITCHER_STITCH_TABLE_H_

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "plugins/avm/lut_stitcher/camera_map.h"
#include "plugins/avm/lut_stitcher/region_assignment.h"

namespace avm::stitch {

struct Span {
  int32_t dst = 0;    // first BEV pixel, v * width + u
  int32_t count = 0;  // pixels
  int32_t first = 0;  // index of its first sample in the camera's xy / frac
};

struct CameraSamples {
  std::vector<Span> spans;    // ascending dst
  std::vector<uint32_t> xy;   // y0 << 16 | x0
  std::vector<uint8_t> frac;  // fx | fy << 4, 1/16 px
};

struct BandPixel {
  int32_t dst = 0;  // BEV pixel, v * width + u
  uint32_t xy[2] = {0, 0};
  uint8_t frac[2] = {0, 0};
  uint8_t camera[2] = {0, 0};  // owner, partner
  uint16_t weight = 256;       // owner's weight out of 256
};

using IndexRange = std::pair<int32_t, int32_t>;  // [begin, end)

struct StitchTable {
  int width = 0;   // [px] BEV
  int height = 0;  // [px]
  std::vector<CameraSamples> cameras;
  std::vector<BandPixel> band;                      // ascending dst
  std::vector<std::vector<IndexRange>> span_range;  // [block][camera]: spans of the block's rows
  std::vector<IndexRange> band_range;               // [block]
  int blocks() const { return static_cast<int>(band_range.size()); }
};

// Fisheye images must be at most 65535 px on a side. Throws std::invalid_argument otherwise.
StitchTable build_stitch_table(const std::vector<CameraMap>& maps,
                               const std::vector<CameraGeometry>& cameras, const Regions& regions,
                               int threads);

// Packs a fisheye position (x, y) in [0, w - 1] x [0, h - 1].
inline void encode_sample(float x, float y, int w, int h, uint32_t* xy, uint8_t* frac) {
  int x0 = static_cast<int>(x);
  int y0 = static_cast<int>(y);
  int fx = static_cast<int>(std::lround((x - static_cast<float>(x0)) * 16.0f));
  int fy = static_cast<int>(std::lround((y - static_cast<float>(y0)) * 16.0f));
  if (fx == 16) {
    ++x0;
    fx = 0;
  }
  if (fy == 16) {
    ++y0;
    fy = 0;
  }
  if (x0 > w - 2) {  // on the last column: interpolate towards it from its left neighbour
    x0 = w - 2;
    fx = 15;
  }
  if (y0 > h - 2) {
    y0 = h - 2;
    fy = 15;
  }
  *xy = static_cast<uint32_t>(y0) << 16 | static_cast<uint32_t>(x0);
  *frac = static_cast<uint8_t>(fx | fy << 4);
}

// The three channels of a BGR8 pixel in 16-bit lanes 0, 1, 2.
inline uint64_t spread_bgr(const uint8_t* p) {
  return static_cast<uint64_t>(p[0]) | static_cast<uint64_t>(p[1]) << 16 |
         static_cast<uint64_t>(p[2]) << 32;
}

// Bilinear sample of a BGR8 image (row stride in bytes), lanes as spread_bgr, rounded.
inline uint64_t sample_bgr(const uint8_t* image, int32_t stride, uint32_t xy, uint8_t frac) {
  const uint8_t* p = image + static_cast<size_t>(xy >> 16) * static_cast<size_t>(stride) +
                     static_cast<size_t>(xy & 0xFFFFu) * 3;
  const uint64_t fx = frac & 15u;
  const uint64_t fy = frac >> 4;
  const uint64_t top = spread_bgr(p) * (16 - fx) + spread_bgr(p + 3) * fx;
  const uint64_t bottom = spread_bgr(p + stride) * (16 - fx) + spread_bgr(p + stride + 3) * fx;
  const uint64_t sum = top * (16 - fy) + bottom * fy + 0x0000008000800080ull;  // each lane <= 65408
  return (sum >> 8) & 0x000000FF00FF00FFull;
}

}  // namespace avm::stitch

#endif  // AVM_PLUGINS_AVM_LUT_STITCHER_STITCH_TABLE_H_
