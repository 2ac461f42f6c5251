// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Semantic extraction, paper Eq. 3-4 with the BEV camera of DESIGN.md §5.
#include "framework/frontend/semantic_extractor.h"

#include <gtest/gtest.h>

#include <vector>

namespace avm::frontend {
namespace {

// The paper's BEV: 1354 x 1632 px at 0.010524 m/px, base_link at the image centre.
rig::BevGeometry paper_bev() { return rig::BevGeometry{}; }

struct Labels {
  Labels(int width, int height) : width(width), height(height), data(width * height, 0) {}
  avm_image_view view(int64_t stamp_ns = 7) const {
    return avm_image_view{stamp_ns, width, height, width, AVM_PIXEL_LABEL8, data.data()};
  }
  uint8_t& at(int u, int v) { return data[v * width + u]; }
  int width;
  int height;
  std::vector<uint8_t> data;
};

TEST(SemanticExtractor, Equations3And4MapALabelledPixelToItsBaseLinkPoint) {
  const rig::BevGeometry bev = paper_bev();
  SemanticExtractor extractor(bev, ExtractionParams{1, 100, 6});
  // Pixel centres are integers (OpenCV): base_link's own pixel (676.5, 815.5) lies between four.
  // One metre ahead of base_link is 95.02 px up; one metre left is 95.02 px left.
  const double m = 0.010524;
  const Eigen::Vector3d ahead = extractor.base_point(676.5, 815.5 - 1.0 / m);
  EXPECT_NEAR(ahead.x(), 1.0, 1e-12);
  EXPECT_NEAR(ahead.y(), 0.0, 1e-12);
  EXPECT_NEAR(ahead.z(), 0.0, 1e-12);
  const Eigen::Vector3d left = extractor.base_point(676.5 - 1.0 / m, 815.5);
  EXPECT_NEAR(left.x(), 0.0, 1e-12);
  EXPECT_NEAR(left.y(), 1.0, 1e-12);
  // The top-left pixel: (c_v - 0) m ahead, (c_u - 0) m to the left.
  const Eigen::Vector3d corner = extractor.base_point(0.0, 0.0);
  EXPECT_NEAR(corner.x(), 815.5 * m, 1e-12);
  EXPECT_NEAR(corner.y(), 676.5 * m, 1e-12);

  Labels labels(bev.width_px, bev.height_px);
  labels.at(1000, 200) = 2;  // a parking-slot line pixel ahead and to the right
  const avm_point_cloud_view cloud = extractor.extract(labels.view(42));
  ASSERT_EQ(cloud.count, 1u);
  EXPECT_EQ(cloud.stamp_ns, 42);
  EXPECT_EQ(cloud.points[0].class_id, 2);
  EXPECT_NEAR(cloud.points[0].x, (815.5 - 200.0) * m, 1e-5);   // 6.4767 m ahead
  EXPECT_NEAR(cloud.points[0].y, (676.5 - 1000.0) * m, 1e-5);  // 3.4045 m to the right
  EXPECT_EQ(cloud.points[0].z, 0.0f);
  EXPECT_EQ(cloud.points[0].weight, 1.0f);
}

TEST(SemanticExtractor, SkipsBackgroundIgnoreAndUnknownClasses) {
  const rig::BevGeometry bev{8, 6, 0.05, {4.0, 3.0}};
  SemanticExtractor extractor(bev, ExtractionParams{1, 100, 6});
  Labels labels(8, 6);
  labels.at(1, 1) = 255;  // ignore
  labels.at(2, 1) = 6;    // no such class in a 6-class table
  labels.at(3, 1) = 5;
  labels.at(4, 1) = 1;
  const avm_point_cloud_view cloud = extractor.extract(labels.view());
  ASSERT_EQ(cloud.count, 2u);
  EXPECT_EQ(cloud.points[0].class_id, 5);
  EXPECT_EQ(cloud.points[1].class_id, 1);
}

TEST(SemanticExtractor, StrideAndEvenThinning) {
  const rig::BevGeometry bev{100, 80, 0.02, {50.0, 40.0}};
  Labels labels(100, 80);
  std::fill(labels.data.begin(), labels.data.end(), 1);
  SemanticExtractor every_pixel(bev, ExtractionParams{1, 100000, 6});
  EXPECT_EQ(every_pixel.extract(labels.view()).count, 8000u);
  SemanticExtractor strided(bev, ExtractionParams{4, 100000, 6});
  EXPECT_EQ(strided.extract(labels.view()).count, 25u * 20u);
  // Thinned to 100 of 8000: evenly spread, so the first and the last rows both contribute.
  SemanticExtractor thinned(bev, ExtractionParams{1, 100, 6});
  const avm_point_cloud_view cloud = thinned.extract(labels.view());
  ASSERT_EQ(cloud.count, 100u);
  float min_x = 1e9f, max_x = -1e9f;
  for (size_t i = 0; i < cloud.count; ++i) {
    min_x = std::min(min_x, cloud.points[i].x);
    max_x = std::max(max_x, cloud.points[i].x);
  }
  EXPECT_GT(max_x - min_x, 0.9f * 79 * 0.02f);
}

TEST(SemanticExtractor, RejectsBadParametersAndImagesNamingThem) {
  const rig::BevGeometry bev{8, 6, 0.05, {4.0, 3.0}};
  EXPECT_THROW(SemanticExtractor(bev, ExtractionParams{0, 10, 6}), std::invalid_argument);
  EXPECT_THROW(SemanticExtractor(bev, ExtractionParams{1, 0, 6}), std::invalid_argument);
  SemanticExtractor extractor(bev, ExtractionParams{1, 10, 6});
  Labels wrong(9, 6);
  try {
    extractor.extract(wrong.view());
    FAIL() << "expected a size error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("9x6, the rig's BEV 8x6"), std::string::npos) << e.what();
  }
  Labels ok(8, 6);
  avm_image_view bgr = ok.view();
  bgr.format = AVM_PIXEL_BGR8;
  EXPECT_THROW(extractor.extract(bgr), std::invalid_argument);
}

}  // namespace
}  // namespace avm::frontend
