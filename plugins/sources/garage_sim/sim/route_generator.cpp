// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The default route over the road graph (generate_route, declared in route_planner.h), as a
// search over attempts on the directed graph of route_graph.h. Lengths are those of the
// smoothed path, so the planned length is what the trajectory drives; times are lower bounds
// from the segments' cruise speeds.
//
// One attempt (CounterRng (seed, kRoute), lane = attempt): a random start edge; per revisit a
// random exploration of 0–2 edges (preferring edges not yet driven and connector aisles), then
// the shortest loop onto an edge driven before whose two passes over the revisit's entry point
// are ≥ revisit_detour_m of path and ≥ RevisitParams::min_dt_s + kRevisitMarginS of time
// apart (exploring on, one edge at a time, while there is none); then a random tail, and at each of
// its nodes the reverse park (on the edge just driven or reached by the shortest way) whose total
// length comes closest to target_length_m. Its cost: the relative length error, plus penalties for
// each revisit short (planned loops or estimated revisit events, revisit_events()), a missing
// bare-floor stretch, fewer than 4 turns, a cramped or missing park. Of kAttempts attempts the
// quickest with no penalty and a length in [1 − kAcceptBelow, 1 + kAcceptAbove]·target is taken,
// else the cheapest (so a route is never shorter than its revisits need).
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "plugins/sources/garage_sim/sim/revisits.h"
#include "plugins/sources/garage_sim/sim/rng.h"
#include "plugins/sources/garage_sim/sim/route_graph.h"
#include "plugins/sources/garage_sim/sim/route_planner.h"

namespace avm::sim {
namespace {

constexpr int kAttempts = 64;
// Acceptable: every feature and a length within [1 − kAcceptBelow, 1 + kAcceptAbove]·target
// (a little short rather than long, for the demo's duration).
constexpr double kAcceptBelow = 0.04;
constexpr double kAcceptAbove = 0.0;
constexpr int kMaxLoopSearchEdges = 50;      // edges explored at most while no loop is long enough
constexpr double kRevisitMarginS = 3.0;      // [s] beyond RevisitParams::min_dt_s
constexpr double kMissingRevisitCost = 5.0;  // per revisit short: revisits come before length
constexpr double kFootprintReachM = 30.0;    // [m] edges shorter than this join revisit runs
constexpr double kBareStretchM = 40.0;       // [m] wanted run of connector edges (if the graph has)
constexpr double kInf = std::numeric_limits<double>::infinity();

// One attempt's route so far: directed edges with the smoothed path length and a lower bound
// of the time at each edge's start.
struct RouteState {
  std::vector<int> edges;
  std::vector<double> start_s, start_t;
  std::vector<int> last_pass;      // per undirected edge: route index of its last traversal, −1
  std::vector<int> revisit_edges;  // route indices of the revisits' target edges
  double length = 0.0;             // [m] to the end node of the last edge
  double time = 0.0;               // [s] lower bound, same place
};

struct Attempt {
  RouteState route;
  int park_edge = -1;  // route index of the park's edge (the last), −1: no park
  ParkOption park;
  double length = 0.0;  // [m] estimated total, reverse leg included
  double time_s = 0.0;  // [s] lower bound of the forward driving time (cruise speeds)
  double cost = kInf;
};

class Planner {
 public:
  Planner(const World& world, const DriveParams& p, uint64_t seed)
      : world_(world), p_(p), g_(make_route_graph(world, p)), rng_(seed, RngStream::kRoute) {
    min_revisit_s_ = RevisitParams{}.min_dt_s + kRevisitMarginS;
    for (size_t e = 0; e < g_.size(); ++e) {
      if (g_.connector[e]) {
        bare_wanted_m_ = std::max(bare_wanted_m_, std::min(kBareStretchM, g_.len[e]));
      }
    }
  }

  double turn(int e, int f) const { return g_.turn(e, f); }
  double cut(int e, int f) const { return g_.cut(e, f); }
  const std::vector<std::pair<int, double>>& next(int e) const { return g_.next[e]; }
  bool stuck(int e) const { return g_.next[e].empty(); }
  double cruise(size_t i) const {
    return rng_.uniform(p_.cruise_speed_min_mps, p_.cruise_speed_max_mps, i, 7);
  }

