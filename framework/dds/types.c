/* SPDX-License-Identifier: Apache-2.0
 * Copyright 2026 The avm-slam Authors
 *
 * Anchor of avm_dds_types: the idlc-generated C of sdk/idl/ is compiled into this one static
 * library (CMakeLists.txt), which every user of the types links. */
#include "avm_slam_msgs.h"
