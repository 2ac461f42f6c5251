// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `kannala_brandt` camera model: the four-coefficient equidistant fisheye model of
// cv::fisheye (Kannala & Brandt 2006), extended to rays beyond 90° from the axis, which
// around-view fisheyes (190–220° field of view) see. For a point p_cam = (X, Y, Z) [m] in the
// camera's optical frame (z along the axis, x right, y down):
//   r = √(X² + Y²),  θ = atan2(r, Z) ∈ [0, π]              angle from the optical axis [rad]
//   θ_d = θ (1 + k1 θ² + k2 θ⁴ + k3 θ⁶ + k4 θ⁸)             distorted angle [rad]
//   u = fx θ_d X / r + cx,  v = fy θ_d Y / r + cy         [px], (0, 0) = centre of top-left pixel
// On the axis (r = 0, Z > 0) the pixel is the principal point, the limit of θ_d / r → 1 / Z.
// cv::fisheye uses θ = atan(r / Z) instead, which maps a ray at 135° onto its mirror at 45°; the
// two agree for Z > 0.
//
// Valid region: 0 < |p_cam|, θ ≤ θ_max and θ < π, where θ_max is the lesser of
//   - max_fov_deg / 2, the configured limit on the full field of view;
//   - the first θ > 0 where dθ_d/dθ = 1 + 3 k1 θ² + 5 k2 θ⁴ + 7 k3 θ⁶ + 9 k4 θ⁸ reaches 0: beyond
//     it θ_d folds back and the raw model returns a pixel that a ray nearer the axis also
//     reaches (a wrapped pixel). Found at construction as the first root of that quartic in θ²,
//     isolated between the roots of its derivatives (each found the same way) and bisected.
// Inside, θ_d is strictly increasing in θ, so project() is one-to-one and never returns a
// wrapped pixel; outside it project() says invalid. The ray straight backwards (θ = π) is
// refused even with max_fov_deg = 360: its pixel would be a whole circle.
//
// unproject() solves θ_d(θ) = r_d, r_d = |((u − cx) / fx, (v − cy) / fy)|, by Newton iteration
// safeguarded by bisection on [0, θ_max], iterated to a few ulp of r_d. A pixel is valid when
// r_d ≤ θ_d(θ_max) + 1e-12 and the residual |θ_d(θ) − r_d| ends at ≤ 1e-12 [rad] (3.3e-10 px at
// fx = 330); its ray is the unit vector (sin θ · x_d / r_d, sin θ · y_d / r_d, cos θ), with
// z < 0 beyond 90°. Pixels outside the image are unprojected too, as
// cv::fisheye::undistortPoints does.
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

// unproject() accepts a θ whose θ_d is this close to the pixel's r_d [rad].
constexpr double kUndistortTolerance = 1e-12;
constexpr int kMaxNewtonIterations = 100;
constexpr int kBisections = 200;

// A polynomial c[0] + c[1] s + c[2] s² + …, without trailing zero coefficients.
using Polynomial = std::vector<double>;

Polynomial trimmed(Polynomial c) {
  while (!c.empty() && c.back() == 0.0) {
    c.pop_back();
  }
  return c;
}

double evaluate(const Polynomial& c, double s) {
  double value = 0.0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) {
    value = value * s + *it;
  }
  return value;
}

Polynomial derivative(const Polynomial& c) {
  Polynomial d;
  for (size_t i = 1; i < c.size(); ++i) {
    d.push_back(static_cast<double>(i) * c[i]);
  }
  return trimmed(d);
}

// The largest t in [lo, hi) with f(t) > 0 that bisection reaches, given f(lo) > 0 ≥ f(hi).
template <typename F>
double last_positive(const F& f, double lo, double hi) {
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) {
      break;
    }
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  return lo;
}

// Sorted real roots of c in (lo, hi]. The roots of c' cut [lo, hi] into pieces on which c is
// monotonic, so each piece holds at most one root, bracketed by a change of sign.
std::vector<double> roots(const Polynomial& c, double lo, double hi) {
  if (c.size() <= 1) {
    return {};
  }
  std::vector<double> knots = roots(derivative(c), lo, hi);
  knots.insert(knots.begin(), lo);
  knots.push_back(hi);
  std::vector<double> out;
  const auto f = [&c](double s) { return evaluate(c, s); };
  for (size_t i = 1; i < knots.size(); ++i) {
    const double a = knots[i - 1], b = knots[i], fa = f(a), fb = f(b);
    if (fb == 0.0) {
      out.push_back(b);
    } else if (fa != 0.0 && (fa > 0.0) != (fb > 0.0)) {
      // Bisection on the sign of c oriented so that it is positive at a.
      const double sign = fa > 0.0 ? 1.0 : -1.0;
      out.push_back(last_positive([&](double s) { return sign * f(s); }, a, b));
    }
  }
  return out;
}

