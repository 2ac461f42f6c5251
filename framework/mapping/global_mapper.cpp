// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/mapping/global_mapper.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace avm::mapping {
namespace {

io::PlanarPose to_planar(const Pose2d& T) { return {T.x, T.y, T.theta}; }

io::MapNodeRef node_ref(backend::NodeId node) {
  return node % 2 == 0 ? io::MapNodeRef{io::MapNodeKind::kKeyframe, node / 2}
                       : io::MapNodeRef{io::MapNodeKind::kSubmap, (node - 1) / 2};
}

io::MapLossKind loss_kind(backend::RobustLossType type) {
  switch (type) {
    case backend::RobustLossType::kHuber:
      return io::MapLossKind::kHuber;
    case backend::RobustLossType::kCauchy:
      return io::MapLossKind::kCauchy;
    case backend::RobustLossType::kNone:
      break;
  }
  return io::MapLossKind::kNone;
}

}  // namespace

std::vector<std::string> validate(const GlobalMapperOptions& o) {
  std::vector<std::string> problems;
  if (o.max_iterations < 1) {
    problems.push_back("backend.pose_graph.max_iterations: expected ≥ 1");
  }
  if (o.loop_loss.type != backend::RobustLossType::kNone && !(o.loop_loss.scale > 0.0)) {
    problems.push_back("backend.pose_graph.loop_loss_scale: expected > 0");
  }
  return problems;
}

GlobalMapper::GlobalMapper(const GlobalMapperOptions& options) : options_(options) {
  throw_if_invalid(validate(options));
}

void GlobalMapper::add_edge(io::MapEdgeKind kind, backend::NodeId from, backend::NodeId to,
                            const Pose2d& T_from_to, const Eigen::Matrix3d& information,
                            const backend::RobustLoss& loss) {
  graph_.add_edge({from, to, T_from_to, information, loss});
  edge_kinds_.push_back(kind);
}

void GlobalMapper::add_keyframe(const MappingKeyframe& keyframe) {
  const bool first = keyframes_.empty();
  if (!first && keyframe.id <= keyframes_.rbegin()->first) {
    throw std::invalid_argument("global mapper: keyframe " + std::to_string(keyframe.id) +
                                " is not after keyframe " +
                                std::to_string(keyframes_.rbegin()->first));
  }
  if (!first && !keyframe.tracking) {
    throw std::invalid_argument("global mapper: keyframe " + std::to_string(keyframe.id) +
                                " has no tracking constraint");
  }
  const int64_t previous = first ? -1 : keyframes_.rbegin()->first;
  graph_.add_node(keyframe_node(keyframe.id),
                  backend::compose(T_map_odom_, keyframe.T_odom_keyframe));
  if (first) {
    graph_.set_fixed(keyframe_node(keyframe.id));
  } else {
    add_edge(io::MapEdgeKind::kTracking, keyframe_node(previous), keyframe_node(keyframe.id),
             keyframe.tracking->T_from_to,
             tracking_information(keyframe, options_.kinematic_constraints));
    if (options_.kinematic_constraints && keyframe.kinematic) {
      add_edge(io::MapEdgeKind::kKinematic, keyframe_node(previous), keyframe_node(keyframe.id),
               keyframe.kinematic->T_from_to, keyframe.kinematic->information);
    }
  }
  keyframes_[keyframe.id] = {keyframe.stamp_ns, keyframe.T_odom_keyframe, {}};
}

void GlobalMapper::add_submap(FinishedSubmap submap) {
  if (submap.keyframe_ids.empty() ||
      submap.keyframe_ids.size() != submap.T_submap_keyframe.size() ||
      submap.keyframe_ids.size() != submap.insertion_information.size()) {
    throw std::invalid_argument("global mapper: submap " + std::to_string(submap.id) +
                                " has no keyframes or mismatched keyframe data");
  }
  if (submaps_.count(submap.id) != 0) {
    throw std::invalid_argument("global mapper: submap " + std::to_string(submap.id) +
                                " added twice");
  }
  for (const int64_t id : submap.keyframe_ids) {
    if (keyframes_.count(id) == 0) {
      throw std::invalid_argument("global mapper: submap " + std::to_string(submap.id) +
                                  " holds keyframe " + std::to_string(id) +
                                  ", which was not added");
    }
  }
  const backend::NodeId node = submap_node(submap.id);
  graph_.add_node(node, graph_.pose(keyframe_node(submap.keyframe_ids.front())));
  for (size_t i = 0; i < submap.keyframe_ids.size(); ++i) {
    const int64_t id = submap.keyframe_ids[i];
    add_edge(io::MapEdgeKind::kInsertion, node, keyframe_node(id), submap.T_submap_keyframe[i],
             submap.insertion_information[i]);
    keyframes_.at(id).submap_ids.push_back(submap.id);
  }
  const int64_t id = submap.id;
  submaps_.emplace(id, std::move(submap));
}

