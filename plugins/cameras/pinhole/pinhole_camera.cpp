// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `pinhole` camera model: OpenCV's pinhole camera with radial-tangential distortion, exactly
// the five-coefficient model of cv::projectPoints (distCoeffs = k1, k2, p1, p2, k3). For a point
// p_cam = (X, Y, Z) [m] in the camera's optical frame (z along the axis, x right, y down):
//   x = X / Z,  y = Y / Z,  r² = x² + y²            undistorted normalized coordinates
//   radial = 1 + k1 r² + k2 r⁴ + k3 r⁶
//   x_d = x · radial + 2 p1 x y + p2 (r² + 2 x²)
//   y_d = y · radial + p1 (r² + 2 y²) + 2 p2 x y
//   u = fx x_d + cx,  v = fy y_d + cy               [px], (0, 0) = centre of the top-left pixel
//
// Valid region: Z > 0 and r ≤ r_max, a disc in undistorted normalized coordinates, where r_max
// is the least of
//   - tan(max_incidence_deg), the limit on the angle between the ray and the optical axis;
//   - the radius where d(r · radial(r))/dr = 1 + 3 k1 r² + 5 k2 r⁴ + 7 k3 r⁶ first reaches 0:
//     beyond it the polynomial folds back and cv::projectPoints returns a pixel that a ray
//     nearer the axis also reaches (a wrapped pixel);
//   - with tangential coefficients, the radius where the Jacobian determinant of the whole 2-D
//     map (x, y) → (x_d, y_d) first reaches 0 in any direction (searched over 360 directions);
//     without them the determinant is radial · d(r · radial)/dr and this is the previous limit.
// All three are computed once, at construction. Inside the disc the map is locally one-to-one,
// so project() never returns a wrapped pixel; outside it project() and unproject() say invalid.
//
// unproject() inverts the map by damped Newton iteration on the 2-D distortion map, starting at
// the distorted point, each step halved until the residual decreases and kept inside the
// valid disc. A pixel is valid when the residual |(x_d, y_d) − pixel's normalized point| ends
// at ≤ 1e-12 (normalized units; 1e-9 px at fx = 1000) inside the disc. Pixels outside the image
// are unprojected too, as cv::undistortPoints does.
//
// Thread-safety: const and stateless after construction; the host may call distinct instances
// concurrently.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"

namespace {

using avm::sdk::ParamSpec;
using avm::sdk::Vec2;
using avm::sdk::Vec3;

constexpr double kPi = 3.14159265358979323846;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// unproject() accepts a solution whose distorted point is this close to the pixel's normalized
// point [normalized units].
constexpr double kUndistortTolerance = 1e-12;
constexpr int kMaxNewtonIterations = 50;
constexpr int kMaxStepHalvings = 40;
// The search for the Jacobian fold: directions around the axis, and radial samples per
// direction before bisection.
constexpr int kFoldDirections = 360;
constexpr int kFoldSamples = 1000;

// ∂(x_d, y_d)/∂(x, y), row-major.
using Jacobian = std::array<double, 4>;

// OpenCV's radial-tangential distortion of undistorted normalized coordinates.
struct Distortion {
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;

  // Distorted normalized point of (x, y); its Jacobian too when `jacobian` is not null. The
  // terms are summed in cv::projectPoints' order.
  Vec2 apply(double x, double y, Jacobian* jacobian = nullptr) const {
    const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
    const double radial = 1.0 + k1 * r2 + k2 * r4 + k3 * r6;
    const double a1 = 2.0 * x * y, a2 = r2 + 2.0 * x * x, a3 = r2 + 2.0 * y * y;
    if (jacobian != nullptr) {
      const double dradial_dr2 = k1 + 2.0 * k2 * r2 + 3.0 * k3 * r4;
      const double cross = 2.0 * x * y * dradial_dr2 + 2.0 * p1 * x + 2.0 * p2 * y;
      *jacobian = {radial + 2.0 * x * x * dradial_dr2 + 2.0 * p1 * y + 6.0 * p2 * x, cross, cross,
                   radial + 2.0 * y * y * dradial_dr2 + 6.0 * p1 * y + 2.0 * p2 * x};
    }
    return {x * radial + p1 * a1 + p2 * a2, y * radial + p1 * a3 + p2 * a1};
  }

