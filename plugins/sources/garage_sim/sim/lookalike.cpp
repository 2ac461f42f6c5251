// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/lookalike.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace avm::sim {
namespace {

constexpr int kClasses = 5;    // painted classes 1..5
constexpr double kTile = 8.0;  // [m] spatial index tile

struct PolygonRef {
  const Polygon* polygon;
  uint8_t cls;
  Eigen::Vector2d lo, hi;  // bounding box
};

// Polygons bucketed by floor tiles, for the windows' queries.
class PolygonIndex {
 public:
  explicit PolygonIndex(const World& world)
      : nx_(std::max(1, static_cast<int>(std::ceil(world.length_m / kTile)))),
        ny_(std::max(1, static_cast<int>(std::ceil(world.width_m / kTile)))),
        tiles_(static_cast<size_t>(nx_) * ny_) {
    for (const Marking& m : world.markings) {
      for (const Polygon& poly : m.polygons) {
        PolygonRef ref{&poly, static_cast<uint8_t>(m.cls), poly.front(), poly.front()};
        for (const Eigen::Vector2d& p : poly) {
          ref.lo = ref.lo.cwiseMin(p);
          ref.hi = ref.hi.cwiseMax(p);
        }
        const int id = static_cast<int>(refs_.size());
        refs_.push_back(ref);
        for_tiles(ref.lo, ref.hi, [&](std::vector<int>& tile) { tile.push_back(id); });
      }
    }
    stamp_.assign(refs_.size(), -1);
  }
  // The polygons whose boxes may meet [lo, hi], each once; `query` distinguishes calls.
  void query(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int query,
             std::vector<const PolygonRef*>* out) {
    out->clear();
    for_tiles(lo, hi, [&](std::vector<int>& tile) {
      for (int id : tile) {
        const PolygonRef& ref = refs_[id];
        if (stamp_[id] != query && ref.hi.x() >= lo.x() && ref.lo.x() <= hi.x() &&
            ref.hi.y() >= lo.y() && ref.lo.y() <= hi.y()) {
          stamp_[id] = query;
          out->push_back(&ref);
        }
      }
    });
  }

 private:
  template <typename F>
  void for_tiles(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, F&& f) {
    const int x0 = std::clamp(static_cast<int>(std::floor(lo.x() / kTile)), 0, nx_ - 1);
    const int x1 = std::clamp(static_cast<int>(std::floor(hi.x() / kTile)), 0, nx_ - 1);
    const int y0 = std::clamp(static_cast<int>(std::floor(lo.y() / kTile)), 0, ny_ - 1);
    const int y1 = std::clamp(static_cast<int>(std::floor(hi.y() / kTile)), 0, ny_ - 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        f(tiles_[static_cast<size_t>(y) * nx_ + x]);
      }
    }
  }
  int nx_, ny_;
  std::vector<std::vector<int>> tiles_;
  std::vector<PolygonRef> refs_;
  std::vector<int> stamp_;
};

// A place's labels on the extended grid (rows along, columns across, `margin` extra cells on
// every side for the translation search), and its core's bit planes.
struct Layout {
  std::vector<uint8_t> labels;   // rows_ext × cols_ext
  std::vector<uint64_t> planes;  // core: (kClasses + 1) planes × rows × words; plane 0 = any
  std::array<int, kClasses + 1> core{}, inner{}, outer{};  // cell counts per class (0 = all)
  // Per-class cell counts of each core row / column (as A), and of each extended row over all
  // extended columns / extended column over all extended rows (as B, bounding any shift).
  std::vector<std::array<int16_t, kClasses + 1>> core_rows, core_cols, ext_rows, ext_cols;
};

struct Grid {
  int rows, cols, margin, words;
  int rows_ext() const { return rows + 2 * margin; }
  int cols_ext() const { return cols + 2 * margin; }
};

