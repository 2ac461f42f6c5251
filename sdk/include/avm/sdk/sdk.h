// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Everything a plugin author includes: the C ABI, the family base classes and clients, and
// AVM_REGISTER_PLUGIN. See docs/plugin-guide.md.
#ifndef AVM_SDK_SDK_H_
#define AVM_SDK_SDK_H_

#include "avm/sdk/abi.h"
#include "avm/sdk/camera_model.h"
#include "avm/sdk/estimation_families.h"
#include "avm/sdk/family.h"
#include "avm/sdk/image.h"
#include "avm/sdk/image_families.h"
#include "avm/sdk/params.h"
#include "avm/sdk/plugin.h"
#include "avm/sdk/register.h"
#include "avm/sdk/rig.h"
#include "avm/sdk/source.h"
#include "avm/sdk/status.h"

#endif  // AVM_SDK_SDK_H_
