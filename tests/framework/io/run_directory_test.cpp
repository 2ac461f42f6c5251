// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/io/run_directory.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace avm::io {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / name;
  fs::remove_all(p);
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RunDirectory, WritesFilesInFoldersWithDeterministicJson) {
  const RunDirectory run = RunDirectory::create(fresh("run_a") / "nested");
  run.write_json(kRunManifestFile, {{"seed", 7}, {"avm_slam", "0.1.0"}});
  run.write_text("truth/readme.txt", "ground truth\n");
  EXPECT_EQ(read(run.path() / kRunManifestFile),
            "{\n  \"avm_slam\": \"0.1.0\",\n  \"seed\": 7\n}\n");
  EXPECT_EQ(read(run.path() / "truth/readme.txt"), "ground truth\n");
  EXPECT_FALSE(fs::exists(run.path() / "truth/readme.txt.partial"));
}

TEST(RunDirectory, ReplacesAPreviousRun) {
  const fs::path p = fresh("run_b");
  RunDirectory::create(p).write_json(kRunManifestFile, {{"seed", 1}});
  RunDirectory::create(p).write_text("old.txt", "x");
  EXPECT_FALSE(fs::exists(p / kRunManifestFile));  // the old run is gone
  EXPECT_TRUE(fs::exists(p / "old.txt"));
}

TEST(RunDirectory, RefusesAFolderThatIsNotARun) {
  const fs::path p = fresh("run_c");
  fs::create_directories(p);
  std::ofstream(p / "thesis.tex") << "precious";
  try {
    RunDirectory::create(p);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "run directory " + p.string() +
                                         ": exists and is not a previous run (no manifest.json); "
                                         "choose another --run-dir or remove it");
  }
  EXPECT_TRUE(fs::exists(p / "thesis.tex"));
}

TEST(RunDirectory, WritesTumTrajectories) {
  const RunDirectory run = RunDirectory::create(fresh("run_d"));
  StampedPose pose;
  pose.stamp_ns = 1'500'000'000;
  pose.p_ref_body = {1.0, 2.0, 0.0};
  pose.q_ref_body = Eigen::Quaterniond::Identity();
  run.write_trajectory("trajectory.tum", {pose}, {"T_odom_base"});
  EXPECT_EQ(read(run.path() / "trajectory.tum"), "# T_odom_base\n1.500000000 1 2 0 0 0 0 1\n");
}

}  // namespace
}  // namespace avm::io
