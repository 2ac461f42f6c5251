// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The pose-graph core (docs/pose-graph.md): nodes are poses T_world_node, edges relative-pose
// measurements T_from_to with a full information matrix, optionally under a robust loss.
// PoseGraph2d (SE(2): x, y, yaw) and PoseGraph3d (SE(3): translation + unit quaternion) share
// this storage; their solve() lives in pose_graph_2d.cpp and pose_graph_3d.cpp.
//
// Chi-square is g2o's: χ² = Σ eᵀ Ω e over the edges, with e = t2v(Z⁻¹ (X_from⁻¹ X_to)) as defined
// in pose_graph_2d.h / pose_graph_3d.h. Ceres reports ½ Σ ‖r‖², so χ² = 2 × its cost.
//
// Gauge: the nodes marked fixed are held constant; when none is marked, solve() fixes the node
// with the smallest id. Incremental use: nodes and edges may be added between solves; each solve
// starts from the current estimates (the Ceres problem is rebuilt per solve, which costs far less
// than the solve itself).
//
// Thread-safety: none; one graph is used from one thread at a time. solve() uses at most
// SolveOptions::num_threads threads; 1 (the default) gives bit-identical results run to run.
#ifndef AVM_FRAMEWORK_BACKEND_POSE_GRAPH_H_
#define AVM_FRAMEWORK_BACKEND_POSE_GRAPH_H_

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/backend/solve_options.h"

namespace avm::backend {

using NodeId = std::int64_t;

// A robust loss ρ applied to an edge's squared residual s = eᵀΩe (Ceres' HuberLoss and
// CauchyLoss): Huber ρ(s) = s for s ≤ a², 2a√s − a² beyond; Cauchy ρ(s) = a² log(1 + s/a²).
enum class RobustLossType { kNone, kHuber, kCauchy };

struct RobustLoss {
  RobustLossType type = RobustLossType::kNone;
  double scale = 1.0;  // a, in units of the whitened residual (√χ² of one edge) [-]
};

// Returns "" when `information` is symmetric positive definite, else what is wrong with it.
template <int kDim>
std::string information_problem(const Eigen::Matrix<double, kDim, kDim>& information) {
  if (!information.allFinite()) {
    return "information matrix has a non-finite entry";
  }
  const double asymmetry = (information - information.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-9 * std::max(1.0, information.cwiseAbs().maxCoeff())) {
    return "information matrix is not symmetric";
  }
  const Eigen::LLT<Eigen::Matrix<double, kDim, kDim>> llt(information);
  if (llt.info() != Eigen::Success) {
    return "information matrix is not positive definite";
  }
  return "";
}

// Storage shared by the SE(2) and SE(3) graphs. PoseT is the node pose type, kTangentDim the
// dimension of the edge error (3 for SE(2), 6 for SE(3)).
template <typename PoseT, int kTangentDim>
class PoseGraph {
 public:
  using Pose = PoseT;
  using Information = Eigen::Matrix<double, kTangentDim, kTangentDim>;  // symmetric, PD

  struct Edge {
    NodeId from = 0;
    NodeId to = 0;
    Pose T_from_to;                                     // the measurement Z
    Information information = Information::Identity();  // Ω, in the error's tangent order
    RobustLoss loss;
  };

  static constexpr int kErrorDim = kTangentDim;

  // Adds node `id` at pose T_world_node. Throws std::invalid_argument when the id exists.
  void add_node(NodeId id, const Pose& T_world_node) {
    if (!nodes_.emplace(id, T_world_node).second) {
      throw std::invalid_argument("node " + std::to_string(id) + " already exists");
    }
  }

  // Adds an edge and returns its index. Throws std::invalid_argument when a node is missing,
  // from == to, or the information matrix is not symmetric positive definite.
  std::size_t add_edge(const Edge& edge) {
    for (const NodeId id : {edge.from, edge.to}) {
      if (nodes_.count(id) == 0) {
        throw std::invalid_argument("edge " + std::to_string(edge.from) + "->" +
                                    std::to_string(edge.to) + ": no node " + std::to_string(id));
      }
    }
    if (edge.from == edge.to) {
      throw std::invalid_argument("edge " + std::to_string(edge.from) + "->" +
                                  std::to_string(edge.to) + " joins a node to itself");
    }
    const std::string problem = information_problem<kTangentDim>(edge.information);
    if (!problem.empty()) {
      throw std::invalid_argument("edge " + std::to_string(edge.from) + "->" +
                                  std::to_string(edge.to) + ": " + problem);
    }
    if (edge.loss.type != RobustLossType::kNone && !(edge.loss.scale > 0.0)) {
      throw std::invalid_argument("edge " + std::to_string(edge.from) + "->" +
                                  std::to_string(edge.to) + ": robust loss scale must be > 0");
    }
    edges_.push_back(edge);
    return edges_.size() - 1;
  }

  // Holds node `id` constant in solve() (the gauge). Throws std::invalid_argument if unknown.
  void set_fixed(NodeId id, bool fixed = true) {
    if (nodes_.count(id) == 0) {
      throw std::invalid_argument("set_fixed: no node " + std::to_string(id));
    }
    if (fixed) {
      fixed_.insert(id);
    } else {
      fixed_.erase(id);
    }
  }

  bool has_node(NodeId id) const { return nodes_.count(id) != 0; }
  const Pose& pose(NodeId id) const { return nodes_.at(id); }
  void set_pose(NodeId id, const Pose& T_world_node) { nodes_.at(id) = T_world_node; }
  const std::map<NodeId, Pose>& nodes() const { return nodes_; }
  const std::vector<Edge>& edges() const { return edges_; }
  const std::set<NodeId>& fixed_nodes() const { return fixed_; }

  // The nodes solve() holds constant: fixed_nodes(), or the smallest id when none is marked.
  std::set<NodeId> gauge_nodes() const {
    if (!fixed_.empty() || nodes_.empty()) {
      return fixed_;
    }
    return {nodes_.begin()->first};
  }

  // g2o's χ² = Σ eᵀΩe at the current estimates, without robust losses; edge_error() is the
  // overload for the pose type (pose_graph_2d.h, pose_graph_3d.h), found by argument lookup.
  double chi2() const {
    double sum = 0.0;
    for (const Edge& edge : edges_) {
      const auto e = edge_error(edge, nodes_.at(edge.from), nodes_.at(edge.to));
      sum += e.dot(edge.information * e);
    }
    return sum;
  }

  // Minimizes options.objective from the current estimates and writes the result back.
  // Throws std::invalid_argument when options are invalid (validate_solve_options()).
  SolveReport solve(const SolveOptions& options = SolveOptions());

 private:
  std::map<NodeId, Pose> nodes_;
  std::vector<Edge> edges_;
  std::set<NodeId> fixed_;
};

}  // namespace avm::backend

#endif  // AVM_FRAMEWORK_BACKEND_POSE_GRAPH_H_
