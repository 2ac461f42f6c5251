// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// DatasetWriter: the folder layout of docs/dataset.md, CSV and TUM values that read back
// bit-exact, byte-identical reruns, and the output-folder rules.
#include "framework/dataset/dataset_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <cstring>
#include <opencv2/imgcodecs.hpp>

#include "dataset_test_events.h"
#include "framework/dataset/output_folder.h"

namespace avm::dataset {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using namespace testing;

DatasetHeader header() {
  DatasetHeader h;
  h.name = "unit";
  h.generator = "avm-slam simulate 0.0.0 (git test)";
  h.seed = 7;
  h.source_plugin = "hand_made";
  h.source_version = "1.2.3";
  h.cameras = {"front", "rear"};
  return h;
}

void write_drive(const fs::path& dir, int frames, bool replace = false) {
  DatasetWriterOptions options;
  options.replace_previous = replace;
  DatasetWriter writer(dir, header(), options);
  for (const SensorEvent& e : drive(frames)) {
    writer.write(e);
  }
  writer.write_extra("preview.png", {1, 2, 3});
  writer.finish("rig_version: 1\n# verbatim\n",
                {{"vector_map.json", "{}\n"}, {"extra/revisits.csv", "a,b\n"}});
}

TEST(DatasetWriter, WritesTheDocumentedLayout) {
  const fs::path dir = fresh_dir("layout");
  write_drive(dir, 3);
  for (const char* f :
       {"dataset.yaml", "rig.yaml", "imu.csv", "wheels.csv", "cameras.csv", "bev.csv",
        "preview.png", "truth/trajectory.tum", "truth/image_poses.tum", "truth/bev.csv",
        "truth/vector_map.json", "truth/extra/revisits.csv", "cameras/front/1000000000.png",
        "cameras/rear/1200000000.png", "bev/1100000000.png", "truth/labels/1000000000.png",
        "truth/flare_free/1200000000.png", "truth/flare_mask/1100000000.png"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "dataset.incomplete"));
  EXPECT_EQ(slurp(dir / "rig.yaml"), "rig_version: 1\n# verbatim\n");
  EXPECT_EQ(slurp(dir / "dataset.yaml"),
            "# An avm-slam dataset; the layout is specified in docs/dataset.md.\n"
            "format: avm-slam-dataset\n"
            "format_version: 1\n"
            "name: \"unit\"\n"
            "generator: \"avm-slam simulate 0.0.0 (git test)\"\n"
            "seed: 7\n"
            "source: {plugin: \"hand_made\", version: \"1.2.3\"}\n"
            "cameras: [\"front\", \"rear\"]\n"
            "sensors: [imu, wheels, cameras, bev, ground_truth, truth_images]\n"
            "counts: {imu: 21, wheels: 11, cameras: 3, bev: 3, ground_truth: 11, "
            "truth_images: 3}\n"
            "start_ns: 1000000000\n"
            "end_ns: 1200000000\n"
            "truth_files: [\"vector_map.json\", \"extra/revisits.csv\"]\n");
  const auto cameras = lines(dir / "cameras.csv");
  EXPECT_THAT(
      cameras,
      ElementsAre("stamp_ns,front_stamp_ns,rear_stamp_ns", "1000000000,1000000000,1000001000",
                  "1100000000,1100000000,1100001000", "1200000000,1200000000,1200001000"));
  EXPECT_EQ(lines(dir / "wheels.csv")[0],
            "stamp_ns,ticks_fl,ticks_fr,ticks_rl,ticks_rr,valid_mask");
  EXPECT_EQ(lines(dir / "wheels.csv")[2], "1020000000,2,-2,1099511627776,-1099511627776,11");
  EXPECT_EQ(lines(dir / "bev.csv").size(), 4u);
  // Ground truth at 50 Hz: 11 poses; 3 of them at the image stamps.
  EXPECT_EQ(lines(dir / "truth/trajectory.tum").size(), 2u + 11u);
  const auto image_poses = lines(dir / "truth/image_poses.tum");
  ASSERT_EQ(image_poses.size(), 2u + 3u);
  EXPECT_THAT(image_poses[3], HasSubstr("1.100000000 1 0.14285714285714285 0 0 0 "));
  // PNGs decode to the written pixels; BGR8 stays BGR8 in OpenCV's order, LABEL8 is 1 channel.
  const cv::Mat front =
      cv::imread((dir / "cameras/front/1000000000.png").string(), cv::IMREAD_UNCHANGED);
  const sdk::Image expected = event(Sensor::kCameras, kS, 0).images[0];
  ASSERT_EQ(front.channels(), 3);
  ASSERT_EQ(front.cols, 6);
  EXPECT_EQ(std::memcmp(front.ptr(2), expected.row(2), 18), 0);
  const cv::Mat labels =
      cv::imread((dir / "truth/labels/1000000000.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(labels.channels(), 1);
}

// DESIGN.md §5: stamps as integers; doubles in the shortest form that reads back bit-exact.
TEST(DatasetWriter, CsvValuesReadBackBitExact) {
  const fs::path dir = fresh_dir("exact");
  write_drive(dir, 2);
  const auto imu = lines(dir / "imu.csv");
  ASSERT_EQ(imu.size(), 1u + 11u);
  ASSERT_EQ(imu[0], "stamp_ns,gyro_x,gyro_y,gyro_z,accel_x,accel_y,accel_z");
  const SensorEvent e = event(Sensor::kImu, kS, 3);
  EXPECT_EQ(imu[1],
            "1000000000,0,-1e-300,1.0000000000000002,0.3333333333333333,-9.80665,"
            "123456.789");
  // Re-parse every field of row 4 (tag 3) with from_chars.
  const std::string& row = imu[4];
  std::vector<double> values;
  int64_t stamp = 0;
  const char* p = row.data();
  const char* end = row.data() + row.size();
  p = std::from_chars(p, end, stamp).ptr;
  while (p < end) {
    double v = 0.0;
    p = std::from_chars(p + 1, end, v).ptr;
    values.push_back(v);
  }
  EXPECT_EQ(stamp, e.stamp_ns + 30'000'000);
  const double expected[6] = {e.imu.gyro[0],  e.imu.gyro[1],  e.imu.gyro[2],
                              e.imu.accel[0], e.imu.accel[1], e.imu.accel[2]};
  ASSERT_EQ(values.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(std::memcmp(&values[i], &expected[i], sizeof(double)), 0) << i;
  }
}

TEST(DatasetWriter, RerunsAreByteIdentical) {
  const fs::path a = fresh_dir("rerun_a"), b = fresh_dir("rerun_b");
  write_drive(a, 4);
  write_drive(b, 4);
  const auto files = all_files(a);
  EXPECT_EQ(files.size(), 4u * 2 + 4 + 4 * 3 + 12);  // cameras, BEV, truth images, the rest
  EXPECT_EQ(files, all_files(b));
}

TEST(DatasetWriter, RefusesAFolderHoldingOtherFiles) {
  const fs::path dir = fresh_dir("other");
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "mine\n";
  EXPECT_EQ(inspect_output_folder(dir).state, FolderState::kOther);
  EXPECT_THAT([&] { DatasetWriter writer(dir, header()); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("refusing to write a dataset into " + dir.string() +
                            ": it holds files that are not an avm-slam dataset")));
  EXPECT_EQ(slurp(dir / "notes.txt"), "mine\n");
}

TEST(DatasetWriter, ReplacesAPreviousDatasetOnlyWhenAsked) {
  const fs::path dir = fresh_dir("previous");
  write_drive(dir, 2);
  const FolderInspection found = inspect_output_folder(dir);
  EXPECT_EQ(found.state, FolderState::kDataset);
  EXPECT_EQ(found.description, "a previous dataset 'unit' (format_version 1)");
  EXPECT_THAT([&] { DatasetWriter writer(dir, header()); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("holds a previous dataset 'unit' (format_version 1)")));
  write_drive(dir, 1, /*replace=*/true);
  EXPECT_FALSE(fs::exists(dir / "bev/1100000000.png"));  // the old frame is gone
}

TEST(DatasetWriter, AnUnfinishedDatasetIsMarkedIncomplete) {
  const fs::path dir = fresh_dir("unfinished");
  {
    DatasetWriter writer(dir, header());
    writer.write(event(Sensor::kImu, kS));
  }
  EXPECT_TRUE(fs::exists(dir / "dataset.incomplete"));
  EXPECT_FALSE(fs::exists(dir / "dataset.yaml"));
  EXPECT_EQ(inspect_output_folder(dir).state, FolderState::kIncompleteDataset);
}

TEST(DatasetWriter, RejectsStampsThatDoNotIncreaseAndBadTruthPaths) {
  DatasetWriter writer(fresh_dir("bad"), header());
  writer.write(event(Sensor::kImu, 2 * kS));
  EXPECT_THAT([&] { writer.write(event(Sensor::kImu, 2 * kS)); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("imu stamp 2.000000000 s is not after the previous 2.000000000 s")));
  EXPECT_THAT(
      [&] {
        writer.finish("", {{"../escape.txt", ""}});
      },
      ::testing::ThrowsMessage<std::runtime_error>(
          HasSubstr("truth file '../escape.txt': must be a relative path inside truth/")));
  EXPECT_THAT(
      [&] {
        writer.finish("", {{"trajectory.tum", ""}});
      },
      ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("collides")));
}

}  // namespace
}  // namespace avm::dataset
