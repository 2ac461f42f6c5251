// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/flare/specular/specular_layer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace avm::flare {
namespace {

constexpr int kGammaSteps = 16384;   // entries of the linear → 8-bit table
constexpr float kMinFloor = 1e-3f;   // [linear] floor level below which nothing is estimated
constexpr float kPaintLow = 0.4f;    // paint fraction below which a pixel is floor
constexpr float kPaintHigh = 0.8f;   // ... and above which it is paint
constexpr int kPaintPasses = 3;      // paint detection passes (wide paint needs more than one)
constexpr float kMinWeight = 0.05f;  // normalized convolution: less floor support, no estimate
constexpr double kPi = 3.14159265358979323846;
constexpr double kPolarArcPx =
    2.0;  // [grid px] azimuth step of the polar images at the largest radius

int odd_at_least_3(double px) { return std::max(3, 2 * static_cast<int>(std::lround(px / 2)) + 1); }

void check(bool ok, const std::string& message, std::vector<std::string>* problems) {
  if (!ok) {
    problems->push_back(message);
  }
}

}  // namespace

std::vector<std::string> validate(const SpecularOptions& o) {
  std::vector<std::string> p;
  check(o.processing_resolution_m > 0 && o.processing_resolution_m <= 0.5,
        "processing_resolution_m: must be in (0, 0.5] m/px", &p);
  check(o.gamma >= 1 && o.gamma <= 4, "gamma: must be in [1, 4]", &p);
  check(o.floor_window_m > 0, "floor_window_m: must be > 0 m", &p);
  check(o.smooth_sigma_m > 0, "smooth_sigma_m: must be > 0 m", &p);
  check(o.edge_ratio > 0, "edge_ratio: must be > 0", &p);
  check(o.edge_radius_m >= 0, "edge_radius_m: must be >= 0 m", &p);
  check(o.paint_window_m > 0, "paint_window_m: must be > 0 m", &p);
  check(o.background_window_m > 0, "background_window_m: must be > 0 m", &p);
  check(o.paint_ratio > 0, "paint_ratio: must be > 0", &p);
  check(o.flare_ratio > 0, "flare_ratio: must be > 0", &p);
  check(o.seed_ratio >= o.flare_ratio, "seed_ratio: must be >= flare_ratio", &p);
  check(o.max_sharp_fraction >= 0 && o.max_sharp_fraction <= 1,
        "max_sharp_fraction: must be in [0, 1]", &p);
  check(o.min_area_m2 >= 0, "min_area_m2: must be >= 0 m^2", &p);
  check(o.paint_gloss >= 0 && o.paint_gloss <= 1, "paint_gloss: must be in [0, 1]", &p);
  check(o.paint_contrast > 1 && o.paint_contrast <= 20, "paint_contrast: must be in (1, 20]", &p);
  check(o.radial_window_m >= 0, "radial_window_m: must be >= 0 m", &p);
  check(o.angular_window_deg >= 0 && o.angular_window_deg < 180,
        "angular_window_deg: must be in [0, 180) deg", &p);
  check(o.radial_close_m >= 0, "radial_close_m: must be >= 0 m", &p);
  check(o.invalid_level >= 0 && o.invalid_level < 255, "invalid_level: must be in [0, 254]", &p);
  if (o.floor_window_m > 0 && o.processing_resolution_m > 0) {
    check(o.floor_window_m >= 3 * o.processing_resolution_m,
          "floor_window_m: must span >= 3 processing pixels (processing_resolution_m)", &p);
  }
  return p;
}

