// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The AVM bird's-eye view as a user of the simulator sees it: paint where the labels say,
// flares radiating from the cameras, ignore labels on the ego region and behind occluders,
// byte-identical output for any thread count. The rig is configs/rigs/sim_garage.yaml's, its
// fisheyes created through the plugin registry; the garage is a small hand-made one
// (render_test_support.h). Set AVM_SIM_DUMP_DIR to write the images for a person to look at.
#include "plugins/sources/garage_sim/sim/bev_renderer.h"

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

using testing::bev_geometry;
using testing::sim_cameras;
using testing::small_garage;
using testing::vehicle_at;

struct Scene {
  World world;
  std::unique_ptr<Shader> shader;
  std::unique_ptr<BevRenderer> renderer;
};

std::unique_ptr<Scene> make_scene(bool lamps, double camera_scale, double bev_scale, int threads,
                                  RenderParams params = {}) {
  auto scene = std::make_unique<Scene>();
  scene->world = small_garage(lamps);
  scene->shader = std::make_unique<Shader>(scene->world, params);
  scene->renderer = std::make_unique<BevRenderer>(*scene->shader, sim_cameras(camera_scale),
                                                  bev_geometry(bev_scale), threads);
  return scene;
}

std::vector<VehicleState> states_at(const VehicleState& s, size_t cameras) {
  return std::vector<VehicleState>(cameras, s);
}

void dump(const std::string& name, const cv::Mat& image) {
  const char* dir = std::getenv("AVM_SIM_DUMP_DIR");
  if (dir != nullptr) {
    cv::imwrite(std::string(dir) + "/" + name + ".png", image);
  }
}

