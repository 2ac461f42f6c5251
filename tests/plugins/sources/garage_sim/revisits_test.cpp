// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Revisit opportunities: the BEV footprint's geometry, polygon overlap, a hand-made loop that
// comes back along its first aisle, no pairs when the return is under min_dt, the CSV.
// Run: build/h2/tests/garage_sim_revisits_test
#include "plugins/sources/garage_sim/sim/revisits.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iostream>

#include "plugins/sources/garage_sim/sim/route_planner.h"
#include "tests/plugins/sources/garage_sim/drive_test_world.h"

namespace avm::sim {
namespace {

std::vector<int64_t> stamps_at(const Trajectory& t, int64_t step_ns) {
  std::vector<int64_t> s;
  for (int64_t x = 0; x <= t.end_ns(); x += step_ns) {
    s.push_back(x);
  }
  return s;
}

// A loop round the test garage that drives along y = 10 twice, ~200 m apart.
RouteSpec loop_route() {
  RouteSpec r;
  r.waypoints = {{20, 10}, {90, 10}, {90, 34}, {10, 34}, {10, 10}, {60, 10}};
  r.cruise_mps.assign(r.waypoints.size() - 1, 3.0);
  return r;
}

TEST(Revisits, FootprintIsTheBevRectangleAroundBaseLink) {
  const auto fp = footprint_in_base(BevFootprint{});
  EXPECT_NEAR(fp[0].x(), -683.0 * 0.010524, 1e-9);  // rear
  EXPECT_NEAR(fp[2].x(), 949.0 * 0.010524, 1e-9);   // front
  EXPECT_NEAR(fp[0].y(), 677.0 * 0.010524, 1e-9);   // left
  EXPECT_NEAR(fp[1].y(), -677.0 * 0.010524, 1e-9);  // right
  EXPECT_NEAR(convex_overlap_area(fp, fp), 1354 * 1632 * 0.010524 * 0.010524, 1e-6);
  auto shifted = fp;
  for (auto& c : shifted) {
    c.y() += 0.5 * 1354 * 0.010524;
  }
  EXPECT_NEAR(convex_overlap_area(fp, shifted) / convex_overlap_area(fp, fp), 0.5, 1e-9);
  for (auto& c : shifted) {
    c.y() += 20.0;
  }
  EXPECT_EQ(convex_overlap_area(fp, shifted), 0.0);
}

TEST(Revisits, FindsTheReturnAlongTheFirstAisle) {
  const World w = testing::make_drive_test_world();
  const auto drive = plan_route(w, loop_route(), DriveParams{});
  const std::vector<int64_t> stamps = stamps_at(*drive, 50'000'000);  // 20 Hz
  const std::vector<RevisitPair> pairs = find_revisits(*drive, stamps, BevFootprint{}, {});
  std::cout << stamps.size() << " frames, " << pairs.size() << " pairs, "
            << count_revisit_events(pairs) << " events, drive " << drive->path_length_m() << " m\n";
  ASSERT_FALSE(pairs.empty());
  EXPECT_EQ(count_revisit_events(pairs), 1);
  for (const RevisitPair& p : pairs) {
    EXPECT_GE(p.stamp_b_ns - p.stamp_a_ns, 60'000'000'000LL);
    EXPECT_GE(p.path_m, 50.0);
    EXPECT_GE(p.overlap, 0.3);
    const VehicleState a = drive->state_at(p.stamp_a_ns), b = drive->state_at(p.stamp_b_ns);
    EXPECT_NEAR(a.y, 10.0, 1e-6);
    EXPECT_NEAR(b.y, 10.0, 4.0);  // on the aisle or turning into it
  }
  // Both passes drive x ∈ [20, 60] along y = 10: the best overlaps are (nearly) complete.
  double best = 0.0;
  for (const RevisitPair& p : pairs) {
    best = std::max(best, p.overlap);
  }
  EXPECT_GT(best, 0.95);
  const std::string csv = ::testing::TempDir() + "revisits.csv";
  write_revisits_csv(csv, pairs);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "stamp_a_ns,stamp_b_ns,overlap,path_m,dt_s");
}

TEST(Revisits, NoneWhenTheReturnComesTooSoon) {
  const World w = testing::make_drive_test_world();
  const auto drive = plan_route(w, loop_route(), DriveParams{});
  RevisitParams p;
  p.min_dt_s = 200.0;  // the loop takes ~75 s
  EXPECT_TRUE(find_revisits(*drive, stamps_at(*drive, 50'000'000), BevFootprint{}, p).empty());
  RouteSpec straight;
  straight.waypoints = {{12, 10}, {88, 10}};
  straight.cruise_mps = {3.0};
  const auto line = plan_route(w, straight, DriveParams{});
  EXPECT_TRUE(find_revisits(*line, stamps_at(*line, 50'000'000), BevFootprint{}, {}).empty());
}

TEST(Revisits, ThousandsOfFramesOfALongDrive) {
  const World w = testing::make_drive_test_world();
  DriveParams dp;
  dp.target_length_m = 1050.0;
  dp.revisits = 3;
  const auto drive = plan_drive(w, dp, 5);
  const std::vector<int64_t> stamps = stamps_at(*drive, 100'000'000);
  const std::vector<RevisitPair> pairs = find_revisits(*drive, stamps, BevFootprint{}, {});
  std::cout << stamps.size() << " frames of a " << drive->path_length_m()
            << " m drive: " << pairs.size() << " pairs in " << count_revisit_events(pairs)
            << " events\n";
  // Measured (seed 5): 2975 pairs in 2 events (the three planned revisits and the passes
  // through shared aisles run together into long events).
  EXPECT_GE(count_revisit_events(pairs), 2);
  EXPECT_GT(pairs.size(), 2000u);
}

}  // namespace
}  // namespace avm::sim
