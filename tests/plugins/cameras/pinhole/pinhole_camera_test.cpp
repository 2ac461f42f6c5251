// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `pinhole` plugin as users see it: loaded through the kernel's registry and called through
// its C table, checked against OpenCV (cv::projectPoints, cv::undistortPoints) as an
// independent reference of the radial-tangential model.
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

const avm::plugin::PluginRegistry& registry() { return avm::testing::build_tree_registry(); }

// Intrinsics in OpenCV's terms: K = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] [px] and
// distCoeffs = (k1, k2, p1, p2, k3).
struct Intrinsics {
  double fx = 800.0, fy = 800.0, cx = 639.5, cy = 479.5;
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;
  int width = 1280, height = 960;

  ParamSet params() const {
    const auto real = [](double v) { return ParamValue::Double(v); };
    return ParamSet()
        .set("fx", real(fx))
        .set("fy", real(fy))
        .set("cx", real(cx))
        .set("cy", real(cy))
        .set("k1", real(k1))
        .set("k2", real(k2))
        .set("p1", real(p1))
        .set("p2", real(p2))
        .set("k3", real(k3))
        .set("width", ParamValue::Int(width))
        .set("height", ParamValue::Int(height));
  }
  cv::Matx33d camera_matrix() const { return {fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0}; }
  cv::Vec<double, 5> dist_coeffs() const { return {k1, k2, p1, p2, k3}; }
};

// A realistic 1280×960 calibration with barrel distortion; its radial fold lies near 61° from
// the axis, beyond the image corners (about 46°).
Intrinsics realistic() {
  Intrinsics i;
  i.fx = 1005.3;
  i.fy = 1003.9;
  i.cx = 641.2;
  i.cy = 478.6;
  i.k1 = -0.28;
  i.k2 = 0.07;
  i.p1 = 1e-4;
  i.p2 = -2e-4;
  i.k3 = -0.008;
  return i;
}

// Strong barrel distortion (k1 = -0.5 alone): r · (1 + k1 r²) peaks at r = 1/√(-3 k1) = 0.8165
// (39.2° from the axis) and folds back beyond; fx = 800 puts the fold's image 435 px from the
// principal point, inside the 1280×960 image.
Intrinsics strong_barrel() {
  Intrinsics i;
  i.k1 = -0.5;
  return i;
}

// An instance and its client; the client stays valid as long as the instance lives.
struct Camera {
  avm::plugin::PluginInstance instance;
  avm::sdk::CameraModel model;
};

Camera create(const ParamSet& params) {
  avm::plugin::PluginInstance instance =
      registry().create(AVM_FAMILY_CAMERA_MODEL, "pinhole", params);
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

TEST(PinholeCamera, IsDiscoveredWithItsVersionAndParameters) {
  for (const auto& r : registry().refused()) {
    ADD_FAILURE() << r.message();
  }
  const avm::plugin::PluginLibrary* library = registry().find(AVM_FAMILY_CAMERA_MODEL, "pinhole");
  ASSERT_NE(library, nullptr);
  EXPECT_EQ(library->info().version, "1.0.0");
  std::vector<std::string> names;
  for (const auto& spec : library->info().params) {
    names.push_back(spec.name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3",
                                             "width", "height", "max_incidence_deg"}));
  const Camera camera = create({});
  EXPECT_EQ(camera.model.image_size().width, 1280);
  EXPECT_EQ(camera.model.image_size().height, 960);
}

