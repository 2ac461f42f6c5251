// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// LutStitcher: the rig's fisheye images (rig order, BGR8) -> one BGR8 BEV image in the rig's
// BEV geometry, through a lookup table computed once at construction (camera_map.h for the
// geometry, region_assignment.h for who samples what, stitch_table.h for the fixed-point form).
//
// Per frame: the blend bands are sampled from both of their cameras; with gain compensation on,
// per-camera gains are solved from the bands' mean intensities (gain_compensation.h) and
// applied to every sample; every other pixel is sampled from its owner only. Pixels that no
// camera sees and ego pixels are black (0); valid_mask() says which pixels carry image data.
//
// Ownership: stitch() returns a reference to a member image, overwritten by the next call.
// Thread-safety: one caller at a time; stitch() uses at most `threads` threads (fixed at
// construction) and gives identical output for every thread count.
#ifndef AVM_PLUGINS_AVM_LUT_STITCHER_LUT_STITCHER_H_
#define AVM_PLUGINS_AVM_LUT_STITCHER_LUT_STITCHER_H_

#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/rig.h"
#include "plugins/avm/lut_stitcher/camera_map.h"
#include "plugins/avm/lut_stitcher/gain_compensation.h"
#include "plugins/avm/lut_stitcher/region_assignment.h"
#include "plugins/avm/lut_stitcher/stitch_table.h"

namespace avm::stitch {

struct StitcherOptions {
  RegionOptions regions;
  bool gain_compensation = true;  // solve and apply per-camera gains every frame
  GainOptions gains;
  int threads = 1;  // at most this many threads per stitch() (>= 1)
};

// Every problem with `options`, each naming its parameter key; empty when valid.
std::vector<std::string> validate_stitcher_options(const StitcherOptions& options);

class LutStitcher {
 public:
  // Throws std::invalid_argument for invalid options or geometry (messages name the key or the
  // camera).
  LutStitcher(std::vector<CameraGeometry> cameras, const sdk::BevGeometry& bev,
              const StitcherOptions& options, const RegionInputs& inputs = {});

  // `count` images in rig order, BGR8 of each camera's size; throws std::invalid_argument
  // naming the image otherwise. The result's stamp is the caller's business.
  const cv::Mat& stitch(const avm_image_view* images, size_t count);
  const cv::Mat& stitch(const std::vector<cv::Mat>& images);

  const cv::Mat& bev() const { return bev_; }
  // GRAY8, 255 where a camera sampled the pixel; 0 on ego pixels and where no camera sees.
  const cv::Mat& valid_mask() const { return valid_; }
  const Regions& regions() const { return regions_; }
  // The lookup table in floating point (fisheye pixel per BEV pixel and camera).
  const std::vector<CameraMap>& camera_maps() const { return maps_; }
  const std::vector<CameraGeometry>& cameras() const { return cameras_; }
  // The gains applied by the last stitch() (1 before the first or without compensation).
  const std::vector<double>& gains() const { return gains_; }
  // The bands' statistics of the last stitch(), before gains: one entry per camera pair.
  const std::vector<BandOverlap>& band_overlaps() const { return overlaps_; }

 private:
  void check_images(const avm_image_view* images, size_t count) const;
  void sample_bands(int block, const avm_image_view* images);
  void write_pixels(int block, const avm_image_view* images);
  void update_gains();
  template <typename Pass>
  void run_blocks(Pass pass);

  std::vector<CameraGeometry> cameras_;
  StitcherOptions options_;
  std::vector<CameraMap> maps_;
  Regions regions_;
  StitchTable table_;
  cv::Mat bev_;
  cv::Mat valid_;
  std::vector<uint64_t> band_samples_;  // 2 per band pixel, spread_bgr lanes
  std::vector<int64_t> band_sums_;      // [block][pair][sum a, sum b, count]
  std::vector<BandOverlap> overlaps_;
  std::vector<double> gains_;
  bool have_gains_ = false;
  std::vector<uint8_t> gain_lut_;  // [camera][256]: the gains for band pixels
};

}  // namespace avm::stitch

#endif  // AVM_PLUGINS_AVM_LUT_STITCHER_LUT_STITCHER_H_
