// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `mei` plugin as users see it: loaded through the kernel's registry and called through its
// C table, checked against cv::omnidir (OpenCV contrib, ccalib) as an independent reference of
// the unified omnidirectional model.
//
// Conventions compared: cv::omnidir::projectPoints maps Xs = X/|X| to (Xs_x, Xs_y)/(Xs_z + xi),
// distorts with x_d = x (1 + k1 r² + k2 r⁴) + 2 p1 x y + p2 (r² + 2 x²), y_d = y (1 + k1 r² +
// k2 r⁴) + p1 (r² + 2 y²) + 2 p2 x y, and applies K = [[gamma1, s, u0], [0, gamma2, v0], [0, 0,
// 1]]: with s = 0 this is CamOdoCal's CataCamera (spaceToPlane: p_u = P_xy / (P_z + xi |P|),
// then p_d = p_u + d_u with the same d_u) term for term, D = (k1, k2, p1, p2) in that order.
// cv::omnidir::undistortPoints inverts the distortion by 20 fixed-point iterations and lifts
// (x, y) to the sphere by the same closed form (the root of (1 + r²) Zs² + 2 xi r² Zs + xi² r² −
// 1 = 0 that the plugin takes); OpenCV 4.6 then returns (Xs_x / Xs_z, Xs_y / Xs_z).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/ccalib/omnidir.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "framework/plugin/plugin_registry.h"
#include "tests/support/build_tree_registry.h"

namespace {

using avm::sdk::ParamSet;
using avm::sdk::ParamValue;
using avm::sdk::Vec2;
using avm::sdk::Vec3;

constexpr double kPi = 3.14159265358979323846;
// Pixels this close to the principal point are "near the image" (5 image widths) [px]; farther
// out, toward the horizon, pixel coordinates grow without bound and errors are relative.
constexpr double kNearImagePx = 6400.0;

const avm::plugin::PluginRegistry& registry() { return avm::testing::build_tree_registry(); }

// Intrinsics in cv::omnidir's terms: K = [[gamma1, 0, u0], [0, gamma2, v0], [0, 0, 1]] [px],
// D = (k1, k2, p1, p2) and xi.
struct Intrinsics {
  double xi = 1.0;
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0;
  double gamma1 = 400.0, gamma2 = 400.0, u0 = 639.5, v0 = 479.5;
  int width = 1280, height = 960;

  ParamSet params() const {
    const auto real = [](double v) { return ParamValue::Double(v); };
    return ParamSet()
        .set("xi", real(xi))
        .set("k1", real(k1))
        .set("k2", real(k2))
        .set("p1", real(p1))
        .set("p2", real(p2))
        .set("gamma1", real(gamma1))
        .set("gamma2", real(gamma2))
        .set("u0", real(u0))
        .set("v0", real(v0))
        .set("width", ParamValue::Int(width))
        .set("height", ParamValue::Int(height));
  }
  cv::Matx33d camera_matrix() const { return {gamma1, 0.0, u0, 0.0, gamma2, v0, 0.0, 0.0, 1.0}; }
  cv::Vec4d dist_coeffs() const { return {k1, k2, p1, p2}; }
};

// A 1280×960 AVM fisheye calibration in the shape CamOdoCal gives (xi > 1): the unprojection
// disc r² ≤ 1/(xi² − 1) reaches 137.8° from the axis and images about 555 px from the principal
// point, so the image corners have no ray.
Intrinsics realistic() {
  Intrinsics i;
  i.xi = 1.35;
  i.k1 = -0.12;
  i.k2 = 0.03;
  i.p1 = 2e-4;
  i.p2 = -1e-4;
  i.gamma1 = 560.4;
  i.gamma2 = 558.9;
  i.u0 = 641.3;
  i.v0 = 478.2;
  return i;
}

// xi < 1 with barrel distortion: the horizon lies at cos θ = −xi (134.4°).
Intrinsics small_xi() {
  Intrinsics i;
  i.xi = 0.7;
  i.k1 = -0.05;
  i.k2 = 0.004;
  i.p1 = -3e-4;
  i.p2 = 5e-4;
  i.gamma1 = i.gamma2 = 350.0;
  return i;
}

// An instance and its client; the client stays valid as long as the instance lives.
struct Camera {
  avm::plugin::PluginInstance instance;
  avm::sdk::CameraModel model;
};

Camera create(const ParamSet& params) {
  avm::plugin::PluginInstance instance = registry().create(AVM_FAMILY_CAMERA_MODEL, "mei", params);
  const auto model = instance.client<avm::sdk::CameraModel, avm_camera_model_table>();
  return {std::move(instance), model};
}

// A point at `range` [m] along the direction `theta` [rad] from the optical axis, at azimuth
// `phi` [rad] around it.
Vec3 point_at(double theta, double phi, double range) {
  return {range * std::sin(theta) * std::cos(phi), range * std::sin(theta) * std::sin(phi),
          range * std::cos(theta)};
}

// cv::omnidir::projectPoints of one point.
cv::Vec2d opencv_project(const Intrinsics& i, const Vec3& p) {
  std::vector<cv::Vec3d> points = {{p[0], p[1], p[2]}};
  cv::Mat uv;
  cv::omnidir::projectPoints(points, uv, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), i.camera_matrix(),
                             i.xi, i.dist_coeffs());
  return uv.at<cv::Vec2d>(0);
}

