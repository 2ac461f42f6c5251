// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/aisle_markings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "plugins/sources/garage_sim/sim/text_glyphs.h"

namespace avm::sim {
namespace {

constexpr double kDash = 3.0;           // [m] dash and gap of dashed lane lines
constexpr double kSolidPiece = 6.0;     // [m] solid lines wear piece by piece
constexpr double kLaneLineEnd = 5.0;    // [m] lane lines stop this far from the aisle ends
constexpr double kEdgeInset = 0.3;      // [m] edge line centre inside the aisle edge
constexpr double kZebraStripe = 0.45;   // [m] stripe width and gap
constexpr double kZebraLength = 3.0;    // [m]
constexpr double kZebraNear = 0.8;      // [m] from the aisle end to the zebra
constexpr double kStopFromEnd = 3.95;   // [m] from the aisle end to the stop line's near edge
constexpr double kCornerSupport = 0.3;  // [m] a surveyed corner's lines are painted this far

std::string name_of(const char* fmt, int a, int b, int c = 0, int d = 0) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, a, b, c, d);
  return buf;
}

// Painted intervals of a line designed over [lo, hi], after its wear.
std::vector<std::pair<double, double>> worn_intervals(double lo, double hi,
                                                      const PaintWear::Segment& w) {
  if (w.missing) {
    return {};
  }
  if (!w.partial) {
    return {{lo, hi}};
  }
  const double len = hi - lo;
  const double cut = std::min(w.cut_length, 0.5 * len);
  const double c0 = lo + w.cut_at * (len - cut);
  std::vector<std::pair<double, double>> out;
  if (c0 - lo > 0.05) {
    out.emplace_back(lo, c0);
  }
  if (hi - (c0 + cut) > 0.05) {
    out.emplace_back(c0 + cut, hi);
  }
  return out;
}

bool covers(const std::vector<std::pair<double, double>>& kept, double lo, double hi) {
  for (const auto& [a, b] : kept) {
    if (a <= lo + 1e-9 && b >= hi - 1e-9) {
      return true;
    }
  }
  return false;
}

class AislePainter {
 public:
  AislePainter(const AisleTemplate& tpl, const AisleGeometry& g, int aisle, PaintWear* wear)
      : tpl_(tpl), g_(g), aisle_(aisle), wear_(wear) {}

  Marking& add(MarkingClass cls, PaintColor color, const char* kind, double paint) {
    Marking m;
    m.cls = cls;
    m.color = color;
    m.kind = kind;
    m.paint = paint;
    m.aisle = aisle_;
    out_.markings.push_back(std::move(m));
    return out_.markings.back();
  }
  Eigen::Vector2d world(double s, double l) const { return g_.T_world_aisle.apply({s, l}); }
  Polygon world(const Polygon& local) const { return g_.T_world_aisle.apply(local); }

  void slot_rows(int first_slot_id);
  void zebras();
  void stop_lines();
  void items();
  AislePaint take() { return std::move(out_); }

 private:
  void slot_row(int side, int* next_slot_id);

  const AisleTemplate& tpl_;
  const AisleGeometry& g_;
  int aisle_;
  PaintWear* wear_;
  AislePaint out_;
};

