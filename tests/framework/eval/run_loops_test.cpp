// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Loop precision and recall of a run directory (framework/eval/run_loops.h) on a hand-built
// run: out 60 m along x and back on the same line, keyframes every metre, submaps of 10
// keyframes starting every 5. Its opportunities, loops, anchors and verdicts are counted by
// hand.
#include "framework/eval/run_loops.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "framework/io/map_file.h"
#include "framework/io/run_directory.h"
#include "framework/io/stamped_pose.h"

namespace avm::eval {
namespace {

namespace fs = std::filesystem;

constexpr int kOut = 60;  // keyframes 0..60 go out along +x, 61..120 come back

// The true position of keyframe i [m] and its heading.
double x_of(int i) { return i <= kOut ? i : 2 * kOut - i; }
double yaw_of(int i) { return i <= kOut ? 0.0 : M_PI; }
int64_t stamp_of(int i) { return 1'000'000'000LL * (i + 1); }

class RunLoopsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test and process: CTest runs this suite's tests in parallel.
    dir_ = fs::temp_directory_path() /
           ("avm_run_loops_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    const io::RunDirectory run = io::RunDirectory::create(dir_);
    run.write_json(io::kRunManifestFile, {{"test", true}});
    io::GlobalMap map;
    map.classes = {{0, "background", 0.0}, {1, "lane_line", 0.1}};
    const int last = 2 * kOut;
    for (int s = 0; 5 * s + 9 <= last; ++s) {
      io::MapSubmap submap;
      submap.id = s;
      submap.T_map_submap = {x_of(5 * s), 0.0, yaw_of(5 * s)};
      for (int i = 5 * s; i < 5 * s + 10; ++i) submap.keyframe_ids.push_back(i);
      map.submaps.push_back(submap);
    }
    std::vector<io::StampedPose> truth;
    for (int i = 0; i <= last; ++i) {
      io::MapKeyframe k;
      k.id = i;
      k.stamp_ns = stamp_of(i);
      k.T_map_keyframe = {x_of(i), 0.0, yaw_of(i)};
      k.T_odom_keyframe = k.T_map_keyframe;
      for (const io::MapSubmap& s : map.submaps) {
        if (i >= s.keyframe_ids.front() && i <= s.keyframe_ids.back()) k.submap_ids.push_back(s.id);
      }
      map.keyframes.push_back(k);
      io::StampedPose p;
      p.stamp_ns = stamp_of(i);
      p.p_ref_body = {x_of(i), 0.0, 0.0};
      p.q_ref_body = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_of(i), Eigen::Vector3d::UnitZ()));
      truth.push_back(p);
    }
    io::save_map(map, dir_ / "map.avmmap");
    run.write_trajectory("truth/trajectory.tum", truth, {"truth"});
  }
  void TearDown() override { fs::remove_all(dir_); }

  // One loops.csv row: keyframe k against submap s with T_submap_keyframe (x, y, yaw).
  static std::string row(int k, int s, bool accepted, double x, double y, double yaw) {
    return std::to_string(k) + ",0," + std::to_string(s) + "," + (accepted ? "1" : "0") +
           ",1.0,1,1,0.5,0.8," + std::to_string(x) + "," + std::to_string(y) + "," +
           std::to_string(yaw) + ",reason\n";
  }
  void write_loops(const std::string& rows) const {
    std::ofstream(dir_ / "loops.csv")
        << "# comment\nkeyframe,stamp,submap,accepted,distance_m,keyframe_prescore,"
           "submap_prescore,coarse_score,score,x,y,yaw,reason\n"
        << rows;
  }

  fs::path dir_;
};

TEST_F(RunLoopsTest, CountsOpportunitiesFromTruthAlone) {
  write_loops("");
  const RunLoopEvaluation e = evaluate_run_loops(dir_);
  // The definition, by brute force: keyframe i is an opportunity when some submap whose last
  // keyframe (5s + 9) is >= 50 m of path behind it (1 m per keyframe) has a keyframe within
  // 2 m of it. Only keyframes on the way back qualify.
  size_t expected = 0;
  for (int i = 0; i <= 2 * kOut; ++i) {
    bool opportunity = false;
    for (int s = 0; 5 * s + 9 <= 2 * kOut; ++s) {
      if (i - (5 * s + 9) < 50) continue;
      for (int j = 5 * s; j < 5 * s + 10; ++j) {
        opportunity = opportunity || std::fabs(x_of(j) - x_of(i)) <= 2.0;
      }
    }
    expected += opportunity ? 1 : 0;
  }
  EXPECT_GT(expected, 30U);
  EXPECT_EQ(e.truth.opportunities, expected);
  EXPECT_EQ(e.keyframes, 121U);
  EXPECT_EQ(e.candidates, 0U);
  EXPECT_TRUE(std::isnan(e.truth.precision));
  EXPECT_EQ(e.truth.recall, 0.0);
}