SpecularLayerRemover::SpecularLayerRemover(const SpecularOptions& options,
                                           const SpecularGeometry& geometry)
    : options_(options), geometry_(geometry) {
  std::vector<std::string> problems = validate(options);
  if (geometry.width_px <= 0 || geometry.height_px <= 0) {
    problems.push_back("BEV size must be positive, got " + std::to_string(geometry.width_px) + "x" +
                       std::to_string(geometry.height_px));
  }
  if (!(geometry.metres_per_pixel > 0)) {
    problems.push_back("BEV metres_per_pixel must be > 0");
  }
  if (!problems.empty()) {
    std::string message = "specular flare remover:";
    for (const std::string& s : problems) {
      message += " " + s + ";";
    }
    message.pop_back();
    throw std::invalid_argument(message);
  }
  const double factor = std::max(1.0, options.processing_resolution_m / geometry.metres_per_pixel);
  grid_ = cv::Size(std::max(1, static_cast<int>(std::lround(geometry.width_px / factor))),
                   std::max(1, static_cast<int>(std::lround(geometry.height_px / factor))));
  const double res = geometry.width_px * geometry.metres_per_pixel / grid_.width;  // [m/px]
  floor_kernel_px_ = odd_at_least_3(options.floor_window_m / res);
  edge_kernel_px_ = 2 * static_cast<int>(std::lround(options.edge_radius_m / res)) + 1;
  paint_kernel_px_ = odd_at_least_3(options.paint_window_m / res);
  background_kernel_px_ = odd_at_least_3(options.background_window_m / res);
  smooth_sigma_px_ = options.smooth_sigma_m / res;
  min_area_px_ = options.min_area_m2 / (res * res);
  radial_close_px_ = 2 * static_cast<int>(std::lround(0.5 * options.radial_close_m / res)) + 1;
  radial_open_px_ = 2 * static_cast<int>(std::lround(0.5 * options.radial_window_m / res)) + 1;
  if (options.radial_window_m > 0) {
    // Polar maps about each camera's grid position: column = radius [grid px], row = azimuth,
    // rows spaced at most one grid pixel apart at the largest radius.
    const double sx = static_cast<double>(grid_.width) / geometry.width_px;
    const double sy = static_cast<double>(grid_.height) / geometry.height_px;
    for (const std::array<double, 2>& c : geometry.cameras_px) {
      const cv::Point2f centre(static_cast<float>((c[0] + 0.5) * sx - 0.5),
                               static_cast<float>((c[1] + 0.5) * sy - 0.5));
      cameras_grid_.push_back(centre);
      double radius = 2.0;
      for (const cv::Point2f corner :
           {cv::Point2f(0, 0), cv::Point2f(grid_.width, 0), cv::Point2f(0, grid_.height),
            cv::Point2f(grid_.width, grid_.height)}) {
        radius = std::max(radius, static_cast<double>(cv::norm(corner - centre)));
      }
      const int radii = static_cast<int>(std::ceil(radius)) + 1;
      const int angles = std::max(8, static_cast<int>(std::ceil(2.0 * kPi * radius / kPolarArcPx)));
      cv::Mat tx(angles, radii, CV_32F), ty(angles, radii, CV_32F);
      for (int a = 0; a < angles; ++a) {
        const double t = 2.0 * kPi * a / angles;
        for (int r = 0; r < radii; ++r) {
          tx.at<float>(a, r) = static_cast<float>(centre.x + r * std::cos(t));
          ty.at<float>(a, r) = static_cast<float>(centre.y + r * std::sin(t));
        }
      }
      cv::Mat fx(grid_, CV_32F), fy(grid_, CV_32F);
      for (int v = 0; v < grid_.height; ++v) {
        for (int u = 0; u < grid_.width; ++u) {
          const double dx = u - centre.x, dy = v - centre.y;
          double t = std::atan2(dy, dx);
          if (t < 0) {
            t += 2.0 * kPi;
          }
          fx.at<float>(v, u) = static_cast<float>(std::hypot(dx, dy));
          fy.at<float>(v, u) = static_cast<float>(std::min(t / (2.0 * kPi) * angles, angles - 1.0));
        }
      }
      angular_px_.push_back(
          2 * static_cast<int>(std::lround(0.5 * options.angular_window_deg / 360.0 * angles)) + 1);
      to_polar_x_.push_back(tx);
      to_polar_y_.push_back(ty);
      from_polar_x_.push_back(fx);
      from_polar_y_.push_back(fy);
    }
  }
  for (int i = 0; i < 256; ++i) {
    to_linear_[i] = static_cast<float>(std::pow(i / 255.0, options.gamma));
  }
  to_gamma_.resize(kGammaSteps);
  for (int i = 0; i < kGammaSteps; ++i) {
    const double v = static_cast<double>(i) / (kGammaSteps - 1);
    to_gamma_[i] = static_cast<uint8_t>(
        std::min(255.0, std::floor(255.0 * std::pow(v, 1.0 / options.gamma) + 0.5)));
  }
}

