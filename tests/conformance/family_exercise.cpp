// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "family_exercise.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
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

// Two seconds standing still, then two seconds of a slow left turn: IMU at 200 Hz (gravity on z,
// the turn's yaw rate), wheels at 50 Hz (rear pair faster on the right); predictions,
// pre-integration (where the mode provides it) and state after each second.
std::string exercise_fusion(const sdk::FusionMode& fusion) {
  std::string out;
  constexpr int64_t kMs = 1'000'000;
  const auto moving = [](int64_t t_ms) { return t_ms >= 2000; };
  std::array<int64_t, 4> ticks{0, 0, 0, 0};
  for (int64_t t_ms = 0; t_ms <= 4000; t_ms += 5) {
    avm_imu_sample imu{};
    imu.stamp_ns = t_ms * kMs;
    imu.accel[2] = 9.81;
    imu.gyro[2] = moving(t_ms) ? 0.1 : 0.0;
    fusion.add_imu(imu);
    if (t_ms % 20 == 0) {
      if (moving(t_ms)) {
        ticks[0] += 2, ticks[1] += 2, ticks[2] += 2, ticks[3] += 3;
      }
      avm_wheel_sample wheels{};
      wheels.stamp_ns = t_ms * kMs;
      std::copy(ticks.begin(), ticks.end(), wheels.ticks);
      wheels.valid_mask = 0xF;
      fusion.add_wheels(wheels);
    }
    if (t_ms % 1000 == 0 && t_ms > 0) {
      append(&out, fusion.predict(t_ms * kMs));
      try {
        append(&out, fusion.preintegrate((t_ms - 1000) * kMs, t_ms * kMs));
        append(&out, fusion.state());
      } catch (const sdk::Error& e) {
        // Not provided, or not yet possible (the imu mode waits for its standstill): part of
        // the output, so that it too must repeat.
        EXPECT_TRUE(e.status() == AVM_ERROR_UNSUPPORTED || e.status() == AVM_ERROR_RUNTIME)
            << e.what();
        append(&out, e.status());
      }
    }
  }
  return out;
}

// A target of four marking lines (two classes) and the same scene seen from a pose 0.1 m and
// 2° off the guess.
std::string exercise_matcher(const sdk::Matcher& matcher) {
  std::vector<avm_point> target;
  const auto add_line = [&](double x0, double y0, double dx, double dy, uint8_t class_id) {
    for (int i = 0; i <= 100; ++i) {
      avm_point p{};
      p.x = static_cast<float>(x0 + dx * i / 100.0);
      p.y = static_cast<float>(y0 + dy * i / 100.0);
      p.weight = 1.0f;
      p.class_id = class_id;
      target.push_back(p);
    }
  };
  add_line(-4.0, 1.5, 8.0, 0.0, 1);
  add_line(-4.0, -1.5, 8.0, 0.0, 1);
  add_line(1.0, 1.5, 0.0, 3.0, 2);
  add_line(-2.0, -4.5, 0.0, 3.0, 2);
  const double yaw = 2.0 * M_PI / 180.0, c = std::cos(yaw), s = std::sin(yaw);
  std::vector<avm_point> source = target;
  for (avm_point& p : source) {  // source = T_target_source⁻¹ · target, T = (0.1, 0, 2°)
    const double x = p.x - 0.1, y = p.y;
    p.x = static_cast<float>(c * x + s * y);
    p.y = static_cast<float>(-s * x + c * y);
  }
  matcher.set_target(avm_point_cloud_view{0, target.data(), target.size()});
  const avm_pose guess{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0, 1.0}};
  const avm_match_result r =
      matcher.match_target(avm_point_cloud_view{1, source.data(), source.size()}, guess);
  std::string out;
  append(&out, r);
  const avm_match_result once = matcher.match(avm_point_cloud_view{1, source.data(), source.size()},
                                              avm_point_cloud_view{0, target.data(), target.size()},
                                              guess);
  EXPECT_EQ(std::memcmp(&once, &r, sizeof(r)), 0) << "match() differs from set_target + match_target";
  return out;
}

avm_point floor_point(double x, double y, uint8_t class_id) {
  avm_point p{};
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  p.weight = 1.0f;
  p.class_id = class_id;
  return p;
}

// A painted place in its own frame, sampled every 0.05 m with no randomness: lane lines
// (class 1) at y = ±3 and slot lines (2) every 2.5 m for x in [-10, 10], and, when `landmarks`,
// a zebra crossing (3) and an arrow (4) near the origin. Seen from T = (x, y, yaw) it is
// expressed in that frame (p_T = T⁻¹ · p).
std::vector<avm_point> painted_place(bool landmarks, double x, double y, double yaw) {
  std::vector<avm_point> out;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const auto add = [&](double x0, double y0, double x1, double y1, uint8_t class_id) {
    const double length = std::hypot(x1 - x0, y1 - y0);
    const int n = static_cast<int>(length / 0.05);
    for (int i = 0; i <= n; ++i) {
      const double px = x0 + (x1 - x0) * i / n - x, py = y0 + (y1 - y0) * i / n - y;
      out.push_back(floor_point(c * px + s * py, -s * px + c * py, class_id));
    }
  };
  for (const double side : {-1.0, 1.0}) {
    add(-10.0, 3.0 * side, 10.0, 3.0 * side, 1);
    for (double sx = -10.0; sx <= 10.0; sx += 2.5) {
      add(sx, 3.3 * side, sx, 7.0 * side, 2);
    }
  }
  if (landmarks) {
    for (int k = 0; k < 5; ++k) {
      add(-1.6 + 0.8 * k, -2.5, -1.6 + 0.8 * k, 2.5, 3);
      add(-1.5 + 0.8 * k, -2.5, -1.5 + 0.8 * k, 2.5, 3);
    }
    add(4.0, -1.2, 7.0, -1.2, 4);
    add(7.0, -0.6, 8.2, -1.2, 4);
    add(7.0, -1.8, 8.2, -1.2, 4);
  }
  return out;
}

