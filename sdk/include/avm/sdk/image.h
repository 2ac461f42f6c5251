// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Image: an owning image whose view() crosses the boundary as avm_image_view. Plugins keep
// their outputs in Image members, reused from call to call, so that the views they return
// stay valid until the next call (abi.h, "Ownership"). Header-only.
#ifndef AVM_SDK_IMAGE_H_
#define AVM_SDK_IMAGE_H_

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/status.h"

namespace avm::sdk {

inline int bytes_per_pixel(uint32_t format) { return format == AVM_PIXEL_BGR8 ? 3 : 1; }

// Throws Error naming `what` when a view is malformed (null data, non-positive size, stride
// shorter than a row).
inline void check_image_view(const avm_image_view& view, const std::string& what) {
  if (view.format != AVM_PIXEL_BGR8 && view.format != AVM_PIXEL_GRAY8 &&
      view.format != AVM_PIXEL_LABEL8) {
    throw invalid_argument(what + ": unknown pixel format " + std::to_string(view.format));
  }
  if (view.width <= 0 || view.height <= 0 || view.data == nullptr) {
    throw invalid_argument(what + ": empty image (" + std::to_string(view.width) + "x" +
                           std::to_string(view.height) + ")");
  }
  if (view.stride_bytes < view.width * bytes_per_pixel(view.format)) {
    throw invalid_argument(what + ": stride " + std::to_string(view.stride_bytes) +
                           " bytes < row of " +
                           std::to_string(view.width * bytes_per_pixel(view.format)));
  }
}

class Image {
 public:
  Image() = default;
  Image(int32_t width, int32_t height, avm_pixel_format format) { reset(width, height, format); }

  // Resizes (keeping capacity) and zero-fills.
  void reset(int32_t width, int32_t height, avm_pixel_format format) {
    width_ = width;
    height_ = height;
    format_ = format;
    stride_ = width * bytes_per_pixel(format);
    data_.assign(static_cast<size_t>(stride_) * static_cast<size_t>(height), 0);
  }
  // Deep copy of a view, packed.
  void assign(const avm_image_view& view) {
    reset(view.width, view.height, static_cast<avm_pixel_format>(view.format));
    stamp_ns_ = view.stamp_ns;
    for (int32_t r = 0; r < height_; ++r) {
      std::memcpy(row(r), view.data + static_cast<size_t>(r) * view.stride_bytes,
                  static_cast<size_t>(stride_));
    }
  }

  int32_t width() const { return width_; }
  int32_t height() const { return height_; }
  int32_t stride_bytes() const { return stride_; }
  avm_pixel_format format() const { return format_; }
  int64_t stamp_ns() const { return stamp_ns_; }
  void set_stamp_ns(int64_t stamp_ns) { stamp_ns_ = stamp_ns; }
  uint8_t* row(int32_t r) { return data_.data() + static_cast<size_t>(r) * stride_; }
  const uint8_t* row(int32_t r) const { return data_.data() + static_cast<size_t>(r) * stride_; }
  uint8_t* data() { return data_.data(); }

  avm_image_view view() const {
    return avm_image_view{stamp_ns_, width_, height_, stride_, format_, data_.data()};
  }

 private:
  int32_t width_ = 0;
  int32_t height_ = 0;
  int32_t stride_ = 0;
  avm_pixel_format format_ = AVM_PIXEL_GRAY8;
  int64_t stamp_ns_ = 0;
  std::vector<uint8_t> data_;
};

}  // namespace avm::sdk

#endif  // AVM_SDK_IMAGE_H_
