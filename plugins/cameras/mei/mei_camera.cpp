// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `mei` camera model: the unified omnidirectional model of Mei & Rives (ICRA 2007) in
// CamOdoCal's convention (CataCamera), which is also cv::omnidir's (OpenCV contrib, ccalib) with
// K = [[gamma1, 0, u0], [0, gamma2, v0], [0, 0, 1]], D = (k1, k2, p1, p2) and xi. For a point
// p_cam = (X, Y, Z) [m] in the camera's optical frame (z along the axis, x right, y down):
//   Xs = p_cam / |p_cam|                             the point on the unit sphere
//   x = Xs_x / (Xs_z + xi),  y = Xs_y / (Xs_z + xi)  undistorted normalized coordinates
//   r² = x² + y²,  radial = 1 + k1 r² + k2 r⁴
//   x_d = x · radial + 2 p1 x y + p2 (r² + 2 x²)
//   y_d = y · radial + p1 (r² + 2 y²) + 2 p2 x y
//   u = gamma1 x_d + u0,  v = gamma2 y_d + v0        [px], (0, 0) = centre of the top-left pixel
//
// Valid region. With θ the angle between the ray and the optical axis, r(θ) = sin θ / (cos θ +
// xi) has dr/dθ = (1 + xi cos θ) / (cos θ + xi)², so the sphere-to-plane map is one-to-one only
// on the front branch cos θ > −min(xi, 1/xi):
//   - xi ≤ 1: the denominator z + xi |p_cam| must stay positive (r → ∞ as it reaches 0);
//   - xi > 1: the denominator never vanishes, but r peaks at cos θ = −1/xi, r² = 1/(xi² − 1),
//     and rays beyond come back inside that disc: project() refuses them (they would be wrapped
//     pixels) and unproject() exists only inside the disc r² ≤ 1/(xi² − 1).
// project() accepts cos θ ≥ −min(xi, 1/xi) + kHorizonMargin and, on that branch, r ≤ r_max, a
// disc in undistorted normalized coordinates, where r_max is the least of
//   - r at the horizon cos θ = −min(xi, 1/xi) + kHorizonMargin;
//   - the radius where d(r · radial(r))/dr = 1 + 3 k1 r² + 5 k2 r⁴ first reaches 0, beyond which
//     the radial polynomial folds back (cv::omnidir::projectPoints wraps there);
//   - with tangential coefficients, the radius where the Jacobian determinant of the 2-D map
//     (x, y) → (x_d, y_d) first reaches 0 in any of kFoldDirections directions.
// All are computed once, at construction. Rays beyond 90° from the axis are valid wherever the
// region reaches them (xi > 0).
//
// unproject() inverts the distortion by damped Newton iteration (kept inside the disc) until
// the residual is ≤ 1e-12 · max(1, |(x_d, y_d)|) (normalized units; 4e-10 px at gamma = 400),
// then lifts (x, y) onto the sphere in closed form:
//   factor = (xi + sqrt(1 + (1 − xi²) r²)) / (1 + r²),  Xs = (factor x, factor y, factor − xi).
// The ray must then pass project()'s own test, so every valid pixel's ray projects. Pixels
// outside the image are unprojected too, as cv::omnidir::undistortPoints does.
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

// Valid rays keep cos θ at least this far above the horizon −min(xi, 1/xi) [unitless].
constexpr double kHorizonMargin = 1e-6;
// unproject() accepts a solution whose distorted point is this close to the pixel's normalized
// point, relative to max(1, its norm) [normalized units].
constexpr double kUndistortTolerance = 1e-12;
constexpr int kMaxNewtonIterations = 50;
constexpr int kMaxStepHalvings = 40;
// The search for the Jacobian fold: directions around the axis, and samples per direction
// (evenly spaced in θ, so that a region reaching far beyond 90° is sampled evenly too).
constexpr int kFoldDirections = 360;
constexpr int kFoldSamples = 1000;

// ∂(x_d, y_d)/∂(x, y), row-major.
using Jacobian = std::array<double, 4>;

// CamOdoCal's (and cv::omnidir's) radial-tangential distortion of undistorted normalized
// coordinates.
struct Distortion {
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0;

  // Distorted normalized point of (x, y); its Jacobian too when `jacobian` is not null.
  Vec2 apply(double x, double y, Jacobian* jacobian = nullptr) const {
    const double r2 = x * x + y * y;
    const double radial = 1.0 + k1 * r2 + k2 * r2 * r2;
    if (jacobian != nullptr) {
      const double dradial_dr2 = k1 + 2.0 * k2 * r2;
      const double cross = 2.0 * x * y * dradial_dr2 + 2.0 * p1 * x + 2.0 * p2 * y;
      *jacobian = {radial + 2.0 * x * x * dradial_dr2 + 2.0 * p1 * y + 6.0 * p2 * x, cross, cross,
                   radial + 2.0 * y * y * dradial_dr2 + 6.0 * p1 * y + 2.0 * p2 * x};
    }
    return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
            y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
  }

