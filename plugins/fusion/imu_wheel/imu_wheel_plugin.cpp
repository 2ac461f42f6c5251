// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `imu_wheel` fusion mode plugin: the gyro-driven EKF with wheel speed and yaw-rate
// measurements (plugins/fusion/core/imu_wheel_mode.h, imu_wheel_ekf.h).
#include <memory>

#include "avm/sdk/sdk.h"
#include "plugins/fusion/core/fusion_plugin.h"
#include "plugins/fusion/core/imu_wheel_mode.h"

namespace {

constexpr uint32_t kGroups = avm::fusion::kCommonParams | avm::fusion::kGyroParams |
                             avm::fusion::kWheelParams | avm::fusion::kEkfParams |
                             avm::fusion::kSpeedParams;

class ImuWheelFusionPlugin final : public avm::fusion::FusionModeAdapter {
 public:
  explicit ImuWheelFusionPlugin(const avm::sdk::PluginContext& context)
      : FusionModeAdapter(context) {
    estimator_ = std::make_unique<avm::fusion::ImuWheelMode>(
        avm::fusion::fusion_options_from(params(), kGroups), rig());
  }
  static avm::sdk::PluginInfo info() {
    return {"imu_wheel", "1.0.0",
            "EKF (x, y, yaw, v, gyro bias): gyro-driven prediction, wheel speed and yaw rate "
            "measurements, weights w1 and w2",
            avm::fusion::fusion_param_specs(kGroups)};
  }
};

}  // namespace

AVM_REGISTER_PLUGIN(ImuWheelFusionPlugin)
