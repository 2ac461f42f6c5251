// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/io/map_image.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "framework/io/png_file.h"

namespace avm::io {
namespace {

std::string number(double value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), result.ptr);
}

struct Extent {
  double x_min = std::numeric_limits<double>::infinity();
  double x_max = -std::numeric_limits<double>::infinity();
  double y_min = std::numeric_limits<double>::infinity();
  double y_max = -std::numeric_limits<double>::infinity();

  bool empty() const { return x_min > x_max; }
  void add(double x, double y) {
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  }
};

// Calls visit(x_map, y_map, class_id) for every drawn point (class ≠ 0), in drawing order
// (for_each_point_in_map). The extent pass and the drawing pass both use it, so they see the
// same doubles.
template <typename Visit>
void for_each_drawn_point(const GlobalMap& map, Visit visit) {
  for_each_point_in_map(map, [&](double x, double y, const MapPoint& p) {
    if (p.class_id != 0) visit(x, y, p.class_id);
  });
}

cv::Scalar scalar(const Bgr& bgr) { return cv::Scalar(bgr[0], bgr[1], bgr[2]); }

}  // namespace

std::vector<std::string> map_image_options_problems(const MapImageOptions& options) {
  std::vector<std::string> problems;
  if (!std::isfinite(options.metres_per_pixel) || options.metres_per_pixel <= 0.0) {
    problems.push_back("metres_per_pixel = " + number(options.metres_per_pixel) +
                       ": must be finite and > 0 [m/px]");
  }
  if (!std::isfinite(options.margin_m) || options.margin_m < 0.0) {
    problems.push_back("margin_m = " + number(options.margin_m) + ": must be finite and >= 0 [m]");
  }
  if (options.max_side_px < 16 || options.max_side_px > kMapImageMaxSidePxLimit) {
    problems.push_back("max_side_px = " + std::to_string(options.max_side_px) +
                       ": must be in 16.." + std::to_string(kMapImageMaxSidePxLimit) + " [px]");
  }
  return problems;
}

Bgr map_class_colour_bgr(uint8_t class_id) {
  return class_id == 0 ? kMapBackgroundBgr : class_colour_bgr(class_id);
}

std::array<int64_t, 2> MapTopView::pixel_of(double x_map, double y_map) const {
  return {std::llround((x_map - x_min_m) / metres_per_pixel),
          std::llround((y_max_m - y_map) / metres_per_pixel)};
}

MapTopView render_map_top_view(const GlobalMap& map, const MapImageOptions& options) {
  if (const std::vector<std::string> problems = map_image_options_problems(options);
      !problems.empty()) {
    std::string message = "map image options:";
    for (const std::string& problem : problems) {
      message += " " + problem + ";";
    }
    message.pop_back();
    throw std::invalid_argument(message);
  }
  validate_map(map);

  Extent extent;
  for_each_drawn_point(map, [&extent](double x, double y, uint8_t) { extent.add(x, y); });
  for (const MapKeyframe& keyframe : map.keyframes) {
    extent.add(keyframe.T_map_keyframe.x, keyframe.T_map_keyframe.y);
  }
  for (const MapSubmap& submap : map.submaps) {
    extent.add(submap.T_map_submap.x, submap.T_map_submap.y);
  }
  if (extent.empty()) {
    extent.add(0.0, 0.0);
  }

  MapTopView view;
  view.x_min_m = extent.x_min - options.margin_m;
  view.y_max_m = extent.y_max + options.margin_m;
  // The same expressions as pixel_of, so that every drawn point lands inside (rounding is
  // monotonic).
  const double width_m = (extent.x_max + options.margin_m) - view.x_min_m;
  const double height_m = view.y_max_m - (extent.y_min - options.margin_m);
  if (!std::isfinite(width_m) || !std::isfinite(height_m)) {
    throw std::invalid_argument("map image: the map's extent x [" + number(extent.x_min) + ", " +
                                number(extent.x_max) + "], y [" + number(extent.y_min) + ", " +
                                number(extent.y_max) + "] m is too large to draw");
  }
  double scale = options.metres_per_pixel;
  const auto sides = [&](double s) {
    return std::array<double, 2>{std::round(width_m / s) + 1.0, std::round(height_m / s) + 1.0};
  };
  while (std::max(sides(scale)[0], sides(scale)[1]) > options.max_side_px) {
    scale *= 2.0;
  }
  view.metres_per_pixel = scale;
  const int width = static_cast<int>(sides(scale)[0]);
  const int height = static_cast<int>(sides(scale)[1]);

  sdk::Image& image = view.image;
  image.reset(width, height, AVM_PIXEL_BGR8);
  for (int r = 0; r < height; ++r) {
    uint8_t* row = image.row(r);
    for (size_t c = 0; c < static_cast<size_t>(width); ++c) {
      std::copy(kMapBackgroundBgr.begin(), kMapBackgroundBgr.end(), row + 3 * c);
    }
  }

  std::array<Bgr, 256> palette{};
  for (size_t id = 0; id < palette.size(); ++id) {
    palette[id] = map_class_colour_bgr(static_cast<uint8_t>(id));
  }
  for_each_drawn_point(map, [&](double x, double y, uint8_t class_id) {
    const auto [u, v] = view.pixel_of(x, y);
    if (u >= 0 && u < width && v >= 0 && v < height) {  // always, by construction
      const Bgr& colour = palette[class_id];
      std::copy(colour.begin(), colour.end(), image.row(static_cast<int32_t>(v)) + 3 * u);
    }
  });

  cv::Mat canvas(height, width, CV_8UC3, image.data(), static_cast<size_t>(image.stride_bytes()));
  const auto point_of = [&view](double x, double y) {
    const auto [u, v] = view.pixel_of(x, y);
    return cv::Point(static_cast<int>(u), static_cast<int>(v));
  };
  for (const MapSubmap& submap : map.submaps) {
    cv::circle(canvas, point_of(submap.T_map_submap.x, submap.T_map_submap.y),
               kMapSubmapOriginRadiusPx, scalar(kMapSubmapOriginBgr), 1, cv::LINE_8);
  }
  for (size_t i = 0; i < map.keyframes.size(); ++i) {
    const PlanarPose& T = map.keyframes[i].T_map_keyframe;
    const PlanarPose& T_previous = map.keyframes[i == 0 ? 0 : i - 1].T_map_keyframe;
    cv::line(canvas, point_of(T_previous.x, T_previous.y), point_of(T.x, T.y),
             scalar(kMapTrajectoryBgr), 1, cv::LINE_8);
  }
  return view;
}

void write_map_png(const GlobalMap& map, const std::filesystem::path& path,
                   const MapImageOptions& options) {
  const MapTopView view = render_map_top_view(map, options);
  std::vector<uint8_t> png;
  encode_png(view.image.view(), &png);
  write_file(path, png.data(), png.size());
}

}  // namespace avm::io