void SpecularLayerRemover::remove(const cv::Mat& bev) {
  if (bev.type() != CV_8UC3 || bev.cols != geometry_.width_px || bev.rows != geometry_.height_px) {
    throw std::invalid_argument("specular flare remover: expected a BGR8 BEV of " +
                                std::to_string(geometry_.width_px) + "x" +
                                std::to_string(geometry_.height_px) + " (the rig's BEV), got " +
                                std::to_string(bev.cols) + "x" + std::to_string(bev.rows) +
                                " with " + std::to_string(bev.channels()) + " channel(s) of " +
                                (bev.depth() == CV_8U ? "8" : "non-8") + "-bit");
  }
  estimate_layers(bev);
  keep_flare_regions();
  subtract(bev);
}

void SpecularLayerRemover::estimate_layers(const cv::Mat& bev) {
  // Brightness (max channel, as a paint segmenter sees it) in linear units and the seen pixels.
  lin_full_.create(bev.size(), CV_32F);
  valid_full_.create(bev.size(), CV_8U);
  grey_full_.create(bev.size(), CV_8U);
  const int invalid = options_.invalid_level;
  for (int v = 0; v < bev.rows; ++v) {
    const uint8_t* in = bev.ptr<uint8_t>(v);
    float* lin = lin_full_.ptr<float>(v);
    uint8_t* ok = valid_full_.ptr<uint8_t>(v);
    uint8_t* grey = grey_full_.ptr<uint8_t>(v);
    for (int u = 0; u < bev.cols; ++u) {
      const uint8_t m = std::max(in[3 * u], std::max(in[3 * u + 1], in[3 * u + 2]));
      lin[u] = to_linear_[m];
      grey[u] = m;
      ok[u] = m > invalid ? 255 : 0;
    }
  }
  cv::resize(grey_full_, grey_, grid_, 0, 0, cv::INTER_AREA);
  cv::resize(lin_full_, lin_, grid_, 0, 0, cv::INTER_AREA);
  cv::resize(valid_full_, valid_, grid_, 0, 0, cv::INTER_AREA);
  cv::compare(valid_, 250, valid_, cv::CMP_GE);  // fully seen grid cells only

  // Unseen cells take the mean of the seen ones around them (medians below stay unbiased).
  valid_.convertTo(weight_, CV_32F, 1.0 / 255.0);
  grey_.convertTo(weighted_, CV_32F);
  weighted_ = weighted_.mul(weight_);
  const cv::Size box(floor_kernel_px_, floor_kernel_px_);
  cv::blur(weighted_, weighted_, box, cv::Point(-1, -1), cv::BORDER_REPLICATE);
  cv::blur(weight_, blur_, box, cv::Point(-1, -1), cv::BORDER_REPLICATE);
  for (int v = 0; v < grid_.height; ++v) {
    const uint8_t* ok = valid_.ptr<uint8_t>(v);
    const float* n = weighted_.ptr<float>(v);
    const float* d = blur_.ptr<float>(v);
    uint8_t* g = grey_.ptr<uint8_t>(v);
    for (int u = 0; u < grid_.width; ++u) {
      if (ok[u] == 0) {
        g[u] = d[u] > kMinWeight ? cv::saturate_cast<uint8_t>(n[u] / d[u]) : 0;
      }
    }
  }

  // Sharp edges: paint has them, flares (soft, low frequency) have not.
  cv::GaussianBlur(lin_, blur_, cv::Size(0, 0), 1.0, 1.0, cv::BORDER_REPLICATE);
  cv::absdiff(lin_, blur_, sharp_);
  cv::compare(sharp_, blur_ * options_.edge_ratio, sharp_, cv::CMP_GT);
  sharp_ &= valid_;
  if (edge_kernel_px_ > 1) {
    cv::dilate(
        sharp_, near_edge_,
        cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(edge_kernel_px_, edge_kernel_px_)));
  } else {
    sharp_.copyTo(near_edge_);
  }

  // Paint: cells clearly brighter than the local median (paint strokes are narrower than the
  // window, flares are soft and wider); replaced by that median to give a paint-free image.
  // Wide paint (zebra stripes) lifts the median: a few passes, each against the median of the
  // image with the paint found so far replaced.
  const float paint_ratio = static_cast<float>(options_.paint_ratio);
  paint_.create(grid_, CV_8U);
  paint_.setTo(0);
  // Paint contrast is measured against the floor without the flare (a flare adds light to paint
  // and floor alike): a grey opening wider than the flares.
  cv::morphologyEx(
      grey_, level_, cv::MORPH_OPEN,
      cv::getStructuringElement(cv::MORPH_RECT, cv::Size(floor_kernel_px_, floor_kernel_px_)));
  cv::blur(level_, level_, box, cv::Point(-1, -1), cv::BORDER_REPLICATE);
  grey_.copyTo(clean_);
  for (int pass = 0; pass < kPaintPasses; ++pass) {
    cv::medianBlur(clean_, median_, paint_kernel_px_);
    for (int v = 0; v < grid_.height; ++v) {
      const uint8_t* g = grey_.ptr<uint8_t>(v);
      const uint8_t* m = median_.ptr<uint8_t>(v);
      const uint8_t* l = level_.ptr<uint8_t>(v);
      const uint8_t* e = near_edge_.ptr<uint8_t>(v);
      uint8_t* p = paint_.ptr<uint8_t>(v);
      for (int u = 0; u < grid_.width; ++u) {
        const bool differs = std::abs(g[u] - m[u]) > paint_ratio * l[u] + 2.0f;
        p[u] = p[u] != 0 || (differs && e[u] != 0) ? 255 : 0;
      }
    }
    cv::dilate(paint_, dilated_, cv::Mat());
    grey_.copyTo(clean_);
    median_.copyTo(clean_, dilated_);
  }
  clean_.copyTo(grey_);

  // Background B (floor + flare): median of the paint-free image, smoothed; diffuse floor F:
  // opening of B with a `floor_window_m` square (flares are narrower), box-smoothed.
  if (cameras_grid_.empty()) {
    cv::medianBlur(grey_, median_, background_kernel_px_);
  } else {
    radial_background();
    radial_.copyTo(median_);
  }
  cv::GaussianBlur(median_, median_, cv::Size(0, 0), smooth_sigma_px_, smooth_sigma_px_,
                   cv::BORDER_REPLICATE);
  background_.create(grid_, CV_32F);
  for (int v = 0; v < grid_.height; ++v) {
    const uint8_t* m = median_.ptr<uint8_t>(v);
    float* b = background_.ptr<float>(v);
    for (int u = 0; u < grid_.width; ++u) {
      b[u] = to_linear_[m[u]];
    }
  }
  const cv::Mat square =
      cv::getStructuringElement(cv::MORPH_RECT, cv::Size(floor_kernel_px_, floor_kernel_px_));
  if (!cameras_grid_.empty() && options_.angular_window_deg > 0) {
    cv::GaussianBlur(radial_floor_, median_, cv::Size(0, 0), smooth_sigma_px_, smooth_sigma_px_,
                     cv::BORDER_REPLICATE);
    floor_.create(grid_, CV_32F);
    for (int v = 0; v < grid_.height; ++v) {
      const uint8_t* m = median_.ptr<uint8_t>(v);
      float* f = floor_.ptr<float>(v);
      for (int u = 0; u < grid_.width; ++u) {
        f[u] = to_linear_[m[u]];
      }
    }
  } else {
    cv::morphologyEx(background_, floor_, cv::MORPH_OPEN, square, cv::Point(-1, -1), 1,
                     cv::BORDER_REPLICATE);
  }
  cv::blur(floor_, floor_, box, cv::Point(-1, -1), cv::BORDER_REPLICATE);
  cv::min(floor_, background_, floor_);
  cv::max(floor_, kMinFloor, floor_);
  cv::subtract(background_, floor_, specular_);
  for (int v = 0; v < grid_.height; ++v) {
    const uint8_t* ok = valid_.ptr<uint8_t>(v);
    float* s = specular_.ptr<float>(v);
    for (int u = 0; u < grid_.width; ++u) {
      s[u] = ok[u] != 0 ? std::max(0.0f, s[u]) : 0.0f;
    }
  }
}

