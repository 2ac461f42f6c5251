// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Paints one parking aisle from its template (aisle_template.h): slot rows on both sides
// (separator, back and entry lines), centre and edge lane lines, zebra crossings, stop lines,
// arrows and text, each worn by PaintWear. Returns the markings (world polygons, CCW), the
// slots, the candidates for surveyed points (exact geometry, painted parts only; definitions
// in world_generator.h) and where pillars stand at the back of the rows.
//
// Thread-safety: pure functions; PaintWear is a per-call counter, not shared.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_AISLE_MARKINGS_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_AISLE_MARKINGS_H_

#include <vector>

#include "plugins/sources/garage_sim/sim/aisle_template.h"
#include "plugins/sources/garage_sim/sim/rng.h"
#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

// Wear of one aisle's (or connector's) paint: reflectance and missing parts, drawn from the
// kWear stream at frame = the aisle id, index = a running count of painted segments, so two
// aisles with the same template wear differently.
class PaintWear {
 public:
  PaintWear(uint64_t seed, int aisle, double paint_wear, double missing, double partial)
      : rng_(seed, RngStream::kWear),
        aisle_(static_cast<uint64_t>(aisle)),
        paint_wear_(paint_wear),
        missing_(missing),
        partial_(partial) {}

  struct Segment {
    bool missing = false;     // entirely absent
    bool partial = false;     // only part of it is painted
    double keep = 1.0;        // fraction kept when partial, in [0.3, 0.8]
    bool keep_start = true;   // partial: the kept part is at the segment's start
    double cut_at = 0.5;      // a gap's centre, as a fraction of the length (long lines)
    double cut_length = 1.0;  // [m] the gap's length (long lines)
    double paint = 1.0;       // reflectance
  };
  // The wear of the next painted segment.
  Segment next();

 private:
  CounterRng rng_;
  uint64_t aisle_;
  uint64_t counter_ = 0;
  double paint_wear_, missing_, partial_;
};

struct SurveyCandidate {
  SurveyedPoint point;
  double s = 0.0;  // [m] along its aisle, to spread the chosen points
};

struct AislePaint {
  std::vector<Marking> markings;  // ids 0 (the caller numbers them), aisle set
  std::vector<Slot> slots;        // ids from first_slot_id
  std::vector<SurveyCandidate> slot_corners, arrow_tips, zebra_corners, stop_line_ends;
  std::vector<double> pillar_s;  // [m] s of the gaps' centres at the back of both rows
};

// Paints aisle `aisle_id` (its slots numbered from `first_slot_id`).
AislePaint paint_aisle(const AisleTemplate& tpl, const AisleGeometry& geometry, int aisle_id,
                       int first_slot_id, PaintWear* wear);

// A lane line along s ∈ [s0, s1] at lateral l in the frame of `T_world_aisle`: solid (pieces
// of 6 m, each its own Marking) or dashed (3 m dashes, 3 m gaps, one Marking). Appends to
// `out`.
void paint_lane_line(bool dashed, PaintColor color, double s0, double s1, double l, double width,
                     const Placement2d& T_world_aisle, int aisle_id, PaintWear* wear,
                     std::vector<Marking>* out);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_AISLE_MARKINGS_H_
