// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The default drive on a hand-made garage (drive_test_world.h): kinematic limits, the
// manoeuvres the issue asks for, staying on the aisles and clear of boxes, derivatives that
// match finite differences of the pose, determinism.
// Run: build/h2/tests/garage_sim_route_planner_test
#include "plugins/sources/garage_sim/sim/route_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "tests/plugins/sources/garage_sim/drive_test_world.h"

namespace avm::sim {
namespace {

using testing::distance_to_box;
using testing::in_aisles;
using testing::in_slot;
using testing::make_drive_test_world;

constexpr int64_t kMs = 1000000;

int count(const Trajectory& t, const std::string& kind) {
  int n = 0;
  for (const Manoeuvre& m : t.manoeuvres()) {
    n += m.kind == kind ? 1 : 0;
  }
  return n;
}

class DefaultDrive : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new World(make_drive_test_world());
    drive_ = plan_drive(*world_, DriveParams{}, 7).release();
  }
  static void TearDownTestSuite() {
    delete drive_;
    delete world_;
  }
  static World* world_;
  static Trajectory* drive_;
};
World* DefaultDrive::world_ = nullptr;
Trajectory* DefaultDrive::drive_ = nullptr;

TEST_F(DefaultDrive, HasTheIssuesManoeuvres) {
  const Trajectory& t = *drive_;
  std::cout << "path " << t.path_length_m() << " m, duration " << t.end_ns() * 1e-9 << " s\n";
  for (const Manoeuvre& m : t.manoeuvres()) {
    std::cout << "  " << m.kind << " " << m.start_ns * 1e-9 << " – " << m.end_ns * 1e-9 << "\n";
  }
  EXPECT_GE(t.path_length_m(), 280.0);
  EXPECT_LE(t.path_length_m(), 450.0);
  for (int64_t s = 0; s <= 3000 * kMs; s += 10 * kMs) {
    ASSERT_EQ(t.state_at(s).speed, 0.0) << "not standing still at " << s * 1e-9 << " s";
  }
  EXPECT_GE(count(t, "stop"), 2);
  EXPECT_GE(count(t, "turn"), 4);
  ASSERT_EQ(count(t, "reverse_park"), 1);
  ASSERT_GE(count(t, "revisit"), 1);
  for (const Manoeuvre& m : t.manoeuvres()) {
    if (m.kind == "reverse_park") {
      EXPECT_LT(t.state_at((m.start_ns + m.end_ns) / 2).speed, -0.5);
    }
    if (m.kind == "revisit") {
      EXPECT_GE(m.start_ns, 60000 * kMs);
    }
  }
}

TEST_F(DefaultDrive, RespectsSpeedAndAccelerationLimits) {
  const Trajectory& t = *drive_;
  const DriveParams p;
  double moving = 0.0, cruising = 0.0, max_pitch = 0.0, max_roll = 0.0;
  for (int64_t s = 0; s <= t.end_ns(); s += 5 * kMs) {
    const VehicleState v = t.state_at(s);
    ASSERT_LE(std::abs(v.speed), p.max_speed_mps + 1e-9);
    // Speeding up is limited by max_accel, slowing down by max_decel (either direction).
    const double a_long = v.linear_acceleration_base.x() * (v.speed < 0.0 ? -1.0 : 1.0);
    ASSERT_LE(a_long, p.max_accel_mps2 + 1e-3) << s * 1e-9;
    ASSERT_GE(a_long, -p.max_decel_mps2 - 1e-3) << s * 1e-9;
    ASSERT_LE(std::abs(v.speed * v.yaw_rate), p.max_lateral_accel_mps2) << s * 1e-9;
    ASSERT_LE(std::abs(v.steering), std::atan(p.wheelbase_m / p.min_turn_radius_m) + 1e-6);
    if (std::abs(v.speed) > 0.0) {
      moving += 1.0;
      cruising += std::abs(v.speed) >= p.min_speed_mps ? 1.0 : 0.0;
    }
    max_pitch = std::max(max_pitch, std::abs(v.pitch));
    max_roll = std::max(max_roll, std::abs(v.roll));
  }
  std::cout << "time at >= 1 m/s while moving " << cruising / moving << ", max pitch "
            << max_pitch * 180 / M_PI << " deg, max roll " << max_roll * 180 / M_PI << " deg\n";
  EXPECT_GT(cruising / moving, 0.85);
  EXPECT_GT(max_pitch, 0.5 * M_PI / 180);
  EXPECT_LT(max_pitch, 2.0 * M_PI / 180);
  EXPECT_GT(max_roll, 0.5 * M_PI / 180);
  EXPECT_LT(max_roll, 2.0 * M_PI / 180);
}

