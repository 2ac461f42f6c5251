// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Wheel-only dead reckoning: exact encoders reproduce the drive; the default encoder errors
// (0.5% radius errors, cornering slip) drift by more than one slot pitch (2.5 m) between the
// two stamps of every revisit opportunity of the default drive (the difficulty
// requirement, measured on the hand-made garage with the default route of seed 7).
// Run: build/h2/tests/garage_sim_wheel_odometry_test
#include "plugins/sources/garage_sim/sim/wheel_odometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "plugins/sources/garage_sim/sim/route_planner.h"
#include "tests/plugins/sources/garage_sim/drive_test_world.h"

namespace avm::sim {
namespace {

std::vector<PlanarPose> odometry(const Trajectory& t, const WheelParams& p, uint64_t seed) {
  WheelSimulator sim(t, WheelGeometry{}, p, seed);
  std::vector<avm_wheel_sample> samples;
  avm_wheel_sample s;
  while (sim.next(&s)) {
    samples.push_back(s);
  }
  const VehicleState s0 = t.state_at(0);
  return integrate_wheel_odometry(samples, WheelGeometry{}, {0, s0.x, s0.y, s0.yaw});
}

TEST(WheelOdometry, ExactEncodersReproduceTheDrive) {
  const World w = testing::make_drive_test_world();
  const auto drive = plan_drive(w, DriveParams{}, 7);
  WheelParams exact;
  exact.radius_error_stddev = exact.slip_per_lateral_accel = exact.slip_noise_stddev = 0.0;
  const std::vector<PlanarPose> odo = odometry(*drive, exact, 7);
  double worst = 0.0;
  for (const PlanarPose& p : odo) {
    const VehicleState s = drive->state_at(p.stamp_ns);
    worst = std::max(worst, std::hypot(p.x - s.x, p.y - s.y));
  }
  std::cout << "exact encoders over " << drive->path_length_m() << " m: worst position error "
            << worst << " m\n";
  // Measured 0.0 m; the error is tick quantisation (2 cm per tick) turned into heading.
  EXPECT_LT(worst, 1.0);
}

TEST(WheelOdometry, DefaultEncodersDriftMoreThanASlotPitchBeforeEachRevisit) {
  const World w = testing::make_drive_test_world();
  const auto drive = plan_drive(w, DriveParams{}, 7);
  std::vector<int64_t> stamps;
  for (int64_t t = 0; t <= drive->end_ns(); t += 100'000'000) {  // images at 10 Hz
    stamps.push_back(t);
  }
  const std::vector<RevisitPair> revisits =
      find_revisits(*drive, stamps, BevFootprint{}, RevisitParams{});
  ASSERT_FALSE(revisits.empty());
  const std::vector<PlanarPose> odo = odometry(*drive, WheelParams{}, 7);
  const std::vector<double> drift = drift_at_revisit_events(odo, *drive, revisits);
  ASSERT_EQ(drift.size(), static_cast<size_t>(count_revisit_events(revisits)));
  const std::vector<double> per_pair = drift_at_revisits(odo, *drive, revisits);
  std::cout << revisits.size() << " revisit pairs in " << drift.size()
            << " events; wheel-only drift when each opens:";
  for (double d : drift) {
    std::cout << " " << d << " m";
  }
  std::cout << " (per pair: " << *std::min_element(per_pair.begin(), per_pair.end()) << " – "
            << *std::max_element(per_pair.begin(), per_pair.end()) << " m)\n";
  // Measured (seed 7): 11.8 m and 5.0 m.
  for (double d : drift) {
    EXPECT_GT(d, 2.5);
  }
}

}  // namespace
}  // namespace avm::sim
