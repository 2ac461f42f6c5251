// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include "framework/backend/initialization.h"
#include "framework/backend/se_sync_objective.h"

namespace avm::backend {
namespace {

// What the generic solver needs of an SE(D) graph.
template <int D>
struct Frame {
  Eigen::Matrix<double, D, D> R;
  Eigen::Matrix<double, D, 1> t;
};

Frame<2> frame_of(const Pose2d& p) {
  return {Eigen::Rotation2Dd(p.theta).toRotationMatrix(), Eigen::Vector2d(p.x, p.y)};
}
Frame<3> frame_of(const Pose3d& p) { return {p.q.normalized().toRotationMatrix(), p.t}; }

Pose2d pose_of(const Frame<2>& f) {
  return {f.t.x(), f.t.y(), wrap_angle(std::atan2(f.R(1, 0), f.R(0, 0)))};
}
Pose3d pose_of(const Frame<3>& f) {
  Pose3d p;
  p.t = f.t;
  p.q = Eigen::Quaterniond(f.R).normalized();
  return p;
}

// The nearest rotation to M in the Frobenius norm.
template <int D>
Eigen::Matrix<double, D, D> project_to_rotation(const Eigen::Matrix<double, D, D>& M) {
  Eigen::JacobiSVD<Eigen::Matrix<double, D, D>> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix<double, D, D> S = Eigen::Matrix<double, D, D>::Identity();
  S(D - 1, D - 1) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * S * svd.matrixV().transpose();
}

// Normal equations H V = B over the free nodes' D×C blocks V_i, the fixed nodes' blocks moved to
// the right-hand side as they are added.
template <int D, int C>
class BlockSystem {
 public:
  using Block = Eigen::Matrix<double, D, D>;
  using Value = Eigen::Matrix<double, D, C>;

  BlockSystem(const std::map<NodeId, int>& index, const std::map<NodeId, Value>& fixed)
      : index_(index), fixed_(fixed), rhs_(Eigen::MatrixXd::Zero(D * index.size(), C)) {}

  // H(row, col) += block.
  void add(NodeId row, NodeId col, const Block& block) {
    const auto r = index_.find(row);
    if (r == index_.end()) {
      return;  // a fixed node's equation is not solved for
    }
    const auto c = index_.find(col);
    if (c == index_.end()) {
      rhs_.template block<D, C>(D * r->second, 0) -= block * fixed_.at(col);
      return;
    }
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j < D; ++j) {
        triplets_.emplace_back(D * r->second + i, D * c->second + j, block(i, j));
      }
    }
  }

  // B(row) += value.
  void add_rhs(NodeId row, const Value& value) {
    const auto r = index_.find(row);
    if (r != index_.end()) {
      rhs_.template block<D, C>(D * r->second, 0) += value;
    }
  }