TEST_F(DefaultDrive, BodyPitchesUnderBrakingAndRollsOutOfTurns) {
  const Trajectory& t = *drive_;
  // Long braking or a steady turn: the suspension has settled (1.5 Hz, ζ 0.7) after ~0.5 s.
  int checked_pitch = 0, checked_roll = 0;
  for (int64_t s = 500 * kMs; s <= t.end_ns(); s += 50 * kMs) {
    const VehicleState v = t.state_at(s), e = t.state_at(s - 500 * kMs);
    if (v.linear_acceleration_base.x() < -1.2 && e.linear_acceleration_base.x() < -1.2) {
      EXPECT_GT(v.pitch, 0.0) << "nose down under braking at " << s * 1e-9;
      ++checked_pitch;
    }
    const double lat = v.speed * v.yaw_rate, lat_e = e.speed * e.yaw_rate;
    if (std::abs(lat) > 1.0 && lat * lat_e > 1.0) {
      EXPECT_GT(v.roll * lat, 0.0) << "rolls outward at " << s * 1e-9;
      ++checked_roll;
    }
  }
  EXPECT_GT(checked_pitch, 5);
  EXPECT_GT(checked_roll, 5);
}

TEST_F(DefaultDrive, StaysOnTheAislesAndClearOfBoxes) {
  const Trajectory& t = *drive_;
  int park_slot = -1;
  const VehicleState end = t.state_at(t.end_ns());
  for (const Slot& s : world_->slots) {
    if (in_slot(s, {end.x, end.y})) {
      park_slot = s.id;
    }
  }
  ASSERT_GE(park_slot, 0) << "the drive does not end in a slot";
  EXPECT_FALSE(world_->slots[park_slot].occupied);
  double min_box = 1e9;
  for (int64_t s = 0; s <= t.end_ns(); s += 20 * kMs) {
    const VehicleState v = t.state_at(s);
    const Eigen::Vector2d p(v.x, v.y);
    ASSERT_TRUE(in_aisles(*world_, p, 0.0) || in_slot(world_->slots[park_slot], p))
        << "off the aisles at " << s * 1e-9 << " s: " << p.transpose();
    for (const Box& b : world_->boxes) {
      min_box = std::min(min_box, distance_to_box(b, p));
    }
  }
  std::cout << "closest approach of base_link to a box: " << min_box << " m\n";
  // Measured 1.6 m (seed 7): base_link keeps more than half the car's width from every box.
  EXPECT_GT(min_box, 0.9);
}