// Scanline fill of `poly` (world) into the extended label grid of the window at (centre, yaw).
void fill(const Polygon& poly, uint8_t cls, const Eigen::Vector2d& centre, double c, double s,
          double cell, const Grid& g, std::vector<double>* xs, Polygon* local,
          std::vector<uint8_t>* labels) {
  local->clear();
  for (const Eigen::Vector2d& p : poly) {
    const Eigen::Vector2d d = p - centre;
    // along = +d·dir, across = d·left; rows follow along, columns follow across.
    local->emplace_back(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  }
  const double a0 = -0.5 * g.rows_ext() * cell, b0 = -0.5 * g.cols_ext() * cell;
  double lo = local->front().x(), hi = lo;
  for (const Eigen::Vector2d& p : *local) {
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
  }
  const int r0 = std::max(0, static_cast<int>(std::ceil((lo - a0) / cell - 0.5)));
  const int r1 = std::min(g.rows_ext() - 1, static_cast<int>(std::floor((hi - a0) / cell - 0.5)));
  const size_t n = local->size();
  for (int r = r0; r <= r1; ++r) {
    const double a = a0 + (r + 0.5) * cell;
    xs->clear();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& p = (*local)[i];
      const Eigen::Vector2d& q = (*local)[(i + 1) % n];
      if ((p.x() <= a) != (q.x() <= a)) {
        xs->push_back(p.y() + (a - p.x()) * (q.y() - p.y()) / (q.x() - p.x()));
      }
    }
    std::sort(xs->begin(), xs->end());
    for (size_t k = 0; k + 1 < xs->size(); k += 2) {
      const int c0 = std::max(0, static_cast<int>(std::ceil(((*xs)[k] - b0) / cell - 0.5)));
      const int c1 = std::min(g.cols_ext() - 1,
                              static_cast<int>(std::ceil(((*xs)[k + 1] - b0) / cell - 0.5)) - 1);
      for (int col = c0; col <= c1; ++col) {
        (*labels)[static_cast<size_t>(r) * g.cols_ext() + col] = cls;
      }
    }
  }
}

// Bit planes of the core shifted by (0, dc) columns: bit j of row r is labels(r + m, j + m + dc)
// for the core (dr applied by the caller on rows of the extended grid: rows_ext rows).
void shifted_planes(const Layout& lay, const Grid& g, int dc, bool all_rows,
                    std::vector<uint64_t>* planes) {
  const int rows = all_rows ? g.rows_ext() : g.rows;
  const int row_off = all_rows ? 0 : g.margin;
  planes->assign(static_cast<size_t>(kClasses + 1) * rows * g.words, 0);
  for (int r = 0; r < rows; ++r) {
    const uint8_t* row = &lay.labels[static_cast<size_t>(r + row_off) * g.cols_ext()];
    for (int j = 0; j < g.cols; ++j) {
      const uint8_t v = row[j + g.margin + dc];
      if (v == 0 || v > kClasses) {
        continue;
      }
      const uint64_t bit = 1ULL << (j % 64);
      const size_t w = static_cast<size_t>(r) * g.words + j / 64;
      (*planes)[w] |= bit;
      (*planes)[static_cast<size_t>(v) * rows * g.words + w] |= bit;
    }
  }
}

void profiles(const Grid& g, Layout* lay) {
  lay->core_rows.assign(g.rows, {});
  lay->core_cols.assign(g.cols, {});
  lay->ext_rows.assign(g.rows_ext(), {});
  lay->ext_cols.assign(g.cols_ext(), {});
  for (int r = 0; r < g.rows_ext(); ++r) {
    for (int c = 0; c < g.cols_ext(); ++c) {
      const uint8_t v = lay->labels[static_cast<size_t>(r) * g.cols_ext() + c];
      if (v == 0 || v > kClasses) {
        continue;
      }
      ++lay->ext_rows[r][v];
      ++lay->ext_cols[c][v];
      const int rc = r - g.margin, cc = c - g.margin;
      if (rc >= 0 && rc < g.rows && cc >= 0 && cc < g.cols) {
        ++lay->core_rows[rc][v];
        ++lay->core_cols[cc][v];
      }
    }
  }
}

// Σ over A's core lines (rows or columns) of Σ_c min(a, b at line + shift): a bound on the
// intersection for every translation with that shift along the lines' axis.
int profile_bound(const std::vector<std::array<int16_t, kClasses + 1>>& a,
                  const std::vector<std::array<int16_t, kClasses + 1>>& b, int shift) {
  int sum = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    for (int c = 1; c <= kClasses; ++c) {
      sum += std::min(a[i][c], b[i + shift][c]);
    }
  }
  return sum;
}

