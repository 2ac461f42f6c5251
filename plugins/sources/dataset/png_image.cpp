// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/dataset/png_image.h"

#include <cstdio>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "avm/sdk/status.h"

namespace avm::dataset_source {
namespace {

constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
// The last 12 bytes of every complete PNG: an empty IEND chunk and its CRC.
constexpr uint8_t kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};

void read_bytes(const std::string& path, const std::string& listed_at,
                std::vector<uint8_t>* buffer) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw sdk::invalid_argument(path + ": missing (listed at " + listed_at + ")");
  }
  buffer->clear();
  uint8_t chunk[65536];
  for (size_t n; (n = std::fread(chunk, 1, sizeof chunk, file)) > 0;) {
    buffer->insert(buffer->end(), chunk, chunk + n);
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) {
    throw sdk::Error(AVM_ERROR_RUNTIME, path + ": read error");
  }
}

}  // namespace

void read_png(const std::string& path, const std::string& listed_at, const ImageExpectation& expect,
              std::vector<uint8_t>* buffer, sdk::Image* image) {
  read_bytes(path, listed_at, buffer);
  if (buffer->size() < sizeof kSignature ||
      std::memcmp(buffer->data(), kSignature, sizeof kSignature) != 0) {
    throw sdk::invalid_argument(path + ": not a PNG image (bad magic number)");
  }
  if (buffer->size() < sizeof kSignature + sizeof kIend ||
      std::memcmp(buffer->data() + buffer->size() - sizeof kIend, kIend, sizeof kIend) != 0) {
    throw sdk::invalid_argument(path + ": truncated or corrupt PNG");
  }
  const cv::Mat encoded(1, static_cast<int>(buffer->size()), CV_8UC1, buffer->data());
  cv::Mat decoded;
  try {
    decoded = cv::imdecode(encoded, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    decoded.release();  // reported below
  }
  if (decoded.empty()) {
    throw sdk::invalid_argument(path + ": truncated or corrupt PNG");
  }
  if (decoded.depth() != CV_8U) {
    throw sdk::invalid_argument(path + ": 16-bit PNG; dataset images are 8-bit");
  }
  const int channels = decoded.channels();
  if (!((channels == 3 && expect.allow_bgr) || (channels == 1 && expect.allow_gray))) {
    const std::string wanted = expect.allow_bgr && expect.allow_gray ? "BGR8 or GRAY8"
                               : expect.allow_bgr                    ? "BGR8 (3 channels)"
                                                                     : "8-bit grey (1 channel)";
    throw sdk::invalid_argument(path + ": " + std::to_string(channels) +
                                (channels == 1 ? " channel; " : " channels; ") + expect.what +
                                " images are " + wanted);
  }
  if (decoded.cols != expect.width || decoded.rows != expect.height) {
    throw sdk::invalid_argument(path + ": " + std::to_string(decoded.cols) + "x" +
                                std::to_string(decoded.rows) + " px; the rig says " +
                                std::to_string(expect.width) + "x" + std::to_string(expect.height) +
                                " for " + expect.what);
  }
  const int64_t stamp_ns = image->stamp_ns();
  image->reset(decoded.cols, decoded.rows, channels == 3 ? AVM_PIXEL_BGR8 : expect.gray_format);
  image->set_stamp_ns(stamp_ns);
  const size_t row_bytes = static_cast<size_t>(image->stride_bytes());
  for (int r = 0; r < decoded.rows; ++r) {
    std::memcpy(image->row(r), decoded.ptr<uint8_t>(r), row_bytes);
  }
}

}  // namespace avm::dataset_source