// For RecordProperty: "2.3e-13".
std::string scientific(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

double angle_between(const Vec3& a, const Vec3& b) {
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double cross =
      std::hypot(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
  return std::atan2(cross, dot);
}

TEST(MeiCamera, IsDiscoveredWithItsVersionAndParameters) {
  for (const auto& r : registry().refused()) {
    ADD_FAILURE() << r.message();
  }
  const avm::plugin::PluginLibrary* library = registry().find(AVM_FAMILY_CAMERA_MODEL, "mei");
  ASSERT_NE(library, nullptr);
  EXPECT_EQ(library->info().version, "1.0.0");
  std::vector<std::string> names;
  for (const auto& spec : library->info().params) {
    names.push_back(spec.name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"xi", "k1", "k2", "p1", "p2", "gamma1", "gamma2", "u0",
                                             "v0", "width", "height"}));
  const Camera camera = create({});
  EXPECT_EQ(camera.model.image_size().width, 1280);
  EXPECT_EQ(camera.model.image_size().height, 960);
}

// Rays from 0° to 179° from the axis in 5° steps, 24 azimuths, 3 ranges; compared wherever the
// plugin calls them valid. Measured, max |Δ| within kNearImagePx of the principal point
// (relative to the distance beyond): realistic 4.6e-13 px (2.7e-15), defaults 5.1e-11 px
// (1.8e-12; rays out to 179°, 45800 px out), small_xi 6.8e-12 px (1.7e-14), xi = 0 2.7e-12 px
// (2.3e-15).
TEST(MeiCamera, ProjectMatchesOpenCvOmnidirProjectPoints) {
  struct Case {
    const char* name;
    Intrinsics intrinsics;
    int expected_compared;
    double min_theta_deg;  // the largest angle from the axis compared exceeds this
  };
  Intrinsics pinhole_like = realistic();
  pinhole_like.xi = 0.0;
  for (const Case& c :
       {Case{"realistic", realistic(), 2016, 130.0}, Case{"defaults", Intrinsics{}, 2664, 175.0},
        Case{"small_xi", small_xi(), 1944, 125.0}, Case{"xi_0", pinhole_like, 1296, 80.0}}) {
    SCOPED_TRACE(c.name);
    const Intrinsics& intrinsics = c.intrinsics;
    const Camera camera = create(intrinsics.params());
    std::vector<cv::Vec3d> points;
    for (int i = 0; i <= 36; ++i) {
      for (int j = 0; j < 24; ++j) {
        for (const double range : {0.4, 2.0, 30.0}) {
          const Vec3 p =
              point_at(std::min(i * 5.0, 179.0) * kPi / 180.0, 2.0 * kPi * j / 24, range);
          points.emplace_back(p[0], p[1], p[2]);
        }
      }
    }
    cv::Mat expected;
    cv::omnidir::projectPoints(points, expected, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                               intrinsics.camera_matrix(), intrinsics.xi, intrinsics.dist_coeffs());
    double max_error = 0.0, max_relative_error = 0.0, max_theta_deg = 0.0;
    int compared = 0;
    for (size_t k = 0; k < points.size(); ++k) {
      const cv::Vec3d& p = points[k];
      Vec2 uv{};
      if (!camera.model.project({p[0], p[1], p[2]}, &uv)) {
        continue;
      }
      const cv::Vec2d e = expected.at<cv::Vec2d>(static_cast<int>(k));
      const double error = std::max(std::abs(uv[0] - e[0]), std::abs(uv[1] - e[1]));
      const double radius = std::hypot(uv[0] - intrinsics.u0, uv[1] - intrinsics.v0);
      if (radius <= kNearImagePx) {
        max_error = std::max(max_error, error);
      }
      max_relative_error = std::max(max_relative_error, error / std::max(1.0, radius));
      max_theta_deg = std::max(max_theta_deg, std::acos(p[2] / cv::norm(p)) * 180.0 / kPi);
      ++compared;
    }
    EXPECT_EQ(compared, c.expected_compared);
    EXPECT_GT(max_theta_deg, c.min_theta_deg);
    EXPECT_LE(max_error, 1e-6) << "px";
    EXPECT_LE(max_relative_error, 1e-11);
    RecordProperty(std::string("max_project_error_px_") + c.name, scientific(max_error));
  }
}

// For every pixel (every 4th) of the image and as much again on every side with a ray,
// project(s · unproject(uv)) == uv and the ray is a unit vector. Measured: max |project(s ·
// unproject(uv)) − uv| = 8.2e-12 px (defaults, out to 161°), 4.6e-13 px (realistic, to 137.5°),
// 1.3e-11 px (small_xi, to 120°), 2.3e-13 px (strong barrel, folding at 61°).
TEST(MeiCamera, RoundTripsEveryPixelThatHasARay) {
  struct Case {
    const char* name;
    Intrinsics intrinsics;
    bool every_pixel_has_a_ray;
    double min_theta_deg;  // the image reaches at least this far from the axis
  };
  Intrinsics strong_barrel = small_xi();
  strong_barrel.k1 = -0.6;
  strong_barrel.k2 = 0.0;
  strong_barrel.gamma1 = strong_barrel.gamma2 = 700.0;
  for (const Case& c :
       {Case{"defaults", Intrinsics{}, true, 120.0}, Case{"realistic", realistic(), false, 135.0},
        Case{"small_xi", small_xi(), true, 110.0},
        Case{"strong_barrel", strong_barrel, false, 60.0}}) {
    SCOPED_TRACE(c.name);
    const Intrinsics& intrinsics = c.intrinsics;
    const Camera camera = create(intrinsics.params());
    double max_error = 0.0, max_theta = 0.0;
    int pixels = 0, with_ray = 0, outside_with_ray = 0;
    // The image and as much again on every side.
    for (int v = -intrinsics.height; v < 2 * intrinsics.height; v += 4) {
      for (int u = -intrinsics.width; u < 2 * intrinsics.width; u += 4) {
        const bool in_image = u >= 0 && u < intrinsics.width && v >= 0 && v < intrinsics.height;
        pixels += in_image ? 1 : 0;
        Vec3 ray{};
        if (!camera.model.unproject({double(u), double(v)}, &ray)) {
          continue;
        }
        (in_image ? with_ray : outside_with_ray) += 1;
        ASSERT_NEAR(std::hypot(ray[0], ray[1], ray[2]), 1.0, 1e-15);
        max_theta = std::max(max_theta, std::acos(ray[2]));
        for (const double s : {0.5, 3.0, 40.0}) {
          Vec2 uv{};
          ASSERT_TRUE(camera.model.project({s * ray[0], s * ray[1], s * ray[2]}, &uv))
              << u << "," << v;
          max_error = std::max({max_error, std::abs(uv[0] - u), std::abs(uv[1] - v)});
        }
      }
    }
    if (c.every_pixel_has_a_ray) {
      EXPECT_EQ(with_ray, pixels);
    } else {
      EXPECT_GT(with_ray, pixels / 10);
      EXPECT_LT(with_ray, pixels);
    }
    EXPECT_GT(max_theta * 180.0 / kPi, c.min_theta_deg);
    EXPECT_LE(max_error, 1e-6) << "px";
    RecordProperty(std::string("max_round_trip_error_px_") + c.name, scientific(max_error));
  }
}

// Over every 8th pixel with a ray, against cv::omnidir::undistortPoints (R = identity). OpenCV
// 4.6 (Debian 12) returns the lifted ray's perspective coordinates (Xs_x / Xs_z, Xs_y / Xs_z)
// (later versions return the unified-plane point Xs_xy / (Xs_z + xi)), so it describes rays in
// front of the camera only; its distortion is inverted by 20 fixed-point iterations, which
// oscillate or diverge towards the rim of the valid region. It is compared wherever its ray
// (x, y, 1), put through cv::omnidir::projectPoints, lands within 1e-6 px of the pixel.
// Measured: OpenCV converged at every pixel whose ray lies in front (7504 of 14227 with xi =
// 1.35, 10267 of 19200 with xi = 0.7); the largest angle between the rays is 8.2e-16 rad.
TEST(MeiCamera, UnprojectMatchesOpenCvOmnidirUndistortPoints) {
  for (const Intrinsics& intrinsics : {realistic(), small_xi()}) {
    SCOPED_TRACE(intrinsics.xi);
    const Camera camera = create(intrinsics.params());
    std::vector<cv::Vec2d> pixels;
    std::vector<Vec3> rays;
    for (int v = 0; v < intrinsics.height; v += 8) {
      for (int u = 0; u < intrinsics.width; u += 8) {
        Vec3 ray{};
        if (camera.model.unproject({double(u), double(v)}, &ray)) {
          pixels.emplace_back(u, v);
          rays.push_back(ray);
        }
      }
    }
    cv::Mat undistorted;
    cv::omnidir::undistortPoints(pixels, undistorted, intrinsics.camera_matrix(),
                                 intrinsics.dist_coeffs(), cv::Matx<double, 1, 1>(intrinsics.xi),
                                 cv::Matx33d::eye());
    double max_angle = 0.0;
    int compared = 0, in_front = 0;
    for (size_t k = 0; k < pixels.size(); ++k) {
      in_front += rays[k][2] > 0.0 ? 1 : 0;
      const cv::Vec2d e = undistorted.at<cv::Vec2d>(static_cast<int>(k));
      const Vec3 opencv_ray = {e[0], e[1], 1.0};
      if (!(cv::norm(opencv_project(intrinsics, opencv_ray) - pixels[k]) <= 1e-6)) {
        continue;  // OpenCV has not converged here, or the ray lies behind the camera
      }
      max_angle = std::max(max_angle, angle_between(rays[k], opencv_ray));
      ++compared;
    }
    EXPECT_GT(compared, static_cast<int>(pixels.size()) / 2);
    EXPECT_LE(max_angle, 1e-12) << "rad";
    RecordProperty("max_unproject_angle_rad_xi_" + scientific(intrinsics.xi),
                   scientific(max_angle));
  }
}

// For xi ≤ 1 the horizon is z + xi |p_cam| = 0 (cos θ = −xi); project() asks for
// (z + xi |p_cam|) / |p_cam| ≥ 1e-6.
TEST(MeiCamera, RefusesRaysAtOrBeyondTheHorizon) {
  const Intrinsics intrinsics = small_xi();
  const Camera camera = create(intrinsics.params());
  Vec2 uv{};
  const auto at_cos = [](double c, double phi) { return point_at(std::acos(c), phi, 2.0); };
  for (int i = 0; i < 8; ++i) {
    const double phi = 2.0 * kPi * i / 8;
    // 133° from the axis: behind the camera, and valid.
    EXPECT_TRUE(camera.model.project(at_cos(-0.68, phi), &uv));
    for (const double c : {-0.7 + 1e-7, -0.7, -0.7 - 1e-9, -0.9, -1.0}) {
      const Vec3 p = at_cos(c, phi);
      EXPECT_LT((p[2] + intrinsics.xi * std::hypot(p[0], p[1], p[2])) / 2.0, 1e-6);
      EXPECT_FALSE(camera.model.project(p, &uv)) << "cos theta " << c << " phi " << phi;
    }
  }
  for (const Vec3& p : {Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, -5.0}, Vec3{0.0, 0.0, std::nan("")},
                        Vec3{std::numeric_limits<double>::infinity(), 0.0, 1.0}}) {
    EXPECT_FALSE(camera.model.project(p, &uv)) << p[0] << ", " << p[1] << ", " << p[2];
  }
  // xi = 0 is the pinhole: the horizon is the image plane z = 0.
  Intrinsics pinhole_like = intrinsics;
  pinhole_like.xi = 0.0;
  const Camera pinhole = create(pinhole_like.params());
  EXPECT_TRUE(pinhole.model.project({0.3, -0.2, 1e-3}, &uv));
  for (const Vec3& p : {Vec3{0.3, -0.2, 0.0}, Vec3{0.3, -0.2, -1e-3}, Vec3{0.0, 0.0, -1.0}}) {
    EXPECT_FALSE(pinhole.model.project(p, &uv)) << p[0] << ", " << p[1] << ", " << p[2];
  }
}

