// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/backend/g2o_io.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

namespace avm::backend {
namespace {

// One record, kept until the whole file is read: vertices may follow the edges naming them.
struct Record {
  int line = 0;
  std::string tag;
  std::vector<std::string> fields;  // after the tag
};

class Parser {
 public:
  Parser(std::string name, const Record& record) : name_(std::move(name)), record_(record) {}

  [[noreturn]] void fail(const std::string& message) const { throw G2oError(location() + message); }
  std::string location() const { return name_ + ":" + std::to_string(record_.line) + ": "; }

  void expect_fields(std::size_t count) const {
    if (record_.fields.size() != count) {
      fail(record_.tag + " needs " + std::to_string(count) + " values after the tag, found " +
           std::to_string(record_.fields.size()));
    }
  }

  NodeId id(std::size_t k) const {
    const std::string& token = record_.fields[k];
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(token.c_str(), &end, 10);
    if (token.empty() || *end != '\0' || errno == ERANGE) {
      fail(record_.tag + " value " + std::to_string(k + 1) + ": '" + token +
           "' is not an integer id");
    }
    return value;
  }

  double number(std::size_t k) const {
    const std::string& token = record_.fields[k];
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (token.empty() || *end != '\0' || !std::isfinite(value)) {
      fail(record_.tag + " value " + std::to_string(k + 1) + ": '" + token +
           "' is not a finite number");
    }
    return value;
  }

  template <int kDim>
  Eigen::Matrix<double, kDim, kDim> information(std::size_t first) const {
    Eigen::Matrix<double, kDim, kDim> m;
    std::size_t k = first;
    for (int r = 0; r < kDim; ++r) {
      for (int c = r; c < kDim; ++c) {
        m(r, c) = m(c, r) = number(k++);
      }
    }
    const std::string problem = information_problem<kDim>(m);
    if (!problem.empty()) {
      fail(record_.tag + ": " + problem);
    }
    return m;
  }

  Eigen::Quaterniond quaternion(std::size_t first, std::vector<std::string>* warnings) const {
    // g2o order qx qy qz qw; Eigen's constructor takes w first.
    Eigen::Quaterniond q(number(first + 3), number(first), number(first + 1), number(first + 2));
    const double norm = q.norm();
    if (!(norm > 1e-12)) {
      fail(record_.tag + ": the quaternion is zero");
    }
    if (std::abs(norm - 1.0) > 1e-3) {
      warnings->push_back(location() + "quaternion norm " + std::to_string(norm) +
                          " normalized to 1");
    }
    // Left as written when unit to rounding, so that writing and reading back is exact.
    return std::abs(norm - 1.0) > 1e-15 ? Eigen::Quaterniond(q.coeffs() / norm) : q;
  }