void SpecularLayerRemover::assign_owners() {
  // The ego region: the unseen component under the cameras' centroid; its corners split the
  // view into the four sectors of an AVM (DESIGN.md §1), each owned by the camera whose
  // azimuth is nearest the sector's direction. Without one, the camera nearest in azimuth.
  cv::Point2f centroid(0, 0);
  for (const cv::Point2f& c : cameras_grid_) {
    centroid += c * (1.0f / static_cast<float>(cameras_grid_.size()));
  }
  const int cu = std::clamp(static_cast<int>(std::lround(centroid.x)), 0, grid_.width - 1);
  const int cv_ = std::clamp(static_cast<int>(std::lround(centroid.y)), 0, grid_.height - 1);
  std::vector<float> corner_angles;
  cv::Point2f centre = centroid;
  if (valid_.at<uint8_t>(cv_, cu) == 0) {
    cv::compare(valid_, 0, dilated_, cv::CMP_EQ);
    const int n =
        cv::connectedComponentsWithStats(dilated_, labels_, stats_, centroids_, 4, CV_32S);
    const int id = labels_.at<int32_t>(cv_, cu);
    if (id > 0 && id < n) {
      const float x0 = static_cast<float>(stats_.at<int32_t>(id, cv::CC_STAT_LEFT)) - 0.5f;
      const float y0 = static_cast<float>(stats_.at<int32_t>(id, cv::CC_STAT_TOP)) - 0.5f;
      const float x1 = x0 + static_cast<float>(stats_.at<int32_t>(id, cv::CC_STAT_WIDTH));
      const float y1 = y0 + static_cast<float>(stats_.at<int32_t>(id, cv::CC_STAT_HEIGHT));
      if (x0 > 0 && y0 > 0 && x1 < grid_.width - 1 && y1 < grid_.height - 1) {
        centre = cv::Point2f(0.5f * (x0 + x1), 0.5f * (y0 + y1));
        // Corners in increasing azimuth (image axes, atan2(dv, du)).
        corner_angles = {
            std::atan2(y0 - centre.y, x1 - centre.x), std::atan2(y1 - centre.y, x1 - centre.x),
            std::atan2(y1 - centre.y, x0 - centre.x), std::atan2(y0 - centre.y, x0 - centre.x)};
      }
    }
  }
  const size_t n_cam = cameras_grid_.size();
  std::vector<float> cam_angles(n_cam);
  for (size_t c = 0; c < n_cam; ++c) {
    cam_angles[c] = std::atan2(cameras_grid_[c].y - centre.y, cameras_grid_[c].x - centre.x);
  }
  auto nearest_camera = [&](float angle) {
    int best = 0;
    float best_d = 10.0f;
    for (size_t c = 0; c < n_cam; ++c) {
      const float d =
          std::abs(std::remainder(angle - cam_angles[c], 2.0f * static_cast<float>(kPi)));
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(c);
      }
    }
    return best;
  };
  // Sector k spans corner k to corner k + 1 (azimuth increasing); its direction is its
  // bisector. Sector 3 (from the top-left corner, through −π, to the top-right) wraps.
  std::array<int, 4> sector_owner{};
  if (!corner_angles.empty()) {
    for (int k = 0; k < 4; ++k) {
      const float a = corner_angles[k];
      float b = corner_angles[(k + 1) % 4];
      if (b < a) {
        b += 2.0f * static_cast<float>(kPi);
      }
      sector_owner[k] = nearest_camera(0.5f * (a + b));
    }
  }
  owner_.create(grid_, CV_8U);
  for (int v = 0; v < grid_.height; ++v) {
    uint8_t* o = owner_.ptr<uint8_t>(v);
    for (int u = 0; u < grid_.width; ++u) {
      const float angle =
          std::atan2(static_cast<float>(v) - centre.y, static_cast<float>(u) - centre.x);
      if (corner_angles.empty()) {
        o[u] = static_cast<uint8_t>(nearest_camera(angle));
        continue;
      }
      int k = 3;
      for (int j = 0; j < 3; ++j) {
        if (angle >= corner_angles[j] && angle < corner_angles[j + 1]) {
          k = j;
        }
      }
      o[u] = static_cast<uint8_t>(sector_owner[k]);
    }
  }
}

