// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/app/run_report.h"

#include <sstream>

#include "framework/eval/map_accuracy.h"
#include "framework/eval/run_accuracy.h"
#include "framework/eval/run_loops.h"
#include "framework/frontend/keyframe_filter.h"
#include "framework/rig/rig_loader.h"

namespace avm::app {

std::string mapping_line(const nlohmann::json& m, const std::filesystem::path& run_dir) {
  std::ostringstream s;
  s << "mapping: " << m["keyframes"].get<int64_t>() << " keyframes in "
    << m["submaps"].get<int64_t>() << " submaps, " << m["optimizations"].get<int64_t>()
    << " global optimizations, " << m["loops"].get<int64_t>() << " loops; map in "
    << (run_dir / "map.avmmap").string();
  return s.str();
}

void print_map_accuracy(const std::filesystem::path& run_dir, bool loop_detector,
                        std::ostream& out) {
  if (!std::filesystem::exists(run_dir / "truth" / "trajectory.tum")) return;
  out << "accuracy (map): "
      << eval::to_string(eval::evaluate_run_accuracy(run_dir, "trajectory_map.tum")) << "\n";
  if (loop_detector) {
    out << "loops: " << eval::to_string(eval::evaluate_run_loops(run_dir)) << "\n";
  }
  const std::filesystem::path rig_file = run_dir / "rig.yaml";
  if (std::filesystem::exists(run_dir / "truth" / "surveyed_points.csv") &&
      std::filesystem::exists(rig_file)) {
    // The BEV footprint decides which keyframes observed a surveyed point.
    const frontend::Footprint f =
        frontend::bev_footprint(rig::load_rig(rig_file.string(), {}, nullptr).rig.bev);
    const eval::BevBox bev{f.x_min, f.x_max, f.y_min, f.y_max};
    out << "accuracy (surveyed points, Table II): "
        << eval::to_string(eval::evaluate_run_map_accuracy(run_dir, bev)) << "\n";
  }
}

}  // namespace avm::app