 private:
  std::string name_;
  const Record& record_;
};

const std::set<std::string> kTags2d = {"VERTEX_SE2", "EDGE_SE2"};
const std::set<std::string> kTags3d = {"VERTEX_SE3:QUAT", "EDGE_SE3:QUAT"};

template <typename Graph>
void add_edge_checked(const Parser& parser, Graph* graph, const typename Graph::Edge& edge,
                      bool create_nodes) {
  for (const NodeId id : {edge.from, edge.to}) {
    if (!graph->has_node(id)) {
      if (!create_nodes) {
        parser.fail("edge names vertex " + std::to_string(id) + ", which the file does not define");
      }
      graph->add_node(id, typename Graph::Pose());
    }
  }
  try {
    graph->add_edge(edge);
  } catch (const std::invalid_argument& e) {
    parser.fail(e.what());
  }
}

void build(const std::string& name, const std::vector<Record>& records, G2oGraph* out) {
  for (const Record& r : records) {
    const Parser parser(name, r);
    if (r.tag == "VERTEX_SE2") {
      parser.expect_fields(4);
      const NodeId id = parser.id(0);
      if (out->graph_2d.has_node(id)) {
        parser.fail("vertex " + std::to_string(id) + " is defined twice");
      }
      out->graph_2d.add_node(id, Pose2d{parser.number(1), parser.number(2), parser.number(3)});
    } else if (r.tag == "VERTEX_SE3:QUAT") {
      parser.expect_fields(8);
      const NodeId id = parser.id(0);
      if (out->graph_3d.has_node(id)) {
        parser.fail("vertex " + std::to_string(id) + " is defined twice");
      }
      Pose3d pose;
      pose.t = Eigen::Vector3d(parser.number(1), parser.number(2), parser.number(3));
      pose.q = parser.quaternion(4, &out->warnings);
      out->graph_3d.add_node(id, pose);
    }
  }
  const bool create_nodes = !out->has_vertices;
  for (const Record& r : records) {
    const Parser parser(name, r);
    if (r.tag == "EDGE_SE2") {
      parser.expect_fields(11);
      Edge2d edge;
      edge.from = parser.id(0);
      edge.to = parser.id(1);
      edge.T_from_to = Pose2d{parser.number(2), parser.number(3), parser.number(4)};
      edge.information = parser.information<3>(5);
      add_edge_checked(parser, &out->graph_2d, edge, create_nodes);
    } else if (r.tag == "EDGE_SE3:QUAT") {
      parser.expect_fields(30);
      Edge3d edge;
      edge.from = parser.id(0);
      edge.to = parser.id(1);
      edge.T_from_to.t = Eigen::Vector3d(parser.number(2), parser.number(3), parser.number(4));
      edge.T_from_to.q = parser.quaternion(5, &out->warnings);
      edge.information = parser.information<6>(9);
      add_edge_checked(parser, &out->graph_3d, edge, create_nodes);
    }
  }
  for (const Record& r : records) {
    if (r.tag != "FIX") {
      continue;
    }
    const Parser parser(name, r);
    if (r.fields.empty()) {
      parser.fail("FIX needs at least one vertex id");
    }
    for (std::size_t k = 0; k < r.fields.size(); ++k) {
      const NodeId id = parser.id(k);
      const bool known =
          out->dimension == 3 ? out->graph_3d.has_node(id) : out->graph_2d.has_node(id);
      if (!known) {
        parser.fail("FIX names vertex " + std::to_string(id) + ", which the file does not define");
      }
      if (out->dimension == 3) {
        out->graph_3d.set_fixed(id);
      } else {
        out->graph_2d.set_fixed(id);
      }
    }
  }
}

template <int kDim>
void write_information(const Eigen::Matrix<double, kDim, kDim>& m, std::ostream& out) {
  for (int r = 0; r < kDim; ++r) {
    for (int c = r; c < kDim; ++c) {
      out << ' ' << m(r, c);
    }
  }
}

template <typename Graph>
void write_fixed(const Graph& graph, std::ostream& out) {
  for (const NodeId id : graph.fixed_nodes()) {
    out << "FIX " << id << '\n';
  }
}

}  // namespace

G2oGraph parse_g2o(std::istream& in, const std::string& name) {
  std::vector<Record> records;
  G2oGraph out;
  std::string line;
  int number = 0;
  int first_line_2d = 0;
  int first_line_3d = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream tokens(line);
    Record record;
    record.line = number;
    if (!(tokens >> record.tag) || record.tag[0] == '#') {
      continue;
    }
    for (std::string token; tokens >> token;) {
      record.fields.push_back(token);
    }
    const Parser parser(name, record);
    if (kTags2d.count(record.tag) != 0) {
      first_line_2d = first_line_2d == 0 ? number : first_line_2d;
    } else if (kTags3d.count(record.tag) != 0) {
      first_line_3d = first_line_3d == 0 ? number : first_line_3d;
    } else if (record.tag != "FIX") {
      parser.fail("unknown tag '" + record.tag +
                  "' (supported: VERTEX_SE2, EDGE_SE2, VERTEX_SE3:QUAT, EDGE_SE3:QUAT, FIX)");
    }
    if (first_line_2d != 0 && first_line_3d != 0) {
      parser.fail("SE(2) records (from line " + std::to_string(first_line_2d) +
                  ") and SE(3) records (from line " + std::to_string(first_line_3d) +
                  ") in one file");
    }
    if (record.tag.rfind("VERTEX_", 0) == 0) {
      out.has_vertices = true;
    }
    records.push_back(std::move(record));
  }
  if (in.bad()) {
    throw G2oError(name + ": read error");
  }
  out.dimension = first_line_3d != 0 ? 3 : (first_line_2d != 0 ? 2 : 0);
  build(name, records, &out);
  return out;
}

G2oGraph read_g2o(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw G2oError(path + ": cannot open for reading");
  }
  return parse_g2o(in, path);
}

void write_g2o(const PoseGraph2d& graph, std::ostream& out) {
  out << std::setprecision(17);
  for (const auto& [id, p] : graph.nodes()) {
    out << "VERTEX_SE2 " << id << ' ' << p.x << ' ' << p.y << ' ' << p.theta << '\n';
  }
  write_fixed(graph, out);
  for (const Edge2d& e : graph.edges()) {
    out << "EDGE_SE2 " << e.from << ' ' << e.to << ' ' << e.T_from_to.x << ' ' << e.T_from_to.y
        << ' ' << e.T_from_to.theta;
    write_information<3>(e.information, out);
    out << '\n';
  }
}

void write_g2o(const PoseGraph3d& graph, std::ostream& out) {
  out << std::setprecision(17);
  auto write_pose = [&out](const Pose3d& p) {
    out << p.t.x() << ' ' << p.t.y() << ' ' << p.t.z() << ' ' << p.q.x() << ' ' << p.q.y() << ' '
        << p.q.z() << ' ' << p.q.w();
  };
  for (const auto& [id, p] : graph.nodes()) {
    out << "VERTEX_SE3:QUAT " << id << ' ';
    write_pose(p);
    out << '\n';
  }
  write_fixed(graph, out);
  for (const Edge3d& e : graph.edges()) {
    out << "EDGE_SE3:QUAT " << e.from << ' ' << e.to << ' ';
    write_pose(e.T_from_to);
    write_information<6>(e.information, out);
    out << '\n';
  }
}

void write_g2o_file(const G2oGraph& g2o, const std::string& path) {
  std::ofstream out(path);
  if (!out) {
    throw G2oError(path + ": cannot open for writing");
  }
  if (g2o.dimension == 3) {
    write_g2o(g2o.graph_3d, out);
  } else {
    write_g2o(g2o.graph_2d, out);
  }
  out.flush();
  if (!out) {
    throw G2oError(path + ": write failed");
  }
}

}  // namespace avm::backend