// Measured: max |Δ| = 4.5e-13 px over the 3508 points with r ≤ 1.75 (x/Z, y/Z on a 0.1 grid in
// [-1.5, 1.5], at 4 ranges).
TEST(PinholeCamera, ProjectMatchesOpenCvProjectPoints) {
  const Intrinsics intrinsics = realistic();
  const Camera camera = create(intrinsics.params());
  std::vector<cv::Point3d> points;
  for (const double z : {0.3, 1.0, 4.0, 25.0}) {
    for (int i = -15; i <= 15; ++i) {
      for (int j = -15; j <= 15; ++j) {
        points.emplace_back(0.1 * i * z, 0.1 * j * z, z);
      }
    }
  }
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), intrinsics.camera_matrix(),
                    intrinsics.dist_coeffs(), expected);
  double max_error = 0.0;
  int compared = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    const cv::Point3d& p = points[k];
    Vec2 uv{};
    const bool valid = camera.model.project({p.x, p.y, p.z}, &uv);
    // The grid's corners (r = 2.12) lie beyond the fold (r = 1.84), where OpenCV wraps.
    if (std::hypot(p.x / p.z, p.y / p.z) > 1.75) {
      continue;
    }
    ASSERT_TRUE(valid) << "point " << p;
    max_error =
        std::max({max_error, std::abs(uv[0] - expected[k].x), std::abs(uv[1] - expected[k].y)});
    ++compared;
  }
  EXPECT_EQ(compared, 3508);
  EXPECT_LE(max_error, 1e-9) << "px";
  RecordProperty("max_project_error_px", scientific(max_error));
}

// Measured over every 8th pixel of the image (19200 pixels), in normalized units (x/z, y/z):
//   - against cv::undistortPoints with 200 fixed-point iterations (converged): max |Δ| = 7.8e-16;
//   - against its default of 5 iterations: max |Δ| = 2.5e-3 (about 2.5 px): OpenCV's default
//     stops short of convergence with this much distortion, so it is recorded, not asserted.
TEST(PinholeCamera, UnprojectMatchesOpenCvUndistortPoints) {
  const Intrinsics intrinsics = realistic();
  const Camera camera = create(intrinsics.params());
  std::vector<cv::Point2d> pixels;
  for (int v = 0; v < intrinsics.height; v += 8) {
    for (int u = 0; u < intrinsics.width; u += 8) {
      pixels.emplace_back(u, v);
    }
  }
  std::vector<cv::Point2d> converged, default_iterations;
  cv::undistortPoints(pixels, converged, intrinsics.camera_matrix(), intrinsics.dist_coeffs(),
                      cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT, 200, 0.0));
  cv::undistortPoints(pixels, default_iterations, intrinsics.camera_matrix(),
                      intrinsics.dist_coeffs());
  double max_error = 0.0, max_error_default = 0.0;
  for (size_t k = 0; k < pixels.size(); ++k) {
    Vec3 ray{};
    ASSERT_TRUE(camera.model.unproject({pixels[k].x, pixels[k].y}, &ray)) << pixels[k];
    const double x = ray[0] / ray[2], y = ray[1] / ray[2];
    max_error = std::max({max_error, std::abs(x - converged[k].x), std::abs(y - converged[k].y)});
    max_error_default = std::max({max_error_default, std::abs(x - default_iterations[k].x),
                                  std::abs(y - default_iterations[k].y)});
  }
  EXPECT_LE(max_error, 1e-12);
  RecordProperty("max_unproject_error", scientific(max_error));
  RecordProperty("max_unproject_error_opencv_default", scientific(max_error_default));
}