void SpecularLayerRemover::radial_background() {
  assign_owners();
  radial_.create(grid_, CV_8U);
  radial_.setTo(0);
  radial_floor_.create(grid_, CV_8U);
  radial_floor_.setTo(0);
  const cv::Mat close = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(radial_close_px_, 1));
  const cv::Mat open = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(radial_open_px_, 1));
  for (size_t c = 0; c < cameras_grid_.size(); ++c) {
    cv::compare(owner_, static_cast<double>(c), dilated_, cv::CMP_EQ);
    if (cv::countNonZero(dilated_) == 0) {
      continue;
    }
    cv::remap(grey_, polar_, to_polar_x_[c], to_polar_y_[c], cv::INTER_LINEAR,
              cv::BORDER_REPLICATE);
    if (radial_close_px_ > 1) {
      cv::morphologyEx(polar_, polar_, cv::MORPH_CLOSE, close, cv::Point(-1, -1), 1,
                       cv::BORDER_REPLICATE);
    }
    if (radial_open_px_ > 1) {
      cv::morphologyEx(polar_, polar_, cv::MORPH_OPEN, open, cv::Point(-1, -1), 1,
                       cv::BORDER_REPLICATE);
    }
    cv::remap(polar_, radial_all_, from_polar_x_[c], from_polar_y_[c], cv::INTER_LINEAR,
              cv::BORDER_REPLICATE);
    radial_all_.copyTo(radial_, dilated_);
    if (angular_px_[c] > 1) {
      // Streaks are narrow across the azimuth, the lamps' diffuse glow is not.
      cv::morphologyEx(polar_, polar_floor_, cv::MORPH_OPEN,
                       cv::getStructuringElement(cv::MORPH_RECT, cv::Size(1, angular_px_[c])),
                       cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
      cv::remap(polar_floor_, radial_all_, from_polar_x_[c], from_polar_y_[c], cv::INTER_LINEAR,
                cv::BORDER_REPLICATE);
      radial_all_.copyTo(radial_floor_, dilated_);
    }
  }
}