// The first s in (0, s_limit] where c(s) ≤ 0, approached from below so that c is still positive
// there; kInfinity when c stays positive on (0, s_limit]. Requires c(0) > 0.
double first_nonpositive(const Polynomial& c, double s_limit) {
  std::vector<double> knots = roots(derivative(c), 0.0, s_limit);
  knots.insert(knots.begin(), 0.0);
  knots.push_back(s_limit);
  const auto f = [&c](double s) { return evaluate(c, s); };
  for (size_t i = 1; i < knots.size(); ++i) {
    if (f(knots[i]) <= 0.0) {
      return last_positive(f, knots[i - 1], knots[i]);
    }
  }
  return kInfinity;
}

std::string format(double v) { return avm::sdk::ParamValue::format_double(v); }

// "parameter 'cx': principal point 700 px lies outside the image [-0.5, 639.5] px (width 640)",
// or "" when c lies in the image. The wording is the pinhole plugin's: plugins share no code.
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

class KannalaBrandtCamera final : public avm::sdk::CameraModelPlugin {
 public:
  explicit KannalaBrandtCamera(const avm::sdk::PluginContext& context)
      : CameraModelPlugin(context),
        fx_(params().get_double("fx")),
        fy_(params().get_double("fy")),
        cx_(params().get_double("cx")),
        cy_(params().get_double("cy")),
        k_{params().get_double("k1"), params().get_double("k2"), params().get_double("k3"),
           params().get_double("k4")},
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

