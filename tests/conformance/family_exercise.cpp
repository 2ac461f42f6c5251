// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "family_exercise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "avm/sdk/sdk.h"

namespace avm::conformance {
namespace {

template <typename T>
void append(std::string* out, const T& value) {
  out->append(reinterpret_cast<const char*>(&value), sizeof value);
}

void append_image(std::string* out, const avm_image_view& view) {
  append(out, view.width);
  append(out, view.height);
  append(out, view.format);
  if (view.data == nullptr) {
    return;
  }
  const size_t row = static_cast<size_t>(view.width) * sdk::bytes_per_pixel(view.format);
  for (int32_t r = 0; r < view.height; ++r) {
    out->append(
        reinterpret_cast<const char*>(view.data) + static_cast<size_t>(r) * view.stride_bytes, row);
  }
}

// A BEV-like test picture: a gradient, a bright stripe and a checker patch.
sdk::Image test_image(avm_pixel_format format, int32_t width = 160, int32_t height = 120) {
  sdk::Image image(width, height, format);
  const int bpp = sdk::bytes_per_pixel(format);
  for (int32_t r = 0; r < image.height(); ++r) {
    for (int32_t c = 0; c < image.width(); ++c) {
      int v = (r + c) % 96;
      if (c >= 70 && c < 78) {
        v = 240;
      }
      if (r > 80 && c < 40 && ((r / 8 + c / 8) % 2 == 0)) {
        v = 200;
      }
      for (int k = 0; k < bpp; ++k) {
        image.row(r)[c * bpp + k] = static_cast<uint8_t>(v + 5 * k);
      }
    }
  }
  image.set_stamp_ns(1'000'000'000);
  return image;
}

std::string exercise_camera(const sdk::CameraModel& model) {
  std::string out;
  const sdk::ImageSize size = model.image_size();
  append(&out, size);
  EXPECT_GT(size.width, 0);
  EXPECT_GT(size.height, 0);
  // Points on a sphere of directions, including behind the camera.
  std::vector<double> points;
  for (int i = 0; i <= 12; ++i) {
    for (int j = 0; j < 24; ++j) {
      const double theta = M_PI * i / 12.0, phi = 2.0 * M_PI * j / 24.0;
      const double range = 0.5 + 0.25 * j;
      points.insert(points.end(),
                    {range * std::sin(theta) * std::cos(phi),
                     range * std::sin(theta) * std::sin(phi), range * std::cos(theta)});
    }
  }
  const size_t n = points.size() / 3;
  std::vector<double> uv(2 * n);
  std::vector<uint8_t> valid(n);
  model.project(points.data(), n, uv.data(), valid.data());
  out.append(reinterpret_cast<const char*>(uv.data()), uv.size() * sizeof(double));
  out.append(reinterpret_cast<const char*>(valid.data()), valid.size());

  // Identity: for a valid pixel, project(s · unproject(uv)) == uv, and rays are unit length.
  for (int32_t v = 0; v < size.height; v += std::max(1, size.height / 8)) {
    for (int32_t u = 0; u < size.width; u += std::max(1, size.width / 8)) {
      sdk::Vec3 ray{};
      if (!model.unproject({double(u), double(v)}, &ray)) {
        continue;
      }
      EXPECT_NEAR(std::hypot(ray[0], ray[1], ray[2]), 1.0, 1e-9) << "pixel " << u << "," << v;
      sdk::Vec2 back{};
      if (!model.project({3.0 * ray[0], 3.0 * ray[1], 3.0 * ray[2]}, &back)) {
        ADD_FAILURE() << "unprojected ray of pixel " << u << "," << v << " does not project";
        continue;
      }
      EXPECT_NEAR(back[0], u, 1e-6);
      EXPECT_NEAR(back[1], v, 1e-6);
    }
  }
  return out;
}

}  // namespace

std::optional<std::string> exercise(const plugin::PluginInstance& instance, const sdk::Rig& rig) {
  std::string out;
  const int32_t bev_width = rig.bev.width_px;
  const int32_t bev_height = rig.bev.height_px;
  switch (instance.library().info().family) {
    case AVM_FAMILY_CAMERA_MODEL:
      return exercise_camera(instance.client<sdk::CameraModel, avm_camera_model_table>());
    case AVM_FAMILY_SEGMENTER: {
      const auto segmenter = instance.client<sdk::Segmenter, avm_segmenter_table>();
      for (const auto format : {AVM_PIXEL_BGR8, AVM_PIXEL_GRAY8}) {
        const sdk::Image image = test_image(format, bev_width, bev_height);
        const avm_image_view labels = segmenter.segment(image.view());
        EXPECT_EQ(labels.format, AVM_PIXEL_LABEL8);
        EXPECT_EQ(labels.width, image.width());
        EXPECT_EQ(labels.height, image.height());
        append_image(&out, labels);
      }
      return out;
    }
    case AVM_FAMILY_FLARE_REMOVER: {
      const auto remover = instance.client<sdk::FlareRemover, avm_flare_remover_table>();
      const sdk::Image image = test_image(AVM_PIXEL_BGR8, bev_width, bev_height);
      const sdk::FlareRemoval result = remover.remove(image.view());
      EXPECT_EQ(result.bev.width, image.width());
      EXPECT_EQ(result.bev.height, image.height());
      append_image(&out, result.bev);
      append_image(&out, result.mask);
      return out;
    }
    case AVM_FAMILY_STITCHER: {
      const auto stitcher = instance.client<sdk::Stitcher, avm_stitcher_table>();
      std::vector<sdk::Image> images;
      std::vector<avm_image_view> views;
      for (const sdk::RigCamera& camera : rig.cameras) {
        images.push_back(test_image(AVM_PIXEL_BGR8, camera.width, camera.height));
      }
      for (const sdk::Image& image : images) {
        views.push_back(image.view());
      }
      const avm_image_view bev = stitcher.stitch(views.data(), views.size());
      EXPECT_EQ(bev.width, bev_width);
      EXPECT_EQ(bev.height, bev_height);
      append_image(&out, bev);
      return out;
    }
    default:
      // Fusion modes, matchers, loop detectors and sources get their workloads with
      // their first real plugins (their tables are provisional until then).
      return std::nullopt;
  }
}

}  // namespace avm::conformance
