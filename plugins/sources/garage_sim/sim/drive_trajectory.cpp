// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/drive_trajectory.h"

#include <algorithm>
#include <cmath>

namespace avm::sim {
namespace {

constexpr int64_t kNodeNs = 1000000;  // 1 kHz table
constexpr double kDt = 1e-3;

struct Node {
  double x, y, yaw;          // [m], [rad]
  double v, a;               // signed speed along base x and its rate
  double yaw_rate, yaw_acc;  // [rad/s], [rad/s²]
  double kappa;              // [1/m] curvature relative to the car's nose
  double pitch, pitch_rate, pitch_acc;
  double roll, roll_rate, roll_acc;
};

// Quintic Hermite on [0, 1] with derivatives already scaled by h and h².
double quintic(double f0, double d0, double dd0, double f1, double d1, double dd1, double u) {
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  return (1 - 10 * u3 + 15 * u4 - 6 * u5) * f0 + (u - 6 * u3 + 8 * u4 - 3 * u5) * d0 +
         (0.5 * u2 - 1.5 * u3 + 1.5 * u4 - 0.5 * u5) * dd0 + (0.5 * u3 - u4 + 0.5 * u5) * dd1 +
         (-4 * u3 + 7 * u4 - 3 * u5) * d1 + (10 * u3 - 15 * u4 + 6 * u5) * f1;
}

class DriveTrajectory final : public Trajectory {
 public:
  DriveTrajectory(std::vector<Node> nodes, std::vector<Manoeuvre> manoeuvres, double length)
      : nodes_(std::move(nodes)), manoeuvres_(std::move(manoeuvres)), length_(length) {}

  int64_t start_ns() const override { return 0; }
  int64_t end_ns() const override { return static_cast<int64_t>(nodes_.size() - 1) * kNodeNs; }
  double path_length_m() const override { return length_; }
  const std::vector<Manoeuvre>& manoeuvres() const override { return manoeuvres_; }

