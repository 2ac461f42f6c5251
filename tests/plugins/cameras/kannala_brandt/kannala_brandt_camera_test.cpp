// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `kannala_brandt` plugin as users see it: loaded through the kernel's registry and called
// through its C table, checked against OpenCV (cv::fisheye::projectPoints,
// cv::fisheye::undistortPoints) as an independent reference of the equidistant model where the
// two agree (z > 0), and against the model's formula written out here beyond 90°.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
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
constexpr double kDeg = kPi / 180.0;

const avm::plugin::PluginRegistry& registry() { return avm::testing::build_tree_registry(); }

// Intrinsics in OpenCV's terms: K = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] [px] and
// D = (k1, k2, k3, k4) of cv::fisheye.
struct Intrinsics {
  double fx = 330.0, fy = 330.0, cx = 639.5, cy = 479.5;
  double k1 = 0.0, k2 = 0.0, k3 = 0.0, k4 = 0.0;
  int width = 1280, height = 960;
  double max_fov_deg = 220.0;

  ParamSet params() const {
    const auto real = [](double v) { return ParamValue::Double(v); };
    return ParamSet()
        .set("fx", real(fx))
        .set("fy", real(fy))
        .set("cx", real(cx))
        .set("cy", real(cy))
        .set("k1", real(k1))
        .set("k2", real(k2))
        .set("k3", real(k3))
        .set("k4", real(k4))
        .set("width", ParamValue::Int(width))
        .set("height", ParamValue::Int(height))
        .set("max_fov_deg", real(max_fov_deg));
  }
  cv::Matx33d camera_matrix() const { return {fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0}; }
  cv::Vec4d dist_coeffs() const { return {k1, k2, k3, k4}; }
  // θ_d(θ) [rad], the model's formula.
  double theta_d(double theta) const {
    const double t2 = theta * theta;
    return theta * (1.0 + t2 * (k1 + t2 * (k2 + t2 * (k3 + t2 * k4))));
  }
};

// A realistic around-view fisheye on 1280×960. dθ_d/dθ first reaches 0 at θ = 136.4829° (the
// positive real root of 1 + 0.15 s − 0.05 s² + 0.014 s³ − 0.0027 s⁴, s = θ², by numpy's
// polynomial roots), so with the default max_fov_deg = 220 its valid region ends at 110°, where
// θ_d · fx = 692.6 px: the image circle is cropped left and right.
Intrinsics avm_fisheye() {
  Intrinsics i;
  i.fx = 331.7;
  i.fy = 330.4;
  i.cx = 641.3;
  i.cy = 478.2;
  i.k1 = 0.05;
  i.k2 = -0.01;
  i.k3 = 0.002;
  i.k4 = -0.0003;
  return i;
}
constexpr double kAvmFisheyeFoldDeg = 136.4829119178282;

// Strong barrel distortion (k1 = −0.1 alone): θ (1 + k1 θ²) peaks at θ = 1/√(−3 k1) = 1.8257
// rad (104.6°) and folds back beyond; its image is the circle fx · θ · 2/3 = 401.6 px around the
// principal point, inside the 1280×960 image.
Intrinsics strong_barrel() {
  Intrinsics i;
  i.k1 = -0.1;
  i.max_fov_deg = 360.0;
  return i;
}

// An instance and its client; the client stays valid as long as the instance lives.
struct Camera {
  avm::plugin::PluginInstance instance;
  avm::sdk::CameraModel model;
};

Camera create(const ParamSet& params) {
  avm::plugin::PluginInstance instance =
      registry().create(AVM_FAMILY_CAMERA_MODEL, "kannala_brandt", params);
  const auto model = instance.client<avm::sdk::CameraModel, avm_camera_model_table>();
  return {std::move(instance), model};
}

// A point at `range` [m] along the direction `theta` [rad] from the optical axis, at azimuth
// `phi` [rad] around it.
Vec3 point_at(double theta, double phi, double range) {
  return {range * std::sin(theta) * std::cos(phi), range * std::sin(theta) * std::sin(phi),
          range * std::cos(theta)};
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

// The largest θ [rad] along azimuth phi that project() accepts, by bisection on (0, π).
double measured_theta_max(const Camera& camera, double phi) {
  double lo = 0.0, hi = kPi;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    Vec2 uv{};
    (camera.model.project(point_at(mid, phi, 2.0), &uv) ? lo : hi) = mid;
  }
  return lo;
}