  // Path length where r's last edge begins, its corner already cut [m].
  double last_start(const RouteState& r) const {
    const size_t n = r.edges.size();
    return r.start_s.back() - (n >= 2 ? cut(r.edges[n - 2], r.edges[n - 1]) : 0.0);
  }

  void push(RouteState& r, int e) const {
    const double ds = g_.len[e] - (r.edges.empty() ? 0.0 : cut(r.edges.back(), e));
    r.start_s.push_back(r.length);
    r.start_t.push_back(r.time);
    r.last_pass[e / 2] = static_cast<int>(r.edges.size());
    r.length += ds;
    r.time += ds / cruise(r.edges.size());
    r.edges.push_back(e);
  }

  // Shortest smoothed paths from the end of r's last edge; dist includes the target edge.
  void dijkstra(const RouteState& r, std::vector<double>& dist, std::vector<int>& parent) const {
    dist.assign(g_.size(), kInf);
    parent.assign(g_.size(), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
    const int last = r.edges.back();
    for (const auto& [f, c] : next(last)) {
      dist[f] = g_.len[f] - c;
      q.push({dist[f], f});
    }
    while (!q.empty()) {
      const auto [d, e] = q.top();
      q.pop();
      if (d > dist[e]) {
        continue;
      }
      for (const auto& [f, c] : next(e)) {
        const double df = d + g_.len[f] - c;
        if (df < dist[f]) {
          dist[f] = df;
          parent[f] = e;
          q.push({df, f});
        }
      }
    }
  }
  void follow(RouteState& r, const std::vector<int>& parent, int target) const {
    std::vector<int> chain;
    for (int e = target; e >= 0; e = parent[e]) {
      chain.push_back(e);
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      push(r, *it);
    }
  }

  // One random step, preferring edges not yet driven and connector aisles; false if stuck.
  bool explore(RouteState& r, uint64_t lane) const {
    const std::vector<std::pair<int, double>>& cand = next(r.edges.back());
    std::vector<double> w(cand.size());
    double total = 0.0;
    for (size_t i = 0; i < cand.size(); ++i) {
      const int f = cand[i].first;
      w[i] = (r.last_pass[f / 2] < 0 ? 4.0 : 1.0) * (g_.connector[f] ? 2.0 : 1.0) *
             (stuck(f) ? 0.0 : 1.0);
      total += w[i];
    }
    if (total <= 0.0) {
      return false;
    }
    double x = rng_.uniform(r.edges.size(), 1, lane) * total;
    size_t pick = 0;
    while (pick + 1 < cand.size() && (x -= w[pick]) > 0.0) {
      ++pick;
    }
    push(r, cand[pick].first);
    return true;
  }

  // Drives the shortest loop back onto an earlier edge whose passes over the revisit's entry
  // point are ≥ revisit_detour_m and ≥ min_revisit_s_ apart; false if there is none.
  bool close_loop(RouteState& r) const {
    std::vector<double> dist;
    std::vector<int> parent;
    dijkstra(r, dist, parent);
    int best = -1;
    double best_detour = kInf;
    for (size_t f = 0; f < dist.size(); ++f) {
      const int k = r.last_pass[f / 2];
      if (k < 0 || !std::isfinite(dist[f])) {
        continue;
      }
      const int e = r.edges[k];
      const double to_entry = dist[f] - g_.len[f];
      // The earlier pass over f's start: e's start if e == f, e's end if driven the other way.
      const double ek = g_.len[e] - (k > 0 ? cut(r.edges[k - 1], e) : 0.0);
      const bool same = e == static_cast<int>(f);
      const double pass_s = r.start_s[k] + (same ? 0.0 : ek);
      const double pass_t = r.start_t[k] + (same ? 0.0 : ek / cruise(k));
      const double detour = r.length + to_entry - pass_s;
      const double detour_t = r.time + to_entry / p_.cruise_speed_max_mps - pass_t;
      if (detour >= p_.revisit_detour_m && detour_t >= min_revisit_s_ && detour < best_detour) {
        best = static_cast<int>(f);
        best_detour = detour;
      }
    }
    if (best < 0) {
      return false;
    }
    follow(r, parent, best);
    r.revisit_edges.push_back(static_cast<int>(r.edges.size()) - 1);
    return true;
  }

  // Revisit events the route will show (revisits.h), estimated on the graph: runs of nodes
  // passed again ≥ min_revisit_s_ after an earlier pass; two such nodes belong to one run when
  // the edge between them was driven before or is shorter than a BEV footprint's reach.
  int revisit_events(const Attempt& a) const {
    const std::vector<int>& e = a.route.edges;
    const size_t nodes = a.park_edge >= 0 ? e.size() : e.size() + 1;
    std::vector<int> node(nodes);
    std::vector<double> t(nodes);
    for (size_t j = 0; j < nodes; ++j) {
      node[j] = j == 0 ? g_.from[e[0]] : g_.to[e[j - 1]];
      t[j] = j < e.size() ? a.route.start_t[j] : a.route.time;
    }
    int events = 0;
    bool previous = false;
    for (size_t j = 0; j < nodes; ++j) {
      bool again = false;
      for (size_t k = 0; k < j && !again; ++k) {
        again = node[k] == node[j] && t[j] - t[k] >= min_revisit_s_;
      }
      bool joined = false;
      if (again && previous) {
        const int f = e[j - 1];
        joined = g_.len[f] < kFootprintReachM;
        for (size_t k = 0; k + 1 < j && !joined; ++k) {
          joined = e[k] / 2 == f / 2;
        }
      }
      events += again && !joined ? 1 : 0;
      previous = again;
    }
    return events;
  }

  double cost_of(const Attempt& a) const {
    const std::vector<int>& e = a.route.edges;
    double bare = 0.0, run = 0.0;
    int turns = 0;
    for (size_t i = 0; i < e.size(); ++i) {
      run = g_.connector[e[i]] ? run + g_.len[e[i]] : 0.0;
      bare = std::max(bare, run);
      turns += i > 0 && std::abs(turn(e[i - 1], e[i])) > 0.1 ? 1 : 0;
    }
    const int missing = std::max(p_.revisits - static_cast<int>(a.route.revisit_edges.size()),
                                 p_.revisits - revisit_events(a));
    return std::abs(a.length - p_.target_length_m) / p_.target_length_m +
           kMissingRevisitCost * std::max(0, missing) + (bare + 1e-6 < bare_wanted_m_ ? 0.3 : 0.0) +
           (turns < 4 ? 0.3 : 0.0) + a.park.penalty_m / p_.target_length_m +
           (p_.reverse_park && a.park_edge < 0 ? 1.0 : 0.0);
  }

  // The best way to end from r: the park (on r's last edge or reached by the shortest way)
  // or, without reverse_park, just here. Replaces `best` where it scores better.
  void try_endings(const RouteState& r, Attempt& best) const {
    Attempt a;
    a.route = r;
    a.length = r.length;
    a.time_s = r.time;
    if (!p_.reverse_park) {
      a.cost = cost_of(a);
      if (a.cost < best.cost) {
        best = std::move(a);
      }
      return;
    }
    std::vector<double> dist;
    std::vector<int> parent;
    dijkstra(r, dist, parent);
    const int last = r.edges.back();
    double best_err = kInf;
    int best_edge = -1;
    ParkOption best_park;
    for (size_t e = 0; e < g_.size(); ++e) {
      // Length to the end edge's start (its corner already cut) or, for r's last edge, to its.
      double to_start;
      if (static_cast<int>(e) == last) {
        to_start = last_start(r);
      } else if (std::isfinite(dist[e])) {
        to_start = r.length + dist[e] - g_.len[e];
      } else {
        continue;
      }
      for (const ParkOption& o : g_.parks[e]) {
        const double err =
            std::abs(to_start + o.along + o.reverse_m - p_.target_length_m) + o.penalty_m;
        if (err < best_err) {
          best_err = err;
          best_edge = static_cast<int>(e);
          best_park = o;
        }
      }
    }
    if (best_edge >= 0) {
      if (best_edge != last) {
        follow(a.route, parent, best_edge);
      }
      a.park_edge = static_cast<int>(a.route.edges.size()) - 1;
      a.park = best_park;
      a.length = last_start(a.route) + best_park.along + best_park.reverse_m;
      a.time_s = a.route.start_t.back() + best_park.along / cruise(a.route.edges.size() - 1);
    }
    a.cost = cost_of(a);
    if (a.cost < best.cost) {
      best = std::move(a);
    }
  }

  Attempt attempt(uint64_t lane, const std::vector<int>& starts) const {
    RouteState r;
    r.last_pass.assign(g_.size() / 2, -1);
    const auto n = static_cast<double>(starts.size());
    push(r, starts[static_cast<size_t>(rng_.uniform(0, 0, lane) * n) % starts.size()]);
    for (int k = 0; k < p_.revisits; ++k) {
      const int steps = static_cast<int>(rng_.uniform(k, 2, lane) * 3.0);
      bool way_on = true;
      for (int s = 0; s < steps && way_on; ++s) {
        way_on = explore(r, lane);
      }
      // Where every loop back is still too short, explore on until one is long enough.
      for (int s = 0; s < kMaxLoopSearchEdges && way_on && !close_loop(r); ++s) {
        way_on = explore(r, lane);
      }
    }
    Attempt best;
    for (int step = 0; step < 200; ++step) {
      try_endings(r, best);
      if (r.length > p_.target_length_m || !explore(r, lane)) {
        break;
      }
    }
    return best;
  }

  RouteSpec run() const {
    if (g_.len.empty()) {
      throw std::runtime_error("route: the world has no roads");
    }
    // Start on a random directed edge with a way on.
    std::vector<int> starts;
    for (size_t e = 0; e < g_.size(); ++e) {
      if (!stuck(static_cast<int>(e))) {
        starts.push_back(static_cast<int>(e));
      }
    }
    if (starts.empty()) {
      throw std::runtime_error("route: the road graph has no drivable edge pair");
    }
    // The quickest acceptable attempt, else the one of least cost.
    Attempt best, quickest;
    for (int lane = 0; lane < kAttempts; ++lane) {
      Attempt a = attempt(static_cast<uint64_t>(lane), starts);
      const double error = (a.length - p_.target_length_m) / p_.target_length_m;
      const bool accept =
          a.cost - std::abs(error) < 1e-3 && error >= -kAcceptBelow && error <= kAcceptAbove;
      if (accept && (quickest.route.edges.empty() || a.time_s < quickest.time_s)) {
        quickest = a;
      }
      if (a.cost < best.cost) {
        best = std::move(a);
      }
    }
    if (!quickest.route.edges.empty()) {
      best = std::move(quickest);
    }
    if (best.route.edges.empty()) {
      throw std::runtime_error("route: the road graph has no way on");
    }
    return to_spec(best);
  }

 private:
  RouteSpec to_spec(const Attempt& a) const {
    const std::vector<int>& route = a.route.edges;
    RouteSpec spec;
    spec.stand_still_s = p_.stand_still_s;
    spec.park_slot = a.park_edge >= 0 ? a.park.slot : -1;
    spec.waypoints.push_back(world_.roads.nodes[g_.from[route.front()]]);
    for (size_t i = 0; i < route.size(); ++i) {
      spec.waypoints.push_back(world_.roads.nodes[g_.to[route[i]]]);
      spec.cruise_mps.push_back(cruise(i));
    }
    for (int k : a.route.revisit_edges) {
      spec.revisits.emplace_back(k, k + 1);
    }
    // Stops at intersections where the route turns (not into the first edge).
    std::vector<int> corners;
    for (size_t i = 1; i < route.size(); ++i) {
      if (std::abs(turn(route[i - 1], route[i])) > 0.1) {
        corners.push_back(static_cast<int>(i));
      }
    }
    for (int k = 0; k < p_.stops && !corners.empty(); ++k) {
      const size_t lo = corners.size() * k / p_.stops, hi = corners.size() * (k + 1) / p_.stops;
      if (hi > lo) {
        const size_t pick =
            lo + static_cast<size_t>(rng_.uniform(k, 3) * static_cast<double>(hi - lo));
        spec.stops.emplace_back(corners[std::min(pick, hi - 1)], p_.stop_duration_s);
      }
    }
    return spec;
  }

  const World& world_;
  const DriveParams& p_;
  RouteGraph g_;
  CounterRng rng_;
  double min_revisit_s_ = 60.0;  // [s] least time between the two passes of a revisit
  double bare_wanted_m_ = 0.0;   // [m] wanted run of connector edges
};

}  // namespace

RouteSpec generate_route(const World& world, const DriveParams& params, uint64_t seed) {
  return Planner(world, params, seed).run();
}

}  // namespace avm::sim
