// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Hand-made events of every sensor for the dataset tests, and file helpers.
#ifndef AVM_TESTS_FRAMEWORK_DATASET_DATASET_TEST_EVENTS_H_
#define AVM_TESTS_FRAMEWORK_DATASET_DATASET_TEST_EVENTS_H_

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "framework/runtime/sensor_event.h"

namespace avm::dataset::testing {

namespace fs = std::filesystem;
using runtime::Sensor;
using runtime::SensorEvent;

inline constexpr int64_t kS = 1'000'000'000;

inline sdk::Image pattern(int width, int height, avm_pixel_format format, int tag) {
  sdk::Image image(width, height, format);
  const int channels = format == AVM_PIXEL_BGR8 ? 3 : 1;
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width * channels; ++c) {
      image.row(r)[c] = static_cast<uint8_t>((tag * 31 + r * 7 + c * 3) & 0xFF);
    }
  }
  return image;
}

inline SensorEvent event(Sensor sensor, int64_t stamp_ns, int tag = 0) {
  SensorEvent e;
  e.sensor = sensor;
  e.stamp_ns = stamp_ns;
  switch (sensor) {
    case Sensor::kImu:
      e.imu = avm_imu_sample{stamp_ns,
                             {0.1 * tag, -1e-300, std::nextafter(1.0, 2.0)},
                             {1.0 / 3.0, -9.80665, 123456.789}};
      break;
    case Sensor::kWheels:
      e.wheels = avm_wheel_sample{stamp_ns, {tag, -tag, 1LL << 40, -(1LL << 40)}, 0xB};
      break;
    case Sensor::kCameras:
      for (int k = 0; k < 2; ++k) {
        e.images.push_back(pattern(6, 4, k == 0 ? AVM_PIXEL_BGR8 : AVM_PIXEL_GRAY8, tag + k));
        e.images.back().set_stamp_ns(stamp_ns + 1000 * k);
      }
      break;
    case Sensor::kBev:
      e.images.push_back(pattern(5, 7, AVM_PIXEL_BGR8, tag));
      break;
    case Sensor::kGroundTruth:
      e.ground_truth.stamp_ns = stamp_ns;
      e.ground_truth.pose.translation[0] = 0.1 * tag;
      e.ground_truth.pose.translation[1] = 1.0 / 7.0;
      e.ground_truth.pose.rotation_xyzw[2] = std::sin(0.05 * tag);
      e.ground_truth.pose.rotation_xyzw[3] = std::cos(0.05 * tag);
      break;
    case Sensor::kTruthImages:
      e.images.push_back(pattern(5, 7, AVM_PIXEL_LABEL8, tag));
      e.images.push_back(pattern(5, 7, AVM_PIXEL_BGR8, tag + 1));
      e.images.push_back(pattern(5, 7, AVM_PIXEL_GRAY8, tag + 2));
      break;
  }
  for (auto& image : e.images) {
    if (sensor != Sensor::kCameras) {
      image.set_stamp_ns(stamp_ns);
    }
  }
  return e;
}

// A drive of `frames` image frames at 10 Hz from t = 1 s, in dispatch order: IMU at 100 Hz,
// wheels at 50 Hz, ground truth at 50 Hz, and at each frame a camera set, a BEV frame and truth
// images.
inline std::vector<SensorEvent> drive(int frames) {
  std::vector<SensorEvent> out;
  const int64_t step = 10'000'000;  // 10 ms
  for (int64_t i = 0; i <= 10 * (frames - 1); ++i) {
    const int64_t t = kS + i * step;
    const int tag = static_cast<int>(i);
    out.push_back(event(Sensor::kImu, t, tag));
    if (i % 2 == 0) {
      out.push_back(event(Sensor::kWheels, t, tag));
    }
    if (i % 10 == 0) {
      out.push_back(event(Sensor::kCameras, t, tag));
      out.push_back(event(Sensor::kBev, t, tag));
    }
    if (i % 2 == 0) {
      out.push_back(event(Sensor::kGroundTruth, t, tag));
    }
    if (i % 10 == 0) {
      out.push_back(event(Sensor::kTruthImages, t, tag));
    }
  }
  return out;
}

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> lines(const fs::path& path) {
  std::vector<std::string> out;
  std::istringstream in(slurp(path));
  for (std::string line; std::getline(in, line);) {
    out.push_back(line);
  }
  return out;
}

// Every file under `dir` by relative path.
inline std::map<std::string, std::string> all_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) {
      files[fs::relative(e.path(), dir).string()] = slurp(e.path());
    }
  }
  return files;
}

inline fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("avm_dataset_" + name);
  fs::remove_all(dir);
  return dir;
}

}  // namespace avm::dataset::testing

#endif  // AVM_TESTS_FRAMEWORK_DATASET_DATASET_TEST_EVENTS_H_