TEST(KannalaBrandtCamera, IsDiscoveredWithItsVersionAndParameters) {
  for (const auto& r : registry().refused()) {
    ADD_FAILURE() << r.message();
  }
  const avm::plugin::PluginLibrary* library =
      registry().find(AVM_FAMILY_CAMERA_MODEL, "kannala_brandt");
  ASSERT_NE(library, nullptr);
  EXPECT_EQ(library->info().version, "1.0.0");
  std::vector<std::string> names;
  for (const auto& spec : library->info().params) {
    names.push_back(spec.name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"fx", "fy", "cx", "cy", "k1", "k2", "k3", "k4",
                                             "width", "height", "max_fov_deg"}));
  const Camera camera = create({});
  EXPECT_EQ(camera.model.image_size().width, 1280);
  EXPECT_EQ(camera.model.image_size().height, 960);
}

// θ_max is where the polynomial folds or max_fov_deg / 2, whichever is less. Measured by
// bisection on project() in 8 directions: 110° (limit) and 136.48291° (fold; reference
// 136.4829119°, |Δ| < 1e-9°).
TEST(KannalaBrandtCamera, ValidRegionEndsAtTheFoldOrTheConfiguredFieldOfView) {
  Intrinsics intrinsics = avm_fisheye();
  const Camera limited = create(intrinsics.params());
  intrinsics.max_fov_deg = 360.0;
  const Camera unlimited = create(intrinsics.params());
  for (int i = 0; i < 8; ++i) {
    const double phi = 2.0 * kPi * i / 8;
    EXPECT_NEAR(measured_theta_max(limited, phi) / kDeg, 110.0, 1e-9);
    const double fold_deg = measured_theta_max(unlimited, phi) / kDeg;
    EXPECT_GT(fold_deg, 100.0);
    EXPECT_NEAR(fold_deg, kAvmFisheyeFoldDeg, 1e-9);
    RecordProperty("theta_max_deg_fold", std::to_string(fold_deg));
  }
}

// z > 0, θ < 89°: the model is cv::fisheye's. Measured: max |Δ| = 4.5e-13 px over 4 ranges ×
// 90 angles × 36 azimuths (12960 points, 0 to 88.99°).
TEST(KannalaBrandtCamera, ProjectMatchesOpenCvFisheyeInFrontOfTheCamera) {
  const Intrinsics intrinsics = avm_fisheye();
  const Camera camera = create(intrinsics.params());
  std::vector<cv::Point3d> points;
  for (const double range : {0.2, 1.0, 5.0, 40.0}) {
    for (int i = 0; i < 90; ++i) {
      for (int j = 0; j < 36; ++j) {
        const Vec3 p = point_at(i * 0.9999 * kDeg, 2.0 * kPi * j / 36, range);
        points.emplace_back(p[0], p[1], p[2]);
      }
    }
  }
  std::vector<cv::Point2d> expected;
  cv::fisheye::projectPoints(points, expected, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                             intrinsics.camera_matrix(), intrinsics.dist_coeffs());
  double max_error = 0.0;
  for (size_t k = 0; k < points.size(); ++k) {
    const cv::Point3d& p = points[k];
    Vec2 uv{};
    ASSERT_TRUE(camera.model.project({p.x, p.y, p.z}, &uv)) << "point " << p;
    max_error =
        std::max({max_error, std::abs(uv[0] - expected[k].x), std::abs(uv[1] - expected[k].y)});
  }
  EXPECT_LE(max_error, 1e-6) << "px";
  RecordProperty("max_project_error_px", scientific(max_error));
}

