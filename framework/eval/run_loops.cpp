// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/run_loops.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "framework/io/map_file.h"

namespace avm::eval {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

Eigen::Isometry3d planar(double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  return T;
}

// loops.csv (mapping_stage.cpp writes it): keyframe,stamp,submap,accepted,distance_m,
// keyframe_prescore,submap_prescore,coarse_score,score,x,y,yaw,reason. Rows of submap -1 (a
// keyframe SPQ did not qualify) are no candidates and are skipped.
std::vector<LoopClosure> read_loop_report(const fs::path& path,
                                          const std::map<int64_t, int64_t>& stamp_of) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot read the loop report");
  std::vector<LoopClosure> loops;
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;  // the column names
      continue;
    }
    std::vector<std::string> fields;
    std::stringstream split(line);
    for (std::string f; std::getline(split, f, ',');) fields.push_back(f);
    const std::string where = path.string() + ":" + std::to_string(number) + ": ";
    if (fields.size() < 12) {
      throw std::runtime_error(where + "expected 13 columns, found " +
                               std::to_string(fields.size()));
    }
    LoopClosure loop;
    try {
      loop.keyframe_id = std::stoll(fields[0]);
      loop.submap_id = std::stoll(fields[2]);
      loop.accepted = std::stoi(fields[3]) != 0;
      loop.score = std::stod(fields[8]);
      loop.T_submap_kf = planar(std::stod(fields[9]), std::stod(fields[10]), std::stod(fields[11]));
    } catch (const std::exception&) {
      throw std::runtime_error(where + "not a loop candidate row");
    }
    if (loop.submap_id < 0) continue;  // a keyframe SPQ did not qualify: no candidate
    const auto stamp = stamp_of.find(loop.keyframe_id);
    if (stamp == stamp_of.end()) {
      throw std::runtime_error(where + "keyframe " + std::to_string(loop.keyframe_id) +
                               " is not in the map");
    }
    loop.keyframe_stamp_ns = stamp->second;
    loops.push_back(loop);
  }
  return loops;
}

// A submap's keyframes with their estimated poses in the submap frame (the insertion edges:
// the local optimization's result), in the order of the edges (ascending keyframe id).
struct Member {
  int64_t keyframe_id;
  Eigen::Isometry3d T_submap_kf;
};

std::map<int64_t, std::vector<Member>> submap_members(const io::GlobalMap& map) {
  std::map<int64_t, std::vector<Member>> members;
  for (const io::MapEdge& e : map.edges) {
    if (e.kind != io::MapEdgeKind::kInsertion) continue;
    members[e.from.id].push_back({e.to.id, planar(e.T_from_to.x, e.T_from_to.y, e.T_from_to.yaw)});
  }
  return members;
}

// The loop's anchor (loop_truth.h): the submap keyframe nearest to where the loop puts the
// keyframe; the first of equals. A submap without insertion edges keeps its origin.
void anchor(const std::map<int64_t, std::vector<Member>>& members, LoopClosure* loop) {
  const auto it = members.find(loop->submap_id);
  if (it == members.end()) return;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Member& m : it->second) {
    const double d =
        (m.T_submap_kf.translation() - loop->T_submap_kf.translation()).head<2>().norm();
    if (d < nearest) {
      nearest = d;
      loop->anchor_keyframe_id = m.keyframe_id;
      loop->T_submap_anchor = m.T_submap_kf;
    }
  }
}

std::string ratio(double value) {
  if (std::isnan(value)) return "n/a";
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", value);
  return text;
}

}  // namespace

