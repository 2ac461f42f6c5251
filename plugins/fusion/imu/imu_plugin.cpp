// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `imu` fusion mode plugin: gyro attitude, speed from corrections
// (plugins/fusion/core/imu_mode.h).
#include <memory>
#include <string>

#include "avm/sdk/sdk.h"
#include "plugins/fusion/core/fusion_plugin.h"
#include "plugins/fusion/core/imu_mode.h"

namespace {

constexpr uint32_t kGroups = avm::fusion::kCommonParams | avm::fusion::kGyroParams |
                             avm::fusion::kStandstillParams | avm::fusion::kSpeedParams;

class ImuFusionPlugin final : public avm::fusion::FusionModeAdapter {
 public:
  explicit ImuFusionPlugin(const avm::sdk::PluginContext& context) : FusionModeAdapter(context) {
    const avm::sdk::Host* host = &this->host();
    estimator_ = std::make_unique<avm::fusion::ImuMode>(
        avm::fusion::fusion_options_from(params(), kGroups), rig(),
        [host](const std::string& message) { host->warn(message); });
  }
  static avm::sdk::PluginInfo info() {
    return {"imu", "1.0.0",
            "gyro attitude initialized at standstill; translation from the corrections' speed",
            avm::fusion::fusion_param_specs(kGroups)};
  }
};

}  // namespace

AVM_REGISTER_PLUGIN(ImuFusionPlugin)
