// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The paper's Mapping module as the pipeline drives it: each keyframe from tracking goes to the
// global graph (global_mapper.h) and into the live submaps (submapper.h); each submap that
// freezes joins the graph with its insertion edges, and the graph is optimized after every
// frozen submap (and, with a loop detector, after every accepted loop). finish() at the end of
// the data freezes the last submap and optimizes once more.
//
// With a loop detector (a plugin client, plugins/loops/): every frozen submap goes to it
// (add_submap, points in the submap frame, its current T_map_submap), every optimization is
// followed by update_poses with every frozen submap's new pose, and every keyframe is queried
// (detect, its loop query — MapperOptions::loop_query_keyframes — in base_link at its current
// T_map_keyframe) once it is in the graph. Each
// accepted candidate becomes a loop edge (information from the matcher's covariance, with the
// floor of constraints.h); the graph is optimized once after a keyframe's accepted loops. An
// accepted candidate whose submap holds a keyframe of the query is turned into a rejected row
// (the match would be partly the submap against itself). Every candidate row, accepted or not,
// is kept for the loop report (loop_rows()).
//
// corrected() maps a tracked odom pose into `map` through the newest keyframe at or before its
// stamp (T_map_keyframe ∘ T_odom_keyframe⁻¹ ∘ T_odom_base), so after finish() a whole
// trajectory can be rewritten with the final estimates. Not thread-safe; one per run.
#ifndef AVM_FRAMEWORK_MAPPING_MAPPER_H_
#define AVM_FRAMEWORK_MAPPING_MAPPER_H_

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "avm/sdk/estimation_families.h"
#include "framework/mapping/global_mapper.h"
#include "framework/mapping/submapper.h"

namespace avm::mapping {

struct MapperOptions {
  SubMapperOptions submap;
  GlobalMapperOptions global;
  // The loop query of a keyframe: its own points and those of the keyframes before it, this
  // many in all, put into its base_link by their relative tracked poses (exact enough over a
  // few metres) and voxel-filtered per class at submap.voxel_m. 1 = the keyframe alone. A
  // query over several keyframes sees more of the place: more markings to pre-qualify by (SPQ)
  // and to tell a repeated aisle from the revisited one. On configs/loop_1km.yaml, 10 (a
  // submap's worth) took spq from 0 to 43 accepted loops, 38 of them true; 20 (with the
  // detector excluding its 4 newest submaps, which hold keyframes of such a query) cut the false
  // loops on seven recordings from 42 to 17 and lowered the map ATE on six (docs/loops.md).
  int loop_query_keyframes = 20;
};

struct MappingStats {
  int64_t keyframes = 0;
  int64_t submaps = 0;  // frozen
  int64_t optimizations = 0;
  int64_t loops = 0;            // accepted loops in the graph
  int64_t loop_candidates = 0;  // rows the loop detector returned
  double final_chi2 = 0.0;      // of the last optimization
};

class Mapper {
 public:
  // Throws std::invalid_argument naming every invalid option.
  // `detector` (may be null) is borrowed, its matcher already set.
  explicit Mapper(const MapperOptions& options, sdk::LoopDetector* detector = nullptr);

  // Throws std::invalid_argument for a keyframe out of order or without its constraints.
  void add_keyframe(const MappingKeyframe& keyframe);
  // End of data: freezes the last submap and optimizes. Idempotent.
  void finish();

  // T_map_base of a tracked pose at `stamp_ns` (see the header comment); the pose itself
  // before the first keyframe.
  Pose2d corrected(int64_t stamp_ns, const Pose2d& T_odom_base) const;
  const Pose2d& T_map_odom() const { return global_.T_map_odom(); }
  const GlobalMapper& global() const { return global_; }
  MappingStats stats() const;
  // Every candidate the loop detector tried, in the order returned, with the keyframe's stamp.
  struct LoopRow {
    int64_t keyframe_stamp_ns = 0;
    avm_loop_candidate candidate{};
  };
  const std::vector<LoopRow>& loop_rows() const { return loop_rows_; }

 private:
  void absorb_finished();
  void optimize();
  void detect_loops(const MappingKeyframe& keyframe);
  // The keyframe's loop query (MapperOptions::loop_query_keyframes), in its base_link.
  std::vector<avm_point> loop_query(const MappingKeyframe& keyframe);
  // Whether some keyframe of the current loop query belongs to `submap`.
  bool shares_query_keyframes(const FinishedSubmap& submap) const;

  SubMapper submapper_;
  GlobalMapper global_;
  sdk::LoopDetector* detector_;
  std::vector<LoopRow> loop_rows_;
  std::map<int64_t, int64_t> keyframe_by_stamp_;  // stamp → keyframe id
  struct QueryKeyframe {
    int64_t id = 0;
    Pose2d T_odom_keyframe;
    std::vector<avm_point> points;
  };
  std::deque<QueryKeyframe> query_;  // the newest loop_query_keyframes keyframes
  int loop_query_keyframes_ = 1;
  double query_voxel_m_ = 0.05;
  int64_t keyframes_ = 0;
  bool finished_ = false;
};

}  // namespace avm::mapping

#endif  // AVM_FRAMEWORK_MAPPING_MAPPER_H_
