// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Example plugin: the ideal equidistant fisheye (r = f·θ), θ = atan2(√(x²+y²), z) so that rays
// beyond 90° project. The whole plugin is this file; see docs/plugin-guide.md.
#include <cmath>

#include "avm/sdk/sdk.h"

class EquidistantCamera final : public avm::sdk::CameraModelPlugin {
 public:
  explicit EquidistantCamera(const avm::sdk::PluginContext& context)
      : CameraModelPlugin(context),
        fx_(params().get_double("fx")),
        fy_(params().get_double("fy")),
        cx_(params().get_double("cx")),
        cy_(params().get_double("cy")),
        max_theta_(params().get_double("max_fov_deg") * M_PI / 360.0),
        size_{int32_t(params().get_int("width")), int32_t(params().get_int("height"))} {}

  static avm::sdk::PluginInfo info() {
    using avm::sdk::ParamSpec;
    return {"example_equidistant",
            "1.0.0",
            "ideal equidistant fisheye camera (r = f theta)",
            {ParamSpec::Double("fx", 320.0, "px", "focal length along u").range(1.0, 1e5),
             ParamSpec::Double("fy", 320.0, "px", "focal length along v").range(1.0, 1e5),
             ParamSpec::Double("cx", 639.5, "px", "principal point u"),
             ParamSpec::Double("cy", 479.5, "px", "principal point v"),
             ParamSpec::Double("max_fov_deg", 200.0, "deg", "full field of view").range(1, 359),
             ParamSpec::Int("width", 1280, "px", "image width").range(1, 16384),
             ParamSpec::Int("height", 960, "px", "image height").range(1, 16384)}};
  }

  bool project(const avm::sdk::Vec3& p, avm::sdk::Vec2* uv) const override {
    const double r = std::hypot(p[0], p[1]), theta = std::atan2(r, p[2]);
    const bool valid = theta <= max_theta_ && (r > 0.0 || p[2] > 0.0);
    const double s = r > 1e-12 ? theta / r : 1.0 / p[2];  // θ/r → 1/z on the axis
    if (valid) *uv = {fx_ * s * p[0] + cx_, fy_ * s * p[1] + cy_};
    return valid;
  }

  bool unproject(const avm::sdk::Vec2& uv, avm::sdk::Vec3* ray) const override {
    const double mx = (uv[0] - cx_) / fx_, my = (uv[1] - cy_) / fy_;
    const double theta = std::hypot(mx, my);
    const double s = theta > 1e-12 ? std::sin(theta) / theta : 1.0;
    if (theta <= max_theta_) *ray = {s * mx, s * my, std::cos(theta)};
    return theta <= max_theta_;
  }

  avm::sdk::ImageSize image_size() const override { return size_; }

 private:
  double fx_, fy_, cx_, cy_, max_theta_;
  avm::sdk::ImageSize size_;
};

AVM_REGISTER_PLUGIN(EquidistantCamera)
