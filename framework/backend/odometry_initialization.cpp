// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The odometry-chain initialization and the name/dispatch functions of initialization.h.
#include <cstdlib>
#include <map>
#include <queue>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "framework/backend/initialization.h"

namespace avm::backend {
namespace {

template <typename Graph>
InitializationReport grow_spanning_tree(Graph* graph) {
  using Pose = typename Graph::Pose;
  std::map<NodeId, std::vector<std::size_t>> incident;
  for (std::size_t k = 0; k < graph->edges().size(); ++k) {
    incident[graph->edges()[k].from].push_back(k);
    incident[graph->edges()[k].to].push_back(k);
  }
  // (target id, |target − source|, edge index): the smallest target first, then the nearest
  // source, then file order.
  using Candidate = std::tuple<NodeId, NodeId, std::size_t>;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> queue;
  std::map<NodeId, bool> reached;
  auto push_neighbours = [&](NodeId id) {
    for (const std::size_t k : incident[id]) {
      const auto& edge = graph->edges()[k];
      const NodeId other = edge.from == id ? edge.to : edge.from;
      if (!reached[other]) {
        queue.emplace(other, std::llabs(other - id), k);
      }
    }
  };
  for (const NodeId id : graph->gauge_nodes()) {
    reached[id] = true;
  }
  for (const NodeId id : graph->gauge_nodes()) {
    push_neighbours(id);
  }
  InitializationReport report;
  while (!queue.empty()) {
    const auto [target, distance, k] = queue.top();
    queue.pop();
    if (reached[target]) {
      continue;
    }
    const auto& edge = graph->edges()[k];
    const Pose T_world_target = edge.to == target
                                    ? compose(graph->pose(edge.from), edge.T_from_to)
                                    : compose(graph->pose(edge.to), inverse(edge.T_from_to));
    graph->set_pose(target, T_world_target);
    reached[target] = true;
    ++report.initialized;
    push_neighbours(target);
  }
  for (const auto& node : graph->nodes()) {
    if (!reached[node.first]) {
      ++report.unreached;
    }
  }
  return report;
}

template <typename Graph>
InitializationReport dispatch(Initialization initialization, Graph* graph) {
  switch (initialization) {
    case Initialization::kOdometry:
      return initialize_odometry(graph);
    case Initialization::kChordal:
      return initialize_chordal(graph);
    case Initialization::kVertices:
      break;
  }
  return {};
}

}  // namespace

const char* initialization_name(Initialization initialization) {
  switch (initialization) {
    case Initialization::kVertices:
      return "vertices";
    case Initialization::kOdometry:
      return "odometry";
    case Initialization::kChordal:
      return "chordal";
  }
  return "?";
}

Initialization parse_initialization(const std::string& name) {
  for (const Initialization i :
       {Initialization::kVertices, Initialization::kOdometry, Initialization::kChordal}) {
    if (name == initialization_name(i)) {
      return i;
    }
  }
  throw std::invalid_argument("unknown initialization '" + name +
                              "' (expected vertices, odometry or chordal)");
}

InitializationReport initialize_odometry(PoseGraph2d* graph) { return grow_spanning_tree(graph); }
InitializationReport initialize_odometry(PoseGraph3d* graph) { return grow_spanning_tree(graph); }

InitializationReport initialize(Initialization initialization, PoseGraph2d* graph) {
  return dispatch(initialization, graph);
}

InitializationReport initialize(Initialization initialization, PoseGraph3d* graph) {
  return dispatch(initialization, graph);
}

}  // namespace avm::backend