void AislePainter::slot_row(int side, int* next_slot_id) {
  const double theta = tpl_.slot_angle, w = tpl_.slot_line_width, d = g_.slot_depth;
  const double p = g_.slot_width / std::sin(theta), sh = d / std::tan(theta);
  const double hx = 0.5 * w / std::sin(theta);  // half width of a separator along s
  const int n = g_.slots_per_group;
  const double pitch = n * p + g_.group_gap;
  const int groups =
      static_cast<int>(std::floor((g_.length - 2 * g_.end_margin + g_.group_gap - sh) / pitch));
  const double total = groups * pitch - g_.group_gap + sh;
  const double s0 = 0.5 * (g_.length - total);
  const double y_entry = side * 0.5 * g_.width, y_back = side * (0.5 * g_.width + d);
  if (side > 0) {
    for (int k = 0; k <= groups; ++k) {
      out_.pillar_s.push_back(s0 + sh - 0.5 * g_.group_gap + k * pitch);
    }
  }
  auto lateral_at = [&](double t) { return y_entry + side * t; };  // t: depth from the entry
  for (int gi = 0; gi < groups; ++gi) {
    const double gs = s0 + gi * pitch;
    // Long lines: back always, entry for closed outlines. Kept intervals for the corners.
    std::vector<std::pair<double, double>> back_kept, entry_kept;
    for (int line = 0; line < (tpl_.closed_slots ? 2 : 1); ++line) {
      const double lo = gs + (line == 0 ? sh : 0.0) - hx,
                   hi = gs + n * p + (line == 0 ? sh : 0.0) + hx;
      const double y = line == 0 ? y_back : y_entry;
      const PaintWear::Segment wear = wear_->next();
      auto kept = worn_intervals(lo, hi, wear);
      if (!kept.empty()) {
        Marking& m =
            add(MarkingClass::kParkingSlotLine, PaintColor::kWhite, "slot_line", wear.paint);
        for (const auto& [a, b] : kept) {
          m.polygons.push_back(world(rectangle(a, b, y - 0.5 * w, y + 0.5 * w)));
        }
      }
      (line == 0 ? back_kept : entry_kept) = std::move(kept);
    }
    // Separators: t from t0 (entry end) to t1 (back end), each its own marking.
    std::vector<bool> entry_ok(n + 1), back_ok(n + 1);
    for (int j = 0; j <= n; ++j) {
      const double xe = gs + j * p;
      const PaintWear::Segment wear = wear_->next();
      double t0 = tpl_.closed_slots ? 0.5 * w : 0.0, t1 = d - 0.5 * w;
      if (wear.partial) {
        const double keep = wear.keep * (t1 - t0);
        (wear.keep_start ? t1 : t0) = wear.keep_start ? t0 + keep : t1 - keep;
      }
      entry_ok[j] = !wear.missing && !(wear.partial && !wear.keep_start) && tpl_.closed_slots &&
                    covers(entry_kept, std::max(gs - hx, xe - kCornerSupport),
                           std::min(gs + n * p + hx, xe + kCornerSupport));
      const double xb = xe + sh;
      back_ok[j] = !wear.missing && !(wear.partial && wear.keep_start) &&
                   covers(back_kept, std::max(gs + sh - hx, xb - kCornerSupport),
                          std::min(gs + n * p + sh + hx, xb + kCornerSupport));
      if (wear.missing) {
        continue;
      }
      const double xa = xe + sh * t0 / d, xz = xe + sh * t1 / d;
      Polygon poly = {{xa - hx, lateral_at(t0)},
                      {xa + hx, lateral_at(t0)},
                      {xz + hx, lateral_at(t1)},
                      {xz - hx, lateral_at(t1)}};
      make_ccw(&poly);
      add(MarkingClass::kParkingSlotLine, PaintColor::kWhite, "slot_line", wear.paint)
          .polygons.push_back(world(poly));
    }
    // Slots, and one corner candidate per separator end (named after the slot it bounds).
    const int first_id = *next_slot_id;
    for (int k = 0; k < n; ++k) {
      const double xa = gs + k * p, xb = xa + p;
      Slot slot;
      slot.id = (*next_slot_id)++;
      slot.aisle = aisle_;
      slot.angle = theta;
      if (side > 0) {
        slot.corners = {world(xa, y_entry), world(xb, y_entry), world(xb + sh, y_back),
                        world(xa + sh, y_back)};
      } else {
        slot.corners = {world(xb, y_entry), world(xa, y_entry), world(xa + sh, y_back),
                        world(xb + sh, y_back)};
      }
      out_.slots.push_back(slot);
    }
    for (int j = 0; j <= n; ++j) {
      const int k = std::min(j, n - 1);
      const bool lower_side = j == k;  // the separator is at the slot's smaller s
      const int c_entry = (side > 0) == lower_side ? 0 : 1;
      const int c_back = (side > 0) == lower_side ? 3 : 2;
      const Slot& slot = out_.slots[out_.slots.size() - n + k];
      for (int end = 0; end < 2; ++end) {
        if (!(end == 0 ? entry_ok[j] : back_ok[j])) {
          continue;
        }
        const int c = end == 0 ? c_entry : c_back;
        SurveyCandidate cand;
        cand.point.name = name_of("A%02d-slot%03d-c%d", aisle_, first_id + k, c);
        cand.point.cls = MarkingClass::kParkingSlotLine;
        cand.point.type = "slot_corner";
        cand.point.position = slot.corners[c];
        cand.s = gs + j * p;
        out_.slot_corners.push_back(cand);
      }
    }
  }
}

