// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The wheel encoders: signed cumulative ticks that count up driving forward and down in
// reverse, outer wheels turning more in a turn, true radii drawn per wheel, determinism.
// Run: build/h2/tests/garage_sim_wheel_simulator_test
#include "plugins/sources/garage_sim/sim/wheel_simulator.h"

#include <gtest/gtest.h>

#include "plugins/sources/garage_sim/sim/route_planner.h"
#include "tests/plugins/sources/garage_sim/drive_test_world.h"

namespace avm::sim {
namespace {

std::vector<avm_wheel_sample> run(const Trajectory& t, const WheelParams& p, uint64_t seed) {
  WheelSimulator sim(t, WheelGeometry{}, p, seed);
  std::vector<avm_wheel_sample> out;
  avm_wheel_sample s;
  while (sim.next(&s)) {
    out.push_back(s);
  }
  return out;
}

TEST(WheelSimulator, TicksFollowTheDirectionOfTravelAndTurns) {
  const World w = testing::make_drive_test_world();
  const auto drive = plan_drive(w, DriveParams{}, 7);
  const std::vector<avm_wheel_sample> ticks = run(*drive, WheelParams{}, 7);
  ASSERT_EQ(ticks.size(), static_cast<size_t>(drive->end_ns() / 20'000'000 + 1));
  int forward = 0, reverse = 0, left_turn = 0, right_turn = 0;
  for (size_t k = 1; k < ticks.size(); ++k) {
    EXPECT_EQ(ticks[k].valid_mask, 0xFu);
    EXPECT_EQ(ticks[k].stamp_ns - ticks[k - 1].stamp_ns, 20'000'000);
    const VehicleState s0 = drive->state_at(ticks[k - 1].stamp_ns);
    const VehicleState s1 = drive->state_at(ticks[k].stamp_ns);
    for (int i = 0; i < 4; ++i) {
      const int64_t d = ticks[k].ticks[i] - ticks[k - 1].ticks[i];
      if (s0.speed > 0.05 && s1.speed > 0.05) {
        ASSERT_GE(d, 0) << "wheel " << i << " counts down driving forward at " << s1.stamp_ns;
        forward += i == 0 ? 1 : 0;
      }
      if (s0.speed < -0.05 && s1.speed < -0.05) {
        ASSERT_LE(d, 0) << "wheel " << i << " counts up in reverse";
        reverse += i == 0 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(forward, 1000);
  EXPECT_GT(reverse, 100);
  // Over each turn, the outer rear wheel advances more than the inner one.
  for (const Manoeuvre& m : drive->manoeuvres()) {
    if (m.kind != "turn") {
      continue;
    }
    const size_t a = m.start_ns / 20'000'000, b = m.end_ns / 20'000'000;
    const int64_t dl = ticks[b].ticks[2] - ticks[a].ticks[2];
    const int64_t dr = ticks[b].ticks[3] - ticks[a].ticks[3];
    const double yaw = drive->state_at(m.end_ns).yaw - drive->state_at(m.start_ns).yaw;
    if (std::abs(yaw) > 1.0 && drive->state_at((m.start_ns + m.end_ns) / 2).speed > 0) {
      (yaw > 0 ? left_turn : right_turn) += 1;
      EXPECT_GT((dr - dl) * (yaw > 0 ? 1 : -1), 5) << "turn at " << m.start_ns * 1e-9;
    }
  }
  EXPECT_GT(left_turn + right_turn, 3);
}

TEST(WheelSimulator, DrawsTrueRadiiPerWheelAndIsDeterministic) {
  const World w = testing::make_drive_test_world();
  const auto drive = plan_drive(w, DriveParams{}, 7);
  WheelSimulator a(*drive, WheelGeometry{}, WheelParams{}, 3);
  WheelSimulator c(*drive, WheelGeometry{}, WheelParams{}, 4);
  double spread = 0.0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(a.true_radii()[i], 0.31, 0.31 * 0.005 * 4);
    spread = std::max(spread, std::abs(a.true_radii()[i] - a.true_radii()[0]));
    EXPECT_NE(a.true_radii()[i], c.true_radii()[i]);
  }
  EXPECT_GT(spread, 0.0);
  const auto x = run(*drive, WheelParams{}, 3), y = run(*drive, WheelParams{}, 3);
  ASSERT_EQ(x.size(), y.size());
  for (size_t k = 0; k < x.size(); ++k) {
    for (int i = 0; i < 4; ++i) {
      ASSERT_EQ(x[k].ticks[i], y[k].ticks[i]);
    }
  }
}

TEST(WheelSimulator, ValidateNamesTheKeys) {
  WheelParams p;
  p.rate_hz = 0.0;
  WheelGeometry g;
  g.ticks_per_revolution = 0;
  const std::vector<std::string> e = validate_wheel_params(p, g);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NE(e[0].find("wheels.rate_hz"), std::string::npos);
  EXPECT_NE(e[1].find("wheels.ticks_per_revolution"), std::string::npos);
}

}  // namespace
}  // namespace avm::sim