// Over every 8th pixel with θ_d < 1.5 rad (θ < 80.3°, z > 0; cv::fisheye::undistortPoints
// clamps θ_d to π/2, i.e. assumes a field of view of at most 180° before distortion), the angle
// between our ray and OpenCV's (x, y, 1), the latter run to convergence (100 Newton steps,
// eps 1e-15). Measured: max angle 1.8e-15 rad over 12023 pixels.
TEST(KannalaBrandtCamera, UnprojectMatchesOpenCvFisheyeInFrontOfTheCamera) {
  const Intrinsics intrinsics = avm_fisheye();
  const Camera camera = create(intrinsics.params());
  std::vector<cv::Point2d> pixels;
  std::vector<Vec3> rays;
  for (int v = 0; v < intrinsics.height; v += 8) {
    for (int u = 0; u < intrinsics.width; u += 8) {
      Vec3 ray{};
      const double theta_d =
          std::hypot((u - intrinsics.cx) / intrinsics.fx, (v - intrinsics.cy) / intrinsics.fy);
      if (theta_d < 1.5) {
        ASSERT_TRUE(camera.model.unproject({double(u), double(v)}, &ray)) << u << "," << v;
        ASSERT_GT(ray[2], 0.0);
        pixels.emplace_back(u, v);
        rays.push_back(ray);
      }
    }
  }
  ASSERT_GT(pixels.size(), 9000u);
  std::vector<cv::Point2d> undistorted;
  cv::fisheye::undistortPoints(
      pixels, undistorted, intrinsics.camera_matrix(), intrinsics.dist_coeffs(), cv::noArray(),
      cv::noArray(), cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-15));
  double max_angle = 0.0;
  for (size_t k = 0; k < pixels.size(); ++k) {
    max_angle =
        std::max(max_angle, angle_between(rays[k], {undistorted[k].x, undistorted[k].y, 1.0}));
  }
  EXPECT_LE(max_angle, 1e-9) << "rad";
  RecordProperty("unproject_pixels", std::to_string(pixels.size()));
  RecordProperty("max_unproject_angle_rad", scientific(max_angle));
}

// The whole valid region, including θ > 90° (z < 0), from both sides:
//   - every 4th pixel with a ray: project(s · unproject(uv)) == uv and the ray is a unit vector;
//   - rays on 64 azimuths × 2001 angles from 0 to θ_max: project(unproject(project(p))) ==
//     project(p), and unproject(project(p)) is p's direction. Where θ_max is the fold,
//     dθ_d/dθ → 0 and a pixel fixes θ only to about √ε (1e-8 rad) in the last 0.1%: the angle
//     there is bounded separately.
// Measured max pixel error [px] / angle inside 0.999 θ_max [rad] / angle in the last 0.1% [rad]:
//   avm_fisheye (θ_max 110°, the limit)     1.4e-12 / 4.3e-15 / 1.2e-15
//   avm_fisheye_360 (θ_max 136.48°, fold)   1.6e-12 / 1.0e-13 / 2.4e-12
//   defaults (no distortion, 110°)          2.3e-13 / 9.9e-16 / 7.7e-16
//   strong_barrel (θ_max 104.61°, fold)     8.0e-13 / 2.2e-13 / 6.9e-08
TEST(KannalaBrandtCamera, RoundTripsTheWholeValidRegion) {
  struct Case {
    const char* name;
    Intrinsics intrinsics;
  };
  Intrinsics full = avm_fisheye();
  full.max_fov_deg = 360.0;
  for (const Case& c : {Case{"avm_fisheye", avm_fisheye()}, Case{"avm_fisheye_360", full},
                        Case{"defaults", Intrinsics{}}, Case{"strong_barrel", strong_barrel()}}) {
    SCOPED_TRACE(c.name);
    const Intrinsics& intrinsics = c.intrinsics;
    const Camera camera = create(intrinsics.params());
    double max_error = 0.0;
    int with_ray = 0, behind = 0;
    for (int v = 0; v < intrinsics.height; v += 4) {
      for (int u = 0; u < intrinsics.width; u += 4) {
        Vec3 ray{};
        if (!camera.model.unproject({double(u), double(v)}, &ray)) {
          continue;
        }
        ++with_ray;
        behind += ray[2] < 0.0 ? 1 : 0;
        ASSERT_NEAR(std::hypot(ray[0], ray[1], ray[2]), 1.0, 1e-15);
        for (const double s : {0.5, 3.0, 40.0}) {
          Vec2 uv{};
          ASSERT_TRUE(camera.model.project({s * ray[0], s * ray[1], s * ray[2]}, &uv))
              << u << "," << v;
          max_error = std::max({max_error, std::abs(uv[0] - u), std::abs(uv[1] - v)});
        }
      }
    }
    EXPECT_GT(with_ray, 10000);
    EXPECT_GT(behind, 1000) << "pixels with rays beyond 90 deg";
    EXPECT_LE(max_error, 1e-6) << "px";

    const double theta_max = measured_theta_max(camera, 0.3);
    double max_angle = 0.0, max_angle_rim = 0.0, max_error_rays = 0.0;
    for (int i = 0; i < 64; ++i) {
      const double phi = 2.0 * kPi * i / 64;
      for (int k = 0; k <= 2000; ++k) {
        const Vec3 p = point_at(theta_max * k / 2000 * (1.0 - 1e-12), phi, 1.0 + 0.01 * k);
        Vec2 uv{};
        ASSERT_TRUE(camera.model.project(p, &uv)) << "theta " << theta_max * k / 2000;
        Vec3 ray{};
        ASSERT_TRUE(camera.model.unproject(uv, &ray)) << "theta " << theta_max * k / 2000;
        double& angle = k < 1998 ? max_angle : max_angle_rim;
        angle = std::max(angle, angle_between(p, ray));
        Vec2 back{};
        ASSERT_TRUE(camera.model.project(ray, &back));
        max_error_rays =
            std::max({max_error_rays, std::abs(back[0] - uv[0]), std::abs(back[1] - uv[1])});
      }
    }
    EXPECT_LE(max_angle, 1e-9) << "rad";
    EXPECT_LE(max_angle_rim, 1e-6) << "rad";
    EXPECT_LE(max_error_rays, 1e-6) << "px";
    RecordProperty(std::string("max_round_trip_error_px_") + c.name,
                   scientific(std::max(max_error, max_error_rays)));
    RecordProperty(std::string("max_round_trip_angle_rad_") + c.name, scientific(max_angle));
    RecordProperty(std::string("max_round_trip_angle_rad_rim_") + c.name,
                   scientific(max_angle_rim));
  }
}