  // d(r · radial(r))/dr as a function of s = r².
  double radial_slope(double s) const {
    return 1.0 + s * (3.0 * k1 + s * (5.0 * k2 + s * 7.0 * k3));
  }
};

double determinant(const Jacobian& j) { return j[0] * j[3] - j[1] * j[2]; }

// The largest t in [lo, hi) with f(t) > 0 that bisection reaches, given f(lo) > 0 ≥ f(hi).
template <typename F>
double last_positive(const F& f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) {
      break;
    }
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  return lo;
}

// The s = r² in (0, s_limit] where the radial slope first reaches ≤ 0 (from just below, so the
// slope is still positive there); kInfinity when it stays positive up to s_limit. The roots of
// the slope's derivative 3 k1 + 10 k2 s + 21 k3 s² cut [0, s_limit] into pieces on which the
// slope is monotonic; the first piece whose right end is ≤ 0 holds the root.
double radial_fold_r2(const Distortion& d, double s_limit) {
  std::vector<double> knots = {0.0, s_limit};
  const double a = 21.0 * d.k3, b = 10.0 * d.k2, c = 3.0 * d.k1;
  if (a == 0.0) {
    if (b != 0.0) {
      knots.push_back(-c / b);
    }
  } else if (const double disc = b * b - 4.0 * a * c; disc >= 0.0) {
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    knots.push_back(q / a);
    if (q != 0.0) {
      knots.push_back(c / q);
    }
  }
  std::sort(knots.begin(), knots.end());
  const auto slope = [&d](double s) { return d.radial_slope(s); };
  for (size_t i = 1; i < knots.size(); ++i) {
    if (knots[i] <= 0.0 || knots[i] > s_limit) {
      continue;
    }
    if (slope(knots[i]) <= 0.0) {
      return last_positive(slope, std::max(knots[i - 1], 0.0), knots[i]);
    }
  }
  return kInfinity;
}

// The radius in (0, r_limit] where the Jacobian determinant of the full map first reaches ≤ 0
// in any of kFoldDirections directions; r_limit when it stays positive.
double jacobian_fold_radius(const Distortion& d, double r_limit) {
  double r_fold = r_limit;
  for (int i = 0; i < kFoldDirections; ++i) {
    const double phi = 2.0 * kPi * i / kFoldDirections, c = std::cos(phi), s = std::sin(phi);
    const auto det = [&](double r) {
      Jacobian j;
      d.apply(r * c, r * s, &j);
      return determinant(j);
    };
    // Nothing beyond the fold found so far matters: search (0, r_fold] only.
    const double step = r_fold / kFoldSamples;
    for (int k = 1; k <= kFoldSamples; ++k) {
      if (det(k * step) <= 0.0) {
        r_fold = last_positive(det, (k - 1) * step, k * step);
        break;
      }
    }
  }
  return r_fold;
}

std::string format(double v) { return avm::sdk::ParamValue::format_double(v); }

// "parameter 'cx': principal point 700 px lies outside the image [-0.5, 639.5] px (width 640)",
// or "" when c lies in the image.
std::string principal_point_problem(const char* name, double c, int64_t extent,
                                    const char* extent_name) {
  const double last = static_cast<double>(extent) - 0.5;
  if (c >= -0.5 && c <= last) {
    return "";
  }
  return std::string("parameter '") + name + "': principal point " + format(c) +
         " px lies outside the image [-0.5, " + format(last) + "] px (" + extent_name + " " +
         std::to_string(extent) + ")";
}