TEST_F(RunLoopsTest, JudgesEachRowAgainstTheSubmapOriginWithoutInsertionEdges) {
  // Keyframe 100 (x = 20, heading π) against submap 3 (origin keyframe 15, x = 15, heading 0):
  // T_submap_keyframe = (5, 0, π).
  write_loops(row(100, 3, true, 5.0, 0.0, M_PI) +        // true, accepted
              row(101, 3, true, 4.0 + 0.5, 0.0, M_PI) +  // 0.5 m off: false, accepted
              row(102, 3, false, 3.0, 0.0, M_PI));       // true, rejected
  const RunLoopEvaluation e = evaluate_run_loops(dir_);
  ASSERT_EQ(e.truth.verdicts.size(), 3U);
  EXPECT_TRUE(e.truth.verdicts[0].is_true);
  EXPECT_FALSE(e.truth.verdicts[1].is_true);
  EXPECT_NEAR(e.truth.verdicts[1].translation_error_m, 0.5, 1e-6);
  EXPECT_TRUE(e.truth.verdicts[2].is_true);
  EXPECT_EQ(e.truth.accepted, 2U);
  EXPECT_EQ(e.truth.true_accepted, 1U);
  EXPECT_EQ(e.truth.true_rejected, 1U);
  EXPECT_DOUBLE_EQ(e.truth.precision, 0.5);
  EXPECT_EQ(e.truth.recalled_keyframes, 1U);
  EXPECT_NEAR(e.truth.recall, 1.0 / static_cast<double>(e.truth.opportunities), 1e-12);
  EXPECT_THAT(to_string(e), ::testing::StartsWith("2 accepted, 1 true (precision 0.500); recall "));

  // loop_verdicts.csv: one row per candidate, in loops.csv's order, with the score and errors.
  write_loop_verdicts(e, dir_ / "loop_verdicts.csv");
  std::ifstream in(dir_ / "loop_verdicts.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  }
  ASSERT_EQ(lines.size(), 4U);
  EXPECT_EQ(lines[0],
            "keyframe,stamp,submap,accepted,score,translation_error_m,yaw_error_deg,true,"
            "anchor_keyframe,origin_translation_error_m,origin_yaw_error_deg,origin_true");
  // Without insertion edges (this map has none) the anchor is the origin (-1): both the same.
  EXPECT_THAT(lines[1], ::testing::StartsWith("100,"));
  EXPECT_THAT(lines[1], ::testing::EndsWith(",3,1,0.8000,0.0000,0.000,1,-1,0.0000,0.000,1"));
  EXPECT_THAT(lines[2], ::testing::EndsWith(",3,1,0.8000,0.5000,0.000,0,-1,0.5000,0.000,0"));
  EXPECT_THAT(lines[3], ::testing::EndsWith(",3,0,0.8000,0.0000,0.000,1,-1,0.0000,0.000,1"));
  EXPECT_THROW(write_loop_verdicts(e, dir_ / "no_such_folder" / "v.csv"), std::runtime_error);
}

// A submap whose local optimization stretched it by 4 % along x: keyframe 15 + j sits at
// 1.04 j in submap 3's frame (insertion edges), so its paint there is 0.04 j m from where the
// truth puts it. A loop that matches that paint is judged against the submap keyframe nearest to
// it, and its error is the match's alone; from the origin it would carry the submap's stretch.
TEST_F(RunLoopsTest, JudgesEachRowAgainstTheSubmapKeyframeNearestToIt) {
  io::GlobalMap map = io::load_map(dir_ / "map.avmmap");
  for (int j = 0; j < 10; ++j) {
    io::MapEdge e;
    e.kind = io::MapEdgeKind::kInsertion;
    e.from = {io::MapNodeKind::kSubmap, 3};
    e.to = {io::MapNodeKind::kKeyframe, 15 + j};
    e.T_from_to = {1.04 * j, 0.0, 0.0};
    map.edges.push_back(e);
  }
  io::save_map(map, dir_ / "map.avmmap");
  // Keyframe 96 (x = 24, heading π) on keyframe 24's paint, at 9.36 in the submap: 0.36 m from
  // the truth measured from the origin (x = 15), exact from keyframe 24. Keyframe 97 (x = 23)
  // 0.5 m beyond keyframe 23's paint (8.32): nearest to keyframe 23, 0.5 m off from it (0.82 m
  // from the origin). Keyframe 100 (x = 20) on keyframe 20's paint (5.2): 0.2 m from the origin.
  write_loops(row(96, 3, true, 9.36, 0.0, M_PI) + row(97, 3, true, 8.82, 0.0, M_PI) +
              row(100, 3, true, 5.2, 0.0, M_PI));
  const RunLoopEvaluation e = evaluate_run_loops(dir_);
  ASSERT_EQ(e.loops.size(), 3U);
  EXPECT_EQ(e.loops[0].anchor_keyframe_id, 24);
  EXPECT_EQ(e.loops[1].anchor_keyframe_id, 23);
  EXPECT_EQ(e.loops[2].anchor_keyframe_id, 20);
  const std::vector<LoopVerdict>& v = e.truth.verdicts;
  EXPECT_NEAR(v[0].translation_error_m, 0.0, 1e-5);
  EXPECT_NEAR(v[0].origin_translation_error_m, 0.36, 1e-5);
  EXPECT_TRUE(v[0].is_true);
  EXPECT_FALSE(v[0].origin_is_true);
  EXPECT_NEAR(v[1].translation_error_m, 0.5, 1e-5);
  EXPECT_NEAR(v[1].origin_translation_error_m, 0.82, 1e-5);
  EXPECT_FALSE(v[1].is_true);
  EXPECT_NEAR(v[2].translation_error_m, 0.0, 1e-5);
  EXPECT_NEAR(v[2].origin_translation_error_m, 0.2, 1e-5);
  EXPECT_TRUE(v[2].origin_is_true);
  EXPECT_EQ(e.truth.true_accepted, 2U);
  EXPECT_EQ(e.truth.origin_true_accepted, 1U);
  EXPECT_THAT(to_string(e), ::testing::EndsWith("; 1 accepted true from the submap origins"));
}

TEST_F(RunLoopsTest, OnlyALoopWithASubmapFarBehindRecallsItsKeyframe) {
  // Keyframe 100 (x = 20, heading π) is true against submap 18 (keyframes 90-99, origin x = 30,
  // heading π: T_submap_keyframe = (10, 0, 0)), but that submap ends 1 m of path behind it: the
  // match repeats odometry. Keyframe 101 (x = 19) against submap 3 (origin x = 15, heading 0,
  // 77 m behind) closes the loop.
  write_loops(row(100, 18, true, 10.0, 0.0, 0.0) + row(101, 3, true, 4.0, 0.0, M_PI) +
              row(101, 18, false, 11.0, 0.0, 0.0));
  const RunLoopEvaluation e = evaluate_run_loops(dir_);
  ASSERT_EQ(e.loops.size(), 3U);
  EXPECT_TRUE(e.truth.verdicts[0].is_true);
  EXPECT_FALSE(e.loops[0].closes_revisit);
  EXPECT_TRUE(e.loops[1].closes_revisit);
  EXPECT_EQ(e.truth.true_accepted, 2U);
  EXPECT_DOUBLE_EQ(e.truth.precision, 1.0);
  EXPECT_EQ(e.truth.recalled_keyframes, 1U);  // 101 only
  EXPECT_EQ(e.truth.recalled_outside_opportunities, 0U);
  ASSERT_EQ(e.opportunity_stamps.size(), e.truth.opportunities);
  EXPECT_EQ(e.opportunity_stamps.at(100), stamp_of(100));

  // loop_opportunities.csv: a row per opportunity, ascending; 100's loop does not count.
  write_loop_opportunities(e, dir_ / "loop_opportunities.csv");
  std::ifstream in(dir_ / "loop_opportunities.csv");
  std::map<std::string, std::string> by_keyframe;
  std::string header;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) {
      header = line;
    } else {
      by_keyframe[line.substr(0, line.find(','))] = line;
    }
  }
  EXPECT_EQ(header, "keyframe,stamp,recalled,candidates,true_candidates");
  EXPECT_EQ(by_keyframe.size(), e.truth.opportunities);
  EXPECT_EQ(by_keyframe["100"], "100,101.000000000,0,1,0");
  EXPECT_EQ(by_keyframe["101"], "101,102.000000000,1,2,1");
  EXPECT_THROW(write_loop_opportunities(e, dir_ / "no_such_folder" / "o.csv"), std::runtime_error);
}

TEST_F(RunLoopsTest, NamesTheFileAndLineOfABadRow) {
  write_loops(row(100, 3, true, 5.0, 0.0, 0.0) + "7,0,x\n");
  EXPECT_THAT([&] { evaluate_run_loops(dir_); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  ::testing::HasSubstr("loops.csv:4: expected 13 columns, found 3")));
  write_loops(row(999, 3, true, 5.0, 0.0, 0.0));
  EXPECT_THAT([&] { evaluate_run_loops(dir_); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  ::testing::HasSubstr("keyframe 999 is not in the map")));
}

}  // namespace
}  // namespace avm::eval
