// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The optional payloads of test_sensor_source (API minor 2): BEV frames, truth images, a rig
// and static truth files. Every pixel is a pure function of (frame, position), so a test can
// recompute what a stream must hold after a round trip through a dataset. Header-only; sees
// only the SDK.
#ifndef AVM_TESTS_PLUGINS_TEST_SOURCE_PAYLOADS_H_
#define AVM_TESTS_PLUGINS_TEST_SOURCE_PAYLOADS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "avm/sdk/image.h"
#include "avm/sdk/source.h"

namespace avm::test_source {

// BEV frame `frame`: B = frame·5 + r, G = c·7, R = (r·c + frame) & 0xFF.
inline void fill_bev(int64_t frame, sdk::Image* bev) {
  for (int32_t r = 0; r < bev->height(); ++r) {
    uint8_t* row = bev->row(r);
    for (int32_t c = 0; c < bev->width(); ++c) {
      row[3 * c + 0] = static_cast<uint8_t>((frame * 5 + r) & 0xFF);
      row[3 * c + 1] = static_cast<uint8_t>((c * 7) & 0xFF);
      row[3 * c + 2] = static_cast<uint8_t>((int64_t{r} * c + frame) & 0xFF);
    }
  }
}

// Truth images of BEV frame `frame` (AVM_TRUTH_* order): labels (r + c + frame) % 6 with the
// top-left 2×2 pixels 255 (ignore); the flare-free BEV is the BEV with R halved; the flare mask
// is 255 on the frame's diagonal band, 0 elsewhere.
inline void fill_truth(int64_t frame, const sdk::Image& bev, sdk::Image* labels,
                       sdk::Image* flare_free, sdk::Image* mask) {
  for (int32_t r = 0; r < bev.height(); ++r) {
    for (int32_t c = 0; c < bev.width(); ++c) {
      const bool ignore = r < 2 && c < 2;
      labels->row(r)[c] = ignore ? 255 : static_cast<uint8_t>((r + c + frame) % 6);
      const uint8_t* in = bev.row(r) + 3 * c;
      uint8_t* out = flare_free->row(r) + 3 * c;
      out[0] = in[0];
      out[1] = in[1];
      out[2] = static_cast<uint8_t>(in[2] / 2);
      mask->row(r)[c] = ((r + c + frame) % 5 == 0) ? 255 : 0;
    }
  }
}

// A rig.yaml (docs/rig.md) for `camera_count` cameras of width × height px named cam0, cam1
// ..., and a BEV of bev_width × bev_height px at 0.1 m/px.
inline std::string rig_yaml(int64_t camera_count, int64_t width, int64_t height, int64_t bev_width,
                            int64_t bev_height) {
  std::string out =
      "# test_sensor_source's rig\nrig_version: 1\nname: test_sensor_source\ncameras:\n";
  for (int64_t k = 0; k < camera_count; ++k) {
    out += "  - name: cam" + std::to_string(k) +
           "\n    model: pinhole\n    params: {fx: " + std::to_string(width) +
           ".0, fy: " + std::to_string(width) + ".0, cx: " + std::to_string(0.5 * (width - 1)) +
           ", cy: " + std::to_string(0.5 * (height - 1)) +
           "}\n"
           "    width: " +
           std::to_string(width) + "\n    height: " + std::to_string(height) +
           "\n    T_base_cam: {translation: [1.0, 0.0, 1.0], rpy_deg: [-120.0, 0.0, " +
           std::to_string(90 * k - 90) + ".0]}\n    time_offset_s: 0.0\n";
  }
  out += "bev:\n  width_px: " + std::to_string(bev_width) +
         "\n  height_px: " + std::to_string(bev_height) +
         "\n  metres_per_pixel: 0.1\n  base_link_px: [" + std::to_string(bev_width / 2) + ".0, " +
         std::to_string(bev_height / 2) + ".0]\n";
  out +=
      "imu:\n  T_base_imu: {translation: [0.0, 0.0, 0.0], rpy_deg: [0.0, 0.0, 0.0]}\n"
      "  time_offset_s: 0.0\n"
      "wheels:\n  radii_m: [0.3, 0.3, 0.3, 0.3]\n  ticks_per_revolution: 4096\n"
      "  front_track_m: 1.6\n  rear_track_m: 1.6\n  wheelbase_m: 2.7\n  time_offset_s: 0.0\n";
  return out;
}

// Two static truth files, one in a sub-folder.
inline std::vector<sdk::SourcePlugin::TruthFile> truth_files() {
  return {{"vector_map.json", "{\"lines\": [[0.0, 0.0, 1.0, 0.0]]}\n"},
          {"extra/revisits.csv", "stamp_a_ns,stamp_b_ns\n1000000000,2000000000\n"}};
}

}  // namespace avm::test_source

#endif  // AVM_TESTS_PLUGINS_TEST_SOURCE_PAYLOADS_H_
