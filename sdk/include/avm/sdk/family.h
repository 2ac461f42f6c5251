// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Names of the plugin families, as configurations, messages and `avm-slam plugins` write them.
#ifndef AVM_SDK_FAMILY_H_
#define AVM_SDK_FAMILY_H_

#include <array>
#include <cstring>
#include <optional>

#include "avm/sdk/abi.h"

namespace avm::sdk {

struct FamilyName {
  avm_family family;
  const char* name;
  bool provisional;  // its table may still change within ABI 0.x
};

inline constexpr std::array<FamilyName, 8> kFamilies = {{
    {AVM_FAMILY_CAMERA_MODEL, "camera_model", false},
    {AVM_FAMILY_STITCHER, "stitcher", true},
    {AVM_FAMILY_FLARE_REMOVER, "flare_remover", true},
    {AVM_FAMILY_SEGMENTER, "segmenter", true},
    {AVM_FAMILY_FUSION_MODE, "fusion_mode", true},
    {AVM_FAMILY_MATCHER, "matcher", true},
    {AVM_FAMILY_LOOP_DETECTOR, "loop_detector", true},
    {AVM_FAMILY_SOURCE, "source", true},
}};

// nullptr for a value no family has.
inline const char* family_name(uint32_t family) {
  for (const auto& f : kFamilies) {
    if (f.family == family) {
      return f.name;
    }
  }
  return nullptr;
}

inline std::optional<avm_family> family_from_name(const char* name) {
  for (const auto& f : kFamilies) {
    if (std::strcmp(f.name, name) == 0) {
      return f.family;
    }
  }
  return std::nullopt;
}

}  // namespace avm::sdk

#endif  // AVM_SDK_FAMILY_H_
