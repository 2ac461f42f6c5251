// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/backend/g2o_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <sstream>

namespace avm::backend {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const char* const kVertices =
    "VERTEX_SE2 0 0 0 0\n"
    "VERTEX_SE2 1 1 0 0\n";

std::string parse_error(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_g2o(in, "bad.g2o");
  } catch (const G2oError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(G2oIo, ReadsTheBenchmarkFiles) {
  const G2oGraph intel = read_g2o(AVM_TEST_DATA_DIR "/posegraph/intel.g2o");
  EXPECT_EQ(intel.dimension, 2);
  EXPECT_TRUE(intel.has_vertices);
  EXPECT_EQ(intel.graph_2d.nodes().size(), 1728u);
  EXPECT_EQ(intel.graph_2d.edges().size(), 2512u);
  const G2oGraph sphere = read_g2o(AVM_TEST_DATA_DIR "/posegraph/sphere2500.g2o");
  EXPECT_EQ(sphere.dimension, 3);
  EXPECT_EQ(sphere.graph_3d.nodes().size(), 2500u);
  EXPECT_EQ(sphere.graph_3d.edges().size(), 4949u);
  const G2oGraph csail = read_g2o(AVM_TEST_DATA_DIR "/posegraph/CSAIL.g2o");
  EXPECT_FALSE(csail.has_vertices);  // edges only: nodes come from the edges
  EXPECT_EQ(csail.graph_2d.nodes().size(), 1045u);
  EXPECT_EQ(csail.graph_2d.edges().size(), 1172u);
}

TEST(G2oIo, InformationIsUpperTriangularRowByRow) {
  std::istringstream in(std::string(kVertices) + "EDGE_SE2 0 1 1 0 0 11 12 13 22 23 33\n");
  const G2oGraph g = parse_g2o(in, "x.g2o");
  Eigen::Matrix3d expected;
  expected << 11, 12, 13, 12, 22, 23, 13, 23, 33;
  EXPECT_EQ(g.graph_2d.edges()[0].information, expected);
}

TEST(G2oIo, MalformedLinesNameFileAndLine) {
  EXPECT_THAT(parse_error(std::string(kVertices) + "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 abc\n"),
              StartsWith("bad.g2o:3: EDGE_SE2 value 11: 'abc' is not a finite number"));
  EXPECT_THAT(parse_error("VERTEX_SE2 0 0 0 0\nVERTEX_XYZ 1 0 0\n"),
              StartsWith("bad.g2o:2: unknown tag 'VERTEX_XYZ'"));
  EXPECT_THAT(parse_error(std::string(kVertices) + "\n# c\nEDGE_SE2 0 1 1 0 0 1 0 0 -1 0 1\n"),
              StartsWith("bad.g2o:5: EDGE_SE2: information matrix is not positive definite"));
  EXPECT_THAT(parse_error("VERTEX_SE2 0 0 0\n"),
              StartsWith("bad.g2o:1: VERTEX_SE2 needs 4 values after the tag, found 3"));
  EXPECT_THAT(parse_error("VERTEX_SE2 x 0 0 0\n"),
              StartsWith("bad.g2o:1: VERTEX_SE2 value 1: 'x' is not an integer id"));
  EXPECT_THAT(parse_error(std::string(kVertices) + "EDGE_SE2 0 7 1 0 0 1 0 0 1 0 1\n"),
              StartsWith("bad.g2o:3: edge names vertex 7, which the file does not define"));
  EXPECT_THAT(parse_error(std::string(kVertices) + "VERTEX_SE2 1 0 0 0\n"),
              StartsWith("bad.g2o:3: vertex 1 is defined twice"));
  EXPECT_THAT(parse_error(std::string(kVertices) + "VERTEX_SE3:QUAT 2 0 0 0 0 0 0 1\n"),
              StartsWith("bad.g2o:3: SE(2) records (from line 1) and SE(3) records"));
  EXPECT_THAT(parse_error("VERTEX_SE3:QUAT 2 0 0 0 0 0 0 0\n"),
              StartsWith("bad.g2o:1: VERTEX_SE3:QUAT: the quaternion is zero"));
  EXPECT_THAT(parse_error(std::string(kVertices) + "EDGE_SE2 0 1 1 0 nan 1 0 0 1 0 1\n"),
              HasSubstr("bad.g2o:3:"));
  EXPECT_THAT(parse_error(std::string(kVertices) + "EDGE_SE2 1 1 1 0 0 1 0 0 1 0 1\n"),
              StartsWith("bad.g2o:3: edge 1->1 joins a node to itself"));
}

TEST(G2oIo, MissingFileIsAnError) { EXPECT_THROW(read_g2o("/no/such/file.g2o"), G2oError); }

TEST(G2oIo, UnnormalizedQuaternionIsAWarning) {
  std::istringstream in("VERTEX_SE3:QUAT 0 0 0 0 0 0 0 2\n");
  const G2oGraph g = parse_g2o(in, "w.g2o");
  ASSERT_EQ(g.warnings.size(), 1u);
  EXPECT_THAT(g.warnings[0], StartsWith("w.g2o:1: quaternion norm 2"));
  EXPECT_DOUBLE_EQ(g.graph_3d.pose(0).q.w(), 1.0);
}

TEST(G2oIo, WriterRoundTripsExactly) {
  for (const char* name : {"intel", "smallGrid3D"}) {
    const G2oGraph a = read_g2o(std::string(AVM_TEST_DATA_DIR "/posegraph/") + name + ".g2o");
    std::ostringstream first;
    if (a.dimension == 2) {
      write_g2o(a.graph_2d, first);
    } else {
      write_g2o(a.graph_3d, first);
    }
    std::istringstream in(first.str());
    const G2oGraph b = parse_g2o(in, "roundtrip.g2o");
    std::ostringstream second;
    if (b.dimension == 2) {
      write_g2o(b.graph_2d, second);
    } else {
      write_g2o(b.graph_3d, second);
    }
    EXPECT_EQ(first.str(), second.str()) << name;
    if (a.dimension == 2) {
      EXPECT_EQ(a.graph_2d.chi2(), b.graph_2d.chi2()) << name;
    } else {
      EXPECT_EQ(a.graph_3d.chi2(), b.graph_3d.chi2()) << name;
    }
  }
}

TEST(G2oIo, FixLinesSetTheGauge) {
  std::istringstream in(std::string(kVertices) + "FIX 1\n");
  const G2oGraph g = parse_g2o(in, "f.g2o");
  EXPECT_EQ(g.graph_2d.gauge_nodes(), std::set<NodeId>{1});
  std::ostringstream out;
  write_g2o(g.graph_2d, out);
  EXPECT_THAT(out.str(), HasSubstr("FIX 1\n"));
}

}  // namespace
}  // namespace avm::backend