void AislePainter::slot_rows(int first_slot_id) {
  int next = first_slot_id;
  slot_row(-1, &next);
  slot_row(+1, &next);
  const double l_edge = 0.5 * g_.width - kEdgeInset;
  const double s0 = kLaneLineEnd, s1 = g_.length - kLaneLineEnd;
  if (tpl_.centre != CentreLine::kNone) {
    paint_lane_line(tpl_.centre == CentreLine::kDashed, tpl_.centre_color, s0, s1, 0.0,
                    tpl_.lane_line_width, g_.T_world_aisle, aisle_, wear_, &out_.markings);
  }
  if (tpl_.edge_lines) {
    for (double l : {-l_edge, l_edge}) {
      paint_lane_line(false, PaintColor::kWhite, s0, s1, l, tpl_.lane_line_width, g_.T_world_aisle,
                      aisle_, wear_, &out_.markings);
    }
  }
}

void AislePainter::zebras() {
  const int n =
      static_cast<int>(std::floor((g_.width - 0.6 + kZebraStripe) / (2.0 * kZebraStripe)));
  const double span = (2 * n - 1) * kZebraStripe;
  for (int z = 0; z < 2; ++z) {
    if (!(z == 0 ? tpl_.zebra_start : tpl_.zebra_end)) {
      continue;
    }
    const double s_lo = z == 0 ? kZebraNear : g_.length - kZebraNear - kZebraLength;
    for (int i = 0; i < n; ++i) {
      const PaintWear::Segment wear = wear_->next();
      if (wear.missing) {
        continue;
      }
      const double l_lo = -0.5 * span + 2 * i * kZebraStripe;
      const Polygon poly = world(rectangle(s_lo, s_lo + kZebraLength, l_lo, l_lo + kZebraStripe));
      add(MarkingClass::kZebraCrossing, PaintColor::kWhite, "zebra_stripe", wear.paint)
          .polygons.push_back(poly);
      for (int c = 0; c < 4; ++c) {
        SurveyCandidate cand;
        cand.point.name = name_of("A%02d-zebra%d-s%d-c%d", aisle_, z, i, c);
        cand.point.cls = MarkingClass::kZebraCrossing;
        cand.point.type = "zebra_corner";
        cand.point.position = poly[c];
        cand.s = s_lo;
        out_.zebra_corners.push_back(cand);
      }
    }
  }
}

void AislePainter::stop_lines() {
  const double l_out = 0.5 * g_.width - kEdgeInset - 0.1;
  for (int e = 0; e < 2; ++e) {
    if (tpl_.one_way && e == 0) {
      continue;  // one-way aisles are left at their end only
    }
    // At the end (e = 1) traffic leaves in +s and keeps right (l < 0).
    const double s_lo = e == 1 ? g_.length - kStopFromEnd - tpl_.stop_line_width : kStopFromEnd;
    const double s_hi = s_lo + tpl_.stop_line_width;
    double l_lo = 0.15, l_hi = l_out;
    if (tpl_.one_way) {
      l_lo = -l_out;
    } else if (e == 1) {
      std::swap(l_lo, l_hi);
      l_lo = -l_lo;
      l_hi = -l_hi;
    }
    const PaintWear::Segment wear = wear_->next();
    if (wear.missing) {
      continue;
    }
    add(MarkingClass::kOtherPaint, PaintColor::kWhite, "stop_line", wear.paint)
        .polygons.push_back(world(rectangle(s_lo, s_hi, l_lo, l_hi)));
    for (int k = 0; k < 2; ++k) {
      SurveyCandidate cand;
      cand.point.name = name_of("A%02d-stop%d-end%d", aisle_, e, k);
      cand.point.cls = MarkingClass::kOtherPaint;
      cand.point.type = "stop_line_end";
      cand.point.position = world(0.5 * (s_lo + s_hi), k == 0 ? l_lo : l_hi);
      cand.s = s_lo;
      out_.stop_line_ends.push_back(cand);
    }
  }
}