// For every pixel (every 4th) with a ray, project(s · unproject(uv)) == uv and the ray is a
// unit vector; with realistic or no distortion, every pixel of the image has a ray.
// Measured: max |project(s · unproject(uv)) − uv| = 4.5e-13 px (realistic), 2.3e-13 px
// (defaults), 2.3e-13 px (strong barrel with tangential terms), 5.7e-13 px (pincushion).
TEST(PinholeCamera, RoundTripsEveryPixelThatHasARay) {
  struct Case {
    const char* name;
    Intrinsics intrinsics;
    double max_incidence_deg;
    bool every_pixel_has_a_ray;
  };
  Intrinsics barrel = strong_barrel();
  barrel.p1 = 0.01;
  barrel.p2 = -0.02;
  Intrinsics pincushion;
  pincushion.fx = pincushion.fy = 250.0;
  pincushion.k1 = 0.2;
  pincushion.k2 = 0.05;
  for (const Case& c :
       {Case{"realistic", realistic(), 80.0, true}, Case{"defaults", Intrinsics{}, 80.0, true},
        Case{"strong_barrel", barrel, 80.0, false}, Case{"pincushion", pincushion, 55.0, false}}) {
    SCOPED_TRACE(c.name);
    const Intrinsics& intrinsics = c.intrinsics;
    const Camera camera = create(
        intrinsics.params().set("max_incidence_deg", ParamValue::Double(c.max_incidence_deg)));
    double max_error = 0.0;
    int pixels = 0, with_ray = 0;
    for (int v = 0; v < intrinsics.height; v += 4) {
      for (int u = 0; u < intrinsics.width; u += 4) {
        ++pixels;
        Vec3 ray{};
        if (!camera.model.unproject({double(u), double(v)}, &ray)) {
          continue;
        }
        ++with_ray;
        ASSERT_NEAR(std::hypot(ray[0], ray[1], ray[2]), 1.0, 1e-15);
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
    EXPECT_LE(max_error, 1e-9) << "px";
    RecordProperty(std::string("max_round_trip_error_px_") + c.name, scientific(max_error));
  }
}

TEST(PinholeCamera, RefusesPointsOnOrBehindTheImagePlane) {
  const Camera camera = create(realistic().params());
  Vec2 uv{};
  EXPECT_TRUE(camera.model.project({1e-4, -2e-4, 1e-3}, &uv));
  for (const Vec3& p :
       {Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, -0.0}, Vec3{1e-6, 0.0, 0.0}, Vec3{0.1, -0.2, -1e-3},
        Vec3{0.0, 0.0, -5.0}, Vec3{0.3, 0.2, -1.0}, Vec3{0.0, 0.0, std::nan("")}}) {
    EXPECT_FALSE(camera.model.project(p, &uv)) << p[0] << ", " << p[1] << ", " << p[2];
  }
}

TEST(PinholeCamera, RefusesRaysBeyondTheIncidenceLimit) {
  // Without distortion and fx = 100, 60° from the axis lies 173 px from the principal point:
  // inside the image, so unproject() must refuse pixels beyond it too.
  Intrinsics intrinsics;
  intrinsics.fx = intrinsics.fy = 100.0;
  const Camera camera =
      create(intrinsics.params().set("max_incidence_deg", ParamValue::Double(60)));
  for (int i = 0; i < 16; ++i) {
    const double phi = 2.0 * kPi * i / 16;
    Vec2 uv{};
    EXPECT_TRUE(camera.model.project(point_at((60.0 - 1e-9) * kPi / 180.0, phi, 2.0), &uv));
    EXPECT_FALSE(camera.model.project(point_at((60.0 + 1e-9) * kPi / 180.0, phi, 2.0), &uv));
    const double inside = 100.0 * std::tan(59.9 * kPi / 180.0);
    const double outside = 100.0 * std::tan(60.1 * kPi / 180.0);
    Vec3 ray{};
    EXPECT_TRUE(camera.model.unproject(
        {639.5 + inside * std::cos(phi), 479.5 + inside * std::sin(phi)}, &ray));
    EXPECT_FALSE(camera.model.unproject(
        {639.5 + outside * std::cos(phi), 479.5 + outside * std::sin(phi)}, &ray));
  }
}

TEST(PinholeCamera, RefusesPointsBeyondTheRadialFold) {
  const Intrinsics intrinsics = strong_barrel();
  const Camera camera = create(intrinsics.params());
  const double r_fold = 1.0 / std::sqrt(-3.0 * intrinsics.k1);
  const auto opencv_u = [&](double r) {
    std::vector<cv::Point2d> uv;
    cv::projectPoints(std::vector<cv::Point3d>{{r, 0.0, 1.0}}, cv::Vec3d(0, 0, 0),
                      cv::Vec3d(0, 0, 0), intrinsics.camera_matrix(), intrinsics.dist_coeffs(), uv);
    return uv[0].x;
  };
  // The raw model wraps: beyond the fold OpenCV returns pixels nearer the centre again.
  ASSERT_LT(opencv_u(1.2), opencv_u(r_fold) - 50.0);

  Vec2 uv{};
  EXPECT_TRUE(camera.model.project({r_fold * (1.0 - 1e-9), 0.0, 1.0}, &uv));
  EXPECT_NEAR(uv[0], opencv_u(r_fold), 1e-6);
  for (const double r : {r_fold * (1.0 + 1e-9), 1.0, 1.2, 2.0, 10.0}) {
    for (int i = 0; i < 16; ++i) {
      const double phi = 2.0 * kPi * i / 16;
      EXPECT_FALSE(camera.model.project({r * std::cos(phi), r * std::sin(phi), 1.0}, &uv))
          << "r " << r << " phi " << phi;
    }
  }
  // The fold's image is the circle fx · r_fold · 2/3 = 435.5 px around the principal point:
  // every pixel inside it has a ray, none outside.
  const double fold_px = intrinsics.fx * r_fold * 2.0 / 3.0;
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

// With tangential terms the 2-D map folds in a different place per direction. Sweeping rays
// out to 3 (72° from the axis) in 64 directions: every pixel project() returns unprojects back
// to its own ray, so no pixel is a wrapped one; and project() does refuse part of each sweep.
// Measured: the largest angle between a ray and the ray back is 2.2e-12 rad.
TEST(PinholeCamera, NeverReturnsAWrappedPixel) {
  Intrinsics intrinsics = strong_barrel();
  intrinsics.p1 = 0.01;
  intrinsics.p2 = -0.02;
  const Camera camera = create(intrinsics.params());
  double max_angle = 0.0;
  for (int i = 0; i < 64; ++i) {
    const double phi = 2.0 * kPi * i / 64;
    int refused = 0;
    for (int k = 1; k <= 6000; ++k) {
      const double r = 0.0005 * k;
      const Vec3 p_cam = {r * std::cos(phi), r * std::sin(phi), 1.0};
      Vec2 uv{};
      if (!camera.model.project(p_cam, &uv)) {
        ++refused;
        continue;
      }
      Vec3 ray{};
      ASSERT_TRUE(camera.model.unproject(uv, &ray)) << "r " << r << " phi " << phi;
      max_angle = std::max(max_angle, angle_between(p_cam, ray));
    }
    EXPECT_GT(refused, 4000) << "phi " << phi;
  }
  EXPECT_LE(max_angle, 1e-9) << "rad";
  RecordProperty("max_wrap_angle_rad", scientific(max_angle));
}

TEST(PinholeCamera, RefusesAPrincipalPointOutsideTheImageNamingIt) {
  const std::string who = "camera_model 'pinhole' (" +
                          registry().find(AVM_FAMILY_CAMERA_MODEL, "pinhole")->path() + ")";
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

TEST(PinholeCamera, RefusesOutOfRangeParametersNamingThem) {
  try {
    create(ParamSet()
               .set("max_incidence_deg", ParamValue::Double(90.0))
               .set("fy", ParamValue::Double(0.0)));
    FAIL() << "created with max_incidence_deg = 90";
  } catch (const avm::sdk::Error& e) {
    EXPECT_EQ(e.status(), AVM_ERROR_INVALID_ARGUMENT);
    const std::string message = e.what();
    EXPECT_NE(message.find("parameter 'max_incidence_deg': expected double in [1, 89.9] [deg], "
                           "got 90"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("parameter 'fy': expected double in [1, 100000] [px], got 0"),
              std::string::npos)
        << message;
  }
}

}  // namespace
