// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The DDS message layer without a network: topic names, ROS time, covariance conventions,
// what is refused before the wire (framework/dds/messages.h).
#include "framework/dds/messages.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "framework/config/dds_names.h"
#include "framework/dds/domain.h"

namespace avm::dds {
namespace {

using ::testing::HasSubstr;

TEST(DdsTopics, NamesFollowRos2) {
  EXPECT_EQ(topic_name("avm_slam", Topic::kPose), "rt/avm_slam/pose");
  EXPECT_EQ(topic_name("/car1/avm_slam/", Topic::kOdometry), "rt/car1/avm_slam/odom");
  EXPECT_EQ(topic_name("", Topic::kStatus), "rt/status");
  EXPECT_EQ(topic_name("anything", Topic::kTf), "rt/tf");  // tf2 listens there exactly
  EXPECT_EQ(parse_topic("map"), Topic::kMap);
  EXPECT_THROW(parse_topic("poses"), std::invalid_argument);
  for (const char* bad : {"a//b", "9lives", "a-b", "a b"}) {
    try {
      normalize_prefix(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr("is not a ROS 2 name"));
    }
  }
}

TEST(DdsTopics, RosTimeSplitsStampsExactly) {
  const RosTime t = ros_time(1234567890123456789);
  EXPECT_EQ(t.sec, 1234567890);
  EXPECT_EQ(t.nanosec, 123456789u);
  EXPECT_EQ(stamp_ns(t.sec, t.nanosec), 1234567890123456789);
  const RosTime neg = ros_time(-1);  // floor: -1 s + 999999999 ns
  EXPECT_EQ(neg.sec, -1);
  EXPECT_EQ(neg.nanosec, 999999999u);
  EXPECT_EQ(stamp_ns(neg.sec, neg.nanosec), -1);
}

TEST(DdsCovariance, UnobservedEntriesGetTheDocumentedLargeValue) {
  Matrix6d planar = Matrix6d::Zero();
  planar(0, 0) = 0.04;
  planar(1, 1) = 0.01;
  planar(0, 1) = planar(1, 0) = 0.005;
  planar(5, 5) = 1e-4;
  const Covariance c = fill_unobserved(planar);
  EXPECT_EQ(c[0], 0.04);
  EXPECT_EQ(c[1], 0.005);
  EXPECT_EQ(c[35], 1e-4);
  for (const int i : {2, 3, 4}) {
    EXPECT_EQ(c[static_cast<size_t>(7 * i)], kUnobservedVariance);
    for (int k = 0; k < 6; ++k) {
      if (k != i) {
        EXPECT_EQ(c[static_cast<size_t>(6 * i + k)], 0.0);
      }
    }
  }
}

TEST(DdsCovariance, BodyFrameErrorsAreRotatedIntoTheParentFrame) {
  // Right perturbation: 0.04 m² along the body's x. Facing +y (yaw 90°), that is the parent's
  // y; yaw stays yaw, and z, roll, pitch stay unobserved.
  Matrix6d body = Matrix6d::Zero();
  body(0, 0) = 0.04;
  body(1, 1) = 0.01;
  body(5, 5) = 1e-4;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Covariance c = ros_pose_covariance(body, R);
  EXPECT_NEAR(c[0], 0.01, 1e-12);
  EXPECT_NEAR(c[7], 0.04, 1e-12);
  EXPECT_NEAR(c[1], 0.0, 1e-12);
  EXPECT_NEAR(c[35], 1e-4, 1e-12);
  EXPECT_EQ(c[14], kUnobservedVariance);
  EXPECT_EQ(c[21], kUnobservedVariance);
  EXPECT_EQ(c[28], kUnobservedVariance);
  EXPECT_EQ(c[5], 0.0);
}

TEST(DdsValidation, RefusesNanAndNonUnitRotations) {
  FrameSample ok;
  ok.T_odom_base.translation() << 1.0, 2.0, 0.0;
  ok.T_odom_base.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(valid_frame(ok));
  FrameSample nan = ok;
  nan.T_odom_base.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(valid_frame(nan));
  FrameSample scaled = ok;
  scaled.T_map_odom.linear() *= 1.01;  // not a rotation: its quaternion is not unit
  EXPECT_FALSE(valid_frame(scaled));
  FrameSample bad_covariance = ok;
  bad_covariance.pose_covariance[3] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(valid_frame(bad_covariance));
  EXPECT_FALSE(valid_pose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(0.9, 0.0, 0.0, 0.0)));
}

TEST(DdsDomain, DomainIdFromRosDomainIdWhenUnset) {
  ::setenv("ROS_DOMAIN_ID", "42", 1);
  EXPECT_EQ(resolve_domain_id(-1), 42);
  EXPECT_EQ(resolve_domain_id(7), 7);
  ::setenv("ROS_DOMAIN_ID", "300", 1);
  try {
    resolve_domain_id(-1);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("ROS_DOMAIN_ID='300'"));
  }
  ::unsetenv("ROS_DOMAIN_ID");
  EXPECT_EQ(resolve_domain_id(-1), 0);
  for (const char* peer : {"127.0.0.1", "::1", "ecu-2.local"}) {
    EXPECT_EQ(config::dds_peer_problem(peer), "") << peer;
  }
  EXPECT_THAT(config::dds_peer_problem("not a host"), HasSubstr("is not an IP address"));
  DomainOptions bad;
  bad.peers = {"127.0.0.1", "not a host"};
  EXPECT_THROW(Participant{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace avm::dds