void AislePainter::items() {
  int arrow_index = 0;
  for (const AisleItem& item : tpl_.items) {
    const PaintWear::Segment wear = wear_->next();
    const Placement2d T_aisle_item{{item.s, item.l}, item.forward ? 0.0 : M_PI};
    if (item.is_text) {
      if (wear.missing) {
        continue;
      }
      Marking& m = add(MarkingClass::kOtherPaint, PaintColor::kWhite, "text", wear.paint);
      for (const Polygon& poly : text_polygons(item.text, item.size)) {
        m.polygons.push_back(world(T_aisle_item.apply(poly)));
      }
      continue;
    }
    const int index = arrow_index++;
    if (wear.missing) {
      continue;
    }
    const ArrowPolygon arrow = arrow_polygon(item.shape, item.size);
    const Polygon poly = world(T_aisle_item.apply(arrow.polygon));
    add(MarkingClass::kArrow, PaintColor::kWhite, arrow_kind(item.shape), wear.paint)
        .polygons.push_back(poly);
    SurveyCandidate cand;
    cand.point.name = name_of("A%02d-arrow%d-tip", aisle_, index);
    cand.point.cls = MarkingClass::kArrow;
    cand.point.type = "arrow_tip";
    cand.point.position = poly[arrow.tip_index];
    cand.s = item.s;
    out_.arrow_tips.push_back(cand);
  }
}

}  // namespace

PaintWear::Segment PaintWear::next() {
  const uint64_t i = counter_++;
  Segment w;
  w.missing = rng_.uniform(aisle_, i, 0) < missing_;
  w.partial = !w.missing && rng_.uniform(aisle_, i, 1) < partial_;
  w.keep = rng_.uniform(0.3, 0.8, aisle_, i, 2);
  w.keep_start = rng_.uniform(aisle_, i, 3) < 0.5;
  w.cut_at = rng_.uniform(aisle_, i, 4);
  w.cut_length = rng_.uniform(0.5, 2.5, aisle_, i, 5);
  w.paint = 1.0 - paint_wear_ * rng_.uniform(aisle_, i, 6);
  return w;
}

void paint_lane_line(bool dashed, PaintColor color, double s0, double s1, double l, double width,
                     const Placement2d& T_world_aisle, int aisle_id, PaintWear* wear,
                     std::vector<Marking>* out) {
  Marking dashes;
  dashes.cls = MarkingClass::kLaneLine;
  dashes.color = color;
  dashes.kind = "lane_dashed";
  dashes.aisle = aisle_id;
  const double step = dashed ? 2.0 * kDash : kSolidPiece;
  for (double a = s0; a < s1 - 0.5; a += step) {
    const double b = std::min(s1, a + (dashed ? kDash : kSolidPiece));
    const PaintWear::Segment w = wear->next();
    if (dashed) {
      if (w.missing) {
        continue;
      }
      double lo = a, hi = b;
      if (w.partial) {
        (w.keep_start ? hi : lo) = w.keep_start ? a + w.keep * (b - a) : b - w.keep * (b - a);
      }
      if (dashes.polygons.empty()) {
        dashes.paint = w.paint;  // one reflectance per line: its first dash's
      }
      dashes.polygons.push_back(
          T_world_aisle.apply(rectangle(lo, hi, l - 0.5 * width, l + 0.5 * width)));
      continue;
    }
    const auto kept = worn_intervals(a, b, w);
    if (kept.empty()) {
      continue;
    }
    Marking piece;
    piece.cls = MarkingClass::kLaneLine;
    piece.color = color;
    piece.kind = "lane_solid";
    piece.paint = w.paint;
    piece.aisle = aisle_id;
    for (const auto& [lo, hi] : kept) {
      piece.polygons.push_back(
          T_world_aisle.apply(rectangle(lo, hi, l - 0.5 * width, l + 0.5 * width)));
    }
    out->push_back(std::move(piece));
  }
  if (!dashes.polygons.empty()) {
    out->push_back(std::move(dashes));
  }
}

AislePaint paint_aisle(const AisleTemplate& tpl, const AisleGeometry& geometry, int aisle_id,
                       int first_slot_id, PaintWear* wear) {
  AislePainter painter(tpl, geometry, aisle_id, wear);
  painter.slot_rows(first_slot_id);
  painter.zebras();
  painter.stop_lines();
  painter.items();
  return painter.take();
}

}  // namespace avm::sim
