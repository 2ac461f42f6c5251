// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Revisit opportunities of a drive: pairs of image stamps (a < b) at least min_dt_s apart in
// time and min_path_m apart in travelled path whose true BEV footprints (the rectangle the BEV
// image covers on the floor, placed at the true planar pose) overlap by ≥ min_overlap, where
// overlap = area(A ∩ B) / area(footprint) (convex polygon clipping). Kept per later frame b:
// only the earlier frame a of largest overlap (so the list has at most one pair per image;
// consecutive b's of one pass form one revisit event, see count_revisit_events).
//
// The footprint in base_link from the BEV geometry (DESIGN.md §5): pixel (u, v) ↦
// x = (v_bl − v)·m, y = (u_bl − u)·m, over u ∈ [−0.5, W − 0.5], v ∈ [−0.5, H − 0.5].
// Frames are hashed on a grid by footprint centre, so the search is ~linear in the frame count.
// Thread-safety: plain functions.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_REVISITS_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_REVISITS_H_

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "plugins/sources/garage_sim/sim/trajectory.h"

namespace avm::sim {

struct BevFootprint {
  double width_px = 1354.0;                    // [px]
  double height_px = 1632.0;                   // [px]
  double metres_per_pixel = 0.010524;          // [m/px]
  Eigen::Vector2d base_link_px{676.5, 948.5};  // [px] pixel of base_link
};

// The footprint's corners in base_link [m], counter-clockwise.
std::array<Eigen::Vector2d, 4> footprint_in_base(const BevFootprint& bev);

struct RevisitParams {
  double min_dt_s = 60.0;    // [s]
  double min_path_m = 50.0;  // [m] path travelled between the two stamps
  double min_overlap = 0.3;  // fraction of the footprint's area
};

struct RevisitPair {
  int64_t stamp_a_ns = 0;
  int64_t stamp_b_ns = 0;
  double overlap = 0.0;  // fraction
  double path_m = 0.0;   // [m] travelled between a and b
};

// Travelled distance (forward and reverse) from the start to each stamp [m] (10 ms steps).
std::vector<double> path_at_stamps(const Trajectory& trajectory,
                                   const std::vector<int64_t>& stamps);

std::vector<RevisitPair> find_revisits(const Trajectory& trajectory,
                                       const std::vector<int64_t>& image_stamps_ns,
                                       const BevFootprint& bev, const RevisitParams& params);

// Area of the intersection of two convex counter-clockwise quadrilaterals [m²].
double convex_overlap_area(const std::array<Eigen::Vector2d, 4>& a,
                           const std::array<Eigen::Vector2d, 4>& b);

// Revisit events: runs of pairs whose b stamps are less than gap_s apart.
int count_revisit_events(const std::vector<RevisitPair>& pairs, double gap_s = 5.0);

// CSV "stamp_a_ns,stamp_b_ns,overlap,path_m,dt_s" with a header, as text or into a file (throws
// std::runtime_error).
std::string revisits_csv(const std::vector<RevisitPair>& pairs);
void write_revisits_csv(const std::string& path, const std::vector<RevisitPair>& pairs);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_REVISITS_H_