  VehicleState state_at(int64_t stamp_ns) const override {
    const int64_t t = std::clamp<int64_t>(stamp_ns, 0, end_ns());
    const size_t k = std::min(static_cast<size_t>(t / kNodeNs), nodes_.size() - 2);
    const double u = static_cast<double>(t - static_cast<int64_t>(k) * kNodeNs) / kNodeNs;
    const Node& p = nodes_[k];
    const Node& q = nodes_[k + 1];
    auto lin = [u](double a, double b) { return a + u * (b - a); };
    const double h = kDt, h2 = kDt * kDt;
    auto x_d = [](const Node& n) { return n.v * std::cos(n.yaw); };
    auto x_dd = [](const Node& n) {
      return n.a * std::cos(n.yaw) - n.v * n.yaw_rate * std::sin(n.yaw);
    };
    auto y_d = [](const Node& n) { return n.v * std::sin(n.yaw); };
    auto y_dd = [](const Node& n) {
      return n.a * std::sin(n.yaw) + n.v * n.yaw_rate * std::cos(n.yaw);
    };
    VehicleState s;
    s.stamp_ns = t;
    s.x = quintic(p.x, x_d(p) * h, x_dd(p) * h2, q.x, x_d(q) * h, x_dd(q) * h2, u);
    s.y = quintic(p.y, y_d(p) * h, y_dd(p) * h2, q.y, y_d(q) * h, y_dd(q) * h2, u);
    s.yaw =
        quintic(p.yaw, p.yaw_rate * h, p.yaw_acc * h2, q.yaw, q.yaw_rate * h, q.yaw_acc * h2, u);
    s.pitch = quintic(p.pitch, p.pitch_rate * h, p.pitch_acc * h2, q.pitch, q.pitch_rate * h,
                      q.pitch_acc * h2, u);
    s.roll = quintic(p.roll, p.roll_rate * h, p.roll_acc * h2, q.roll, q.roll_rate * h,
                     q.roll_acc * h2, u);
    s.speed = lin(p.v, q.v);
    s.yaw_rate = lin(p.yaw_rate, q.yaw_rate);
    const double yaw_acc = lin(p.yaw_acc, q.yaw_acc);
    const double accel = lin(p.a, q.a);
    const double pd = lin(p.pitch_rate, q.pitch_rate), pdd = lin(p.pitch_acc, q.pitch_acc);
    const double rd = lin(p.roll_rate, q.roll_rate), rdd = lin(p.roll_acc, q.roll_acc);
    s.steering = std::atan(wheelbase_ * lin(p.kappa, q.kappa));
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(s.pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(s.roll, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    s.T_world_base = Eigen::Isometry3d::Identity();
    s.T_world_base.linear() = R;
    s.T_world_base.translation() = Eigen::Vector3d(s.x, s.y, 0.0);
    // Body rates from ZYX Euler rates, and their derivative.
    const double sp = std::sin(s.pitch), cp = std::cos(s.pitch);
    const double sr = std::sin(s.roll), cr = std::cos(s.roll);
    const double yd = s.yaw_rate, ydd = yaw_acc;
    s.angular_velocity_base =
        Eigen::Vector3d(rd - yd * sp, pd * cr + yd * sr * cp, -pd * sr + yd * cr * cp);
    s.angular_acceleration_base = Eigen::Vector3d(
        rdd - ydd * sp - yd * pd * cp,
        pdd * cr - pd * rd * sr + ydd * sr * cp + yd * rd * cr * cp - yd * pd * sr * sp,
        -pdd * sr - pd * rd * cr + ydd * cr * cp - yd * rd * sr * cp - yd * pd * cr * sp);
    const double cy = std::cos(s.yaw), sy = std::sin(s.yaw);
    const Eigen::Vector3d a_world(accel * cy - s.speed * yd * sy, accel * sy + s.speed * yd * cy,
                                  0.0);
    s.linear_acceleration_base = R.transpose() * a_world;
    return s;
  }

  void set_wheelbase(double wheelbase) { wheelbase_ = wheelbase; }

 private:
  std::vector<Node> nodes_;
  std::vector<Manoeuvre> manoeuvres_;
  double length_;
  double wheelbase_ = 2.8;
};

// Appends motion nodes; records (leg, s) per node for the manoeuvre bookkeeping.
struct Builder {
  std::vector<Node> nodes;
  std::vector<int> leg_of;
  std::vector<double> s_of;
  std::vector<Manoeuvre> manoeuvres;

  int64_t now_ns() const { return static_cast<int64_t>(nodes.size() - 1) * kNodeNs; }

  void hold(double seconds, const std::string& kind) {
    const int64_t start = now_ns();
    const int count = static_cast<int>(std::lround(seconds / kDt));
    Node n = nodes.back();
    n.v = n.a = n.yaw_rate = n.yaw_acc = 0.0;
    for (int i = 0; i < count; ++i) {
      nodes.push_back(n);
      leg_of.push_back(leg_of.back());
      s_of.push_back(s_of.back());
    }
    if (count > 0 && !kind.empty()) {
      manoeuvres.push_back({kind, start, now_ns()});
    }
  }

  void move(const DriveLeg& leg, int leg_index, double sa, double sb, double yaw_offset,
            const SpeedLimits& limits) {
    const double ds = leg.path.ds;
    const int n = std::max(2, static_cast<int>(std::lround((sb - sa) / ds)) + 1);
    const double h = (sb - sa) / (n - 1);
    std::vector<double> cap(n);
    for (int i = 0; i < n; ++i) {
      const double f = (sa + i * h) / ds;
      const size_t j = std::min(leg.v_cap.size() - 2, static_cast<size_t>(f));
      const double u = std::clamp(f - static_cast<double>(j), 0.0, 1.0);
      cap[i] = (1.0 - u) * leg.v_cap[j] + u * leg.v_cap[j + 1];
    }
    const LegProfile prof = plan_leg_profile(cap, h, limits, kDt);
    for (size_t k = 1; k < prof.s.size(); ++k) {
      const double s = sa + prof.s[k];
      const PathSample p = path_at(leg.path, s);
      Node node{};
      node.x = p.x;
      node.y = p.y;
      node.yaw = p.theta + yaw_offset;
      node.v = leg.direction * prof.v[k];
      node.a = leg.direction * prof.a[k];
      node.yaw_rate = p.kappa * prof.v[k];
      node.kappa = leg.direction * p.kappa;
      nodes.push_back(node);
      leg_of.push_back(leg_index);
      s_of.push_back(s);
    }
  }

  // First and last time of nodes on `leg` with s in [s0, s1] while moving.
  void mark(int leg, double s0, double s1, const std::string& kind) {
    int64_t first = -1, last = -1;
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (leg_of[i] == leg && s_of[i] >= s0 && s_of[i] <= s1) {
        if (first < 0) {
          first = static_cast<int64_t>(i) * kNodeNs;
        }
        last = static_cast<int64_t>(i) * kNodeNs;
      }
    }
    if (first >= 0 && last > first) {
      manoeuvres.push_back({kind, first, last});
    }
  }
};

}  // namespace

std::unique_ptr<Trajectory> build_drive(const std::vector<DriveLeg>& legs,
                                        const DriveDynamics& dyn) {
  Builder b;
  const DriveLeg& first = legs.front();
  const PathSample p0 = first.path.samples.front();
  Node start{};
  start.x = p0.x;
  start.y = p0.y;
  start.yaw = p0.theta + (first.direction < 0 ? M_PI : 0.0);
  b.nodes.push_back(start);
  b.leg_of.push_back(0);
  b.s_of.push_back(0.0);
  b.hold(dyn.stand_still_s, "stand");
  double length = 0.0;
  for (size_t li = 0; li < legs.size(); ++li) {
    const DriveLeg& leg = legs[li];
    const double yaw0 = leg.path.samples.front().theta + (leg.direction < 0 ? M_PI : 0.0);
    const double yaw_offset = (leg.direction < 0 ? M_PI : 0.0) +
                              2.0 * M_PI * std::round((b.nodes.back().yaw - yaw0) / (2 * M_PI));
    std::vector<double> cuts = {0.0};
    std::vector<double> holds;
    for (const auto& [s, d] : leg.stops) {
      if (s > cuts.back() + 0.05 && s < leg.path.length - 0.05) {
        cuts.push_back(s);
        holds.push_back(d);
      }
    }
    cuts.push_back(leg.path.length);
    b.leg_of.back() = static_cast<int>(li);
    b.s_of.back() = 0.0;
    for (size_t c = 0; c + 1 < cuts.size(); ++c) {
      const int64_t t0 = b.now_ns();
      b.move(leg, static_cast<int>(li), cuts[c], cuts[c + 1], yaw_offset, dyn.limits);
      b.manoeuvres.push_back({leg.kind, t0, b.now_ns()});
      if (c < holds.size()) {
        b.hold(holds[c], "stop");
      }
    }
    b.hold(leg.hold_after_s, li + 1 == legs.size() ? "stand" : "stop");
    length += leg.path.length;
  }
  std::vector<Node>& nodes = b.nodes;
  const size_t n = nodes.size();
  for (size_t k = 1; k + 1 < n; ++k) {
    nodes[k].yaw_acc = (nodes[k + 1].yaw_rate - nodes[k - 1].yaw_rate) / (2.0 * kDt);
  }
  // Suspension: damped spring per axis, semi-implicit Euler.
  const double wn = 2.0 * M_PI * dyn.suspension_frequency_hz;
  const double z = dyn.suspension_damping;
  double p = 0.0, pd = 0.0, r = 0.0, rd = 0.0;
  for (size_t k = 0; k < n; ++k) {
    Node& node = nodes[k];
    const double pt = -dyn.pitch_gain * node.a;
    const double rt = dyn.roll_gain * node.v * node.yaw_rate;
    const double pdd = wn * wn * (pt - p) - 2.0 * z * wn * pd;
    const double rdd = wn * wn * (rt - r) - 2.0 * z * wn * rd;
    node.pitch = p;
    node.pitch_rate = pd;
    node.pitch_acc = pdd;
    node.roll = r;
    node.roll_rate = rd;
    node.roll_acc = rdd;
    pd += pdd * kDt;
    p += pd * kDt;
    rd += rdd * kDt;
    r += rd * kDt;
  }
  // Turns (curvature above 1/200 m while moving) and the legs' revisit ranges.
  for (size_t k = 0; k < n;) {
    if (std::abs(nodes[k].kappa) > 5e-3 && nodes[k].v != 0.0) {
      size_t e = k;
      while (e + 1 < n && std::abs(nodes[e + 1].kappa) > 5e-3) {
        ++e;
      }
      b.manoeuvres.push_back(
          {"turn", static_cast<int64_t>(k) * kNodeNs, static_cast<int64_t>(e) * kNodeNs});
      k = e + 1;
    } else {
      ++k;
    }
  }
  for (size_t li = 0; li < legs.size(); ++li) {
    for (const auto& [s0, s1] : legs[li].revisit_s) {
      b.mark(static_cast<int>(li), s0, s1, "revisit");
    }
  }
  std::stable_sort(b.manoeuvres.begin(), b.manoeuvres.end(),
                   [](const Manoeuvre& a, const Manoeuvre& c) { return a.start_ns < c.start_ns; });
  auto traj = std::make_unique<DriveTrajectory>(std::move(nodes), std::move(b.manoeuvres), length);
  traj->set_wheelbase(dyn.wheelbase_m);
  return traj;
}

}  // namespace avm::sim
