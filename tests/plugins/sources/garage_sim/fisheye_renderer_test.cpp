// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The fisheye images as a user of the simulator sees them: an independent geometry check
// against the camera model (small bright discs at known floor positions are found where the
// model projects them, across the valid region, beyond 90° from the axis too), byte-identical
// output for any thread count, and frame times. The rig is configs/rigs/sim_garage.yaml's,
// its fisheyes created through the plugin registry (kannala_brandt).
#include "plugins/sources/garage_sim/sim/fisheye_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "plugins/sources/garage_sim/sim/render_params.h"
#include "tests/plugins/sources/garage_sim/render_test_support.h"

namespace avm::sim {
namespace {

using testing::sim_cameras;
using testing::small_garage;
using testing::vehicle_at;

constexpr double kDiscRadius = 0.08;  // [m]

Polygon disc(const Eigen::Vector2d& centre) {
  Polygon p;
  for (int k = 0; k < 64; ++k) {
    const double a = 2.0 * M_PI * k / 64;
    p.emplace_back(centre + kDiscRadius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}

struct DiscTarget {
  Eigen::Vector2d p_base;
  Eigen::Vector2d expected_uv;  // the disc's image centroid by the camera model
  double theta_deg = 0.0;       // of the disc centre from the optical axis
  cv::Rect window;
};

constexpr int kMargin = 4;  // [px] around a disc's image

// The pixel window around the image of the disc at floor point `centre` (base_link), from 32
// points 3 cm outside its rim, widened by kMargin; false if a point does not project.
bool image_window(const SimCamera& cam, const Eigen::Vector2d& centre, cv::Rect* window) {
  const Eigen::Isometry3d T_cam_base = cam.T_base_cam.inverse();
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (int k = 0; k < 32; ++k) {
    const double a = 2.0 * M_PI * k / 32;
    const Eigen::Vector2d p =
        centre + (kDiscRadius + 0.03) * Eigen::Vector2d(std::cos(a), std::sin(a));
    Eigen::Vector2d uv;
    if (!cam.project(T_cam_base * Eigen::Vector3d(p.x(), p.y(), 0.0), &uv)) {
      return false;
    }
    lo = lo.cwiseMin(uv);
    hi = hi.cwiseMax(uv);
  }
  const int u0 = static_cast<int>(std::floor(lo.x())) - kMargin;
  const int v0 = static_cast<int>(std::floor(lo.y())) - kMargin;
  const int u1 = static_cast<int>(std::ceil(hi.x())) + kMargin;
  const int v1 = static_cast<int>(std::ceil(hi.y())) + kMargin;
  *window = cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1);
  return true;
}

// The centroid of the disc's image by the model alone: the area-weighted mean of the pixels of
// 1600 floor points spread uniformly over the disc, each weighted by the local area scale of
// the projection (|det| of its Jacobian on the floor, by central differences). This is what an
// intensity-weighted centroid of a uniformly bright disc measures; it differs from the
// projection of the centre by perspective (up to ~0.1 px here at grazing views).
bool model_centroid(const SimCamera& cam, const Eigen::Vector2d& centre, DiscTarget* target) {
  const Eigen::Isometry3d T_cam_base = cam.T_base_cam.inverse();
  const auto project = [&](const Eigen::Vector2d& p, Eigen::Vector2d* uv) {
    return cam.project(T_cam_base * Eigen::Vector3d(p.x(), p.y(), 0.0), uv);
  };
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0.0;
  constexpr int kRings = 40, kSpokes = 40;
  constexpr double h = 1e-4;
  for (int r = 0; r < kRings; ++r) {
    for (int s = 0; s < kSpokes; ++s) {
      // Equal-area rings.
      const double rho = kDiscRadius * std::sqrt((r + 0.5) / kRings);
      const double a = 2.0 * M_PI * (s + 0.5 * (r % 2)) / kSpokes;
      const Eigen::Vector2d p = centre + rho * Eigen::Vector2d(std::cos(a), std::sin(a));
      Eigen::Vector2d uv, ux0, ux1, uy0, uy1;
      if (!project(p, &uv) || !project(p + Eigen::Vector2d(-h, 0), &ux0) ||
          !project(p + Eigen::Vector2d(h, 0), &ux1) || !project(p + Eigen::Vector2d(0, -h), &uy0) ||
          !project(p + Eigen::Vector2d(0, h), &uy1)) {
        return false;
      }
      const Eigen::Vector2d jx = (ux1 - ux0) / (2 * h), jy = (uy1 - uy0) / (2 * h);
      const double area = std::abs(jx.x() * jy.y() - jx.y() * jy.x());
      sum += area * uv;
      weight += area;
    }
  }
  if (!image_window(cam, centre, &target->window)) {
    return false;
  }
  const int u0 = target->window.x, v0 = target->window.y;
  const int u1 = u0 + target->window.width - 1, v1 = v0 + target->window.height - 1;
  if (u0 < 0 || v0 < 0 || u1 >= cam.width || v1 >= cam.height) {
    return false;
  }
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      if (cam.ray_valid[static_cast<size_t>(v) * cam.width + u] == 0) {
        return false;  // the disc's window touches the edge of the valid region
      }
    }
  }
  const double extent = std::min(target->window.width, target->window.height) - 2.0 * kMargin;
  if (extent < 5.0) {
    return false;  // a disc of a few pixels: sampling, not geometry, would dominate
  }
  target->expected_uv = sum / weight;
  const Eigen::Vector3d p_cam = T_cam_base * Eigen::Vector3d(centre.x(), centre.y(), 0.0);
  target->theta_deg = std::acos(p_cam.normalized().z()) * 180.0 / M_PI;
  return true;
}

// Each camera images a grid of discs (0.08 m radius, white paint on dark bare floor, 1.4 m
// apart) without lamps, noise, vignetting, gamma or the ego body; the intensity-weighted
// centroid of each disc (above the window's border median) is compared with the camera model's
// image centroid of the disc. Only discs at least 5 px across whose window holds no other disc
// count. Measured: max error 0.165 px over 210 discs, 0.081 px over the 44 beyond 90°; bound:
// the 0.25 px (1.5× measured). garage_sim_fisheye_renderer_test.
TEST(FisheyeRenderer, BrightDiscsAreImagedWhereTheCameraModelProjectsThem) {
  std::vector<SimCamera> cameras = sim_cameras(1.0);
  const VehicleState state = vehicle_at(20.0, 15.0, 0.3);
  const Eigen::Isometry3d& T_world_base = state.T_world_base;
  World world;
  world.seed = 7;
  world.length_m = 40.0;
  world.width_m = 30.0;
  std::vector<std::vector<DiscTarget>> targets(cameras.size());
  std::vector<std::vector<cv::Rect>> windows(cameras.size());  // of every disc in view
  for (double x = -7.0; x <= 10.0; x += 1.4) {
    for (double y = -7.0; y <= 7.0; y += 1.4) {
      const Eigen::Vector2d p_base(x, y);
      if (p_base.x() > -1.3 && p_base.x() < 4.1 && std::abs(p_base.y()) < 1.2) {
        continue;  // under the car: seen only at grazing angles
      }
      const Eigen::Vector3d p_world = T_world_base * Eigen::Vector3d(x, y, 0.0);
      Marking m;
      m.cls = MarkingClass::kOtherPaint;
      m.polygons = {disc(p_world.head<2>())};
      world.markings.push_back(m);
      for (size_t c = 0; c < cameras.size(); ++c) {
        DiscTarget t;
        t.p_base = p_base;
        cv::Rect window;
        if (image_window(cameras[c], p_base, &window)) {
          windows[c].push_back(window);
        }
        if (model_centroid(cameras[c], p_base, &t)) {
          targets[c].push_back(t);
        }
      }
    }
  }
  // Only discs whose window holds no other disc (at grazing views, discs along one line of
  // sight crowd together).
  for (size_t c = 0; c < cameras.size(); ++c) {
    std::vector<DiscTarget> alone;
    for (const DiscTarget& t : targets[c]) {
      int overlaps = 0;
      for (const cv::Rect& w : windows[c]) {
        overlaps += (t.window & w).area() > 0 ? 1 : 0;
      }
      if (overlaps == 1) {
        alone.push_back(t);
      }
    }
    targets[c] = alone;
  }
  RenderParams params;
  params.ego.enabled = false;
  params.floor_albedo = 0.08;
  params.floor_albedo_variation = 0.0;
  params.paint_albedo = 0.9;
  params.vignetting = 0.0;
  params.read_noise = 0.0;
  params.shot_noise = 0.0;
  params.gamma = 1.0;
  params.exposure_target = 0.04;
  params.exposure_jitter = 0.0;
  const Shader shader(world, params);
  FisheyeRenderer renderer(shader, cameras, 2);
  AutoExposure exposure(static_cast<int>(cameras.size()), params);
  double max_error = 0.0, max_error_beyond_90 = 0.0;
  int discs = 0, beyond_90 = 0;
  for (size_t c = 0; c < cameras.size(); ++c) {
    cv::Mat image, grey;
    renderer.render(static_cast<int>(c), state, 0, &exposure, &image);
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    grey.convertTo(grey, CV_64F);
    if (const char* dir = std::getenv("AVM_SIM_DUMP_DIR")) {
      cv::imwrite(std::string(dir) + "/discs_" + cameras[c].name + ".png", image);
    }
    for (const DiscTarget& t : targets[c]) {
      const cv::Mat w = grey(t.window);
      std::vector<double> border;
      for (int u = 0; u < w.cols; ++u) {
        border.push_back(w.at<double>(0, u));
        border.push_back(w.at<double>(w.rows - 1, u));
      }
      for (int v = 0; v < w.rows; ++v) {
        border.push_back(w.at<double>(v, 0));
        border.push_back(w.at<double>(v, w.cols - 1));
      }
      std::nth_element(border.begin(), border.begin() + border.size() / 2, border.end());
      const double background = border[border.size() / 2];
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      double weight = 0.0;
      for (int v = 0; v < w.rows; ++v) {
        for (int u = 0; u < w.cols; ++u) {
          const double i = std::max(0.0, w.at<double>(v, u) - background);
          sum += i * Eigen::Vector2d(t.window.x + u, t.window.y + v);
          weight += i;
        }
      }
      ASSERT_GT(weight, 0.0) << cameras[c].name << " disc at " << t.p_base.transpose();
      const double error = (sum / weight - t.expected_uv).norm();
      EXPECT_LE(error, 0.25) << cameras[c].name << " disc at " << t.p_base.transpose()
                             << " θ = " << t.theta_deg << "°";
      max_error = std::max(max_error, error);
      ++discs;
      if (t.theta_deg > 90.0) {
        ++beyond_90;
        max_error_beyond_90 = std::max(max_error_beyond_90, error);
      }
    }
  }
  std::printf("discs %d (beyond 90 deg: %d), max centroid error %.4f px (beyond 90 deg %.4f)\n",
              discs, beyond_90, max_error, max_error_beyond_90);
  EXPECT_GE(discs, 60);
  EXPECT_GE(beyond_90, 4);
  RecordProperty("max_error_px", std::to_string(max_error));
}

// The small test configuration: 640×480 fisheyes (fx halved). Two threads and one give
// byte-identical images (two frames, the car moving, pitched and rolled).
TEST(FisheyeRenderer, IsByteIdenticalForOneAndTwoThreads) {
  const World world = small_garage(true);
  const RenderParams params;
  const Shader shader(world, params);
  FisheyeRenderer renderer(shader, sim_cameras(0.5), 1);
  std::vector<std::vector<cv::Mat>> images(2, std::vector<cv::Mat>(4));
  for (int t = 0; t < 2; ++t) {
    renderer.set_threads(t + 1);
    AutoExposure exposure(4, params);
    for (uint64_t f = 0; f < 2; ++f) {
      const VehicleState s = vehicle_at(15.0 + 0.3 * f, 15.0, 0.02 * f, 100000000 * f, 0.01, -0.01);
      for (int c = 0; c < 4; ++c) {
        renderer.render(c, s, f, &exposure, &images[t][c]);
      }
    }
  }
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(cv::norm(images[0][c], images[1][c], cv::NORM_INF), 0.0) << "camera " << c;
  }
  if (const char* dir = std::getenv("AVM_SIM_DUMP_DIR")) {
    for (int c = 0; c < 4; ++c) {
      cv::imwrite(std::string(dir) + "/fisheye_" + std::to_string(c) + ".png", images[1][c]);
    }
  }
}

}  // namespace
}  // namespace avm::sim
