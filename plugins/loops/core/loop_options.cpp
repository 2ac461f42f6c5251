// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/loops/core/loop_options.h"

#include <sstream>

namespace avm::loops {
namespace {

void check(bool ok, const std::string& name, const std::string& expected, double value,
           std::vector<std::string>* problems) {
  if (!ok) {
    std::ostringstream s;
    s << "parameter '" << name << "': expected " << expected << ", got " << value;
    problems->push_back(s.str());
  }
}

}  // namespace

std::vector<std::string> validate_loop_options(const LoopOptions& o) {
  std::vector<std::string> p;
  const auto finite = [](double v) { return std::isfinite(v); };
  check(finite(o.search_radius_m) && o.search_radius_m > 0.0, "search_radius_m", "> 0",
        o.search_radius_m, &p);
  check(o.exclude_recent_submaps >= 0, "exclude_recent_submaps", ">= 0", o.exclude_recent_submaps,
        &p);
  check(o.max_candidates >= 1, "max_candidates", ">= 1", o.max_candidates, &p);
  check(finite(o.search_window_m) && o.search_window_m >= 0.0, "search_window_m", ">= 0",
        o.search_window_m, &p);
  check(finite(o.search_window_rad) && o.search_window_rad >= 0.0 && o.search_window_rad <= M_PI,
        "search_window_deg", "in [0, 180]", o.search_window_rad / kDegree, &p);
  check(finite(o.coarse_resolution_m) && o.coarse_resolution_m > 0.0, "coarse_resolution_m", "> 0",
        o.coarse_resolution_m, &p);
  check(finite(o.coarse_sigma_m) && o.coarse_sigma_m > 0.0, "coarse_sigma_m", "> 0",
        o.coarse_sigma_m, &p);
  if (finite(o.search_window_m) && o.search_window_m >= 0.0 && finite(o.coarse_resolution_m) &&
      o.coarse_resolution_m > 0.0) {
    // The window in cells bounds the coarse grids' memory (their padding is 2^levels cells).
    std::ostringstream expected;
    expected << "at most 1000 cells of coarse_resolution_m (" << o.coarse_resolution_m << " m)";
    check(o.search_window_m / o.coarse_resolution_m <= 1000.0, "search_window_m", expected.str(),
          o.search_window_m, &p);
  }
  check(finite(o.min_coarse_score) && o.min_coarse_score >= 0.0 && o.min_coarse_score <= 1.0,
        "min_coarse_score", "in [0, 1]", o.min_coarse_score, &p);
  check(o.min_overlap_points >= 0, "min_overlap_points", ">= 0", o.min_overlap_points, &p);
  check(finite(o.min_score) && o.min_score >= 0.0 && o.min_score <= 1.0, "min_score", "in [0, 1]",
        o.min_score, &p);
  check(finite(o.max_ambiguity) && o.max_ambiguity > 0.0 && o.max_ambiguity <= 1.0,
        "max_ambiguity", "in (0, 1]", o.max_ambiguity, &p);
  check(finite(o.ambiguity_radius_m) && o.ambiguity_radius_m > 0.0, "ambiguity_radius_m", "> 0",
        o.ambiguity_radius_m, &p);
  check(finite(o.consistency_translation_m) && o.consistency_translation_m > 0.0,
        "consistency_translation_m", "> 0", o.consistency_translation_m, &p);
  check(finite(o.consistency_rotation_rad) && o.consistency_rotation_rad > 0.0,
        "consistency_rotation_deg", "> 0", o.consistency_rotation_rad / kDegree, &p);
  check(o.consistency_max_keyframe_gap >= 1, "consistency_max_keyframe_gap", ">= 1",
        o.consistency_max_keyframe_gap, &p);
  check(o.min_class_points >= 1, "min_class_points", ">= 1", o.min_class_points, &p);
  check(finite(o.min_prescore) && o.min_prescore >= 0.0, "min_prescore", ">= 0", o.min_prescore,
        &p);
  double total = 0.0;
  for (size_t c = 0; c < o.class_weights.size(); ++c) {
    const double w = o.class_weights[c];
    if (!finite(w) || w < 0.0) {
      check(false, "class_weights", "finite weights >= 0 (class " + std::to_string(c) + ")", w, &p);
    } else if (c != 0 && c != 255) {
      total += w;
    }
  }
  if (o.prequalify && o.min_prescore > 0.0 && total < o.min_prescore) {
    std::ostringstream s;
    s << "parameter 'class_weights': the weights sum to " << total << " < min_prescore "
      << o.min_prescore << ", so nothing could ever qualify";
    p.push_back(s.str());
  }
  return p;
}

}  // namespace avm::loops