// cv::fisheye takes θ = atan(r / z) and puts a ray at 135° (z < 0) on its mirror at 45°; here
// it lands at its own pixel, θ_d(135°) from the principal point on its own azimuth, inside the
// fold (136.48°), and is invalid once max_fov_deg = 180 excludes it.
TEST(KannalaBrandtCamera, ARayAt135DegreesProjectsToItsOwnPixelNotItsMirror) {
  Intrinsics intrinsics = avm_fisheye();
  intrinsics.max_fov_deg = 360.0;
  const Camera camera = create(intrinsics.params());
  const double phi = 30.0 * kDeg, theta = 135.0 * kDeg;
  const Vec3 p = point_at(theta, phi, 3.0);
  ASSERT_LT(p[2], 0.0);
  Vec2 uv{};
  ASSERT_TRUE(camera.model.project(p, &uv));
  const double theta_d = intrinsics.theta_d(theta);
  EXPECT_NEAR(uv[0], intrinsics.fx * theta_d * std::cos(phi) + intrinsics.cx, 1e-9);
  EXPECT_NEAR(uv[1], intrinsics.fy * theta_d * std::sin(phi) + intrinsics.cy, 1e-9);

  std::vector<cv::Point2d> mirror;
  cv::fisheye::projectPoints(std::vector<cv::Point3d>{{p[0], p[1], p[2]}}, mirror,
                             cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), intrinsics.camera_matrix(),
                             intrinsics.dist_coeffs());
  // OpenCV's pixel is the 45° ray's, on the opposite azimuth.
  const Vec3 p_mirror = point_at(45.0 * kDeg, phi + kPi, 1.0);
  Vec2 uv_mirror{};
  ASSERT_TRUE(camera.model.project(p_mirror, &uv_mirror));
  EXPECT_NEAR(mirror[0].x, uv_mirror[0], 1e-6);
  EXPECT_NEAR(mirror[0].y, uv_mirror[1], 1e-6);
  EXPECT_GT(std::hypot(uv[0] - mirror[0].x, uv[1] - mirror[0].y), 500.0);

  Vec3 ray{};
  ASSERT_TRUE(camera.model.unproject(uv, &ray));
  EXPECT_LE(angle_between(ray, p), 1e-12);

  intrinsics.max_fov_deg = 180.0;
  const Camera hemisphere = create(intrinsics.params());
  EXPECT_FALSE(hemisphere.model.project(p, &uv));
  EXPECT_TRUE(hemisphere.model.project(point_at(90.0 * kDeg - 1e-9, phi, 3.0), &uv));
  EXPECT_FALSE(hemisphere.model.project(point_at(90.0 * kDeg + 1e-9, phi, 3.0), &uv));
}