void SpecularLayerRemover::label_regions(const cv::Mat& mask, const cv::Mat& edge, float seed) {
  const int n = cv::connectedComponentsWithStats(mask, labels_, stats_, centroids_, 8, CV_32S);
  // A region's boundary: paint ends at sharp edges, a flare fades out on bare floor.
  cv::erode(mask, boundary_, cv::Mat());
  cv::subtract(mask, boundary_, boundary_);
  seed_.assign(n, 0);
  boundary_count_.assign(n, 0);
  sharp_count_.assign(n, 0);
  keep_.assign(n, 0);
  for (int v = 0; v < grid_.height; ++v) {
    const int32_t* l = labels_.ptr<int32_t>(v);
    const float* s = seed > 0 ? specular_.ptr<float>(v) : nullptr;
    const float* f = floor_.ptr<float>(v);
    const uint8_t* b = boundary_.ptr<uint8_t>(v);
    const uint8_t* e = edge.ptr<uint8_t>(v);
    for (int u = 0; u < grid_.width; ++u) {
      if (l[u] > 0) {
        seed_[l[u]] |= s != nullptr && s[u] > seed * f[u] ? 1 : 0;
        if (b[u] != 0) {
          ++boundary_count_[l[u]];
          sharp_count_[l[u]] += e[u] != 0 ? 1 : 0;
        }
      }
    }
  }
}