    const double fov_theta = 0.5 * params().get_double("max_fov_deg") * kPi / 180.0;
    // dθ_d/dθ as a polynomial in s = θ².
    const Polynomial slope = trimmed({1.0, 3.0 * k_[0], 5.0 * k_[1], 7.0 * k_[2], 9.0 * k_[3]});
    const double fold_theta = std::sqrt(first_nonpositive(slope, fov_theta * fov_theta));
    theta_max_ = std::min(fov_theta, fold_theta);
    theta_d_max_ = distorted_angle(theta_max_);
    report_valid_region(fov_theta);
  }

  static avm::sdk::PluginInfo info() {
    constexpr double kMaxK = 100.0, kMaxSize = 16384.0;
    return {"kannala_brandt",
            "1.0.0",
            "equidistant fisheye (cv::fisheye k1..k4) extended to rays beyond 90 deg",
            {ParamSpec::Double("fx", 330.0, "px", "focal length along u").range(1.0, 1e5),
             ParamSpec::Double("fy", 330.0, "px", "focal length along v").range(1.0, 1e5),
             ParamSpec::Double("cx", 639.5, "px", "principal point u; inside the image")
                 .range(-0.5, kMaxSize - 0.5),
             ParamSpec::Double("cy", 479.5, "px", "principal point v; inside the image")
                 .range(-0.5, kMaxSize - 0.5),
             ParamSpec::Double("k1", 0.0, "", "coefficient of theta^3").range(-kMaxK, kMaxK),
             ParamSpec::Double("k2", 0.0, "", "coefficient of theta^5").range(-kMaxK, kMaxK),
             ParamSpec::Double("k3", 0.0, "", "coefficient of theta^7").range(-kMaxK, kMaxK),
             ParamSpec::Double("k4", 0.0, "", "coefficient of theta^9").range(-kMaxK, kMaxK),
             ParamSpec::Int("width", 1280, "px", "image width").range(1, kMaxSize),
             ParamSpec::Int("height", 960, "px", "image height").range(1, kMaxSize),
             ParamSpec::Double("max_fov_deg", 220.0, "deg",
                               "largest full field of view: twice the largest angle between a "
                               "valid ray and the optical axis")
                 .range(1.0, 360.0)}};
  }

  bool project(const Vec3& p_cam, Vec2* uv) const override {
    const double r = std::hypot(p_cam[0], p_cam[1]);
    const double theta = std::atan2(r, p_cam[2]);
    if (!in_valid_region(r, p_cam[2], theta)) {
      return false;
    }
    if (r == 0.0) {
      *uv = {cx_, cy_};  // on the axis, in front of the camera
      return true;
    }
    const double scale = distorted_angle(theta) / r;
    *uv = {fx_ * scale * p_cam[0] + cx_, fy_ * scale * p_cam[1] + cy_};
    return true;
  }

  bool unproject(const Vec2& uv, Vec3* ray) const override {
    const double x_d = (uv[0] - cx_) / fx_, y_d = (uv[1] - cy_) / fy_;
    const double r_d = std::hypot(x_d, y_d);
    // The tolerance admits the rim's pixels, whose r_d rounds either side of θ_d(θ_max).
    if (!(r_d <= theta_d_max_ + kUndistortTolerance)) {
      return false;  // also refuses NaN and infinity
    }
    double theta = 0.0;
    if (!undistort_angle(r_d, &theta)) {
      return false;
    }
    const double s = std::sin(theta);
    *ray = r_d > 0.0 ? Vec3{s * x_d / r_d, s * y_d / r_d, std::cos(theta)} : Vec3{0.0, 0.0, 1.0};
    // The test project() applies, on the ray itself: a solution on the rim must not give a ray
    // that project() then refuses.
    const double r = std::hypot((*ray)[0], (*ray)[1]);
    return in_valid_region(r, (*ray)[2], std::atan2(r, (*ray)[2]));
  }

  avm::sdk::ImageSize image_size() const override { return size_; }

 private:
  // θ_d(θ) [rad], summed in cv::fisheye's order.
  double distorted_angle(double theta) const {
    const double t2 = theta * theta, t4 = t2 * t2, t6 = t4 * t2, t8 = t4 * t4;
    return theta * (1.0 + k_[0] * t2 + k_[1] * t4 + k_[2] * t6 + k_[3] * t8);
  }

  double distorted_angle_slope(double theta) const {
    const double t2 = theta * theta;
    return 1.0 + t2 * (3.0 * k_[0] + t2 * (5.0 * k_[1] + t2 * (7.0 * k_[2] + t2 * 9.0 * k_[3])));
  }

  // r = √(X² + Y²) and Z of a point, and its θ; false also for the origin, NaN and infinity.
  bool in_valid_region(double r, double z, double theta) const {
    if (!std::isfinite(r) || !std::isfinite(z) || (r == 0.0 && z <= 0.0)) {
      return false;  // the origin, or straight backwards (θ = π)
    }
    return theta <= theta_max_ && theta < kPi;
  }

  // The θ in [0, θ_max] with θ_d(θ) = r_d to kUndistortTolerance, for 0 ≤ r_d ≤ θ_d(θ_max)
  // (plus the tolerance). θ_d increases strictly on [0, θ_max]; Newton steps that leave the
  // bracket fall back to bisection (near the fold the slope approaches 0 and plain Newton
  // overshoots). Iterates on to a few ulp of r_d, not just to the tolerance: near the fold a
  // residual of 1e-12 would still move the ray by 1e-11 rad.
  bool undistort_angle(double r_d, double* theta_out) const {
    const double converged = 8.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, r_d);
    double lo = 0.0, hi = theta_max_;
    double theta = std::min(r_d, theta_max_);
    double best_theta = theta, best_error = kInfinity;
    for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
      const double residual = distorted_angle(theta) - r_d;
      if (std::abs(residual) < best_error) {
        best_error = std::abs(residual);
        best_theta = theta;
      }
      if (best_error <= converged) {
        break;
      }
      (residual < 0.0 ? lo : hi) = theta;
      const double slope = distorted_angle_slope(theta);
      double next = slope > 0.0 ? theta - residual / slope : lo - 1.0;
      if (!(next > lo && next < hi)) {
        next = 0.5 * (lo + hi);
      }
      if (next == theta) {
        break;  // the bracket cannot shrink further
      }
      theta = next;
    }
    if (!(best_error <= kUndistortTolerance)) {
      return false;
    }
    *theta_out = best_theta;
    return true;
  }

  void report_valid_region(double fov_theta) const {
    char degrees[64];
    std::snprintf(degrees, sizeof degrees, "%.2f deg from the axis, %.1f px",
                  theta_max_ * 180 / kPi, theta_d_max_ * std::max(fx_, fy_));
    const std::string region =
        std::string("valid up to ") + degrees + " from the principal point (" +
        (theta_max_ == fov_theta ? "max_fov_deg" : "the distortion's fold") + ")";
    if (theta_max_ < fov_theta) {
      // The calibration's polynomial folds inside the configured field of view.
      host().warn(context().instance_name() + ": " + region);
    } else {
      host().debug(context().instance_name() + ": " + region);
    }
  }

  double fx_, fy_, cx_, cy_;
  std::array<double, 4> k_;  // k1..k4
  avm::sdk::ImageSize size_;
  double theta_max_ = 0.0;    // largest valid angle from the axis [rad]
  double theta_d_max_ = 0.0;  // θ_d(θ_max) [rad]
};

}  // namespace

AVM_REGISTER_PLUGIN(KannalaBrandtCamera)