TEST(KannalaBrandtCamera, RefusesRaysBehindTheCameraBeyondThetaMax) {
  const Camera camera = create(avm_fisheye().params());  // θ_max = 110°
  Vec2 uv{};
  for (int i = 0; i < 16; ++i) {
    const double phi = 2.0 * kPi * i / 16;
    EXPECT_TRUE(camera.model.project(point_at(110.0 * kDeg - 1e-9, phi, 2.0), &uv));
    for (const double theta_deg : {110.0 + 1e-7, 120.0, 150.0, 179.0, 179.999999}) {
      EXPECT_FALSE(camera.model.project(point_at(theta_deg * kDeg, phi, 2.0), &uv))
          << theta_deg << " deg, phi " << phi;
    }
  }
  for (const Vec3& p : {Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, -0.0}, Vec3{0.0, 0.0, -5.0},
                        Vec3{0.0, 0.0, std::nan("")}, Vec3{std::nan(""), 0.0, 1.0},
                        Vec3{0.0, std::numeric_limits<double>::infinity(), 1.0}}) {
    EXPECT_FALSE(camera.model.project(p, &uv)) << p[0] << ", " << p[1] << ", " << p[2];
  }
  // Straight backwards has no pixel even when every other direction has one.
  Intrinsics everything;
  everything.max_fov_deg = 360.0;
  const Camera sphere = create(everything.params());
  EXPECT_FALSE(sphere.model.project({0.0, 0.0, -5.0}, &uv));
  EXPECT_TRUE(sphere.model.project(point_at(179.9 * kDeg, 1.0, 2.0), &uv));
  // On the axis in front: the principal point.
  ASSERT_TRUE(camera.model.project({0.0, 0.0, 2.0}, &uv));
  EXPECT_EQ(uv[0], avm_fisheye().cx);
  EXPECT_EQ(uv[1], avm_fisheye().cy);
}