void count(const Layout& lay, const Grid& g, int shrink, std::array<int, kClasses + 1>* out) {
  out->fill(0);
  const int m = g.margin - shrink;  // first row/column counted
  for (int r = m; r < g.rows_ext() - m; ++r) {
    for (int c = m; c < g.cols_ext() - m; ++c) {
      const uint8_t v = lay.labels[static_cast<size_t>(r) * g.cols_ext() + c];
      if (v != 0 && v <= kClasses) {
        ++(*out)[v];
        ++(*out)[0];
      }
    }
  }
}

}  // namespace

std::vector<std::string> validate_lookalike_params(const LookalikeParams& p) {
  std::vector<std::string> e;
  auto check = [&](const char* key, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) {
      std::ostringstream os;
      os << key << ": must be in [" << lo << ", " << hi << "], got " << v;
      e.push_back(os.str());
    }
  };
  check("place_step_m", p.place_step_m, 0.5, 100.0);
  check("window_across_m", p.window_across_m, 1.0, 100.0);
  check("window_along_m", p.window_along_m, 1.0, 100.0);
  check("cell_m", p.cell_m, 0.02, 1.0);
  check("min_iou", p.min_iou, 0.0, 1.0);
  check("min_separation_m", p.min_separation_m, 0.0, 1e4);
  check("search_m", p.search_m, 0.0, 2.0);
  check("min_painted_cells", p.min_painted_cells, 1, 1e9);
  return e;
}