  Eigen::MatrixXd solve(const char* step) const {
    Eigen::SparseMatrix<double> H(rhs_.rows(), rhs_.rows());
    H.setFromTriplets(triplets_.begin(), triplets_.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(H);
    if (ldlt.info() != Eigen::Success) {
      throw std::runtime_error(std::string("chordal initialization: the ") + step +
                               " system cannot be factorized");
    }
    return ldlt.solve(rhs_);
  }

 private:
  const std::map<NodeId, int>& index_;
  const std::map<NodeId, Value>& fixed_;
  std::vector<Eigen::Triplet<double>> triplets_;
  Eigen::MatrixXd rhs_;
};

// The nodes connected to the gauge through edges.
template <typename Graph>
std::set<NodeId> connected_to_gauge(const Graph& graph) {
  std::map<NodeId, std::vector<NodeId>> neighbours;
  for (const auto& edge : graph.edges()) {
    neighbours[edge.from].push_back(edge.to);
    neighbours[edge.to].push_back(edge.from);
  }
  std::set<NodeId> seen = graph.gauge_nodes();
  std::vector<NodeId> stack(seen.begin(), seen.end());
  while (!stack.empty()) {
    const NodeId id = stack.back();
    stack.pop_back();
    for (const NodeId n : neighbours[id]) {
      if (seen.insert(n).second) {
        stack.push_back(n);
      }
    }
  }
  return seen;
}

template <int D, typename Graph>
InitializationReport chordal(Graph* graph) {
  using Matrix = Eigen::Matrix<double, D, D>;
  using Vector = Eigen::Matrix<double, D, 1>;
  const std::set<NodeId> gauge = graph->gauge_nodes();
  const std::set<NodeId> connected = connected_to_gauge(*graph);
  std::map<NodeId, int> index;
  std::map<NodeId, Frame<D>> frames;
  for (const NodeId id : connected) {
    frames[id] = frame_of(graph->pose(id));
    if (gauge.count(id) == 0) {
      const int next = static_cast<int>(index.size());
      index[id] = next;
    }
  }
  InitializationReport report;
  report.unreached = static_cast<int>(graph->nodes().size() - connected.size());
  if (index.empty()) {
    return report;
  }
  std::vector<const typename Graph::Edge*> edges;
  for (const auto& edge : graph->edges()) {
    if (connected.count(edge.from) != 0) {
      edges.push_back(&edge);
    }
  }

  // Rotations: V_i = R_iᵀ, residual (R_to − R_from R_Z)ᵀ = V_to − R_Zᵀ V_from.
  std::map<NodeId, Matrix> fixed_rotations;
  for (const NodeId id : gauge) {
    fixed_rotations[id] = frames.at(id).R.transpose();
  }
  BlockSystem<D, D> rotations(index, fixed_rotations);
  for (const auto* edge : edges) {
    const double kappa = se_sync_weights(edge->information).kappa;
    const Matrix R_z = frame_of(edge->T_from_to).R;
    rotations.add(edge->from, edge->from, kappa * Matrix::Identity());
    rotations.add(edge->to, edge->to, kappa * Matrix::Identity());
    rotations.add(edge->from, edge->to, -kappa * R_z);
    rotations.add(edge->to, edge->from, -kappa * R_z.transpose());
  }
  const Eigen::MatrixXd V = rotations.solve("rotation");
  for (const auto& [id, k] : index) {
    frames[id].R = project_to_rotation<D>(V.template block<D, D>(D * k, 0).transpose());
  }

  // Translations: residual t_to − t_from − R_from t_Z, weight W = R Ω_tt Rᵀ with R = R_from R_Z
  // (g2o's translation error lives in Z's frame).
  std::map<NodeId, Vector> fixed_translations;
  for (const NodeId id : gauge) {
    fixed_translations[id] = frames.at(id).t;
  }
  BlockSystem<D, 1> translations(index, fixed_translations);
  for (const auto* edge : edges) {
    const Frame<D> z = frame_of(edge->T_from_to);
    const Matrix R = frames.at(edge->from).R * z.R;
    const Matrix W = R * edge->information.template topLeftCorner<D, D>() * R.transpose();
    const Vector c = frames.at(edge->from).R * z.t;
    translations.add(edge->from, edge->from, W);
    translations.add(edge->to, edge->to, W);
    translations.add(edge->from, edge->to, -W);
    translations.add(edge->to, edge->from, -W);
    translations.add_rhs(edge->from, -W * c);
    translations.add_rhs(edge->to, W * c);
  }
  const Eigen::MatrixXd t = translations.solve("translation");
  for (const auto& [id, k] : index) {
    frames[id].t = t.template block<D, 1>(D * k, 0);
    graph->set_pose(id, pose_of(frames.at(id)));
    ++report.initialized;
  }
  return report;
}

}  // namespace

InitializationReport initialize_chordal(PoseGraph2d* graph) { return chordal<2>(graph); }
InitializationReport initialize_chordal(PoseGraph3d* graph) { return chordal<3>(graph); }

}  // namespace avm::backend
