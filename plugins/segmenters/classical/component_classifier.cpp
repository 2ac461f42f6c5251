// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/segmenters/classical/component_classifier.h"

#include <cmath>

namespace avm::seg {
namespace {

constexpr double kPi = 3.14159265358979323846;

// |a − b| folded into [0, π/2]: the angle between two undirected axes.
double axis_difference(double a, double b) {
  double d = std::fmod(std::abs(a - b), kPi);
  return d > 0.5 * kPi ? kPi - d : d;
}

}  // namespace

Shape ComponentClassifier::shape_of(const ComponentFeatures& f) const {
  const ClassicalOptions& o = options_;
  if (f.pixels == 0 || f.area_m2 < o.min_area_m2 || f.max_width_m > o.max_stroke_width_m ||
      f.edge_sharpness < o.min_edge_sharpness || f.max_contrast < o.seed_ratio) {
    return Shape::kNone;
  }
  const double elongation = f.length_m / std::max(f.width_m, 1e-9);
  // A thick part (the head, 0.9 m wide) on a thinner stroke, arrow-long and at most a turn
  // arm wide.
  if (f.length_m >= o.arrow_min_length_m && f.length_m <= 1.5 * o.arrow_min_length_m + 1.0 &&
      f.width_m <= o.arrow_max_width_m && f.max_width_m >= o.arrow_min_head_m &&
      f.max_width_m >= 1.6 * f.stroke_m && f.fill >= 0.1 && f.fill < 0.7) {
    return Shape::kArrow;
  }
  // Thin strokes spanning an area: a slot outline (a back or entry line with its separators).
  if (f.stroke_m <= o.stripe_max_width_m && f.length_m >= 2.0 && f.width_m >= 1.0 &&
      f.fill < 0.35) {
    return Shape::kComb;
  }
  if (f.stroke_m <= o.line_max_width_m && f.length_m >= o.line_min_length_m && f.fill >= 0.35 &&
      elongation >= 5.0) {
    return Shape::kLine;
  }
  if (f.stroke_m > o.line_max_width_m && f.stroke_m <= o.stripe_max_width_m && f.fill >= 0.6 &&
      f.length_m >= 1.0 && elongation >= 2.5) {
    return Shape::kStripe;
  }
  // Glyph-sized (text: 1.8 m and 3 m high), not a speck.
  if (f.length_m >= 0.8 && f.length_m <= 3.3 && f.width_m >= 0.25 && f.fill >= 0.3) {
    return Shape::kCompact;
  }
  return Shape::kNone;
}

bool ComponentClassifier::beside(const ComponentFeatures& a, const ComponentFeatures& b, double lo,
                                 double hi) const {
  if (axis_difference(a.angle, b.angle) > options_.parallel_tolerance_deg * kPi / 180.0) {
    return false;
  }
  const double dx = b.centre.x - a.centre.x, dy = b.centre.y - a.centre.y;
  const double ca = std::cos(a.angle), sa = std::sin(a.angle);
  const double along = dx * ca + dy * sa, lateral = std::abs(-dx * sa + dy * ca);
  return lateral >= lo && lateral <= hi &&
         std::abs(along) <= 0.5 * std::max(a.length_m, b.length_m);
}

void ComponentClassifier::classify(const std::vector<ComponentFeatures>& features,
                                   std::vector<uint8_t>* classes) {
  const ClassicalOptions& o = options_;
  const size_t n = features.size();
  shapes_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    shapes_[i] = i == 0 ? Shape::kNone : shape_of(features[i]);
  }
  classes->assign(n, o.ids.background);
  // The aisle's axis: the longest line longer than any separator, else the vehicle's axis (the
  // BEV's v axis: the car drives along aisles).
  bool aisle_found = true;
  double aisle_angle = 0.5 * kPi, longest = o.slot_max_length_m;
  for (size_t i = 1; i < n; ++i) {
    if (shapes_[i] == Shape::kLine && features[i].length_m > longest) {
      aisle_found = true;
      aisle_angle = features[i].angle;
      longest = features[i].length_m;
    }
  }
  for (size_t i = 1; i < n; ++i) {
    const ComponentFeatures& f = features[i];
    uint8_t id = o.ids.background;
    switch (shapes_[i]) {
      case Shape::kNone:
        break;
      case Shape::kArrow:
        id = o.ids.arrow;
        break;
      case Shape::kComb:
        id = o.ids.slot_line;
        break;
      case Shape::kCompact: {
        // Text: a glyph of "SLOW" or "EXIT" (1.8 m high) beside another one, or a "P" (3 m
        // high, 0.7 m wide) alone.
        const bool letter_p = f.length_m >= 2.4 && f.width_m >= 0.45 && f.width_m <= 0.9;
        bool word = false;
        for (size_t j = 1; j < n && !letter_p && !word; ++j) {
          const ComponentFeatures& g = features[j];
          word = j != i && shapes_[j] == Shape::kCompact &&
                 std::hypot(g.centre.x - f.centre.x, g.centre.y - f.centre.y) <=
                     o.glyph_spacing_max_m &&
                 std::abs(g.length_m - f.length_m) <= 0.4 * std::max(g.length_m, f.length_m);
        }
        id = letter_p || word ? o.ids.other_paint : o.ids.background;
        break;
      }
      case Shape::kLine: {
        // Lane lines run along the aisle, the direction of the longest line longer than any
        // separator; lines across it are separators, and so are lines with a parallel
        // neighbour at the slot pitch.
        id = o.ids.lane_line;
        if (f.length_m <= o.slot_max_length_m) {
          const bool across = aisle_found && axis_difference(f.angle, aisle_angle) >
                                                 o.aisle_tolerance_deg * kPi / 180.0;
          bool pitch = false;
          for (size_t j = 1; j < n && !across && !pitch; ++j) {
            pitch = j != i && shapes_[j] == Shape::kLine &&
                    features[j].length_m <= o.slot_max_length_m &&
                    beside(f, features[j], o.slot_pitch_min_m, o.slot_pitch_max_m);
          }
          id = across || pitch ? o.ids.slot_line : o.ids.lane_line;
        }
        // Along the aisle and twice a lane line's width: an arrow's shaft (its head hidden).
        if (id == o.ids.lane_line && f.max_width_m >= o.arrow_shaft_min_m &&
            f.length_m <= o.slot_max_length_m) {
          id = o.ids.arrow;
        }
        break;
      }
      case Shape::kStripe: {
        id = o.ids.other_paint;
        for (size_t j = 1; j < n; ++j) {
          if (j != i && shapes_[j] == Shape::kStripe &&
              beside(f, features[j], o.zebra_spacing_min_m, o.zebra_spacing_max_m)) {
            id = o.ids.zebra;
            break;
          }
        }
        break;
      }
    }
    (*classes)[i] = id;
  }
}

}  // namespace avm::seg