// For xi > 1, r(θ) peaks at cos θ = −1/xi with r² = 1/(xi² − 1): with xi = 1.5, gamma = 400 and
// no distortion the disc images 400/√1.25 = 357.8 px around the principal point, 131.8° from
// the axis. No pixel outside it has a ray, every pixel inside does; rays beyond 131.8° (for
// which z + xi |p_cam| > 0 still) are refused, because cv::omnidir maps them back inside the
// disc, onto pixels of rays nearer the axis.
TEST(MeiCamera, ForXiAboveOneRefusesPixelsOutsideTheUnprojectionDisc) {
  Intrinsics intrinsics;
  intrinsics.xi = 1.5;
  const Camera camera = create(intrinsics.params());
  const double disc_px = intrinsics.gamma1 / std::sqrt(intrinsics.xi * intrinsics.xi - 1.0);
  int inside = 0, outside = 0;
  for (int v = 0; v < intrinsics.height; v += 2) {
    for (int u = 0; u < intrinsics.width; u += 2) {
      const double radius = std::hypot(u - intrinsics.u0, v - intrinsics.v0);
      if (std::abs(radius - disc_px) < 0.01) {
        continue;
      }
      Vec3 ray{};
      const bool valid = camera.model.unproject({double(u), double(v)}, &ray);
      EXPECT_EQ(valid, radius < disc_px) << u << "," << v << " at " << radius << " px";
      ++(radius < disc_px ? inside : outside);
    }
  }
  EXPECT_GT(inside, 10000);
  EXPECT_GT(outside, 10000);

  const double theta_fold = std::acos(-1.0 / intrinsics.xi);
  for (int i = 0; i < 16; ++i) {
    const double phi = 2.0 * kPi * i / 16;
    Vec2 uv{};
    EXPECT_TRUE(camera.model.project(point_at(theta_fold - 1e-4, phi, 2.0), &uv));
    EXPECT_NEAR(std::hypot(uv[0] - intrinsics.u0, uv[1] - intrinsics.v0), disc_px, 1e-3);
    for (const double theta : {theta_fold + 1e-4, 150.0 * kPi / 180.0, 179.0 * kPi / 180.0}) {
      const Vec3 p = point_at(theta, phi, 2.0);
      ASSERT_GT(p[2] + intrinsics.xi * 2.0, 0.0);
      EXPECT_FALSE(camera.model.project(p, &uv)) << "theta " << theta << " phi " << phi;
      const cv::Vec2d wrapped = opencv_project(intrinsics, p);
      EXPECT_LT(std::hypot(wrapped[0] - intrinsics.u0, wrapped[1] - intrinsics.v0), disc_px);
    }
  }
}

