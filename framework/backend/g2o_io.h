// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Reading and writing pose graphs in g2o's text format (docs/pose-graph.md):
//   VERTEX_SE2 id x y θ
//   EDGE_SE2 from to x y θ  I11 I12 I13 I22 I23 I33
//   VERTEX_SE3:QUAT id x y z qx qy qz qw
//   EDGE_SE3:QUAT from to x y z qx qy qz qw  I11 I12 .. I16 I22 .. I66   (21 values)
//   FIX id [id ...]
// Information matrices are given upper-triangular, row by row, in the error's order (x, y, θ)
// or (x, y, z, qx, qy, qz). Blank lines and lines starting with '#' are skipped.
//
// Errors (G2oError, whose message starts "FILE:LINE: "): an unknown tag, a bad or missing or
// extra token, a non-finite value, a zero quaternion, an information matrix that is not positive
// definite, a duplicate vertex, an edge joining a node to itself or naming a vertex the file does
// not define (when it defines any), SE(2) and SE(3) records in one file. A file without vertices
// (CSAIL, manhattan) is accepted: its nodes are created at the identity, has_vertices is false,
// and an initialization (initialization.h) must follow. Warnings (the same "FILE:LINE: "
// prefix): a quaternion whose norm differs from 1 by more than 1e-3 is normalized (every quaternion
// is normalized).
#ifndef AVM_FRAMEWORK_BACKEND_G2O_IO_H_
#define AVM_FRAMEWORK_BACKEND_G2O_IO_H_

#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/backend/pose_graph_2d.h"
#include "framework/backend/pose_graph_3d.h"

namespace avm::backend {

class G2oError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct G2oGraph {
  int dimension = 0;  // 2 (graph_2d is filled) or 3 (graph_3d); 0 for an empty file
  PoseGraph2d graph_2d;
  PoseGraph3d graph_3d;
  bool has_vertices = false;  // false: nodes came from edges only, at the identity
  std::vector<std::string> warnings;
};

// Reads `path`; throws G2oError (also when the file cannot be opened).
G2oGraph read_g2o(const std::string& path);
// Parses `in`, naming it `name` in messages.
G2oGraph parse_g2o(std::istream& in, const std::string& name);

// Writes every node (in id order), FIX lines for the explicitly fixed nodes, and every edge, with
// 17 significant digits so that reading the output back gives the same doubles. Robust losses
// are not part of the format and are not written.
void write_g2o(const PoseGraph2d& graph, std::ostream& out);
void write_g2o(const PoseGraph3d& graph, std::ostream& out);
// Writes the graph of `g2o` (by its dimension) to `path`; throws G2oError when it cannot.
void write_g2o_file(const G2oGraph& g2o, const std::string& path);

}  // namespace avm::backend

#endif  // AVM_FRAMEWORK_BACKEND_G2O_IO_H_