void GlobalMapper::add_loop(const LoopConstraint& loop) {
  if (keyframes_.count(loop.keyframe_id) == 0 || submaps_.count(loop.submap_id) == 0) {
    throw std::invalid_argument("global mapper: loop keyframe " + std::to_string(loop.keyframe_id) +
                                " → submap " + std::to_string(loop.submap_id) +
                                " names an unknown node");
  }
  add_edge(io::MapEdgeKind::kLoop, submap_node(loop.submap_id), keyframe_node(loop.keyframe_id),
           loop.T_submap_keyframe, loop.information, options_.loop_loss);
  ++loops_;
}

backend::SolveReport GlobalMapper::optimize() {
  backend::SolveOptions solve;
  solve.max_iterations = options_.max_iterations;
  const backend::SolveReport report = graph_.solve(solve);
  ++summary_.optimizations;
  summary_.last_initial_chi2 = report.initial_chi2;
  summary_.last_final_chi2 = report.final_chi2;
  summary_.last_iterations = report.iterations;
  summary_.total_time_s += report.time_s;
  if (!keyframes_.empty()) {
    const auto& [id, entry] = *keyframes_.rbegin();
    T_map_odom_ =
        backend::compose(graph_.pose(keyframe_node(id)), backend::inverse(entry.T_odom_keyframe));
  }
  return report;
}

Pose2d GlobalMapper::T_map_keyframe(int64_t id) const {
  if (keyframes_.count(id) == 0) {
    throw std::invalid_argument("global mapper: no keyframe " + std::to_string(id));
  }
  return graph_.pose(keyframe_node(id));
}

Pose2d GlobalMapper::T_odom_keyframe(int64_t id) const {
  if (keyframes_.count(id) == 0) {
    throw std::invalid_argument("global mapper: no keyframe " + std::to_string(id));
  }
  return keyframes_.at(id).T_odom_keyframe;
}

Pose2d GlobalMapper::T_map_submap(int64_t id) const {
  if (submaps_.count(id) == 0) {
    throw std::invalid_argument("global mapper: no submap " + std::to_string(id));
  }
  return graph_.pose(submap_node(id));
}

io::GlobalMap GlobalMapper::global_map(std::vector<io::MapClass> classes) const {
  io::GlobalMap map;
  map.classes = std::move(classes);
  std::sort(map.classes.begin(), map.classes.end(),
            [](const io::MapClass& a, const io::MapClass& b) { return a.id < b.id; });
  for (const auto& [id, entry] : keyframes_) {
    io::MapKeyframe kf;
    kf.id = id;
    kf.stamp_ns = entry.stamp_ns;
    kf.T_map_keyframe = to_planar(graph_.pose(keyframe_node(id)));
    kf.T_odom_keyframe = to_planar(entry.T_odom_keyframe);
    kf.submap_ids = entry.submap_ids;
    map.keyframes.push_back(std::move(kf));
  }
  for (const auto& [id, submap] : submaps_) {
    io::MapSubmap s;
    s.id = id;
    s.T_map_submap = to_planar(graph_.pose(submap_node(id)));
    s.keyframe_ids = submap.keyframe_ids;
    s.points.reserve(submap.points.size());
    for (const avm_point& p : submap.points) {
      s.points.push_back({p.x, p.y, p.z, p.class_id});
    }
    map.submaps.push_back(std::move(s));
  }
  const auto& edges = graph_.edges();
  for (size_t i = 0; i < edges.size(); ++i) {
    const backend::Edge2d& e = edges[i];
    io::MapEdge edge;
    edge.kind = edge_kinds_[i];
    edge.from = node_ref(e.from);
    edge.to = node_ref(e.to);
    edge.T_from_to = to_planar(e.T_from_to);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c)
        edge.information[static_cast<size_t>(r * 3 + c)] = e.information(r, c);
    }
    edge.loss = loss_kind(e.loss.type);
    edge.loss_scale = e.loss.scale;
    map.edges.push_back(edge);
  }
  map.T_map_odom = to_planar(T_map_odom_);
  return map;
}

}  // namespace avm::mapping