// Sweeping rays from the axis to 180° in 0.1° steps and 64 directions, out to the edge of the
// valid region far beyond the image: every pixel project() returns unprojects back to its own
// ray, so no pixel is a wrapped one, and projects again onto itself. Measured (largest angle
// between a ray and the ray back; largest |project(unproject(uv)) − uv| within kNearImagePx,
// and relative to the distance from the principal point beyond): strong tangential 1.1e-12
// rad, 2.5e-13 px; defaults (valid to 179.9°) 1.6e-13 rad, 8.6e-11 px, 2.8e-11 relative;
// small_xi (valid to 134.4°) 8.5e-16 rad, 4.2e-11 px, 1.1e-12 relative.
TEST(MeiCamera, NeverReturnsAWrappedPixel) {
  struct Case {
    const char* name;
    Intrinsics intrinsics;
    int min_refused;  // per direction, of the 1801 rays
  };
  Intrinsics strong = realistic();
  strong.k1 = -0.35;
  strong.p1 = 0.01;
  strong.p2 = -0.02;
  for (const Case& c : {Case{"strong_tangential", strong, 300}, Case{"defaults", Intrinsics{}, 1},
                        Case{"small_xi", small_xi(), 400}}) {
    SCOPED_TRACE(c.name);
    const Camera camera = create(c.intrinsics.params());
    double max_angle = 0.0, max_error = 0.0, max_relative_error = 0.0, max_theta = 0.0;
    for (int i = 0; i < 64; ++i) {
      const double phi = 2.0 * kPi * i / 64;
      int refused = 0;
      for (int k = 0; k <= 1800; ++k) {
        const double theta = k * 0.1 * kPi / 180.0;
        const Vec3 p_cam = point_at(theta, phi, 1.5);
        Vec2 uv{};
        if (!camera.model.project(p_cam, &uv)) {
          ++refused;
          continue;
        }
        Vec3 ray{};
        ASSERT_TRUE(camera.model.unproject(uv, &ray)) << "theta " << theta << " phi " << phi;
        max_angle = std::max(max_angle, angle_between(p_cam, ray));
        max_theta = std::max(max_theta, theta);
        Vec2 back{};
        ASSERT_TRUE(camera.model.project(ray, &back)) << "theta " << theta << " phi " << phi;
        const double error = std::hypot(back[0] - uv[0], back[1] - uv[1]);
        const double radius = std::hypot(uv[0] - c.intrinsics.u0, uv[1] - c.intrinsics.v0);
        if (radius <= kNearImagePx) {
          max_error = std::max(max_error, error);
        }
        max_relative_error = std::max(max_relative_error, error / std::max(1.0, radius));
      }
      EXPECT_GE(refused, c.min_refused) << "phi " << phi;
    }
    EXPECT_LE(max_angle, 1e-9) << "rad";
    EXPECT_LE(max_error, 1e-6) << "px";
    EXPECT_LE(max_relative_error, 1e-9);
    RecordProperty(std::string("max_wrap_angle_rad_") + c.name, scientific(max_angle));
    RecordProperty(std::string("max_ray_round_trip_error_px_") + c.name, scientific(max_error));
  }
}

