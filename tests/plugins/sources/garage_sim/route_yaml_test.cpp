// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Route files: a valid route with a stop, a speed change and a reverse park plans a drive that
// ends in the slot; bad files fail with file:line:col, the key and the problem.
// Run: build/h2/tests/garage_sim_route_yaml_test
#include <gtest/gtest.h>

#include <fstream>

#include "plugins/sources/garage_sim/sim/route_planner.h"
#include "tests/plugins/sources/garage_sim/drive_test_world.h"

namespace avm::sim {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  const World w = testing::make_drive_test_world();
  try {
    read_route_yaml(w, path, DriveParams{});
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Slot 0: north of aisle 0, x ∈ [14, 16.5], free (slots 1 and 2 are occupied).
const char* kRoute = R"(route_version: 1
stand_still_s: 4.0
steps:
  - [10.0, 34.0]
  - [10.0, 10.0]
  - {stop: 2.5}
  - {speed: 2.0}
  - [30.0, 10.0]
  - {reverse_park: 0}
)";

TEST(RouteYaml, PlansTheFilesRoute) {
  const World w = testing::make_drive_test_world();
  const std::string path = write("route_ok.yaml", kRoute);
  const RouteSpec spec = read_route_yaml(w, path, DriveParams{});
  ASSERT_EQ(spec.waypoints.size(), 3u);
  EXPECT_EQ(spec.stops.size(), 1u);
  EXPECT_EQ(spec.stops[0].first, 1);
  EXPECT_DOUBLE_EQ(spec.cruise_mps[1], 2.0);
  EXPECT_EQ(spec.park_slot, 0);
  const auto drive = plan_drive_from_yaml(w, path, DriveParams{});
  EXPECT_EQ(drive->state_at(3'900'000'000).speed, 0.0);
  const VehicleState end = drive->state_at(drive->end_ns());
  EXPECT_TRUE(testing::in_slot(w.slots[0], {end.x, end.y}));
  EXPECT_NEAR(std::remainder(end.yaw + M_PI / 2, 2 * M_PI), 0.0, 1e-3) << "nose out of the slot";
  bool stopped = false;
  for (const Manoeuvre& m : drive->manoeuvres()) {
    stopped = stopped || (m.kind == "stop" && m.end_ns - m.start_ns == 2'500'000'000);
  }
  EXPECT_TRUE(stopped);
}

TEST(RouteYaml, ErrorsNameFileLineAndKey) {
  const std::string unknown = write("unknown.yaml", "route_version: 1\nsteps: []\nspeed: 3\n");
  EXPECT_EQ(error_of(unknown).rfind(unknown + ":3:1: speed: unknown key", 0), 0u)
      << error_of(unknown);
  const std::string bad_number =
      write("bad_number.yaml", "route_version: 1\nsteps:\n  - [10.0, 34.0]\n  - [abc, 10.0]\n");
  EXPECT_EQ(error_of(bad_number).rfind(bad_number + ":4:6: steps[1][0]: expected a number", 0), 0u)
      << error_of(bad_number);
  const std::string outside =
      write("outside.yaml", "route_version: 1\nsteps:\n  - [10.0, 34.0]\n  - [30.0, 22.0]\n");
  EXPECT_NE(error_of(outside).find(":4:5: steps[1]: waypoint (30.000000, 22.000000) is not inside"),
            std::string::npos)
      << error_of(outside);
  const std::string occupied =
      write("occupied.yaml",
            "route_version: 1\nsteps:\n  - [10.0, 10.0]\n  - [30.0, 10.0]\n"
            "  - {reverse_park: 1}\n");
  EXPECT_NE(error_of(occupied).find(":5:20: steps[2].reverse_park: slot 1 is occupied"),
            std::string::npos)
      << error_of(occupied);
  const std::string manoeuvre =
      write("manoeuvre.yaml", "route_version: 1\nsteps:\n  - [10.0, 10.0]\n  - {jump: 1}\n");
  EXPECT_NE(error_of(manoeuvre).find(":4:5: steps[1].jump: unknown manoeuvre"), std::string::npos)
      << error_of(manoeuvre);
  const std::string version = write("version.yaml", "steps: []\n");
  EXPECT_NE(error_of(version).find("route_version: missing"), std::string::npos);
  const std::string syntax = write("syntax.yaml", "route_version: 1\nsteps: [\n");
  EXPECT_EQ(error_of(syntax).rfind(syntax + ":", 0), 0u) << error_of(syntax);
  EXPECT_EQ(error_of(::testing::TempDir() + "missing.yaml").find("cannot read"),
            error_of(::testing::TempDir() + "missing.yaml").size() - 26);
}

}  // namespace
}  // namespace avm::sim
