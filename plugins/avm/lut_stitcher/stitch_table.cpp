// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/avm/lut_stitcher/stitch_table.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace avm::stitch {

StitchTable build_stitch_table(const std::vector<CameraMap>& maps,
                               const std::vector<CameraGeometry>& cameras, const Regions& regions,
                               int threads) {
  if (maps.size() != cameras.size()) {
    throw std::invalid_argument("stitch table: camera maps and cameras differ in count");
  }
  for (const CameraGeometry& c : cameras) {
    if (c.width > 65535 || c.height > 65535) {
      throw std::invalid_argument("camera '" + c.name + "': images over 65535 px per side");
    }
  }
  StitchTable table;
  table.width = regions.owner.cols;
  table.height = regions.owner.rows;
  table.cameras.resize(maps.size());
  const int n = static_cast<int>(maps.size());
  for (int v = 0; v < table.height; ++v) {
    const auto* owner = regions.owner.ptr<uint8_t>(v);
    const auto* partner = regions.partner.ptr<uint8_t>(v);
    const auto* weight = regions.owner_weight.ptr<uint16_t>(v);
    for (int u = 0; u < table.width; ++u) {
      const int a = owner[u];
      if (a >= n) {
        continue;
      }
      const int32_t dst = v * table.width + u;
      const cv::Vec2f pa = maps[a].coords.at<cv::Vec2f>(v, u);
      const int b = partner[u];
      if (b < n) {
        BandPixel px;
        px.dst = dst;
        px.camera[0] = static_cast<uint8_t>(a);
        px.camera[1] = static_cast<uint8_t>(b);
        px.weight = weight[u];
        const cv::Vec2f pb = maps[b].coords.at<cv::Vec2f>(v, u);
        encode_sample(pa[0], pa[1], cameras[a].width, cameras[a].height, &px.xy[0], &px.frac[0]);
        encode_sample(pb[0], pb[1], cameras[b].width, cameras[b].height, &px.xy[1], &px.frac[1]);
        table.band.push_back(px);
        continue;
      }
      CameraSamples& s = table.cameras[a];
      const int32_t index = static_cast<int32_t>(s.xy.size());
      if (!s.spans.empty() && s.spans.back().dst + s.spans.back().count == dst &&
          u > 0) {  // spans stay within one row, so blocks of rows split them cleanly
        ++s.spans.back().count;
      } else {
        s.spans.push_back(Span{dst, 1, index});
      }
      uint32_t xy = 0;
      uint8_t frac = 0;
      encode_sample(pa[0], pa[1], cameras[a].width, cameras[a].height, &xy, &frac);
      s.xy.push_back(xy);
      s.frac.push_back(frac);
    }
  }
  const int blocks = std::max(1, std::min(threads, table.height));
  table.span_range.assign(blocks, std::vector<IndexRange>(maps.size()));
  table.band_range.resize(blocks);
  for (int k = 0; k < blocks; ++k) {
    const int32_t begin_dst =
        static_cast<int32_t>(static_cast<int64_t>(table.height) * k / blocks * table.width);
    const int32_t end_dst =
        static_cast<int32_t>(static_cast<int64_t>(table.height) * (k + 1) / blocks * table.width);
    const auto by_dst = [](const auto& item, int32_t d) { return item.dst < d; };
    for (size_t c = 0; c < maps.size(); ++c) {
      const auto& spans = table.cameras[c].spans;
      const auto lo = std::lower_bound(spans.begin(), spans.end(), begin_dst, by_dst);
      const auto hi = std::lower_bound(spans.begin(), spans.end(), end_dst, by_dst);
      table.span_range[k][c] = {static_cast<int32_t>(lo - spans.begin()),
                                static_cast<int32_t>(hi - spans.begin())};
    }
    const auto lo = std::lower_bound(table.band.begin(), table.band.end(), begin_dst, by_dst);
    const auto hi = std::lower_bound(table.band.begin(), table.band.end(), end_dst, by_dst);
    table.band_range[k] = {static_cast<int32_t>(lo - table.band.begin()),
                           static_cast<int32_t>(hi - table.band.begin())};
  }
  return table;
}

}  // namespace avm::stitch