avm_pose planar_pose(double x, double y, double yaw) {
  return {{x, y, 0.0}, {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)}};
}

// Three submaps of the place with landmarks (at slightly different poses), one of its lines
// only, two far away; update_poses moves one; keyframes: at the place 0.8 m / 2° off its
// estimate, and one of lines only. Every row of every detect, byte for byte.
std::optional<std::string> exercise_loop_detector(sdk::LoopDetector detector,
                                                  const ExerciseContext& context,
                                                  std::string* skip) {
  const plugin::PluginLibrary* matcher_library =
      context.registry.find(AVM_FAMILY_MATCHER, "icp_line");
  for (const auto& p : context.registry.plugins()) {
    if (matcher_library == nullptr && p.info().family == AVM_FAMILY_MATCHER) {
      matcher_library = &p;
    }
  }
  if (matcher_library == nullptr) {
    *skip = "a loop detector composes a matcher, and no matcher plugin was discovered";
    return std::nullopt;
  }
  plugin::InstanceOptions options;
  options.instance_name = "conformance.matcher";
  context.composed->push_back(
      context.registry.create(AVM_FAMILY_MATCHER, matcher_library->info().name, {}, options));
  const plugin::PluginInstance& matcher = context.composed->back();
  detector.set_matcher(matcher.table<avm_matcher_table>(), matcher.handle());

  const std::vector<avm_point> rich = painted_place(true, 0.0, 0.0, 0.0);
  const std::vector<avm_point> plain = painted_place(false, 0.0, 0.0, 0.0);
  detector.add_submap(1, {0, rich.data(), rich.size()}, planar_pose(0.0, 0.0, 0.0));
  detector.add_submap(2, {0, plain.data(), plain.size()}, planar_pose(0.5, 0.2, 0.0));
  detector.add_submap(3, {0, rich.data(), rich.size()}, planar_pose(0.3, -0.4, 0.01));
  detector.add_submap(4, {0, rich.data(), rich.size()}, planar_pose(-30.0, 0.0, 0.0));
  detector.add_submap(5, {0, rich.data(), rich.size()}, planar_pose(500.0, 0.0, 0.0));
  detector.add_submap(6, {0, rich.data(), rich.size()}, planar_pose(900.0, 0.0, 0.0));
  // Two more far away, so that 1..4 stay candidates under the default exclude_recent_submaps 4.
  detector.add_submap(7, {0, rich.data(), rich.size()}, planar_pose(1300.0, 0.0, 0.0));
  detector.add_submap(8, {0, rich.data(), rich.size()}, planar_pose(1700.0, 0.0, 0.0));
  detector.update_poses({3}, {planar_pose(0.1, -0.2, 0.0)});

  std::string out;
  const auto detect = [&](int64_t id, const std::vector<avm_point>& points, const avm_pose& T) {
    for (const avm_loop_candidate& row :
         detector.detect(id, {id, points.data(), points.size()}, T)) {
      append(&out, row);
    }
    append(&out, id);
  };
  const double yaw = 2.0 * M_PI / 180.0;
  const std::vector<avm_point> at_place = painted_place(true, 1.0, 0.3, 0.05);
  detect(10, at_place, planar_pose(1.0 + 0.6, 0.3 - 0.5, 0.05 + yaw));
  detect(11, painted_place(false, 1.0, 0.3, 0.05), planar_pose(1.5, 0.0, 0.05));
  detect(10, at_place, planar_pose(1.0 + 0.6, 0.3 - 0.5, 0.05 + yaw));  // the same keyframe again
  return out;
}

}  // namespace

std::optional<std::string> exercise(const plugin::PluginInstance& instance,
                                    const ExerciseContext& context, std::string* skip) {
  std::string out;
  const sdk::Rig& rig = context.rig;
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
    case AVM_FAMILY_FUSION_MODE:
      return exercise_fusion(instance.client<sdk::FusionMode, avm_fusion_mode_table>());
    case AVM_FAMILY_MATCHER:
      return exercise_matcher(instance.client<sdk::Matcher, avm_matcher_table>());
    case AVM_FAMILY_LOOP_DETECTOR:
      return exercise_loop_detector(instance.client<sdk::LoopDetector, avm_loop_detector_table>(),
                                    context, skip);
    default:
      // Sources get their workload with their first real plugin (its table is provisional
      // until then).
      *skip =
          std::string(sdk::family_name(instance.library().info().family)) + " has no exercise yet";
      return std::nullopt;
  }
}

}  // namespace avm::conformance
