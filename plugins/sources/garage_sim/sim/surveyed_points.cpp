// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/surveyed_points.h"

#include <algorithm>
#include <vector>

#include "plugins/sources/garage_sim/sim/rng.h"

namespace avm::sim {
namespace {

// A uniformly chosen candidate among those with s in [s_lo, s_hi) not taken yet; -1 if none.
int pick(const std::vector<SurveyCandidate>& candidates, const std::vector<bool>& taken,
         double s_lo, double s_hi, double u) {
  std::vector<int> pool;
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (!taken[i] && candidates[i].s >= s_lo && candidates[i].s < s_hi) {
      pool.push_back(static_cast<int>(i));
    }
  }
  if (pool.empty()) {
    return -1;
  }
  return pool[std::min(pool.size() - 1, static_cast<size_t>(u * static_cast<double>(pool.size())))];
}

}  // namespace

void choose_surveyed_points(const AislePaint& paint, int aisle_id, int count, uint64_t seed,
                            World* world) {
  const CounterRng rng(seed, RngStream::kSurvey);
  const auto frame = static_cast<uint64_t>(aisle_id);
  uint64_t draw = 0;
  int chosen = 0;
  double s_max = 0.0;
  for (const SurveyCandidate& c : paint.slot_corners) {
    s_max = std::max(s_max, c.s);
  }
  std::vector<bool> corner_taken(paint.slot_corners.size(), false);
  auto take_corner = [&](double s_lo, double s_hi) {
    const int i = pick(paint.slot_corners, corner_taken, s_lo, s_hi, rng.uniform(frame, draw++));
    if (i >= 0 && chosen < count) {
      corner_taken[i] = true;
      world->surveyed_points.push_back(paint.slot_corners[i].point);
      ++chosen;
    }
    return i >= 0;
  };
  for (int third = 0; third < 3; ++third) {
    take_corner(third * s_max / 3.0, third == 2 ? s_max + 1.0 : (third + 1) * s_max / 3.0);
  }
  for (const auto* list : {&paint.arrow_tips, &paint.zebra_corners, &paint.stop_line_ends}) {
    std::vector<bool> taken(list->size(), false);
    const int i = pick(*list, taken, -1e9, 1e9, rng.uniform(frame, draw++));
    if (i >= 0 && chosen < count) {
      world->surveyed_points.push_back((*list)[i].point);
      ++chosen;
    }
  }
  while (chosen < count && take_corner(-1e9, 1e9)) {
  }
}

}  // namespace avm::sim
