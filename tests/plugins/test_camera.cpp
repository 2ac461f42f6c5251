// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// A well-behaved test camera model (an ideal pinhole) used by the loader, registry and
// conformance tests. TEST_PLUGIN_NAME lets one source build several libraries (duplicates,
// shadowing); TEST_CAMERA_THROWS makes the constructor refuse every configuration.
#include <cmath>
#include <stdexcept>

#include "avm/sdk/sdk.h"

#ifndef TEST_PLUGIN_NAME
#define TEST_PLUGIN_NAME "test_pinhole"
#endif

namespace {

class TestPinhole final : public avm::sdk::CameraModelPlugin {
 public:
  explicit TestPinhole(const avm::sdk::PluginContext& context)
      : CameraModelPlugin(context),
        fx_(params().get_double("fx")),
        fy_(params().get_double("fy")),
        cx_(params().get_double("cx")),
        cy_(params().get_double("cy")),
        size_{static_cast<int32_t>(params().get_int("width")),
              static_cast<int32_t>(params().get_int("height"))} {
#ifdef TEST_CAMERA_THROWS
    throw std::runtime_error("constructor refuses: no calibration for this camera");
#endif
  }

  static avm::sdk::PluginInfo info() {
    using avm::sdk::ParamSpec;
    return {TEST_PLUGIN_NAME,
            "1.0.0",
            "test pinhole camera without distortion",
            {ParamSpec::Double("fx", 400.0, "px", "focal length along u").range(1.0, 1e5),
             ParamSpec::Double("fy", 400.0, "px", "focal length along v").range(1.0, 1e5),
             ParamSpec::Double("cx", 319.5, "px", "principal point u"),
             ParamSpec::Double("cy", 239.5, "px", "principal point v"),
             ParamSpec::Int("width", 640, "px", "image width").range(1, 16384),
             ParamSpec::Int("height", 480, "px", "image height").range(1, 16384)}};
  }

  bool project(const avm::sdk::Vec3& p, avm::sdk::Vec2* uv) const override {
    if (!(p[2] > 1e-9)) {
      return false;
    }
    (*uv)[0] = fx_ * p[0] / p[2] + cx_;
    (*uv)[1] = fy_ * p[1] / p[2] + cy_;
    return true;
  }
  bool unproject(const avm::sdk::Vec2& uv, avm::sdk::Vec3* ray) const override {
    const double x = (uv[0] - cx_) / fx_, y = (uv[1] - cy_) / fy_;
    const double n = std::sqrt(x * x + y * y + 1.0);
    *ray = {x / n, y / n, 1.0 / n};
    return true;
  }
  avm::sdk::ImageSize image_size() const override { return size_; }

 private:
  double fx_, fy_, cx_, cy_;
  avm::sdk::ImageSize size_;
};

}  // namespace

AVM_REGISTER_PLUGIN(TestPinhole)
