// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The garage's laser-surveyed points (the paper's Table II): a few exact points per parking
// aisle chosen from the candidates its painter found (painted markings only; definitions of
// the point types in world_generator.h): slot corners spread over the aisle's thirds, then one
// arrow tip, one zebra corner and one stop line end where the aisle has them, then more slot
// corners up to the count. Choices from the kSurvey stream at frame = the aisle id.
//
// Thread-safety: a pure function that appends to world->surveyed_points.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_SURVEYED_POINTS_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_SURVEYED_POINTS_H_

#include <cstdint>

#include "plugins/sources/garage_sim/sim/aisle_markings.h"
#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

void choose_surveyed_points(const AislePaint& paint, int aisle_id, int count, uint64_t seed,
                            World* world);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_SURVEYED_POINTS_H_
