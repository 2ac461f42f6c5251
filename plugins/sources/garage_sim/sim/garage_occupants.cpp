// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/garage_occupants.h"

#include <algorithm>
#include <cmath>

#include "plugins/sources/garage_sim/sim/rng.h"

namespace avm::sim {
namespace {

constexpr uint64_t kCarFrame = 0;               // kOccluders frame of parked cars (index slot)
constexpr uint64_t kVehicleFrame = 1ULL << 32;  // ... of moving vehicles (index vehicle)

}  // namespace

void add_parked_cars(double occupancy, uint64_t seed, World* world) {
  const CounterRng rng(seed, RngStream::kOccluders);
  for (Slot& slot : world->slots) {
    const auto i = static_cast<uint64_t>(slot.id);
    slot.occupied = rng.uniform(kCarFrame, i, 0) < occupancy;
    if (!slot.occupied) {
      continue;
    }
    const Eigen::Vector2d entry = 0.5 * (slot.corners[0] + slot.corners[1]);
    const Eigen::Vector2d back = 0.5 * (slot.corners[2] + slot.corners[3]);
    const Eigen::Vector2d axis = (back - entry).normalized();
    const Eigen::Vector2d across(-axis.y(), axis.x());
    Box car;
    car.kind = Box::Kind::kParkedCar;
    car.centre = 0.5 * (entry + back) + rng.uniform(-0.1, 0.1, kCarFrame, i, 1) * axis +
                 rng.uniform(-0.08, 0.08, kCarFrame, i, 2) * across;
    // Half of the cars were driven in forwards, half reversed in: the box's x points either way.
    const bool nose_in = rng.uniform(kCarFrame, i, 3) < 0.5;
    car.yaw = std::remainder(std::atan2(axis.y(), axis.x()) + (nose_in ? 0.0 : M_PI) +
                                 rng.uniform(-0.03, 0.03, kCarFrame, i, 4),
                             2.0 * M_PI);
    car.half_size = {rng.uniform(2.2, 2.4, kCarFrame, i, 5),
                     rng.uniform(0.88, 0.95, kCarFrame, i, 6)};
    car.height = rng.uniform(1.4, 1.7, kCarFrame, i, 7);
    car.albedo = rng.uniform(0.08, 0.85, kCarFrame, i, 8);
    world->boxes.push_back(car);
  }
}

void add_moving_vehicles(int count, uint64_t seed, World* world) {
  const CounterRng rng(seed, RngStream::kOccluders);
  if (world->aisles.empty()) {
    return;
  }
  const size_t n_aisles = world->aisles.size();
  for (int v = 0; v < count; ++v) {
    const auto i = static_cast<uint64_t>(v);
    const size_t a = std::min(n_aisles - 1, static_cast<size_t>(rng.uniform(kVehicleFrame, i, 0) *
                                                                static_cast<double>(n_aisles)));
    const Aisle& aisle = world->aisles[a];
    const Eigen::Vector2d d = (aisle.end - aisle.start).normalized();
    const Eigen::Vector2d right(d.y(), -d.x());
    MovingVehicle car;
    const Eigen::Vector2d offset = 0.25 * aisle.width * right;
    car.path = {aisle.start + 3.0 * d + offset, aisle.end - 3.0 * d + offset};
    car.speed = rng.uniform(1.0, 2.5, kVehicleFrame, i, 1);
    const double cycle = 2.0 * (car.path[1] - car.path[0]).norm() / car.speed;
    car.phase_s = rng.uniform(0.0, cycle, kVehicleFrame, i, 2);
    car.half_size = {rng.uniform(2.2, 2.45, kVehicleFrame, i, 3),
                     rng.uniform(0.88, 0.95, kVehicleFrame, i, 4)};
    car.height = rng.uniform(1.4, 1.7, kVehicleFrame, i, 5);
    car.albedo = rng.uniform(0.1, 0.8, kVehicleFrame, i, 6);
    world->moving_vehicles.push_back(car);
  }
}

void add_lamps(double spacing_m, double jitter, double failure_fraction, uint64_t seed,
               World* world) {
  const CounterRng rng(seed, RngStream::kLamps);
  for (const Aisle& aisle : world->aisles) {
    const auto frame = static_cast<uint64_t>(aisle.id);
    const double length = (aisle.end - aisle.start).norm();
    const Eigen::Vector2d d = (aisle.end - aisle.start) / length;
    const Eigen::Vector2d left(-d.y(), d.x());
    const double heading = std::atan2(d.y(), d.x());
    const bool across = !aisle.connector && rng.uniform(frame, 1ULL << 32) < 0.3;
    const int rows = aisle.width > 9.0 ? 2 : 1;
    const int per_row = std::max(1, static_cast<int>(std::floor(length / spacing_m)));
    const double first = 0.5 * (length - (per_row - 1) * spacing_m);
    for (int r = 0; r < rows; ++r) {
      const double l = rows == 1 ? 0.0 : (r == 0 ? -0.25 : 0.25) * aisle.width;
      for (int k = 0; k < per_row; ++k) {
        const auto index = static_cast<uint64_t>(r) * per_row + k;
        if (rng.uniform(frame, index, 0) < failure_fraction) {
          continue;
        }
        Lamp lamp;
        const Eigen::Vector2d p = aisle.start + (first + k * spacing_m) * d + l * left;
        lamp.position = {p.x(), p.y(), world->ceiling_height_m};
        lamp.yaw = across ? heading + M_PI / 2 : heading;
        lamp.length = 1.2;
        lamp.intensity = std::max(0.3, 1.0 + jitter * rng.normal(frame, index, 1));
        world->lamps.push_back(lamp);
      }
    }
  }
}

}  // namespace avm::sim
