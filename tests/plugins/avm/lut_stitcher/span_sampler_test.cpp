// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The SSSE3 span kernel and the scalar one give identical bytes (so the BEV does not depend on
// the machine), including samples on the image's last rows and columns, and with gains.
#include "plugins/avm/lut_stitcher/span_sampler.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <vector>

#include "plugins/avm/lut_stitcher/stitch_table.h"

namespace avm::stitch {
namespace {

TEST(SpanSampler, SimdAndScalarAgreeEverywhere) {
  const int w = 97, h = 61;
  cv::Mat image(h, w, CV_8UC3);  // packed: the last row ends exactly at the buffer's end
  cv::RNG rng(7);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  std::vector<uint32_t> xy;
  std::vector<uint8_t> frac;
  for (int i = 0; i < 20000; ++i) {
    uint32_t p = 0;
    uint8_t f = 0;
    const float x = i < 200 ? static_cast<float>(w - 1) - 0.01f * static_cast<float>(i)
                            : rng.uniform(0.0f, static_cast<float>(w - 1));
    const float y =
        i < 200 ? static_cast<float>(h - 1) : rng.uniform(0.0f, static_cast<float>(h - 1));
    encode_sample(x, y, w, h, &p, &f);
    xy.push_back(p);
    frac.push_back(f);
  }
  for (int gain_q8 : {256, 200, 300, 1024}) {
    std::vector<uint8_t> simd(3 * xy.size()), scalar(3 * xy.size());
    sample_span(image.data, static_cast<int32_t>(image.step[0]), w, h, xy.data(), frac.data(),
                static_cast<int32_t>(xy.size()), gain_q8, simd.data());
    sample_span_scalar(image.data, static_cast<int32_t>(image.step[0]), xy.data(), frac.data(),
                       static_cast<int32_t>(xy.size()), gain_q8, scalar.data());
    EXPECT_EQ(simd, scalar) << "gain_q8 " << gain_q8;
  }
  // Gain 1 at integer positions reproduces the pixels.
  uint32_t p = 0;
  uint8_t f = 0;
  encode_sample(5.0f, 7.0f, w, h, &p, &f);
  uint8_t out[3];
  sample_span(image.data, static_cast<int32_t>(image.step[0]), w, h, &p, &f, 1, 256, out);
  EXPECT_EQ(out[0], image.at<cv::Vec3b>(7, 5)[0]);
  EXPECT_EQ(out[2], image.at<cv::Vec3b>(7, 5)[2]);
  RecordProperty("simd", span_sampler_is_simd() ? "ssse3" : "scalar");
}

}  // namespace
}  // namespace avm::stitch
