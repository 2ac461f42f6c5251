// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/avm/lut_stitcher/lut_stitcher.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <utility>

#include "plugins/avm/lut_stitcher/span_sampler.h"

namespace avm::stitch {
namespace {

std::string join(const std::vector<std::string>& problems) {
  std::string out;
  for (const std::string& p : problems) {
    out += (out.empty() ? "" : "; ") + p;
  }
  return out;
}

inline int lane(uint64_t s, int channel) { return static_cast<int>((s >> (16 * channel)) & 0xFF); }

}  // namespace

std::vector<std::string> validate_stitcher_options(const StitcherOptions& options) {
  std::vector<std::string> problems = validate_region_options(options.regions);
  for (std::string& p : validate_gain_options(options.gains)) {
    problems.push_back(std::move(p));
  }
  if (options.threads < 1) {
    problems.push_back("thread budget must be >= 1");
  }
  return problems;
}

LutStitcher::LutStitcher(std::vector<CameraGeometry> cameras, const sdk::BevGeometry& bev,
                         const StitcherOptions& options, const RegionInputs& inputs)
    : cameras_(std::move(cameras)), options_(options) {
  const std::vector<std::string> problems = validate_stitcher_options(options_);
  if (!problems.empty()) {
    throw std::invalid_argument(join(problems));
  }
  if (bev.width_px <= 0 || bev.height_px <= 0 || !(bev.metres_per_pixel > 0.0)) {
    throw std::invalid_argument("BEV geometry: size and metres_per_pixel must be positive");
  }
  maps_.reserve(cameras_.size());
  for (const CameraGeometry& c : cameras_) {
    maps_.push_back(compute_camera_map(c, bev));
  }
  regions_ = assign_regions(maps_, bev, options_.regions, inputs);
  table_ = build_stitch_table(maps_, cameras_, regions_, options_.threads);
  bev_ = cv::Mat::zeros(bev.height_px, bev.width_px, CV_8UC3);
  valid_ = regions_.owner < static_cast<int>(cameras_.size());
  const size_t n = cameras_.size();
  band_samples_.assign(2 * table_.band.size(), 0);
  band_sums_.assign(static_cast<size_t>(table_.blocks()) * n * n * 3, 0);
  gains_.assign(n, 1.0);
  gain_lut_.resize(256 * n);
  for (size_t c = 0; c < n; ++c) {
    for (int v = 0; v < 256; ++v) {
      gain_lut_[256 * c + v] = static_cast<uint8_t>(v);
    }
  }
}

void LutStitcher::check_images(const avm_image_view* images, size_t count) const {
  if (count != cameras_.size()) {
    throw std::invalid_argument("stitch: got " + std::to_string(count) + " images, the rig has " +
                                std::to_string(cameras_.size()) + " cameras");
  }
  if (images == nullptr) {
    throw std::invalid_argument("stitch: no images");
  }
  for (size_t i = 0; i < count; ++i) {
    const avm_image_view& im = images[i];
    const std::string what = "stitch: image " + std::to_string(i) + " ('" + cameras_[i].name + "')";
    if (im.format != AVM_PIXEL_BGR8) {
      throw std::invalid_argument(what + " has pixel format " + std::to_string(im.format) +
                                  "; expected BGR8");
    }
    if (im.width != cameras_[i].width || im.height != cameras_[i].height) {
      throw std::invalid_argument(what + " is " + std::to_string(im.width) + "x" +
                                  std::to_string(im.height) + "; the rig says " +
                                  std::to_string(cameras_[i].width) + "x" +
                                  std::to_string(cameras_[i].height));
    }
    if (im.data == nullptr || im.stride_bytes < 3 * im.width) {
      throw std::invalid_argument(what + ": no data or stride " + std::to_string(im.stride_bytes) +
                                  " bytes shorter than a row");
    }
  }
}

template <typename Pass>
void LutStitcher::run_blocks(Pass pass) {
  const int blocks = table_.blocks();
  if (blocks == 1) {
    pass(0);
    return;
  }
  std::vector<std::thread> workers;
  workers.reserve(blocks - 1);
  for (int k = 1; k < blocks; ++k) {
    workers.emplace_back(pass, k);
  }
  pass(0);
  for (std::thread& t : workers) {
    t.join();
  }
}

void LutStitcher::sample_bands(int block, const avm_image_view* images) {
  const size_t n = cameras_.size();
  int64_t* sums = band_sums_.data() + static_cast<size_t>(block) * n * n * 3;
  std::fill(sums, sums + n * n * 3, 0);
  const auto [begin, end] = table_.band_range[block];
  for (int32_t i = begin; i < end; ++i) {
    const BandPixel& px = table_.band[i];
    const avm_image_view& ia = images[px.camera[0]];
    const avm_image_view& ib = images[px.camera[1]];
    const uint64_t sa = sample_bgr(ia.data, ia.stride_bytes, px.xy[0], px.frac[0]);
    const uint64_t sb = sample_bgr(ib.data, ib.stride_bytes, px.xy[1], px.frac[1]);
    band_samples_[2 * static_cast<size_t>(i)] = sa;
    band_samples_[2 * static_cast<size_t>(i) + 1] = sb;
    const bool ordered = px.camera[0] < px.camera[1];
    const size_t lo = ordered ? px.camera[0] : px.camera[1];
    const size_t hi = ordered ? px.camera[1] : px.camera[0];
    int64_t* pair = sums + 3 * (lo * n + hi);
    const int64_t grey_a = lane(sa, 0) + lane(sa, 1) + lane(sa, 2);
    const int64_t grey_b = lane(sb, 0) + lane(sb, 1) + lane(sb, 2);
    pair[0] += ordered ? grey_a : grey_b;
    pair[1] += ordered ? grey_b : grey_a;
    pair[2] += 1;
  }
}

void LutStitcher::update_gains() {
  const size_t n = cameras_.size();
  overlaps_.clear();
  for (size_t a = 0; a < n; ++a) {
    for (size_t b = a + 1; b < n; ++b) {
      int64_t sum_a = 0, sum_b = 0, count = 0;
      for (int k = 0; k < table_.blocks(); ++k) {  // integer sums: any block order is exact
        const int64_t* pair =
            band_sums_.data() + static_cast<size_t>(k) * n * n * 3 + 3 * (a * n + b);
        sum_a += pair[0];
        sum_b += pair[1];
        count += pair[2];
      }
      if (count > 0) {
        const double c = static_cast<double>(count);
        overlaps_.push_back(BandOverlap{static_cast<int>(a), static_cast<int>(b), c,
                                        static_cast<double>(sum_a) / (3.0 * c),
                                        static_cast<double>(sum_b) / (3.0 * c)});
      }
    }
  }
  if (!options_.gain_compensation) {
    return;
  }
  const std::vector<double> fresh = solve_gains(static_cast<int>(n), overlaps_, options_.gains);
  const double s = have_gains_ ? options_.gains.smoothing : 0.0;
  for (size_t c = 0; c < n; ++c) {
    gains_[c] = s * gains_[c] + (1.0 - s) * fresh[c];
    for (int v = 0; v < 256; ++v) {
      gain_lut_[256 * c + v] = static_cast<uint8_t>(std::min(255L, std::lround(v * gains_[c])));
    }
  }
  have_gains_ = true;
}

void LutStitcher::write_pixels(int block, const avm_image_view* images) {
  uint8_t* out = bev_.data;
  for (size_t c = 0; c < cameras_.size(); ++c) {
    const CameraSamples& s = table_.cameras[c];
    const int32_t gain_q8 = static_cast<int32_t>(std::lround(256.0 * gains_[c]));
    const auto [begin, end] = table_.span_range[block][c];
    for (int32_t k = begin; k < end; ++k) {
      const Span& span = s.spans[k];
      sample_span(images[c].data, images[c].stride_bytes, cameras_[c].width, cameras_[c].height,
                  s.xy.data() + span.first, s.frac.data() + span.first, span.count, gain_q8,
                  out + 3 * static_cast<size_t>(span.dst));
    }
  }
  const auto [begin, end] = table_.band_range[block];
  for (int32_t i = begin; i < end; ++i) {
    const BandPixel& px = table_.band[i];
    const uint8_t* lut_a = gain_lut_.data() + 256 * static_cast<size_t>(px.camera[0]);
    const uint8_t* lut_b = gain_lut_.data() + 256 * static_cast<size_t>(px.camera[1]);
    const uint64_t sa = band_samples_[2 * static_cast<size_t>(i)];
    const uint64_t sb = band_samples_[2 * static_cast<size_t>(i) + 1];
    const int wa = px.weight;
    const int wb = 256 - wa;
    uint8_t* dst = out + 3 * static_cast<size_t>(px.dst);
    for (int ch = 0; ch < 3; ++ch) {
      dst[ch] =
          static_cast<uint8_t>((lut_a[lane(sa, ch)] * wa + lut_b[lane(sb, ch)] * wb + 128) >> 8);
    }
  }
}

const cv::Mat& LutStitcher::stitch(const avm_image_view* images, size_t count) {
  check_images(images, count);
  run_blocks([this, images](int k) { sample_bands(k, images); });
  update_gains();
  run_blocks([this, images](int k) { write_pixels(k, images); });
  return bev_;
}

const cv::Mat& LutStitcher::stitch(const std::vector<cv::Mat>& images) {
  std::vector<avm_image_view> views(images.size());
  for (size_t i = 0; i < images.size(); ++i) {
    const cv::Mat& m = images[i];
    views[i] = avm_image_view{0,
                              m.cols,
                              m.rows,
                              static_cast<int32_t>(m.step[0]),
                              m.type() == CV_8UC3 ? static_cast<uint32_t>(AVM_PIXEL_BGR8)
                                                  : static_cast<uint32_t>(AVM_PIXEL_GRAY8),
                              m.data};
  }
  return stitch(views.data(), views.size());
}

}  // namespace avm::stitch
