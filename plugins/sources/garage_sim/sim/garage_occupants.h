// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// What the world generator places into a laid-out garage (slots and aisles already in World):
// parked cars (boxes) in a fraction of the slots, moving vehicles on aisle paths, and the
// rows of ceiling lamps over every aisle. Randomness from the kOccluders and kLamps streams.
//
// Thread-safety: pure functions of their inputs that append to *world.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_GARAGE_OCCUPANTS_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_GARAGE_OCCUPANTS_H_

#include <cstdint>

#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

// Marks each slot occupied with probability `occupancy` and stands a car-sized box in it
// (about 4.6 × 1.8 × 1.5 m, along the slot axis, clear of the slot's lines).
void add_parked_cars(double occupancy, uint64_t seed, World* world);

// `count` cars driving back and forth along the right-hand lane of random aisles.
void add_moving_vehicles(int count, uint64_t seed, World* world);

// Rows of tube lamps at the ceiling over every aisle's centreline (two rows over aisles wider
// than 9 m), `spacing_m` apart, along or across the aisle (per aisle), intensity 1 with
// relative std. dev. `jitter`; a `failure_fraction` of them is dark and left out.
void add_lamps(double spacing_m, double jitter, double failure_fraction, uint64_t seed,
               World* world);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_GARAGE_OCCUPANTS_H_