void SpecularLayerRemover::keep_flare_regions() {
  const float ratio = static_cast<float>(options_.flare_ratio);
  candidates_.create(grid_, CV_8U);
  for (int v = 0; v < grid_.height; ++v) {
    const float* s = specular_.ptr<float>(v);
    const float* f = floor_.ptr<float>(v);
    uint8_t* c = candidates_.ptr<uint8_t>(v);
    for (int u = 0; u < grid_.width; ++u) {
      c[u] = s[u] > ratio * f[u] ? 255 : 0;
    }
  }
  label_regions(candidates_, near_edge_, static_cast<float>(options_.seed_ratio));
  const int n = static_cast<int>(keep_.size());
  for (int i = 1; i < n; ++i) {
    const double area = stats_.at<int32_t>(i, cv::CC_STAT_AREA);
    keep_[i] = seed_[i] != 0 && area >= min_area_px_ &&
                       sharp_count_[i] <= options_.max_sharp_fraction * boundary_count_[i]
                   ? 1
                   : 0;
  }
  for (int v = 0; v < grid_.height; ++v) {
    const int32_t* l = labels_.ptr<int32_t>(v);
    uint8_t* c = candidates_.ptr<uint8_t>(v);
    for (int u = 0; u < grid_.width; ++u) {
      c[u] = keep_[l[u]] != 0 ? 255 : 0;
    }
  }
  // The kept regions, grown and feathered so that the subtraction fades out without a step (a
  // step would be a sharp edge, i.e. paint, to a segmenter).
  const int grow = odd_at_least_3(4.0 * smooth_sigma_px_);
  cv::dilate(candidates_, candidates_,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(grow, grow)));
  candidates_.convertTo(weight_, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(weight_, weight_, cv::Size(0, 0), 2.0 * smooth_sigma_px_, 2.0 * smooth_sigma_px_,
                   cv::BORDER_REPLICATE);
  cv::multiply(specular_, weight_, specular_kept_);
}

void SpecularLayerRemover::subtract(const cv::Mat& bev) {
  const cv::Size full = bev.size();
  cv::resize(specular_kept_, specular_full_, full, 0, 0, cv::INTER_LINEAR);
  cv::resize(floor_, floor_full_, full, 0, 0, cv::INTER_LINEAR);
  bev.copyTo(cleaned_);
  mask_.create(full, CV_8U);
  mask_.setTo(0);
  const float ratio = static_cast<float>(options_.flare_ratio);
  const float paint_gloss = static_cast<float>(options_.paint_gloss);
  const float rho = static_cast<float>(options_.paint_contrast);
  const float min_contrast = 0.1f * (rho - 1.0f);
  const float steps = static_cast<float>(kGammaSteps - 1);
  for (int v = 0; v < full.height; ++v) {
    const float* s = specular_full_.ptr<float>(v);
    const float* f = floor_full_.ptr<float>(v);
    const float* lin = lin_full_.ptr<float>(v);
    const uint8_t* ok = valid_full_.ptr<uint8_t>(v);
    uint8_t* out = cleaned_.ptr<uint8_t>(v);
    uint8_t* m = mask_.ptr<uint8_t>(v);
    for (int u = 0; u < full.width; ++u) {
      if (s[u] <= 0.0f || ok[u] == 0) {
        continue;
      }
      // Paint fraction a of the pixel from lin = (1 + a (rho - 1)) F + (1 - a (1 - g_p)) S: paint
      // keeps its contrast (it reflects only paint_gloss of the flare), floor returns to F.
      // Under a strong flare (S > (rho - 1) F / (1 - g_p)) paint is darker than the floor around
      // it, so the contrast is signed; where it vanishes the pixel counts as floor.
      const float contrast = (rho - 1.0f) * f[u] - (1.0f - paint_gloss) * s[u];
      float a = std::abs(contrast) < min_contrast * f[u]
                    ? 0.0f
                    : std::clamp((lin[u] - f[u] - s[u]) / contrast, 0.0f, 1.0f);
      a = std::clamp((a - kPaintLow) / (kPaintHigh - kPaintLow), 0.0f, 1.0f);
      const float g = 1.0f - (1.0f - paint_gloss) * a;
      const float specular = g * s[u];
      for (int k = 0; k < 3; ++k) {
        const float value = std::max(0.0f, to_linear_[out[3 * u + k]] - specular);
        out[3 * u + k] = to_gamma_[static_cast<int>(std::min(1.0f, value) * steps + 0.5f)];
      }
      m[u] = specular > ratio * std::max(kMinFloor, lin[u] - specular) ? 255 : 0;
    }
  }
}

}  // namespace avm::flare
