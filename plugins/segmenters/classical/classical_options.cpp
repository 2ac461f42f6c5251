// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/segmenters/classical/classical_options.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace avm::seg {
namespace {

void require(bool ok, const char* key, const std::string& what, double value,
             std::vector<std::string>* problems) {
  if (!ok) {
    std::ostringstream s;
    s << "parameter '" << key << "': " << what << ", got " << value;
    problems->push_back(s.str());
  }
}

void positive(double value, const char* key, std::vector<std::string>* problems) {
  require(std::isfinite(value) && value > 0.0, key, "expected > 0", value, problems);
}

}  // namespace

std::vector<std::string> validate_options(const ClassicalOptions& o) {
  std::vector<std::string> p;
  positive(o.metres_per_pixel, "metres_per_pixel", &p);
  require(o.scale > 0.1 - 1e-12 && o.scale <= 1.0, "scale", "expected in [0.1, 1]", o.scale, &p);
  positive(o.floor_window_m, "floor_window_m", &p);
  positive(o.blob_width_m, "blob_width_m", &p);
  require(o.threshold_ratio >= 0.0, "threshold_ratio", "expected >= 0", o.threshold_ratio, &p);
  require(o.boundary_ratio >= 0.0, "boundary_ratio", "expected >= 0", o.boundary_ratio, &p);
  require(o.threshold_offset >= 0.0, "threshold_offset", "expected >= 0", o.threshold_offset, &p);
  require(o.seed_ratio >= o.threshold_ratio, "seed_ratio", "expected >= threshold_ratio",
          o.seed_ratio, &p);
  require(o.min_edge_sharpness >= 0.0, "min_edge_sharpness", "expected >= 0", o.min_edge_sharpness,
          &p);
  require(o.min_area_m2 >= 0.0, "min_area_m2", "expected >= 0", o.min_area_m2, &p);
  positive(o.max_stroke_width_m, "max_stroke_width_m", &p);
  positive(o.line_max_width_m, "line_max_width_m", &p);
  require(o.stripe_max_width_m > o.line_max_width_m, "stripe_max_width_m",
          "expected > line_max_width_m", o.stripe_max_width_m, &p);
  positive(o.line_min_length_m, "line_min_length_m", &p);
  positive(o.arrow_min_length_m, "arrow_min_length_m", &p);
  positive(o.arrow_max_width_m, "arrow_max_width_m", &p);
  positive(o.arrow_min_head_m, "arrow_min_head_m", &p);
  positive(o.arrow_shaft_min_m, "arrow_shaft_min_m", &p);
  positive(o.slot_pitch_min_m, "slot_pitch_min_m", &p);
  require(o.slot_pitch_max_m > o.slot_pitch_min_m, "slot_pitch_max_m",
          "expected > slot_pitch_min_m", o.slot_pitch_max_m, &p);
  positive(o.slot_max_length_m, "slot_max_length_m", &p);
  positive(o.zebra_spacing_min_m, "zebra_spacing_min_m", &p);
  positive(o.glyph_spacing_max_m, "glyph_spacing_max_m", &p);
  require(o.zebra_spacing_max_m > o.zebra_spacing_min_m, "zebra_spacing_max_m",
          "expected > zebra_spacing_min_m", o.zebra_spacing_max_m, &p);
  require(o.aisle_tolerance_deg > 0.0 && o.aisle_tolerance_deg < 90.0, "aisle_tolerance_deg",
          "expected in (0, 90)", o.aisle_tolerance_deg, &p);
  require(o.parallel_tolerance_deg > 0.0 && o.parallel_tolerance_deg < 45.0,
          "parallel_tolerance_deg", "expected in (0, 45)", o.parallel_tolerance_deg, &p);
  // The processing grid must resolve the floor window.
  if (p.empty()) {
    const double processing_mpp = o.metres_per_pixel / o.scale;
    require(o.floor_window_m >= 3.0 * processing_mpp, "floor_window_m",
            "expected >= 3 processing pixels (" + std::to_string(3.0 * processing_mpp) + " m)",
            o.floor_window_m, &p);
  }
  return p;
}

void check_options(const ClassicalOptions& options) {
  const std::vector<std::string> problems = validate_options(options);
  if (problems.empty()) {
    return;
  }
  std::string message;
  for (const std::string& problem : problems) {
    message += (message.empty() ? "" : "; ") + problem;
  }
  throw std::invalid_argument(message);
}

}  // namespace avm::seg