class PinholeCamera final : public avm::sdk::CameraModelPlugin {
 public:
  explicit PinholeCamera(const avm::sdk::PluginContext& context)
      : CameraModelPlugin(context),
        fx_(params().get_double("fx")),
        fy_(params().get_double("fy")),
        cx_(params().get_double("cx")),
        cy_(params().get_double("cy")),
        distortion_{params().get_double("k1"), params().get_double("k2"), params().get_double("p1"),
                    params().get_double("p2"), params().get_double("k3")},
        size_{static_cast<int32_t>(params().get_int("width")),
              static_cast<int32_t>(params().get_int("height"))} {
    std::string problems;
    for (const std::string& p : {principal_point_problem("cx", cx_, size_.width, "width"),
                                 principal_point_problem("cy", cy_, size_.height, "height")}) {
      if (!p.empty()) {
        problems += (problems.empty() ? "" : "; ") + p;
      }
    }
    if (!problems.empty()) {
      throw avm::sdk::invalid_argument(problems);
    }

    const double incidence_r = std::tan(params().get_double("max_incidence_deg") * kPi / 180.0);
    const double radial_r = std::sqrt(radial_fold_r2(distortion_, incidence_r * incidence_r));
    double r_max = std::min(incidence_r, radial_r);
    if (distortion_.p1 != 0.0 || distortion_.p2 != 0.0) {
      r_max = jacobian_fold_radius(distortion_, r_max);
    }
    r2_max_ = r_max * r_max;
    report_valid_region(incidence_r, radial_r, r_max);
  }

  static avm::sdk::PluginInfo info() {
    constexpr double kMaxK = 1000.0, kMaxSize = 16384.0;
    return {"pinhole",
            "1.0.0",
            "pinhole camera with OpenCV radial-tangential distortion (k1, k2, p1, p2, k3)",
            {ParamSpec::Double("fx", 800.0, "px", "focal length along u").range(1.0, 1e5),
             ParamSpec::Double("fy", 800.0, "px", "focal length along v").range(1.0, 1e5),
             ParamSpec::Double("cx", 639.5, "px", "principal point u; inside the image")
                 .range(-0.5, kMaxSize - 0.5),
             ParamSpec::Double("cy", 479.5, "px", "principal point v; inside the image")
                 .range(-0.5, kMaxSize - 0.5),
             ParamSpec::Double("k1", 0.0, "", "radial coefficient of r^2").range(-kMaxK, kMaxK),
             ParamSpec::Double("k2", 0.0, "", "radial coefficient of r^4").range(-kMaxK, kMaxK),
             ParamSpec::Double("p1", 0.0, "", "tangential coefficient p1").range(-1.0, 1.0),
             ParamSpec::Double("p2", 0.0, "", "tangential coefficient p2").range(-1.0, 1.0),
             ParamSpec::Double("k3", 0.0, "", "radial coefficient of r^6").range(-kMaxK, kMaxK),
             ParamSpec::Int("width", 1280, "px", "image width").range(1, kMaxSize),
             ParamSpec::Int("height", 960, "px", "image height").range(1, kMaxSize),
             ParamSpec::Double("max_incidence_deg", 80.0, "deg",
                               "largest angle between a valid ray and the optical axis")
                 .range(1.0, 89.9)}};
  }

  bool project(const Vec3& p_cam, Vec2* uv) const override {
    if (!(p_cam[2] > 0.0)) {
      return false;
    }
    const double x = p_cam[0] / p_cam[2], y = p_cam[1] / p_cam[2];
    if (!(x * x + y * y <= r2_max_)) {
      return false;  // also refuses NaN and infinity
    }
    const Vec2 xy_dist = distortion_.apply(x, y);
    *uv = {fx_ * xy_dist[0] + cx_, fy_ * xy_dist[1] + cy_};
    return true;
  }

  bool unproject(const Vec2& uv, Vec3* ray) const override {
    Vec2 xy{};
    if (!undistort({(uv[0] - cx_) / fx_, (uv[1] - cy_) / fy_}, &xy)) {
      return false;
    }
    const double norm = std::sqrt(xy[0] * xy[0] + xy[1] * xy[1] + 1.0);
    *ray = {xy[0] / norm, xy[1] / norm, 1.0 / norm};
    // The test project() applies, on the ray itself: a solution on the disc's rim must not
    // give a ray that project() then refuses.
    const double x = (*ray)[0] / (*ray)[2], y = (*ray)[1] / (*ray)[2];
    return x * x + y * y <= r2_max_;
  }