  // d(r · radial(r))/dr as a function of s = r².
  double radial_slope(double s) const { return 1.0 + s * (3.0 * k1 + s * 5.0 * k2); }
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
// slope is still positive there); kInfinity when it stays positive up to s_limit. The slope is
// monotonic on either side of the root of its derivative 3 k1 + 10 k2 s.
double radial_fold_r2(const Distortion& d, double s_limit) {
  std::vector<double> knots = {0.0, s_limit};
  if (d.k2 != 0.0) {
    knots.push_back(-3.0 * d.k1 / (10.0 * d.k2));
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

class MeiCamera final : public avm::sdk::CameraModelPlugin {
 public:
  explicit MeiCamera(const avm::sdk::PluginContext& context)
      : CameraModelPlugin(context),
        xi_(params().get_double("xi")),
        distortion_{params().get_double("k1"), params().get_double("k2"), params().get_double("p1"),
                    params().get_double("p2")},
        gamma1_(params().get_double("gamma1")),
        gamma2_(params().get_double("gamma2")),
        u0_(params().get_double("u0")),
        v0_(params().get_double("v0")),
        size_{static_cast<int32_t>(params().get_int("width")),
              static_cast<int32_t>(params().get_int("height"))},
        cos_theta_min_((xi_ <= 1.0 ? -xi_ : -1.0 / xi_) + kHorizonMargin) {
    std::string problems;
    for (const std::string& p : {principal_point_problem("u0", u0_, size_.width, "width"),
                                 principal_point_problem("v0", v0_, size_.height, "height")}) {
      if (!p.empty()) {
        problems += (problems.empty() ? "" : "; ") + p;
      }
    }
    if (!problems.empty()) {
      throw avm::sdk::invalid_argument(problems);
    }

    const double sin_theta_max = std::sqrt(1.0 - cos_theta_min_ * cos_theta_min_);
    const double horizon_r = sin_theta_max / (cos_theta_min_ + xi_);
    const double radial_r = std::sqrt(radial_fold_r2(distortion_, horizon_r * horizon_r));
    double r_max = std::min(horizon_r, radial_r);
    if (distortion_.p1 != 0.0 || distortion_.p2 != 0.0) {
      r_max = jacobian_fold_radius(r_max);
    }
    r2_max_ = r_max * r_max;
    report_valid_region(horizon_r, radial_r, r_max);
  }

  static avm::sdk::PluginInfo info() {
    constexpr double kMaxK = 1000.0, kMaxSize = 16384.0;
    return {"mei",
            "1.0.0",
            "unified omnidirectional camera (Mei & Rives; CamOdoCal's xi, k1, k2, p1, p2, gamma1, "
            "gamma2, u0, v0)",
            {ParamSpec::Double("xi", 1.0, "", "mirror parameter: the sphere centre's offset")
                 .range(0.0, 20.0),
             ParamSpec::Double("k1", 0.0, "", "radial coefficient of r^2").range(-kMaxK, kMaxK),
             ParamSpec::Double("k2", 0.0, "", "radial coefficient of r^4").range(-kMaxK, kMaxK),
             ParamSpec::Double("p1", 0.0, "", "tangential coefficient p1").range(-1.0, 1.0),
             ParamSpec::Double("p2", 0.0, "", "tangential coefficient p2").range(-1.0, 1.0),
             ParamSpec::Double("gamma1", 400.0, "px", "generalized focal length along u")
                 .range(1.0, 1e5),
             ParamSpec::Double("gamma2", 400.0, "px", "generalized focal length along v")
                 .range(1.0, 1e5),
             ParamSpec::Double("u0", 639.5, "px", "principal point u; inside the image")
                 .range(-0.5, kMaxSize - 0.5),
             ParamSpec::Double("v0", 479.5, "px", "principal point v; inside the image")
                 .range(-0.5, kMaxSize - 0.5),
             ParamSpec::Int("width", 1280, "px", "image width").range(1, kMaxSize),
             ParamSpec::Int("height", 960, "px", "image height").range(1, kMaxSize)}};
  }

  bool project(const Vec3& p_cam, Vec2* uv) const override {
    Vec2 xy{};
    if (!undistorted_of(p_cam, &xy)) {
      return false;
    }
    const Vec2 xy_dist = distortion_.apply(xy[0], xy[1]);
    *uv = {gamma1_ * xy_dist[0] + u0_, gamma2_ * xy_dist[1] + v0_};
    return true;
  }

  bool unproject(const Vec2& uv, Vec3* ray) const override {
    Vec2 xy{};
    if (!undistort({(uv[0] - u0_) / gamma1_, (uv[1] - v0_) / gamma2_}, &xy)) {
      return false;
    }
    const double r2 = xy[0] * xy[0] + xy[1] * xy[1];
    const double root = std::sqrt(1.0 + (1.0 - xi_ * xi_) * r2);  // real: r2 ≤ r2_max_
    const double factor = (xi_ + root) / (1.0 + r2);
    // factor − xi without its cancellation near the axis.
    const Vec3 xs = {factor * xy[0], factor * xy[1], (root - xi_ * r2) / (1.0 + r2)};
    const double norm = std::hypot(xs[0], xs[1], xs[2]);
    *ray = {xs[0] / norm, xs[1] / norm, xs[2] / norm};
    // The test project() applies, on the ray itself: a solution on the region's rim must not
    // give a ray that project() then refuses.
    Vec2 check{};
    return undistorted_of(*ray, &check);
  }

  avm::sdk::ImageSize image_size() const override { return size_; }

 private:
  static std::string format(double v) { return avm::sdk::ParamValue::format_double(v); }

  // "parameter 'u0': principal point 700 px lies outside the image [-0.5, 639.5] px (width
  // 640)", or "" when c lies in the image.
  static std::string principal_point_problem(const char* name, double c, int64_t extent,
                                             const char* extent_name) {
    const double last = static_cast<double>(extent) - 0.5;
    if (c >= -0.5 && c <= last) {
      return "";
    }
    return std::string("parameter '") + name + "': principal point " + format(c) +
           " px lies outside the image [-0.5, " + format(last) + "] px (" + extent_name + " " +
           std::to_string(extent) + ")";
  }

  // Undistorted normalized coordinates of p_cam; false outside the valid region (also for the
  // origin, NaN and infinity).
  bool undistorted_of(const Vec3& p_cam, Vec2* xy) const {
    const double norm = std::hypot(p_cam[0], p_cam[1], p_cam[2]);
    if (!(norm > 0.0) || !std::isfinite(norm)) {
      return false;
    }
    if (!(p_cam[2] / norm >= cos_theta_min_)) {
      return false;  // beyond the horizon: z + xi |p_cam| ≤ 0, or the far branch for xi > 1
    }
    const double denominator = p_cam[2] + xi_ * norm;
    *xy = {p_cam[0] / denominator, p_cam[1] / denominator};
    return (*xy)[0] * (*xy)[0] + (*xy)[1] * (*xy)[1] <= r2_max_;
  }

  // The radius r at angle theta [rad] from the axis, on the front branch.
  double radius_at(double theta) const { return std::sin(theta) / (std::cos(theta) + xi_); }

  // The angle from the axis [rad] of the ray through radius r on the front branch.
  double angle_at(double r) const {
    const double r2 = r * r, root = std::sqrt(std::max(0.0, 1.0 + (1.0 - xi_ * xi_) * r2));
    return std::atan2(r * (xi_ + root), root - xi_ * r2);
  }

  // The radius in (0, r_limit] where the Jacobian determinant of the distortion first reaches
  // ≤ 0 in any of kFoldDirections directions; r_limit when it stays positive.
  double jacobian_fold_radius(double r_limit) const {
    double r_fold = r_limit;
    for (int i = 0; i < kFoldDirections; ++i) {
      const double phi = 2.0 * kPi * i / kFoldDirections, c = std::cos(phi), s = std::sin(phi);
      const auto det = [&](double r) {
        Jacobian j;
        distortion_.apply(r * c, r * s, &j);
        return determinant(j);
      };
      // Nothing beyond the fold found so far matters: search (0, r_fold] only.
      const double theta_fold = angle_at(r_fold);
      double previous = 0.0;
      for (int k = 1; k <= kFoldSamples; ++k) {
        const double r = k == kFoldSamples ? r_fold : radius_at(theta_fold * k / kFoldSamples);
        if (det(r) <= 0.0) {
          r_fold = last_positive(det, previous, r);
          break;
        }
        previous = r;
      }
    }
    return r_fold;
  }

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
  // disc reaches it to the tolerance.
  bool undistort(const Vec2& xy_dist, Vec2* xy_undist) const {
    if (!std::isfinite(xy_dist[0]) || !std::isfinite(xy_dist[1])) {
      return false;
    }
    const double tolerance =
        kUndistortTolerance * std::max(1.0, std::hypot(xy_dist[0], xy_dist[1]));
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
        if (error <= tolerance) {
          break;
        }
      }
      if (!improved) {
        break;
      }
    }
    if (!(error <= tolerance)) {
      return false;
    }
    *xy_undist = xy;
    return true;
  }

  void report_valid_region(double horizon_r, double radial_r, double r_max) const {
    char degrees[32];
    std::snprintf(degrees, sizeof degrees, "%.2f", angle_at(r_max) * 180.0 / kPi);
    const char* limit = r_max == horizon_r  ? "the horizon cos(theta) > -min(xi, 1/xi)"
                        : r_max == radial_r ? "the radial distortion's fold"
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

  double xi_;
  Distortion distortion_;
  double gamma1_, gamma2_, u0_, v0_;
  avm::sdk::ImageSize size_;
  double cos_theta_min_;  // the least cos θ of a valid ray [unitless]
  double r2_max_ = 0.0;   // square of the valid disc's radius [normalized units²]
};

}  // namespace

AVM_REGISTER_PLUGIN(MeiCamera)