TEST_F(DefaultDrive, DerivativesMatchFiniteDifferences) {
  const Trajectory& t = *drive_;
  const int64_t h = 500000;  // 0.5 ms
  double worst_v = 0.0, worst_w = 0.0, worst_a = 0.0, worst_alpha = 0.0;
  std::vector<double> alpha_errors;
  for (int64_t s = h; s + h <= t.end_ns(); s += 37 * kMs + 123457) {
    const VehicleState a = t.state_at(s - h), b = t.state_at(s), c = t.state_at(s + h);
    const double dt = 2e-9 * h;
    const Eigen::Vector3d v_fd = (c.T_world_base.translation() - a.T_world_base.translation()) / dt;
    // base_link stays on the floor: its velocity is horizontal, along the heading.
    worst_v = std::max(
        worst_v, (v_fd - b.speed * Eigen::Vector3d(std::cos(b.yaw), std::sin(b.yaw), 0.0)).norm());
    const Eigen::AngleAxisd dR(a.T_world_base.linear().transpose() * c.T_world_base.linear());
    worst_w = std::max(worst_w, (dR.axis() * dR.angle() / dt - b.angular_velocity_base).norm());
    const auto vel = [](const VehicleState& x) {
      return Eigen::Vector3d(x.speed * std::cos(x.yaw), x.speed * std::sin(x.yaw), 0.0);
    };
    const Eigen::Vector3d a_fd = b.T_world_base.linear().transpose() * (vel(c) - vel(a)) / dt;
    worst_a = std::max(worst_a, (a_fd - b.linear_acceleration_base).norm());
    const double e_alpha =
        ((c.angular_velocity_base - a.angular_velocity_base) / dt - b.angular_acceleration_base)
            .norm();
    worst_alpha = std::max(worst_alpha, e_alpha);
    alpha_errors.push_back(e_alpha);
  }
  std::sort(alpha_errors.begin(), alpha_errors.end());
  const double alpha_p99 = alpha_errors[alpha_errors.size() * 99 / 100];
  std::cout << "worst |v_fd − v| " << worst_v << " m/s, |ω_fd − ω| " << worst_w
            << " rad/s, |a_fd − a| " << worst_a << " m/s², |α_fd − α| " << worst_alpha
            << " rad/s² (99th percentile " << alpha_p99 << ")\n";
  // Measured (seed 7): 1.8e-3 m/s (linear interpolation between 1 cm path samples on the
  // tightest curves), 8.6e-4 rad/s, 2.9e-3 m/s², α 0.14 rad/s² at worst where a clothoid
  // begins (yaw jerk is a step there; the 1 ms difference straddles it), p99 below.
  EXPECT_LT(worst_v, 2.5e-3);
  EXPECT_LT(worst_w, 1.3e-3);
  EXPECT_LT(worst_a, 4.5e-3);
  EXPECT_LT(worst_alpha, 0.2);
  EXPECT_LT(alpha_p99, 0.05);
}

TEST(RoutePlanner, IsDeterministic) {
  const World w = make_drive_test_world();
  const auto a = plan_drive(w, DriveParams{}, 11);
  const auto b = plan_drive(w, DriveParams{}, 11);
  const auto c = plan_drive(w, DriveParams{}, 12);
  ASSERT_EQ(a->end_ns(), b->end_ns());
  bool differs = a->end_ns() != c->end_ns();
  for (int64_t s = 0; s <= a->end_ns(); s += 100 * kMs) {
    const VehicleState x = a->state_at(s), y = b->state_at(s);
    ASSERT_EQ(x.x, y.x);
    ASSERT_EQ(x.y, y.y);
    ASSERT_EQ(x.pitch, y.pitch);
    if (s <= c->end_ns()) {
      differs = differs || c->state_at(s).x != x.x;
    }
  }
  EXPECT_TRUE(differs) << "another seed should give another route";
}

TEST(RoutePlanner, LongDriveForTheBackEndRevisitsSeveralTimes) {
  const World w = make_drive_test_world();
  DriveParams p;
  p.target_length_m = 1050.0;  // the reverse park shortens the last aisle by up to its length
  p.revisits = 3;
  const auto t = plan_drive(w, p, 5);
  std::cout << "1 km drive: " << t->path_length_m() << " m, " << t->end_ns() * 1e-9 << " s, "
            << count(*t, "revisit") << " revisits\n";
  EXPECT_GE(t->path_length_m(), 1000.0);
  EXPECT_GE(count(*t, "revisit"), 3);
  EXPECT_EQ(count(*t, "reverse_park"), 1);
}

TEST(RoutePlanner, ValidateReportsEveryProblem) {
  DriveParams p;
  p.stand_still_s = 1.0;
  p.cruise_speed_max_mps = 6.0;
  p.turn_radius_m = 3.0;
  const std::vector<std::string> e = validate_drive_params(p);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_NE(e[0].find("cruise_speed_max_mps"), std::string::npos);
  EXPECT_NE(e[1].find("turn_radius_m"), std::string::npos);
  EXPECT_NE(e[2].find("stand_still_s"), std::string::npos);
  EXPECT_TRUE(validate_drive_params(DriveParams{}).empty());
}

}  // namespace
}  // namespace avm::sim
