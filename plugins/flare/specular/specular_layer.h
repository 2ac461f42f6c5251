// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// SpecularLayerRemover: detects the floor reflections of ceiling lamps ("flares") in a BEV
// image and removes them by subtracting an estimated specular layer (no inpainting, so paint
// inside a flare keeps its edges).
//
// Model. A camera adds specular light to the diffuse floor in linear radiance; the image holds
// 255 · radiance^(1/gamma). With lin = (max channel / 255)^gamma per pixel (the brightness a
// paint segmenter thresholds):
//   lin = D + g · S,
// D the diffuse image (floor or paint), S a smooth, non-negative specular layer (the lamps'
// highlights after inverse perspective mapping: streaks radiating from the camera, soft-edged,
// low spatial frequency) and g the surface's gloss relative to bare floor. The remover works on
// a coarse grid of `processing_resolution_m`:
//   paint   cells near a sharp edge (|lin − blur| > edge_ratio · blur, within edge_radius_m)
//           whose grey differs from the median of a `paint_window_m` window by more than
//           paint_ratio × the flare-free grey level (a grey opening of floor_window_m); found in
//           a few passes, each against the median of the image with the paint so far replaced;
//   B       the background (floor + flare), Gaussian-smoothed (σ smooth_sigma_m), in linear
//           units. Radial cue (radial_window_m > 0 and the cameras' BEV positions given): a
//           flare streaks along its camera's rays, paint crosses them. Each grid cell belongs to
//           one camera, as an AVM stitches: the ego region (the unseen component under the
//           cameras' centroid) is split into four sectors by the diagonals through its corners,
//           each owned by the camera nearest in azimuth to the sector's bisector (without an ego
//           region, the camera nearest in azimuth). Per camera, the paint-free grey is resampled
//           in polar coordinates (r, θ) about the camera (one grid pixel per step in r, at most
//           one per step in θ at the largest radius), optionally closed along r over
//           radial_close_m, then opened along r over radial_window_m (removes what is shorter
//           along the ray: paint crossing it; keeps the streak), and mapped back. Without the
//           radial cue: the median of the paint-free grey over `background_window_m`;
//   F       the diffuse floor, box-smoothed, at most B: with the radial cue, B opened across the
//           azimuth over angular_window_deg in the same polar images (streaks are narrow in θ,
//           the lamps' diffuse glow is not), smoothed like B; otherwise B opened with a
//           `floor_window_m` square (flares are narrower);
//   S       B − F, kept in the connected regions where S > flare_ratio · F that reach
//           seed_ratio · F, cover min_area_m2 and whose boundary does not run mostly along sharp
//           edges; grown and feathered;
// and subtracts g · S at full resolution in every channel, with g = 1 − (1 − paint_gloss) · a
// and a the pixel's paint fraction solved from lin = (1 + a (paint_contrast − 1)) F +
// (1 − a (1 − paint_gloss)) S (signed: paint under a strong flare is darker than the floor
// around it). paint_gloss defaults to 1 (subtract S everywhere): on the simulator the paint
// fraction's errors cost more segmentation accuracy than the paint's lower gloss recovers. The
// mask marks the pixels whose subtracted term exceeds flare_ratio times the remaining diffuse
// term (the simulator's ground-truth definition, with a lower ratio).
//
// Inputs: BGR8 BEV images of the size given at construction (DESIGN.md §5 geometry; black
// pixels, max channel <= invalid_level, are unseen and left unchanged). Outputs are owned by the
// remover and valid until the next call. Deterministic; single-threaded apart from OpenCV's own
// (row-split, result-identical) parallelism. One caller at a time.
#ifndef AVM_PLUGINS_FLARE_SPECULAR_SPECULAR_LAYER_H_
#define AVM_PLUGINS_FLARE_SPECULAR_SPECULAR_LAYER_H_

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace avm::flare {

struct SpecularOptions {
  double processing_resolution_m = 0.04;  // [m/px] grid of the floor and specular estimates
  double gamma = 2.0;                     // camera encoding: value = 255 · linear^(1/gamma)
  double floor_window_m = 1.6;            // [m] side of the opening of B giving the floor F
  double smooth_sigma_m = 0.15;           // [m] σ of the background's smoothing
  double edge_ratio = 0.1;                // sharp edge: |lin − blur| > edge_ratio · blur
  double edge_radius_m = 0.28;            // [m] paint is sought this close to a sharp edge
  double paint_window_m = 1.0;            // [m] median window against which paint is found
  double paint_ratio = 0.12;              // paint: grey > (1 + ratio) · median + 2
  double background_window_m = 0.6;       // [m] median window of the paint-free background
  double radial_window_m = 1.0;           // [m] radial opening of the background (0 = off)
  double radial_close_m = 0.0;            // [m] radial closing before it (0 = off)
  double angular_window_deg = 30.0;       // [deg] floor: angular opening of B (0 = square)
  double flare_ratio = 0.08;              // flare where specular > flare_ratio · diffuse (*)
  double seed_ratio = 0.3;                // a kept flare region reaches S > seed_ratio · F
  double max_sharp_fraction = 0.8;        // regions whose boundary is more sharp-edged: paint
  double min_area_m2 = 0.05;              // [m²] smaller flare regions are dropped
  double paint_gloss = 1.0;               // specular weight of paint relative to bare floor, as
                                          // subtracted (the simulator renders 0.35; see above)
  double paint_contrast = 1.6;            // paint's diffuse level relative to the floor's (linear)
  int invalid_level = 8;                  // [grey] pixels with every channel <= this are unseen
  // (*) The simulator's ground truth uses 0.2; the estimate S runs low where broad glow is
  // folded into F, so the default is lower. Defaults tuned on sim_small.yaml seeds 3 and 5 for
  // the classical segmenter's mIoU on flare-heavy frames; smooth_sigma_m, radial_close_m and
  // angular_window_deg then on the demo configuration's seeds 11-13 (the layouts of
  // scripts/frontend_results.py), for the share of the segmentation gap closed.
};

// Every problem with `options`, each naming its field; empty when valid.
std::vector<std::string> validate(const SpecularOptions& options);

// The BEV geometry the remover works on and the cameras' BEV pixels (flares radiate from them).
struct SpecularGeometry {
  int width_px = 0;
  int height_px = 0;
  double metres_per_pixel = 0.0;  // [m/px]
  // [px] each camera's (u, v) in the BEV (the radial cue); empty: no radial cue
  std::vector<std::array<double, 2>> cameras_px;
};

class SpecularLayerRemover {
 public:
  // Throws std::invalid_argument listing every problem of `options` or `geometry`.
  SpecularLayerRemover(const SpecularOptions& options, const SpecularGeometry& geometry);

  // Removes flares from `bev` (BGR8, width_px × height_px; throws std::invalid_argument
  // otherwise). Returns references to the remover's cleaned BEV (BGR8) and mask (GRAY8,
  // 255 = flare removed), valid until the next call.
  void remove(const cv::Mat& bev);
  const cv::Mat& cleaned() const { return cleaned_; }
  const cv::Mat& mask() const { return mask_; }

  // Intermediate layers of the last call, on the processing grid (linear units), for tests and
  // figures: the floor estimate F and the kept specular layer S (0 outside kept regions).
  const cv::Mat& floor_layer() const { return floor_; }
  const cv::Mat& specular_layer() const { return specular_kept_; }
  // GRAY8 on the processing grid: 255 near a sharp edge (left out of the specular estimate).
  const cv::Mat& edge_layer() const { return near_edge_; }
  const SpecularGeometry& geometry() const { return geometry_; }
  const SpecularOptions& options() const { return options_; }

 private:
  void estimate_layers(const cv::Mat& bev);
  void keep_flare_regions();
  void subtract(const cv::Mat& bev);
  // Components of `mask` (labels_) with, per label, whether it reaches S > seed · F (seed_),
  // its boundary cells (boundary_count_) and those on `edge` (sharp_count_); keep_ zeroed.
  void label_regions(const cv::Mat& mask, const cv::Mat& edge, float seed);
  // Radial background: per camera, the paint-free grey in polar coordinates about the camera's
  // BEV position, closed then opened along the radius; each cell takes its owner camera's.
  void radial_background();
  // owner_ (CV_8U, camera index per grid cell) from the ego region and the cameras' azimuths.
  void assign_owners();

  SpecularOptions options_;
  SpecularGeometry geometry_;
  cv::Size grid_;
  int floor_kernel_px_ = 1;
  int edge_kernel_px_ = 1;
  int paint_kernel_px_ = 1;
  int background_kernel_px_ = 1;
  double smooth_sigma_px_ = 1.0;
  double min_area_px_ = 1.0;
  std::array<float, 256> to_linear_{};
  std::vector<uint8_t> to_gamma_;  // linear [0, 1] in kGammaSteps steps → 8-bit value

  // Per-call buffers, reused.
  cv::Mat lin_full_, lin_, valid_full_, valid_, eroded_, floor_, blur_, sharp_, weight_, weighted_,
      specular_, specular_kept_, candidates_, labels_, stats_, centroids_, specular_full_,
      floor_full_, near_edge_, boundary_, paint_, grey_full_, grey_, median_, background_, clean_,
      dilated_, level_;
  std::vector<cv::Mat> to_polar_x_, to_polar_y_, from_polar_x_, from_polar_y_;
  std::vector<cv::Point2f> cameras_grid_;
  int radial_close_px_ = 1, radial_open_px_ = 1;
  std::vector<int> angular_px_;
  cv::Mat owner_, radial_floor_, polar_floor_, polar_, polar_work_, radial_, radial_all_;
  std::vector<uint8_t> keep_;
  std::vector<int> seed_;
  std::vector<int> boundary_count_;
  std::vector<int> sharp_count_;
  cv::Mat cleaned_, mask_;
};

}  // namespace avm::flare

#endif  // AVM_PLUGINS_FLARE_SPECULAR_SPECULAR_LAYER_H_