TEST(MeiCamera, RefusesAPrincipalPointOutsideTheImageNamingIt) {
  const std::string who =
      "camera_model 'mei' (" + registry().find(AVM_FAMILY_CAMERA_MODEL, "mei")->path() + ")";
  Intrinsics intrinsics;
  intrinsics.width = 640;
  intrinsics.u0 = 700.0;
  try {
    create(intrinsics.params());
    FAIL() << "created with u0 outside the image";
  } catch (const avm::sdk::Error& e) {
    EXPECT_EQ(e.status(), AVM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(std::string(e.what()),
              who +
                  ": create failed: parameter 'u0': principal point 700 px lies outside the "
                  "image [-0.5, 639.5] px (width 640)");
  }
  // Every problem at once.
  intrinsics.height = 480;
  intrinsics.v0 = 480.0;
  try {
    create(intrinsics.params());
    FAIL() << "created with u0 and v0 outside the image";
  } catch (const avm::sdk::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              who +
                  ": create failed: parameter 'u0': principal point 700 px lies outside the "
                  "image [-0.5, 639.5] px (width 640); parameter 'v0': principal point 480 px "
                  "lies outside the image [-0.5, 479.5] px (height 480)");
  }
  // The edges of the image are inside it.
  intrinsics.u0 = 639.5;
  intrinsics.v0 = -0.5;
  EXPECT_NO_THROW(create(intrinsics.params()));
}

TEST(MeiCamera, RefusesOutOfRangeParametersNamingThem) {
  try {
    create(ParamSet().set("xi", ParamValue::Double(-0.5)).set("gamma2", ParamValue::Double(0.0)));
    FAIL() << "created with xi = -0.5";
  } catch (const avm::sdk::Error& e) {
    EXPECT_EQ(e.status(), AVM_ERROR_INVALID_ARGUMENT);
    const std::string message = e.what();
    EXPECT_NE(message.find("parameter 'xi': expected double in [0, 20], got -0.5"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("parameter 'gamma2': expected double in [1, 100000] [px], got 0"),
              std::string::npos)
        << message;
  }
}

}  // namespace
