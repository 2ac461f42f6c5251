// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Composition test plugin: a camera model that creates another camera-model plugin through the
// host (create_instance) and shifts its pixels by a fixed offset.
#include <string>

#include "avm/sdk/sdk.h"

namespace {

class ShiftedCamera final : public avm::sdk::CameraModelPlugin {
 public:
  explicit ShiftedCamera(const avm::sdk::PluginContext& context)
      : CameraModelPlugin(context),
        inner_instance_(host().create(
            AVM_FAMILY_CAMERA_MODEL, params().get_string("inner"),
            avm::sdk::ParamSet().set(
                "fx", avm::sdk::ParamValue::Double(params().get_double("inner_fx"))))),
        inner_(inner_instance_.instance(),
               static_cast<const avm_camera_model_table*>(inner_instance_.table())),
        du_(params().get_double("offset_u")) {
    host().info("composed over '" + params().get_string("inner") + "'");
  }

  static avm::sdk::PluginInfo info() {
    using avm::sdk::ParamSpec;
    return {"test_shifted_camera",
            "1.0.0",
            "test camera composing another camera model, shifted along u",
            {ParamSpec::String("inner", "test_pinhole", "camera-model plugin to compose"),
             ParamSpec::Double("inner_fx", 400.0, "px", "fx passed to the inner model"),
             ParamSpec::Double("offset_u", 10.0, "px", "shift added to u")}};
  }

  bool project(const avm::sdk::Vec3& p, avm::sdk::Vec2* uv) const override {
    if (!inner_.project(p, uv)) {
      return false;
    }
    (*uv)[0] += du_;
    return true;
  }
  bool unproject(const avm::sdk::Vec2& uv, avm::sdk::Vec3* ray) const override {
    return inner_.unproject({uv[0] - du_, uv[1]}, ray);
  }
  avm::sdk::ImageSize image_size() const override { return inner_.image_size(); }

 private:
  avm::sdk::HostInstance inner_instance_;
  avm::sdk::CameraModel inner_;
  double du_;
};

}  // namespace

AVM_REGISTER_PLUGIN(ShiftedCamera)