// Where dθ_d/dθ reaches 0 the raw model wraps. project() is valid just inside the fold,
// invalid just beyond, and every pixel it returns along 64 azimuths × 4000 angles up to 180°
// unprojects back to its own ray. Measured: largest angle between a ray and its ray back
// 5.8e-13 rad.
TEST(KannalaBrandtCamera, RefusesRaysBeyondTheFoldNeverWrapping) {
  const Intrinsics intrinsics = strong_barrel();
  const Camera camera = create(intrinsics.params());
  const double theta_fold = 1.0 / std::sqrt(-3.0 * intrinsics.k1);
  // The raw model wraps: beyond the fold it returns angles nearer the axis again.
  ASSERT_LT(intrinsics.theta_d(2.5), intrinsics.theta_d(theta_fold) - 0.1);

  Vec2 uv{};
  for (int i = 0; i < 16; ++i) {
    const double phi = 2.0 * kPi * i / 16;
    ASSERT_TRUE(camera.model.project(point_at(theta_fold * (1.0 - 1e-9), phi, 2.0), &uv));
    EXPECT_NEAR(std::hypot(uv[0] - intrinsics.cx, uv[1] - intrinsics.cy),
                intrinsics.fx * intrinsics.theta_d(theta_fold), 1e-6);
    for (const double theta : {theta_fold * (1.0 + 1e-9), 2.0, 2.5, 3.0, 3.14}) {
      EXPECT_FALSE(camera.model.project(point_at(theta, phi, 2.0), &uv))
          << "theta " << theta << " phi " << phi;
    }
  }

  double max_angle = 0.0;
  for (int i = 0; i < 64; ++i) {
    const double phi = 2.0 * kPi * i / 64;
    int refused = 0;
    for (int k = 1; k <= 4000; ++k) {
      const Vec3 p = point_at(kPi * k / 4000, phi, 2.0);
      if (!camera.model.project(p, &uv)) {
        ++refused;
        continue;
      }
      Vec3 ray{};
      ASSERT_TRUE(camera.model.unproject(uv, &ray)) << "k " << k << " phi " << phi;
      max_angle = std::max(max_angle, angle_between(p, ray));
    }
    EXPECT_EQ(refused, 4000 - static_cast<int>(theta_fold / kPi * 4000)) << "phi " << phi;
  }
  EXPECT_LE(max_angle, 1e-9) << "rad";
  RecordProperty("max_wrap_angle_rad", scientific(max_angle));

  // The fold's image is the circle fx · θ_d(θ_fold) = 401.6 px around the principal point:
  // every pixel inside it has a ray, none outside.
  const double fold_px = intrinsics.fx * intrinsics.theta_d(theta_fold);
  for (int v = 0; v < intrinsics.height; v += 2) {
    for (int u = 0; u < intrinsics.width; u += 2) {
      const double radius = std::hypot(u - intrinsics.cx, v - intrinsics.cy);
      if (std::abs(radius - fold_px) < 0.01) {
        continue;
      }
      Vec3 ray{};
      EXPECT_EQ(camera.model.unproject({double(u), double(v)}, &ray), radius < fold_px)
          << u << "," << v << " at " << radius << " px";
    }
  }
}

TEST(KannalaBrandtCamera, RefusesAPrincipalPointOutsideTheImageNamingIt) {
  const std::string who = "camera_model 'kannala_brandt' (" +
                          registry().find(AVM_FAMILY_CAMERA_MODEL, "kannala_brandt")->path() + ")";
  Intrinsics intrinsics;
  intrinsics.width = 640;
  intrinsics.cx = 700.0;
  try {
    create(intrinsics.params());
    FAIL() << "created with cx outside the image";
  } catch (const avm::sdk::Error& e) {
    EXPECT_EQ(e.status(), AVM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(std::string(e.what()),
              who +
                  ": create failed: parameter 'cx': principal point 700 px lies outside the "
                  "image [-0.5, 639.5] px (width 640)");
  }
  // Every problem at once.
  intrinsics.height = 480;
  intrinsics.cy = 480.0;
  try {
    create(intrinsics.params());
    FAIL() << "created with cx and cy outside the image";
  } catch (const avm::sdk::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              who +
                  ": create failed: parameter 'cx': principal point 700 px lies outside the "
                  "image [-0.5, 639.5] px (width 640); parameter 'cy': principal point 480 px "
                  "lies outside the image [-0.5, 479.5] px (height 480)");
  }
  // The edges of the image are inside it.
  intrinsics.cx = 639.5;
  intrinsics.cy = -0.5;
  EXPECT_NO_THROW(create(intrinsics.params()));
}

TEST(KannalaBrandtCamera, RefusesOutOfRangeParametersNamingThem) {
  try {
    create(ParamSet()
               .set("max_fov_deg", ParamValue::Double(361.0))
               .set("fy", ParamValue::Double(0.0))
               .set("k4", ParamValue::Double(-1000.0)));
    FAIL() << "created with max_fov_deg = 361";
  } catch (const avm::sdk::Error& e) {
    EXPECT_EQ(e.status(), AVM_ERROR_INVALID_ARGUMENT);
    const std::string message = e.what();
    for (const char* expected :
         {"parameter 'max_fov_deg': expected double in [1, 360] [deg], got 361",
          "parameter 'fy': expected double in [1, 100000] [px], got 0",
          "parameter 'k4': expected double in [-100, 100], got -1000"}) {
      EXPECT_NE(message.find(expected), std::string::npos) << message;
    }
  }
}

}  // namespace
