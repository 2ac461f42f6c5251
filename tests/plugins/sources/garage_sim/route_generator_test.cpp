// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The default route on the REAL default garage (generate_world(WorldParams{}, seed), 220 × 110
// m): the demo drive (target 300 m, 1 revisit) and the 1 km loop drive (configs/loop_1km.yaml:
// 1050 m, 3 revisits after ≥ 250 m) have the issue's features: ≥ 3 s standing still, stops,
// turns, a long bare-floor stretch, a reverse park into a free slot at the end, revisits ≥ 60 s
// later whose footprint pairs (find_revisits at 10 Hz) are ≥ revisit_detour_m of path apart,
// and wheel-only drift (integrate_wheel_odometry of the WheelSimulator defaults, as in
// simulation.cpp) above one slot pitch at every revisit event; the length follows
// target_length_m and revisit_detour_m.
// Run: build/h8/tests/garage_sim_route_generator_test
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "plugins/sources/garage_sim/sim/revisits.h"
#include "plugins/sources/garage_sim/sim/route_planner.h"
#include "plugins/sources/garage_sim/sim/wheel_odometry.h"
#include "plugins/sources/garage_sim/sim/world_generator.h"
#include "tests/plugins/sources/garage_sim/drive_test_world.h"

namespace avm::sim {
namespace {

constexpr int64_t kMs = 1000000;

struct Figures {
  double length_m = 0.0, duration_s = 0.0, bare_floor_m = 0.0;
  double standing_s = 0.0;  // [s] until the car first moves (10 ms steps)
  int stops = 0, turns = 0, reverse_parks = 0;
  bool ends_in_free_slot = false;
  std::vector<double> revisit_start_s;   // per "revisit" manoeuvre
  std::vector<double> revisit_detour_m;  // per "revisit" manoeuvre: longest pair path in it
  int events = 0;
  double min_pair_dt_s = 1e9;
  std::vector<double> drift_m;  // per revisit event
};

bool in_connector(const World& w, const Eigen::Vector2d& p) {
  for (const Aisle& a : w.aisles) {
    const Eigen::Vector2d d = a.end - a.start;
    const double l = d.norm(), along = (p - a.start).dot(d / l);
    const double across = std::abs(d.x() * (p - a.start).y() - d.y() * (p - a.start).x()) / l;
    if (a.connector && along >= 0.0 && along <= l && across <= 0.5 * a.width) {
      return true;
    }
  }
  return false;
}

Figures measure(const World& w, const DriveParams& p, uint64_t seed) {
  const auto t = plan_drive(w, p, seed);
  Figures f;
  f.length_m = t->path_length_m();
  f.duration_s = static_cast<double>(t->end_ns()) * 1e-9;
  for (const Manoeuvre& m : t->manoeuvres()) {
    f.stops += m.kind == "stop" ? 1 : 0;
    f.turns += m.kind == "turn" ? 1 : 0;
    f.reverse_parks += m.kind == "reverse_park" ? 1 : 0;
    if (m.kind == "revisit") {
      f.revisit_start_s.push_back(static_cast<double>(m.start_ns) * 1e-9);
    }
  }
  std::vector<int64_t> stamps;  // the cameras' 10 Hz
  for (int64_t s = 0; s <= t->end_ns(); s += 100 * kMs) {
    stamps.push_back(s);
  }
  int64_t still = 0;  // first 10 ms step on which the car moves
  while (still <= t->end_ns() && t->state_at(still).speed == 0.0) {
    still += 10 * kMs;
  }
  f.standing_s = static_cast<double>(still) * 1e-9;
  double run = 0.0;
  VehicleState last = t->state_at(0);
  for (int64_t s : stamps) {
    const VehicleState v = t->state_at(s);
    run = in_connector(w, {v.x, v.y}) ? run + std::hypot(v.x - last.x, v.y - last.y) : 0.0;
    f.bare_floor_m = std::max(f.bare_floor_m, run);
    last = v;
  }
  const VehicleState end = t->state_at(t->end_ns());
  for (const Slot& s : w.slots) {
    f.ends_in_free_slot =
        f.ends_in_free_slot || (!s.occupied && testing::in_slot(s, {end.x, end.y}));
  }
  const std::vector<RevisitPair> pairs = find_revisits(*t, stamps, BevFootprint{}, RevisitParams{});
  f.events = count_revisit_events(pairs);
  for (const RevisitPair& r : pairs) {
    f.min_pair_dt_s =
        std::min(f.min_pair_dt_s, static_cast<double>(r.stamp_b_ns - r.stamp_a_ns) * 1e-9);
  }
  for (const Manoeuvre& m : t->manoeuvres()) {
    if (m.kind == "revisit") {
      double detour = 0.0;
      for (const RevisitPair& r : pairs) {
        if (r.stamp_b_ns >= m.start_ns && r.stamp_b_ns <= m.end_ns) {
          detour = std::max(detour, r.path_m);
        }
      }
      f.revisit_detour_m.push_back(detour);
    }
  }
  WheelSimulator wheels(*t, WheelGeometry{}, WheelParams{}, seed);
  std::vector<avm_wheel_sample> samples;
  avm_wheel_sample sample{};
  while (wheels.next(&sample)) {
    samples.push_back(sample);
  }
  const VehicleState s0 = t->state_at(0);
  const std::vector<PlanarPose> odometry =
      integrate_wheel_odometry(samples, WheelGeometry{}, {0, s0.x, s0.y, s0.yaw});
  f.drift_m = drift_at_revisit_events(odometry, *t, pairs);
  return f;
}

void print(const std::string& what, const Figures& f) {
  std::cout << what << ": " << f.length_m << " m, " << f.duration_s << " s, standing "
            << f.standing_s << " s, " << f.stops << " stops, " << f.turns << " turns, bare floor "
            << f.bare_floor_m << " m, " << f.events << " revisit events, detours [m]:";
  for (double d : f.revisit_detour_m) {
    std::cout << " " << d;
  }
  std::cout << ", drift [m]:";
  for (double d : f.drift_m) {
    std::cout << " " << d;
  }
  std::cout << "\n";
}

// The features every default route has; `p` its parameters.
void expect_features(const Figures& f, const DriveParams& p) {
  EXPECT_GE(f.standing_s, 3.0);
  EXPECT_GE(f.stops, p.stops + 1) << "intersection stops and the stop before reversing";
  EXPECT_GE(f.turns, 4);
  // Measured 131–184 m (seeds 1–3 demo, seed 1 loop): the cross aisles and ring roads.
  EXPECT_GE(f.bare_floor_m, 40.0);
  EXPECT_EQ(f.reverse_parks, 1);
  EXPECT_TRUE(f.ends_in_free_slot);
  ASSERT_GE(f.revisit_start_s.size(), static_cast<size_t>(p.revisits));
  for (size_t k = 0; k < f.revisit_start_s.size(); ++k) {
    EXPECT_GE(f.revisit_start_s[k], 60.0);
    EXPECT_GE(f.revisit_detour_m[k], p.revisit_detour_m) << "revisit " << k;
  }
  EXPECT_GE(f.events, p.revisits);
  EXPECT_GE(f.min_pair_dt_s, 60.0);
  ASSERT_EQ(f.drift_m.size(), static_cast<size_t>(f.events));
  for (double d : f.drift_m) {
    EXPECT_GT(d, 2.5) << "wheel-only drift below one slot pitch at a revisit event";
  }
}

TEST(DefaultGarageRoute, DemoDriveHasTheIssuesFeatures) {
  // Measured (seeds 1, 2, 3): 294.6, 299.9, 300.0 m; 121.0, 126.5, 121.3 s; 1 revisit event
  // each, detours 231, 231, 233 m; drift 64.6, 73.6, 36.4 m.
  const DriveParams p;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const World w = generate_world(WorldParams{}, seed);
    const Figures f = measure(w, p, seed);
    print("demo seed " + std::to_string(seed), f);
    EXPECT_GE(f.length_m, 0.95 * p.target_length_m);
    EXPECT_LE(f.length_m, 1.01 * p.target_length_m);
    EXPECT_LE(f.duration_s, 130.0) << "the demo drive should stay near two minutes";
    expect_features(f, p);
  }
}

TEST(DefaultGarageRoute, KilometreLoopDriveRevisitsThreeTimes) {
  // configs/loop_1km.yaml. Measured (seed 1): 1034.9 m, 363.8 s, 5 revisit events, detours
  // 266, 539, 438 m, drift 60.0, 87.3, 79.3, 66.6, 57.9 m.
  DriveParams p;
  p.target_length_m = 1050.0;
  p.revisits = 3;
  p.revisit_detour_m = 250.0;
  const World w = generate_world(WorldParams{}, 1);
  const Figures f = measure(w, p, 1);
  print("1 km seed 1", f);
  EXPECT_GE(f.length_m, 1000.0);
  EXPECT_LE(f.length_m, 1.01 * p.target_length_m);
  expect_features(f, p);
}

double route_length(const World& w, const DriveParams& p) {
  return plan_drive(w, p, 1)->path_length_m();
}

TEST(DefaultGarageRoute, LengthFollowsTheTargetAndTheRevisitsNeeds) {
  const World w = generate_world(WorldParams{}, 1);
  // Measured (seed 1): target 400 → 398.8 m, 600 with 2 revisits → 591.8 m; target 200 →
  // 257.4 m, as the garage's shortest loop (~240 m) and the park need; revisit_detour_m 300 →
  // 336.3 m for target 300 (its revisit 301 m after the first pass).
  DriveParams p;
  p.target_length_m = 400.0;
  EXPECT_NEAR(route_length(w, p), 400.0, 0.05 * 400.0);
  p.target_length_m = 600.0;
  p.revisits = 2;
  EXPECT_NEAR(route_length(w, p), 600.0, 0.05 * 600.0);
  p = DriveParams{};
  p.target_length_m = 200.0;
  const double shortest = route_length(w, p);
  EXPECT_GE(shortest, 240.0);
  EXPECT_LE(shortest, 300.0);
  p = DriveParams{};
  p.revisit_detour_m = 300.0;
  const Figures f = measure(w, p, 1);
  print("detour 300 seed 1", f);
  ASSERT_EQ(f.revisit_detour_m.size(), 1u);
  EXPECT_GE(f.revisit_detour_m[0], 300.0);
  EXPECT_GE(f.length_m, 300.0);
}

}  // namespace
}  // namespace avm::sim
