// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// `avm-slam simulate` on the garage simulator's small configuration
// (tests/data/sim/sim_small.yaml): the dataset is byte-identical for one and two threads, and
// configs/dataset.yaml reads it back through the `dataset` source.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "avm/sdk/sdk.h"
#include "framework/plugin/plugin_registry.h"

namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("avm_garage_sim_dataset_test_" + name);
  fs::remove_all(dir);
  return dir.string();
}

int simulate(const std::string& out, int threads) {
  const std::string command =
      std::string(AVM_SLAM_EXE) + " simulate --config " + AVM_TEST_DATA_DIR +
      "/sim/sim_small.yaml --name sim_small --max-frames 20" + " --out " + out + " --threads " +
      std::to_string(threads) + " > " + out + ".log 2>&1";
  return std::system(command.c_str());
}

std::map<std::string, std::string> files_of(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) {
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      files[fs::relative(entry.path(), dir).string()] = bytes.str();
    }
  }
  return files;
}

TEST(GarageSimDataset, SameSeedSameFilesForOneAndTwoThreads) {
  const std::string one = scratch("one"), two = scratch("two");
  ASSERT_EQ(simulate(one, 1), 0) << "see " << one << ".log";
  ASSERT_EQ(simulate(two, 2), 0) << "see " << two << ".log";
  const auto a = files_of(one), b = files_of(two);
  ASSERT_EQ(a.size(), b.size());
  // 20 frames of 4 fisheyes, BEV and 3 truth images, plus CSVs, rig, truth files.
  EXPECT_GE(a.size(), 20u * 8u);
  for (const auto& [path, bytes] : a) {
    ASSERT_TRUE(b.count(path)) << path;
    EXPECT_TRUE(bytes == b.at(path)) << path << " differs";
  }
  EXPECT_TRUE(a.count("truth/vector_map.json"));
  EXPECT_TRUE(a.count("preview.png"));

  // configs/dataset.yaml reads it back (the dataset's rig, its 20 frames and ground truth).
  const std::string run = scratch("run");
  const std::string command = std::string(AVM_SLAM_EXE) + " run --config " + AVM_SOURCE_DIR +
                              "/configs/dataset.yaml --set source.params.path=" + one +
                              " --run-dir " + run + " > " + run + ".log 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "see " << run << ".log";
  std::ifstream log(run + ".log");
  std::ostringstream text;
  text << log.rdbuf();
  EXPECT_NE(text.str().find("cameras: 20 dispatched; bev: 20 dispatched"), std::string::npos)
      << text.str();
  EXPECT_TRUE(fs::exists(fs::path(run) / "truth" / "vector_map.json"));
}

}  // namespace
