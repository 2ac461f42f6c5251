// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// A test segmenter: pixels brighter than `threshold` become `class_id`, the rest background.
// Exercises the image families in the conformance suite.
#include "avm/sdk/sdk.h"

namespace {

class ThresholdSegmenter final : public avm::sdk::SegmenterPlugin {
 public:
  explicit ThresholdSegmenter(const avm::sdk::PluginContext& context)
      : SegmenterPlugin(context),
        threshold_(static_cast<int>(params().get_int("threshold"))),
        class_id_(static_cast<uint8_t>(params().get_int("class_id"))) {}

  static avm::sdk::PluginInfo info() {
    using avm::sdk::ParamSpec;
    return {"test_threshold_segmenter",
            "1.0.0",
            "test segmenter thresholding gray levels",
            {ParamSpec::Int("threshold", 128, "", "gray level above which a pixel is paint")
                 .range(0, 255),
             ParamSpec::Int("class_id", 1, "", "class given to bright pixels").range(1, 254)}};
  }

  avm_image_view segment(const avm_image_view& bev) override {
    labels_.reset(bev.width, bev.height, AVM_PIXEL_LABEL8);
    labels_.set_stamp_ns(bev.stamp_ns);
    const int bpp = avm::sdk::bytes_per_pixel(bev.format);
    for (int32_t r = 0; r < bev.height; ++r) {
      const uint8_t* in = bev.data + static_cast<size_t>(r) * bev.stride_bytes;
      uint8_t* out = labels_.row(r);
      for (int32_t c = 0; c < bev.width; ++c) {
        int gray = 0;
        for (int k = 0; k < bpp; ++k) {
          gray += in[c * bpp + k];
        }
        out[c] = gray / bpp > threshold_ ? class_id_ : 0;
      }
    }
    return labels_.view();
  }

 private:
  int threshold_;
  uint8_t class_id_;
  avm::sdk::Image labels_;
};

}  // namespace

AVM_REGISTER_PLUGIN(ThresholdSegmenter)
