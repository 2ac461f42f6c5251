// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/rig.h"

namespace avm::rig {

const Camera* Rig::find_camera(const std::string& camera_name) const {
  for (const auto& c : cameras) {
    if (c.name == camera_name) {
      return &c;
    }
  }
  return nullptr;
}

}  // namespace avm::rig
