// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/io/png_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

#include "avm/sdk/image.h"

namespace avm::io {

void encode_png(const avm_image_view& image, std::vector<uint8_t>* png) {
  sdk::check_image_view(image, "PNG image");
  const int type = image.format == AVM_PIXEL_BGR8 ? CV_8UC3 : CV_8UC1;
  // The view is only read; cv::Mat wants a non-const pointer.
  const cv::Mat mat(image.height, image.width, type, const_cast<uint8_t*>(image.data),
                    static_cast<size_t>(image.stride_bytes));
  const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, kPngCompression,
                                   cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_DEFAULT};
  if (!cv::imencode(".png", mat, *png, params)) {
    throw std::runtime_error("PNG encoding failed for a " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " image");
  }
}

void write_file(const std::filesystem::path& path, const uint8_t* bytes, size_t size) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
  }
  const size_t written = size == 0 ? 0 : std::fwrite(bytes, 1, size, file);
  const int write_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (written != size || !closed) {
    throw std::runtime_error("cannot write " + path.string() + ": " +
                             std::strerror(written != size ? write_errno : errno));
  }
}

}  // namespace avm::io
