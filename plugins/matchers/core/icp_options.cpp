// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/matchers/core/icp_options.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace avm::matchers {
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

std::vector<std::string> validate_icp_options(const IcpOptions& o) {
  std::vector<std::string> p;
  require(o.max_iterations >= 1 && o.max_iterations <= 1000, "max_iterations",
          "expected in [1, 1000]", o.max_iterations, &p);
  positive(o.max_correspondence_distance_m, "max_correspondence_distance_m", &p);
  positive(o.min_correspondence_distance_m, "min_correspondence_distance_m", &p);
  require(!(o.min_correspondence_distance_m > o.max_correspondence_distance_m),
          "min_correspondence_distance_m", "expected <= max_correspondence_distance_m",
          o.min_correspondence_distance_m, &p);
  require(o.correspondence_distance_decay > 0.0 && o.correspondence_distance_decay <= 1.0,
          "correspondence_distance_decay", "expected in (0, 1]", o.correspondence_distance_decay,
          &p);
  positive(o.translation_tolerance_m, "translation_tolerance_m", &p);
  positive(o.rotation_tolerance_rad, "rotation_tolerance_rad", &p);
  positive(o.robust_scale_m, "robust_scale_m", &p);
  positive(o.line_radius_m, "line_radius_m", &p);
  require(o.line_max_eigen_ratio > 0.0 && o.line_max_eigen_ratio < 1.0, "line_max_eigen_ratio",
          "expected in (0, 1)", o.line_max_eigen_ratio, &p);
  positive(o.characteristic_length_m, "characteristic_length_m", &p);
  require(std::isfinite(o.degeneracy_threshold) && o.degeneracy_threshold >= 0.0 &&
              o.degeneracy_threshold <= 1.0,
          "degeneracy_threshold", "expected in [0, 1]", o.degeneracy_threshold, &p);
  positive(o.covariance_scale, "covariance_scale", &p);
  require(o.min_points >= 3, "min_points", "expected >= 3 (three unknowns)", o.min_points, &p);
  positive(o.overlap_radius_m, "overlap_radius_m", &p);
  require(!(o.overlap_radius_m < kScoreMatchDistance), "overlap_radius_m",
          "expected >= the score's match distance 0.1 m", o.overlap_radius_m, &p);
  double total = 0.0;
  bool weights_ok = true;
  for (size_t c = 0; c < o.class_weights.size(); ++c) {
    const double w = o.class_weights[c];
    const bool never_matched = c == kBackgroundClass || c == kIgnoreClass;
    if (!std::isfinite(w) || w < 0.0 || (never_matched && w != 0.0)) {
      weights_ok = false;
    }
    total += std::isfinite(w) ? w : 0.0;
  }
  require(weights_ok && total > 0.0, "class_weights",
          "expected finite weights >= 0, zero for classes 0 and 255, not all zero", total, &p);
  return p;
}

void check_icp_options(const IcpOptions& options) {
  const std::vector<std::string> problems = validate_icp_options(options);
  if (problems.empty()) {
    return;
  }
  std::string message;
  for (const std::string& problem : problems) {
    message += (message.empty() ? "" : "; ") + problem;
  }
  throw std::invalid_argument(message);
}

void class_weights_from_rows(const std::vector<double>& rows_x2, std::array<double, 256>* out,
                             std::vector<std::string>* problems) {
  const size_t before = problems->size();
  std::array<double, 256> w{};
  std::array<bool, 256> seen{};
  if (rows_x2.size() % 2 != 0 || rows_x2.empty()) {
    problems->push_back("parameter 'class_weights': expected rows (class_id, weight), got " +
                        std::to_string(rows_x2.size()) + " values");
    return;
  }
  double total = 0.0;
  for (size_t i = 0; i + 1 < rows_x2.size(); i += 2) {
    const double id = rows_x2[i];
    const double weight = rows_x2[i + 1];
    const std::string row = "parameter 'class_weights': row " + std::to_string(i / 2) + ": ";
    if (!(id >= 1.0 && id <= 254.0 && id == std::floor(id))) {
      std::ostringstream s;
      s << row << "class id expected an integer in [1, 254], got " << id;
      problems->push_back(s.str());
      continue;
    }
    const int c = static_cast<int>(id);
    if (seen[c]) {
      problems->push_back(row + "class " + std::to_string(c) + " given twice");
    }
    seen[c] = true;
    if (!std::isfinite(weight) || weight < 0.0) {
      std::ostringstream s;
      s << row << "weight expected finite and >= 0, got " << weight;
      problems->push_back(s.str());
      continue;
    }
    w[c] = weight;
    total += weight;
  }
  if (problems->size() == before && !(total > 0.0)) {
    problems->push_back("parameter 'class_weights': every weight is 0");
  }
  if (problems->size() == before) {
    *out = w;
  }
}

}  // namespace avm::matchers
