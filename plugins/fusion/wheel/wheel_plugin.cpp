// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `wheel` fusion mode plugin: rear-wheel odometry (plugins/fusion/core/wheel_mode.h).
#include <memory>

#include "avm/sdk/sdk.h"
#include "plugins/fusion/core/fusion_plugin.h"
#include "plugins/fusion/core/wheel_mode.h"

namespace {

constexpr uint32_t kGroups = avm::fusion::kCommonParams | avm::fusion::kWheelParams;

class WheelFusionPlugin final : public avm::fusion::FusionModeAdapter {
 public:
  explicit WheelFusionPlugin(const avm::sdk::PluginContext& context) : FusionModeAdapter(context) {
    estimator_ = std::make_unique<avm::fusion::WheelMode>(
        avm::fusion::fusion_options_from(params(), kGroups), rig());
  }
  static avm::sdk::PluginInfo info() {
    return {"wheel", "1.0.0",
            "planar odometry from the rear wheel pair (slip flagged against the gyro when given)",
            avm::fusion::fusion_param_specs(kGroups)};
  }
};

}  // namespace

AVM_REGISTER_PLUGIN(WheelFusionPlugin)