  avm::sdk::ImageSize image_size() const override { return size_; }

 private:
  // Moves xy onto the valid disc when it lies outside.
  Vec2 into_valid_region(const Vec2& xy) const {
    const double r2 = xy[0] * xy[0] + xy[1] * xy[1];
    if (r2 <= r2_max_) {
      return xy;
    }
    const double scale = std::sqrt(r2_max_ / r2);
    return {xy[0] * scale, xy[1] * scale};
  }

  // Undistorted normalized point whose distorted point is xy_dist; false when none in the valid
  // disc reaches it to kUndistortTolerance.
  bool undistort(const Vec2& xy_dist, Vec2* xy_undist) const {
    if (!std::isfinite(xy_dist[0]) || !std::isfinite(xy_dist[1])) {
      return false;
    }
    const auto residual = [&xy_dist](const Vec2& f) {
      return std::hypot(f[0] - xy_dist[0], f[1] - xy_dist[1]);
    };
    Vec2 xy = into_valid_region(xy_dist);
    Jacobian jacobian{};
    Vec2 f = distortion_.apply(xy[0], xy[1], &jacobian);
    double error = residual(f);
    for (int iteration = 0; iteration < kMaxNewtonIterations && error > 0.0; ++iteration) {
      const double det = determinant(jacobian);
      if (!(det > 0.0)) {
        break;  // on the fold: the disc's rim
      }
      const double ex = f[0] - xy_dist[0], ey = f[1] - xy_dist[1];
      const Vec2 step = {(jacobian[3] * ex - jacobian[1] * ey) / det,
                         (jacobian[0] * ey - jacobian[2] * ex) / det};
      bool improved = false;
      double t = 1.0;
      for (int halving = 0; halving < kMaxStepHalvings; ++halving, t *= 0.5) {
        const Vec2 candidate = into_valid_region({xy[0] - t * step[0], xy[1] - t * step[1]});
        Jacobian candidate_jacobian{};
        const Vec2 candidate_f = distortion_.apply(candidate[0], candidate[1], &candidate_jacobian);
        const double candidate_error = residual(candidate_f);
        if (candidate_error < error) {
          xy = candidate;
          f = candidate_f;
          jacobian = candidate_jacobian;
          error = candidate_error;
          improved = true;
          break;
        }
        // Converged to rounding: a full Newton step no longer helps, and halving will not.
        if (error <= kUndistortTolerance) {
          break;
        }
      }
      if (!improved) {
        break;
      }
    }
    if (!(error <= kUndistortTolerance)) {
      return false;
    }
    *xy_undist = xy;
    return true;
  }

  void report_valid_region(double incidence_r, double radial_r, double r_max) const {
    char degrees[32];
    std::snprintf(degrees, sizeof degrees, "%.2f", std::atan(r_max) * 180.0 / kPi);
    const char* limit = r_max == incidence_r ? "max_incidence_deg"
                        : r_max == radial_r  ? "the radial distortion's fold"
                                             : "the distortion's fold (with tangential terms)";
    const std::string region =
        std::string("valid up to ") + degrees + " deg from the axis (" + limit + ")";
    int corners_without_ray = 0;
    for (const double u : {-0.5, size_.width - 0.5}) {
      for (const double v : {-0.5, size_.height - 0.5}) {
        Vec3 ray{};
        if (!unproject({u, v}, &ray)) {
          ++corners_without_ray;
        }
      }
    }
    if (corners_without_ray > 0) {
      host().warn(context().instance_name() + ": " + std::to_string(corners_without_ray) +
                  " of 4 image corners have no ray; " + region);
    } else {
      host().debug(context().instance_name() + ": " + region);
    }
  }

  double fx_, fy_, cx_, cy_;
  Distortion distortion_;
  avm::sdk::ImageSize size_;
  double r2_max_ = 0.0;  // square of the valid disc's radius [normalized units²]
};

}  // namespace

AVM_REGISTER_PLUGIN(PinholeCamera)
