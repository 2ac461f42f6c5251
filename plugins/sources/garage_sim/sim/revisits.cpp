// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/revisits.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>

namespace avm::sim {
namespace {

using Quad = std::array<Eigen::Vector2d, 4>;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double polygon_area(const Eigen::Vector2d* p, int n) {
  double a = 0.0;
  for (int i = 0; i < n; ++i) {
    a += cross(p[i], p[(i + 1) % n]);
  }
  return 0.5 * a;
}

}  // namespace

std::array<Eigen::Vector2d, 4> footprint_in_base(const BevFootprint& bev) {
  const double m = bev.metres_per_pixel;
  const double u0 = -0.5, u1 = bev.width_px - 0.5, v0 = -0.5, v1 = bev.height_px - 0.5;
  auto to_base = [&](double u, double v) {
    return Eigen::Vector2d((bev.base_link_px.y() - v) * m, (bev.base_link_px.x() - u) * m);
  };
  // Rear-left, rear-right, front-right, front-left: counter-clockwise in base_link.
  return {to_base(u0, v1), to_base(u1, v1), to_base(u1, v0), to_base(u0, v0)};
}

double convex_overlap_area(const Quad& a, const Quad& b) {
  // Sutherland–Hodgman: clip a by each edge of b; at most 8 vertices.
  Eigen::Vector2d buf[2][12];
  int n = 4;
  for (int i = 0; i < 4; ++i) {
    buf[0][i] = a[i];
  }
  int cur = 0;
  for (int e = 0; e < 4 && n > 0; ++e) {
    const Eigen::Vector2d& p = b[e];
    const Eigen::Vector2d d = b[(e + 1) % 4] - p;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& s = buf[cur][i];
      const Eigen::Vector2d& t = buf[cur][(i + 1) % n];
      const double cs = cross(d, s - p), ct = cross(d, t - p);
      if (cs >= 0.0) {
        buf[1 - cur][m++] = s;
      }
      if ((cs >= 0.0) != (ct >= 0.0)) {
        buf[1 - cur][m++] = s + (t - s) * (cs / (cs - ct));
      }
    }
    n = m;
    cur = 1 - cur;
  }
  return n >= 3 ? std::abs(polygon_area(buf[cur], n)) : 0.0;
}

std::vector<double> path_at_stamps(const Trajectory& traj, const std::vector<int64_t>& stamps) {
  const int64_t step = 10000000;  // 10 ms
  std::vector<double> out(stamps.size());
  double dist = 0.0;
  int64_t t = traj.start_ns();
  double v_prev = std::abs(traj.state_at(t).speed);
  for (size_t i = 0; i < stamps.size(); ++i) {
    const int64_t target = std::clamp(stamps[i], traj.start_ns(), traj.end_ns());
    if (target < t) {
      throw std::invalid_argument("path_at_stamps: stamps must be non-decreasing");
    }
    while (t < target) {
      const int64_t t1 = std::min(target, t + step);
      const double v = std::abs(traj.state_at(t1).speed);
      dist += 0.5 * (v_prev + v) * static_cast<double>(t1 - t) * 1e-9;
      v_prev = v;
      t = t1;
    }
    out[i] = dist;
  }
  return out;
}

std::vector<RevisitPair> find_revisits(const Trajectory& traj, const std::vector<int64_t>& stamps,
                                       const BevFootprint& bev, const RevisitParams& p) {
  const Quad fp = footprint_in_base(bev);
  const double area = std::abs(polygon_area(fp.data(), 4));
  double radius = 0.0;
  Eigen::Vector2d centre_base = Eigen::Vector2d::Zero();
  for (const auto& c : fp) {
    centre_base += 0.25 * c;
  }
  for (const auto& c : fp) {
    radius = std::max(radius, (c - centre_base).norm());
  }
  const std::vector<double> path = path_at_stamps(traj, stamps);
  const size_t n = stamps.size();
  std::vector<Quad> quads(n);
  std::vector<Eigen::Vector2d> centres(n);
  const double cell = radius;
  std::unordered_map<int64_t, std::vector<int>> grid;
  auto key = [](int64_t ix, int64_t iy) { return ix * 1000003LL + iy; };
  for (size_t i = 0; i < n; ++i) {
    const VehicleState s = traj.state_at(stamps[i]);
    const Eigen::Rotation2Dd R(s.yaw);
    const Eigen::Vector2d t(s.x, s.y);
    for (int k = 0; k < 4; ++k) {
      quads[i][k] = R * fp[k] + t;
    }
    centres[i] = R * centre_base + t;
    grid[key(static_cast<int64_t>(std::floor(centres[i].x() / cell)),
             static_cast<int64_t>(std::floor(centres[i].y() / cell)))]
        .push_back(static_cast<int>(i));
  }
  std::vector<RevisitPair> out;
  const int64_t min_dt = static_cast<int64_t>(std::llround(p.min_dt_s * 1e9));
  for (size_t b = 0; b < n; ++b) {
    const int64_t cx = static_cast<int64_t>(std::floor(centres[b].x() / cell));
    const int64_t cy = static_cast<int64_t>(std::floor(centres[b].y() / cell));
    RevisitPair best;
    best.overlap = -1.0;
    for (int64_t ix = cx - 2; ix <= cx + 2; ++ix) {
      for (int64_t iy = cy - 2; iy <= cy + 2; ++iy) {
        const auto it = grid.find(key(ix, iy));
        if (it == grid.end()) {
          continue;
        }
        for (int a : it->second) {
          if (stamps[b] - stamps[a] < min_dt || path[b] - path[a] < p.min_path_m ||
              (centres[a] - centres[b]).norm() >= 2.0 * radius) {
            continue;
          }
          const double ov = convex_overlap_area(quads[a], quads[b]) / area;
          if (ov >= p.min_overlap && ov > best.overlap) {
            best = {stamps[a], stamps[b], ov, path[b] - path[a]};
          }
        }
      }
    }
    if (best.overlap >= 0.0) {
      out.push_back(best);
    }
  }
  return out;
}

int count_revisit_events(const std::vector<RevisitPair>& pairs, double gap_s) {
  int events = 0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    if (i == 0 ||
        static_cast<double>(pairs[i].stamp_b_ns - pairs[i - 1].stamp_b_ns) * 1e-9 > gap_s) {
      ++events;
    }
  }
  return events;
}

std::string revisits_csv(const std::vector<RevisitPair>& pairs) {
  std::string out = "stamp_a_ns,stamp_b_ns,overlap,path_m,dt_s\n";
  char line[128];
  for (const RevisitPair& r : pairs) {
    std::snprintf(line, sizeof line, "%" PRId64 ",%" PRId64 ",%.4f,%.3f,%.3f\n", r.stamp_a_ns,
                  r.stamp_b_ns, r.overlap, r.path_m,
                  static_cast<double>(r.stamp_b_ns - r.stamp_a_ns) * 1e-9);
    out += line;
  }
  return out;
}

void write_revisits_csv(const std::string& path, const std::vector<RevisitPair>& pairs) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    throw std::runtime_error(path + ": cannot write the revisit list");
  }
  const std::string text = revisits_csv(pairs);
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !written) {
    throw std::runtime_error(path + ": cannot write the revisit list");
  }
}

}  // namespace avm::sim