RunLoopEvaluation evaluate_run_loops(const RunFiles& files,
                                     const LoopOpportunityOptions& opportunities,
                                     const LoopTruthOptions& truth_options) {
  if (!(opportunities.max_distance_m >= 0.0) || !(opportunities.min_path_gap_m >= 0.0)) {
    throw std::invalid_argument("loop opportunities: distances must be finite and >= 0");
  }
  const io::GlobalMap map = io::load_map(files.run / "map.avmmap");
  const std::vector<Eigen::Isometry3d> truth =
      true_keyframe_poses(map, files.truth / "trajectory.tum");

  // The true path length up to each keyframe.
  LoopGroundTruth ground_truth;
  std::map<int64_t, double> path_at;
  std::map<int64_t, int64_t> stamp_of;
  double path = 0.0;
  for (size_t i = 0; i < map.keyframes.size(); ++i) {
    if (i > 0) path += (truth[i].translation() - truth[i - 1].translation()).head<2>().norm();
    stamp_of[map.keyframes[i].id] = map.keyframes[i].stamp_ns;
    ground_truth.T_world_kf[map.keyframes[i].id] = truth[i];
    path_at[map.keyframes[i].id] = path;
  }
  for (const io::MapSubmap& s : map.submaps) {
    if (s.keyframe_ids.empty()) continue;
    ground_truth.T_world_submap[s.id] = ground_truth.T_world_kf.at(s.keyframe_ids.front());
  }

  // Whether submap s ends at least min_path_gap_m of true path before keyframe k: a match
  // between them closes a loop rather than repeating odometry.
  const auto far_behind = [&](int64_t k, const io::MapSubmap& s) {
    return !s.keyframe_ids.empty() && path_at.count(k) > 0 &&
           path_at.at(k) - path_at.at(s.keyframe_ids.back()) >= opportunities.min_path_gap_m;
  };
  std::set<int64_t> opportunity_ids;
  for (const io::MapKeyframe& k : map.keyframes) {
    const Eigen::Vector2d p = ground_truth.T_world_kf.at(k.id).translation().head<2>();
    for (const io::MapSubmap& s : map.submaps) {
      if (!far_behind(k.id, s)) continue;
      bool near = false;
      for (const int64_t j : s.keyframe_ids) {
        near = near || (ground_truth.T_world_kf.at(j).translation().head<2>() - p).norm() <=
                           opportunities.max_distance_m;
      }
      if (near) {
        opportunity_ids.insert(k.id);
        break;
      }
    }
  }

  RunLoopEvaluation out;
  for (const int64_t id : opportunity_ids) out.opportunity_stamps[id] = stamp_of.at(id);
  out.keyframes = map.keyframes.size();
  out.truth_options = truth_options;
  out.opportunity_options = opportunities;
  const fs::path report = files.run / "loops.csv";
  std::vector<LoopClosure> loops =
      fs::exists(report) ? read_loop_report(report, stamp_of) : std::vector<LoopClosure>{};
  std::map<int64_t, const io::MapSubmap*> submap_of;
  for (const io::MapSubmap& s : map.submaps) submap_of[s.id] = &s;
  const std::map<int64_t, std::vector<Member>> members = submap_members(map);
  for (LoopClosure& l : loops) {
    const auto s = submap_of.find(l.submap_id);
    l.closes_revisit = s != submap_of.end() && far_behind(l.keyframe_id, *s->second);
    anchor(members, &l);
  }
  out.candidates = loops.size();
  out.truth = evaluate_loops(loops, ground_truth, opportunity_ids, truth_options);
  out.loops = loops;
  return out;
}

std::string to_string(const RunLoopEvaluation& e) {
  const LoopTruthResult& t = e.truth;
  std::ostringstream s;
  s << t.accepted << " accepted, " << t.true_accepted << " true (precision " << ratio(t.precision)
    << "); recall " << ratio(t.recall) << " (" << t.recalled_keyframes << " of " << t.opportunities
    << " revisiting keyframes); " << t.true_rejected << " true candidates rejected; "
    << e.candidates << " candidates; " << t.origin_true_accepted
    << " accepted true from the submap origins";
  return s.str();
}

void write_loop_verdicts(const RunLoopEvaluation& e, const fs::path& file) {
  std::ofstream out(file);
  out << "# every candidate of loops.csv against the ground truth (docs/evaluation.md)\n"
      << "keyframe,stamp,submap,accepted,score,translation_error_m,yaw_error_deg,true,"
         "anchor_keyframe,origin_translation_error_m,origin_yaw_error_deg,origin_true\n";
  char row[256];
  for (std::size_t k = 0; k < e.loops.size(); ++k) {
    const LoopClosure& l = e.loops[k];
    const LoopVerdict& v = e.truth.verdicts.at(k);
    std::snprintf(row, sizeof(row),
                  "%lld,%lld.%09lld,%lld,%d,%.4f,%.4f,%.3f,%d,%lld,%.4f,%.3f,%d\n",
                  static_cast<long long>(l.keyframe_id),
                  static_cast<long long>(l.keyframe_stamp_ns / 1000000000),
                  static_cast<long long>(l.keyframe_stamp_ns % 1000000000),
                  static_cast<long long>(l.submap_id), l.accepted ? 1 : 0, l.score,
                  v.translation_error_m, v.yaw_error_rad * 180.0 / kPi, v.is_true ? 1 : 0,
                  static_cast<long long>(l.anchor_keyframe_id), v.origin_translation_error_m,
                  v.origin_yaw_error_rad * 180.0 / kPi, v.origin_is_true ? 1 : 0);
    out << row;
  }
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

void write_loop_opportunities(const RunLoopEvaluation& e, const fs::path& file) {
  struct Tally {
    int candidates = 0, true_candidates = 0;
  };
  std::map<int64_t, Tally> tally;
  for (std::size_t k = 0; k < e.loops.size(); ++k) {
    const LoopClosure& l = e.loops[k];
    if (e.opportunity_stamps.count(l.keyframe_id) == 0) continue;
    Tally& t = tally[l.keyframe_id];
    const bool is_true = e.truth.verdicts.at(k).is_true && l.closes_revisit;
    ++t.candidates;
    t.true_candidates += is_true ? 1 : 0;
  }
  std::ofstream out(file);
  out << "# every revisiting keyframe of the run and whether a true loop closed there "
         "(docs/evaluation.md)\n"
      << "keyframe,stamp,recalled,candidates,true_candidates\n";
  char row[120];
  for (const auto& [id, stamp] : e.opportunity_stamps) {
    const Tally t = tally.count(id) ? tally.at(id) : Tally{};
    const bool recalled = e.truth.recalled_keyframe_ids.count(id) > 0;
    std::snprintf(row, sizeof(row), "%lld,%lld.%09lld,%d,%d,%d\n", static_cast<long long>(id),
                  static_cast<long long>(stamp / 1000000000),
                  static_cast<long long>(stamp % 1000000000), recalled ? 1 : 0, t.candidates,
                  t.true_candidates);
    out << row;
  }
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

}  // namespace avm::eval
