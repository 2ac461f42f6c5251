// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/route_graph.h"

#include <Eigen/Core>
#include <cstdint>
#include <map>

#include "plugins/sources/garage_sim/sim/path_geometry.h"

namespace avm::sim {
namespace {

bool on_connector(const World& world, const Eigen::Vector2d& p, const Eigen::Vector2d& dir) {
  for (const Aisle& a : world.aisles) {
    const Eigen::Vector2d ad = a.end - a.start;
    const double l = ad.norm();
    if (!a.connector || l < 1e-6) {
      continue;
    }
    const Eigen::Vector2d u = ad / l;
    const double along = (p - a.start).dot(u);
    const double across = std::abs(u.x() * (p - a.start).y() - u.y() * (p - a.start).x());
    if (along >= 0.0 && along <= l && across <= 0.5 * a.width && std::abs(u.dot(dir)) > 0.9) {
      return true;
    }
  }
  return false;
}

Eigen::Vector2d slot_centre(const Slot& s) {
  return 0.25 * (s.corners[0] + s.corners[1] + s.corners[2] + s.corners[3]);
}

double heading_of(const Eigen::Vector2d& d) { return std::atan2(d.y(), d.x()); }

// corner_shape for one radius, memoized (turns equal to 1e-9 rad share a shape): the graph's
// turns and a slot row's reverse turns repeat, and each shape is an integration.
class CornerMemo {
 public:
  CornerMemo(double radius_m, double clothoid_length_m)
      : radius_m_(radius_m), clothoid_length_m_(clothoid_length_m) {}
  const CornerShape& operator()(double turn) {
    const auto [it, added] = shapes_.emplace(std::llround(turn * 1e9), CornerShape{});
    if (added) {
      it->second = corner_shape(turn, radius_m_, clothoid_length_m_);
    }
    return it->second;
  }
  double cut(double turn) {
    if (std::abs(turn) < 1e-6) {
      return 0.0;
    }
    const CornerShape& c = (*this)(turn);
    return 2.0 * c.tangent_length - c.length();
  }

 private:
  double radius_m_, clothoid_length_m_;
  std::map<int64_t, CornerShape> shapes_;
};

void add_turns(RouteGraph& g, const std::vector<std::vector<int>>& out, const DriveParams& p) {
  CornerMemo corner(p.turn_radius_m, p.clothoid_length_m);
  g.right_tangent_m = corner(M_PI / 2).tangent_length;
  g.next.resize(g.size());
  for (size_t e = 0; e < g.size(); ++e) {
    for (int f : out[g.to[e]]) {
      const double t = g.turn(static_cast<int>(e), f);
      if ((static_cast<int>(e) ^ 1) == f) {
        continue;
      }
      if (std::abs(t) < 1e-6) {
        g.next[e].emplace_back(f, 0.0);
        continue;
      }
      const double need = corner(t).tangent_length + g.right_tangent_m;
      if (std::abs(t) < 2.6 && g.len[e] >= need && g.len[f] >= need) {
        g.next[e].emplace_back(f, corner.cut(t));
      }
    }
  }
}

void add_parks(RouteGraph& g, const World& world, const DriveParams& p) {
  std::vector<double> penalty(world.slots.size(), 0.0);
  for (size_t s = 0; s < world.slots.size(); ++s) {
    for (const Slot& o : world.slots) {
      if (o.occupied && (slot_centre(o) - slot_centre(world.slots[s])).norm() < 3.5) {
        penalty[s] += 20.0;
      }
    }
  }
  CornerMemo corner(p.min_turn_radius_m, p.clothoid_length_m);
  const auto tangent_of = [&corner](double turn) { return corner(turn).tangent_length; };
  g.parks.resize(g.size());
  for (size_t e = 0; e < g.size(); ++e) {
    const Eigen::Vector2d a = world.roads.nodes[g.from[e]], b = world.roads.nodes[g.to[e]];
    const Eigen::Vector2d d = (b - a).normalized();
    for (size_t s = 0; s < world.slots.size(); ++s) {
      const Slot& slot = world.slots[s];
      const Eigen::Vector2d entry = 0.5 * (slot.corners[0] + slot.corners[1]);
      const double u = (entry - a).dot(d);
      // A cheap necessary condition of the checks below (entry within 6 m of the vertex, which
      // lies on the edge), before the costlier plan_reverse_park.
      if (slot.occupied || u < -6.0 || u > g.len[e] + 6.0 || (a + u * d - entry).norm() > 6.0) {
        continue;
      }
      const ReversePark rp = plan_reverse_park(slot, a, b, p, tangent_of);
      if (!rp.ok || rp.along > g.len[e] - 0.5 || (rp.vertex - a).dot(d) < g.right_tangent_m + 1.0 ||
          (rp.vertex - a).norm() > g.len[e] || (entry - rp.vertex).norm() > 6.0) {
        continue;
      }
      ParkOption o;
      o.slot = static_cast<int>(s);
      o.along = rp.along;
      const Eigen::Vector2d d1 = rp.vertex - rp.stop, d2 = rp.park - rp.vertex;
      o.reverse_m = d1.norm() + d2.norm() -
                    corner.cut(std::remainder(heading_of(d2) - heading_of(d1), 2 * M_PI));
      o.penalty_m = penalty[s];
      g.parks[e].push_back(o);
    }
  }
}

}  // namespace

double RouteGraph::cut(int e, int f) const {
  for (const auto& [g, c] : next[e]) {
    if (g == f) {
      return c;
    }
  }
  return 0.0;
}

double corner_cut(double turn, double radius_m, double clothoid_length_m) {
  if (std::abs(turn) < 1e-6) {
    return 0.0;
  }
  const CornerShape c = corner_shape(turn, radius_m, clothoid_length_m);
  return 2.0 * c.tangent_length - c.length();
}

RouteGraph make_route_graph(const World& world, const DriveParams& params) {
  RouteGraph g;
  std::vector<std::vector<int>> out(world.roads.nodes.size());
  for (const auto& [a, b] : world.roads.edges) {
    const Eigen::Vector2d pa = world.roads.nodes.at(a), pb = world.roads.nodes.at(b);
    const Eigen::Vector2d d = pb - pa;
    const bool conn = on_connector(world, 0.5 * (pa + pb), d.normalized());
    for (int k = 0; k < 2; ++k) {
      const int f = k == 0 ? a : b, t = k == 0 ? b : a;
      out[f].push_back(static_cast<int>(g.from.size()));
      g.from.push_back(f);
      g.to.push_back(t);
      g.len.push_back(d.norm());
      g.heading.push_back(heading_of(k == 0 ? d : Eigen::Vector2d(-d)));
      g.connector.push_back(conn);
    }
  }
  add_turns(g, out, params);
  if (params.reverse_park) {
    add_parks(g, world, params);
  } else {
    g.parks.resize(g.size());
  }
  return g;
}

}  // namespace avm::sim