LookalikeReport find_lookalikes(const World& world, const LookalikeParams& p) {
  const std::vector<std::string> errors = validate_lookalike_params(p);
  if (!errors.empty()) {
    throw std::invalid_argument("invalid look-alike parameters: " + errors.front());
  }
  LookalikeReport report;
  for (const Aisle& aisle : world.aisles) {
    if (aisle.connector && !p.include_connectors) {
      continue;
    }
    const Eigen::Vector2d d = aisle.end - aisle.start;
    const double length = d.norm();
    for (double s = 0.5 * p.place_step_m; s <= length; s += p.place_step_m) {
      LookalikePlace place;
      place.centre = aisle.start + s / length * d;
      place.yaw = std::atan2(d.y(), d.x());
      place.aisle = aisle.id;
      report.places.push_back(place);
    }
  }
  Grid g;
  g.rows = static_cast<int>(std::lround(p.window_along_m / p.cell_m));
  g.cols = static_cast<int>(std::lround(p.window_across_m / p.cell_m));
  g.margin = static_cast<int>(std::lround(p.search_m / p.cell_m));
  g.words = (g.cols + 63) / 64;
  PolygonIndex index(world);
  std::vector<Layout> layouts(report.places.size());
  std::vector<const PolygonRef*> candidates;
  std::vector<double> xs;
  Polygon local;
  const double radius = 0.5 * std::hypot(g.rows_ext(), g.cols_ext()) * p.cell_m;
  for (size_t i = 0; i < report.places.size(); ++i) {
    LookalikePlace& place = report.places[i];
    Layout& lay = layouts[i];
    lay.labels.assign(static_cast<size_t>(g.rows_ext()) * g.cols_ext(), 0);
    const Eigen::Vector2d half = Eigen::Vector2d::Constant(radius);
    index.query(place.centre - half, place.centre + half, static_cast<int>(i), &candidates);
    const double c = std::cos(place.yaw), s = std::sin(place.yaw);
    for (const PolygonRef* ref : candidates) {
      fill(*ref->polygon, ref->cls, place.centre, c, s, p.cell_m, g, &xs, &local, &lay.labels);
    }
    count(lay, g, 0, &lay.core);
    count(lay, g, -g.margin, &lay.inner);
    count(lay, g, g.margin, &lay.outer);
    place.painted_cells = lay.core[0];
    if (place.painted_cells >= p.min_painted_cells) {
      ++report.described_places;
      shifted_planes(lay, g, 0, false, &lay.planes);
      profiles(g, &lay);
    } else {
      ++report.bare_places;
    }
  }

  std::vector<std::vector<uint64_t>> b_shifts(2 * g.margin + 1);
  std::vector<int> row_bound(2 * g.margin + 1), col_bound(2 * g.margin + 1);
  // Shifts nearest to no translation first: 0, -1, +1, -2, ... (as indices m + shift).
  std::vector<int> order;
  for (int k = 0; k <= g.margin; ++k) {
    order.push_back(g.margin - k);
    if (k > 0) {
      order.push_back(g.margin + k);
    }
  }
  std::vector<bool> has_lookalike(report.places.size(), false);
  const size_t plane_a = static_cast<size_t>(g.rows) * g.words;
  const size_t plane_b = static_cast<size_t>(g.rows_ext()) * g.words;
  for (size_t b = 0; b < report.places.size(); ++b) {
    const Layout& lb = layouts[b];
    if (report.places[b].painted_cells < p.min_painted_cells) {
      continue;
    }
    bool shifts_ready = false;
    for (size_t a = 0; a < b; ++a) {
      const Layout& la = layouts[a];
      if (report.places[a].painted_cells < p.min_painted_cells ||
          (report.places[a].centre - report.places[b].centre).norm() <= p.min_separation_m) {
        continue;
      }
      // IoU ≤ Σ_c min(a_c, b_c) / max(|A|, |B|), with B's counts bounded over the shifts.
      int inter_bound = 0;
      for (int cl = 1; cl <= kClasses; ++cl) {
        inter_bound += std::min(la.core[cl], lb.outer[cl]);
      }
      if (inter_bound < p.min_iou * std::max(la.core[0], lb.inner[0])) {
        continue;
      }
      const double need = p.min_iou * std::max(la.core[0], lb.inner[0]);
      bool any = false;
      for (int k = 0; k <= 2 * g.margin; ++k) {
        row_bound[k] = profile_bound(la.core_rows, lb.ext_rows, k);
        col_bound[k] = profile_bound(la.core_cols, lb.ext_cols, k);
      }
      for (int dr = 0; dr <= 2 * g.margin; ++dr) {
        for (int dc = 0; dc <= 2 * g.margin; ++dc) {
          any = any || std::min(row_bound[dr], col_bound[dc]) >= need;
        }
      }
      if (!any) {
        continue;
      }
      if (!shifts_ready) {
        for (int dc = -g.margin; dc <= g.margin; ++dc) {
          shifted_planes(lb, g, dc, true, &b_shifts[dc + g.margin]);
        }
        shifts_ready = true;
      }
      int active[kClasses + 1];
      int n_active = 0;
      active[n_active++] = 0;  // plane 0 (any paint) gives the union
      for (int cl = 1; cl <= kClasses; ++cl) {
        if (la.core[cl] > 0 && lb.outer[cl] > 0) {
          active[n_active++] = cl;
        }
      }
      const size_t words_b = static_cast<size_t>(g.rows) * g.words;
      double best = 0.0;
      for (size_t ic = 0; ic < order.size() && best < p.min_iou; ++ic) {
        const int dc = order[ic];
        for (size_t ir = 0; ir < order.size() && best < p.min_iou; ++ir) {
          const int dr = order[ir];
          if (std::min(row_bound[dr], col_bound[dc]) < need) {
            continue;
          }
          int64_t inter = 0, uni = 0;
          for (int k = 0; k < n_active; ++k) {
            const uint64_t* pa = &la.planes[active[k] * plane_a];
            const uint64_t* pb =
                &b_shifts[dc][active[k] * plane_b + static_cast<size_t>(dr) * g.words];
            int64_t sum = 0;
            if (k == 0) {
              for (size_t w = 0; w < words_b; ++w) {
                sum += __builtin_popcountll(pa[w] | pb[w]);
              }
              uni = sum;
            } else {
              for (size_t w = 0; w < words_b; ++w) {
                sum += __builtin_popcountll(pa[w] & pb[w]);
              }
              inter += sum;
            }
          }
          best =
              std::max(best, uni > 0 ? static_cast<double>(inter) / static_cast<double>(uni) : 0.0);
        }
      }
      if (best >= p.min_iou) {
        report.pairs.push_back({static_cast<int>(a), static_cast<int>(b), best});
        has_lookalike[a] = has_lookalike[b] = true;
        if (report.places[a].aisle != report.places[b].aisle) {
          ++report.cross_aisle_pairs;
        }
      }
    }
  }
  std::sort(report.pairs.begin(), report.pairs.end(),
            [](const LookalikePair& x, const LookalikePair& y) {
              return x.a != y.a ? x.a < y.a : x.b < y.b;
            });
  report.places_with_lookalike =
      static_cast<int>(std::count(has_lookalike.begin(), has_lookalike.end(), true));
  report.fraction_with_lookalike =
      report.described_places > 0
          ? static_cast<double>(report.places_with_lookalike) / report.described_places
          : 0.0;
  return report;
}

}  // namespace avm::sim