cv::Mat luminance(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

double median(std::vector<uint8_t> v) {
  if (v.empty()) {
    return 0.0;
  }
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Thresholding the flare-free BEV halfway between the bare floor's and the paint's median
// luminance recovers the painted pixels (classes 1–5) in unoccluded pixels within 5 m of
// base_link. Measured: IoU 0.912 (floor median 136, paint 230; world seed 7, default
// RenderParams, lamps on; garage_sim_bev_renderer_test). The bound, 0.9, is kept.
TEST(BevRenderer, FlareFreeBevThresholdedAtPaintMatchesThePaintLabels) {
  const auto scene = make_scene(true, 1.0, 1.0, 2);
  AutoExposure exposure(4, scene->shader->params());
  BevImages out;
  scene->renderer->render(states_at(vehicle_at(15.0, 15.0, 0.0), 4), 0, &exposure, &out);
  dump("bev", out.bev);
  dump("flare_mask", out.flare_mask);
  const BevGeometry& g = scene->renderer->geometry();
  const cv::Mat y = luminance(out.flare_free);
  std::vector<uint8_t> floor, paint;
  std::vector<int> region;
  for (int v = 0; v < g.height; ++v) {
    for (int u = 0; u < g.width; ++u) {
      const uint8_t label = out.labels.at<uint8_t>(v, u);
      if (label == kIgnoreLabel || g.floor_point(u, v).norm() > 5.0) {
        continue;
      }
      region.push_back(v * g.width + u);
      (label == 0 ? floor : paint).push_back(y.at<uint8_t>(v, u));
    }
  }
  ASSERT_GT(paint.size(), 1000u);
  const double threshold = 0.5 * (median(floor) + median(paint));
  int both = 0, either = 0;
  for (const int i : region) {
    const bool is_paint = out.labels.data[i] != 0;
    const bool bright = y.data[i] > threshold;
    both += is_paint && bright ? 1 : 0;
    either += is_paint || bright ? 1 : 0;
  }
  const double iou = static_cast<double>(both) / either;
  std::printf("floor median %.0f, paint median %.0f, threshold %.1f, IoU %.4f over %zu px\n",
              median(floor), median(paint), threshold, iou, region.size());
  EXPECT_GE(iou, 0.9);
  RecordProperty("iou", std::to_string(iou));
}

// Streak statistics of one BEV frame: components of the flare mask of at least 0.05 m², the
// acute angle between each one's principal axis and the line from its owning camera's BEV
// position to its centroid (0° = radial), for the elongated ones (length / width ≥ 2).
struct Streaks {
  double fraction = 0.0;  // of floor (non-ignore) pixels in the mask
  int components = 0, elongated = 0;
  double median_angle_deg = 90.0;
  double within_20_deg = 0.0;
};

Streaks streak_statistics(const BevRenderer& renderer, const BevImages& out) {
  const BevGeometry& g = renderer.geometry();
  Streaks s;
  int valid = 0, flare = 0;
  for (int i = 0; i < g.width * g.height; ++i) {
    if (out.labels.data[i] != kIgnoreLabel) {
      ++valid;
      flare += out.flare_mask.data[i] != 0 ? 1 : 0;
    }
  }
  s.fraction = static_cast<double>(flare) / std::max(1, valid);
  cv::Mat components;
  const int n = cv::connectedComponents(out.flare_mask, components, 8, CV_32S);
  const double min_px = 0.05 / (g.metres_per_pixel * g.metres_per_pixel);
  std::vector<double> sum(6 * static_cast<size_t>(n), 0.0);
  for (int v = 0; v < g.height; ++v) {
    for (int u = 0; u < g.width; ++u) {
      const int c = components.at<int>(v, u);
      if (c > 0) {
        double* m = &sum[6 * static_cast<size_t>(c)];
        m[0] += 1;
        m[1] += u;
        m[2] += v;
        m[3] += static_cast<double>(u) * u;
        m[4] += static_cast<double>(v) * v;
        m[5] += static_cast<double>(u) * v;
      }
    }
  }
  std::vector<double> angles;
  for (int c = 1; c < n; ++c) {
    const double* m = &sum[6 * static_cast<size_t>(c)];
    if (m[0] < min_px) {
      continue;
    }
    ++s.components;
    const double cu = m[1] / m[0], cv_ = m[2] / m[0];
    const double suu = m[3] / m[0] - cu * cu, svv = m[4] / m[0] - cv_ * cv_;
    const double suv = m[5] / m[0] - cu * cv_;
    const double root = std::sqrt(0.25 * (suu - svv) * (suu - svv) + suv * suv);
    const double l1 = 0.5 * (suu + svv) + root, l2 = std::max(1e-9, 0.5 * (suu + svv) - root);
    if (std::sqrt(l1 / l2) < 2.0) {
      continue;
    }
    ++s.elongated;
    const double axis = 0.5 * std::atan2(2.0 * suv, suu - svv);
    const int owner = renderer.lookup().camera[static_cast<size_t>(std::lround(cv_)) * g.width +
                                               static_cast<size_t>(std::lround(cu))];
    if (owner >= static_cast<int>(renderer.cameras().size())) {
      continue;
    }
    const Eigen::Vector2d cam =
        g.pixel(renderer.cameras()[owner].T_base_cam.translation().head<2>());
    const double radial = std::atan2(cv_ - cam.y(), cu - cam.x());
    double d = std::abs(std::remainder(axis - radial, M_PI));
    angles.push_back(d * 180.0 / M_PI);
  }
  if (!angles.empty()) {
    std::sort(angles.begin(), angles.end());
    s.median_angle_deg = angles[angles.size() / 2];
    s.within_20_deg = static_cast<double>(std::count_if(angles.begin(), angles.end(),
                                                        [](double a) { return a <= 20.0; })) /
                      angles.size();
  }
  return s;
}

// With the lamp rows above the aisle, the glossy floor's reflections cover a flare-heavy share
// of the floor (≥ 5 %) as streaks pointing at the camera that sees them. Measured: fraction
// 0.250, 14 components of ≥ 0.05 m², all elongated, median angle to the camera line 13.1°
// (64 % within 20°); world seed 7, default RenderParams. Bounds: the 5 %, ≤ 20°.
TEST(BevRenderer, LampReflectionsAreStreaksRadiatingFromTheCameras) {
  const auto scene = make_scene(true, 1.0, 1.0, 2);
  AutoExposure exposure(4, scene->shader->params());
  BevImages out;
  scene->renderer->render(states_at(vehicle_at(15.0, 15.0, 0.0), 4), 0, &exposure, &out);
  const Streaks s = streak_statistics(*scene->renderer, out);
  std::printf(
      "flare fraction %.4f, components %d, elongated %d, median angle %.1f deg, "
      "within 20 deg %.2f\n",
      s.fraction, s.components, s.elongated, s.median_angle_deg, s.within_20_deg);
  EXPECT_GE(s.fraction, 0.05);
  EXPECT_GE(s.elongated, 3);
  EXPECT_LE(s.median_angle_deg, 20.0);
  // Flare-free is the same image without the specular term: never brighter.
  cv::Mat brighter;
  cv::compare(luminance(out.flare_free), luminance(out.bev) + 1, brighter, cv::CMP_GT);
  EXPECT_EQ(cv::countNonZero(brighter), 0);
}

// Without lamps nothing is specular: the mask is empty and the twins are identical.
TEST(BevRenderer, NoLampsNoFlare) {
  const auto scene = make_scene(false, 0.5, 0.5, 2);
  AutoExposure exposure(4, scene->shader->params());
  BevImages out;
  scene->renderer->render(states_at(vehicle_at(15.0, 15.0, 0.0), 4), 0, &exposure, &out);
  EXPECT_EQ(cv::countNonZero(out.flare_mask), 0);
  EXPECT_EQ(cv::norm(out.bev, out.flare_free, cv::NORM_INF), 0.0);
}

// The ego region and everything the cameras cannot see of the floor are 255; the pillar beside
// the car on the right (world (14.4, 11.8), 2.8 m tall) hides the floor from the right camera
// from its footprint to the BEV's edge, away from the camera, and not in front of it.
TEST(BevRenderer, EgoRegionAndOccludedFloorAreIgnored) {
  const auto scene = make_scene(true, 0.5, 0.5, 2);
  AutoExposure exposure(4, scene->shader->params());
  BevImages out;
  const VehicleState state = vehicle_at(15.0, 15.0, 0.0);
  scene->renderer->render(states_at(state, 4), 0, &exposure, &out);
  const BevGeometry& g = scene->renderer->geometry();
  const auto label_at = [&](const Eigen::Vector2d& p_base) {
    const Eigen::Vector2d px = g.pixel(p_base);
    return out.labels.at<uint8_t>(static_cast<int>(std::lround(px.y())),
                                  static_cast<int>(std::lround(px.x())));
  };
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(1.4, 0.0), Eigen::Vector2d(-0.9, 0.85), Eigen::Vector2d(3.7, -0.85)}) {
    EXPECT_EQ(label_at(p), kIgnoreLabel) << "ego region at " << p.transpose();
  }
  const Eigen::Vector2d pillar = Eigen::Vector2d(14.4, 11.8) - Eigen::Vector2d(15.0, 15.0);
  const int owner = scene->renderer->lookup().camera[static_cast<size_t>(
      std::lround(g.pixel(pillar).y()) * g.width + std::lround(g.pixel(pillar).x()))];
  ASSERT_LT(owner, 4);
  const Eigen::Vector2d camera =
      scene->renderer->cameras()[owner].T_base_cam.translation().head<2>();
  const Eigen::Vector2d away = (pillar - camera).normalized();
  EXPECT_EQ(label_at(pillar), kIgnoreLabel);
  int hidden = 0, beyond = 0;
  for (double s = 0.5; s < 6.0; s += 0.1) {
    const Eigen::Vector2d p = pillar + s * away;
    const Eigen::Vector2d px = g.pixel(p);
    if (px.x() < 0 || px.y() < 0 || px.x() > g.width - 1 || px.y() > g.height - 1) {
      break;
    }
    const size_t i = static_cast<size_t>(std::lround(px.y()) * g.width + std::lround(px.x()));
    if (scene->renderer->lookup().camera[i] != owner) {
      continue;  // another camera's region sees this floor from elsewhere
    }
    ++beyond;
    hidden += label_at(p) == kIgnoreLabel ? 1 : 0;
  }
  EXPECT_GT(beyond, 5);
  EXPECT_EQ(hidden, beyond) << "the floor behind the pillar, seen from camera " << owner;
  EXPECT_NE(label_at(pillar - 0.8 * away), kIgnoreLabel) << "between the camera and the pillar";
}

// Output does not depend on the thread count: 1 and 2 threads give byte-identical images.
TEST(BevRenderer, IsByteIdenticalForOneAndTwoThreads) {
  const auto scene = make_scene(true, 0.5, 0.5, 1);
  std::vector<BevImages> outs(2);
  for (int t = 0; t < 2; ++t) {
    scene->renderer->set_threads(t + 1);
    AutoExposure exposure(4, scene->shader->params());
    for (uint64_t f = 0; f < 2; ++f) {
      scene->renderer->render(
          states_at(vehicle_at(15.0 + 0.3 * f, 15.0, 0.02 * f, 100000000 * f, 0.01, -0.01), 4), f,
          &exposure, &outs[t]);
    }
  }
  EXPECT_EQ(cv::norm(outs[0].bev, outs[1].bev, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(outs[0].flare_free, outs[1].flare_free, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(outs[0].flare_mask, outs[1].flare_mask, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(outs[0].labels, outs[1].labels, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace avm::sim
