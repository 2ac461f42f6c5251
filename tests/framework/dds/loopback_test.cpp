// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Publisher and subscriber in one process over loopback (unicast discovery, DESIGN.md §7): what
// goes in comes out, in order, with exact stamps; invalid samples are refused and counted; a
// late joiner gets the current status and map at once. Each test has its own domain id.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "framework/dds/publisher.h"
#include "framework/dds/subscriber.h"

namespace avm::dds {
namespace {

PublisherOptions publisher_options(int domain) {
  PublisherOptions o;
  o.domain.domain_id = domain;
  o.topic_prefix = "test/avm";
  o.status_period_s = 0.2;
  return o;
}

SubscriberOptions subscriber_options(int domain) {
  SubscriberOptions o;
  o.domain.domain_id = domain;
  o.topic_prefix = "test/avm";
  return o;
}

FrameSample frame(int i) {
  FrameSample f;
  f.stamp_ns = 1000000000LL * 100 + 100000000LL * i + 7;  // not a round number of ms
  f.T_odom_base.translation() << 0.5 * i, 0.1 * i, 0.0;
  f.T_odom_base.linear() =
      Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f.T_map_odom.translation() << 1.0, -2.0, 0.0;
  f.T_map_odom.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f.pose_covariance = fill_unobserved(Matrix6d::Identity() * 0.01);
  f.twist_covariance = fill_unobserved(Matrix6d::Zero());
  f.twist << 5.0, 0.0, 0.0, 0.0, 0.0, 0.1;
  return f;
}

// Takes until `done` says so or `timeout_s` passes.
template <typename Done>
std::vector<Received> take_until(Subscriber& s, double timeout_s, Done done) {
  std::vector<Received> all;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    for (Received& r : s.take(0.05)) all.push_back(std::move(r));
    if (done(all)) break;
  }
  return all;
}

size_t count(const std::vector<Received>& all, Topic t) {
  return static_cast<size_t>(
      std::count_if(all.begin(), all.end(), [t](const Received& r) { return r.topic == t; }));
}

TEST(DdsLoopback, EveryFrameArrivesInOrderWithExactStamps) {
  PublisherOptions options = publisher_options(201);
  options.queue_capacity = 1000;  // the whole burst below fits
  Publisher publisher(options);
  Subscriber subscriber(subscriber_options(201));
  ASSERT_EQ(publisher.wait_for_subscribers(1, 10.0), 1);
  constexpr int kFrames = 300;
  for (int i = 0; i < kFrames; ++i) {
    publisher.publish_frame(frame(i));
  }
  const std::vector<Received> all = take_until(subscriber, 20.0, [](const auto& a) {
    return count(a, Topic::kPose) == kFrames && count(a, Topic::kOdometry) == kFrames &&
           count(a, Topic::kTf) == kFrames;
  });
  std::vector<const Received*> poses, odoms, tfs;
  for (const Received& r : all) {
    if (r.topic == Topic::kPose) poses.push_back(&r);
    if (r.topic == Topic::kOdometry) odoms.push_back(&r);
    if (r.topic == Topic::kTf) tfs.push_back(&r);
  }
  ASSERT_EQ(poses.size(), static_cast<size_t>(kFrames));
  ASSERT_EQ(odoms.size(), static_cast<size_t>(kFrames));
  ASSERT_EQ(tfs.size(), static_cast<size_t>(kFrames));
  for (int i = 0; i < kFrames; ++i) {
    const FrameSample f = frame(i);
    const Eigen::Isometry3d T_map_base = f.T_map_odom * f.T_odom_base;
    const Received& p = *poses[static_cast<size_t>(i)];
    EXPECT_EQ(p.stamp_ns, f.stamp_ns);
    EXPECT_EQ(p.frame_id, "map");
    EXPECT_LT((p.position - T_map_base.translation()).norm(), 1e-12);
    EXPECT_LT(p.orientation.angularDistance(Eigen::Quaterniond(T_map_base.linear())), 1e-9);
    const Received& o = *odoms[static_cast<size_t>(i)];
    EXPECT_EQ(o.stamp_ns, f.stamp_ns);
    EXPECT_EQ(o.frame_id, "odom");
    EXPECT_EQ(o.child_frame_id, "base_link");
    EXPECT_LT((o.position - f.T_odom_base.translation()).norm(), 1e-12);
    EXPECT_EQ(o.pose_covariance, f.pose_covariance);
    EXPECT_EQ(o.twist_covariance[0], kUnobservedVariance);
    EXPECT_EQ(o.twist, f.twist);
    const Received& t = *tfs[static_cast<size_t>(i)];
    ASSERT_EQ(t.transforms.size(), 1u);  // publish_odom_tf off: map → odom only
    EXPECT_EQ(t.transforms[0].frame_id, "map");
    EXPECT_EQ(t.transforms[0].child_frame_id, "odom");
    EXPECT_LT((t.transforms[0].translation - f.T_map_odom.translation()).norm(), 1e-12);
  }
  publisher.close();
  const PublisherCounts c = publisher.counts();
  EXPECT_EQ(c.frames, static_cast<uint64_t>(kFrames));
  EXPECT_EQ(c.published, static_cast<uint64_t>(3 * kFrames));
  EXPECT_EQ(c.dropped, 0u);
  EXPECT_EQ(c.refused, 0u);
}

TEST(DdsLoopback, ABurstBeyondTheQueueDropsTheOldestAndCountsThem) {
  PublisherOptions options = publisher_options(206);
  options.queue_capacity = 8;
  Publisher publisher(options);
  Subscriber subscriber(subscriber_options(206));
  ASSERT_EQ(publisher.wait_for_subscribers(1, 10.0), 1);
  constexpr int kFrames = 2000;  // enqueued far faster than three writes a frame
  for (int i = 0; i < kFrames; ++i) {
    publisher.publish_frame(frame(i));
  }
  publisher.close();
  const PublisherCounts c = publisher.counts();
  const std::vector<Received> all = take_until(subscriber, 10.0, [&](const auto& a) {
    return count(a, Topic::kPose) == c.frames - c.dropped;
  });
  std::vector<int64_t> stamps;
  for (const Received& r : all) {
    if (r.topic == Topic::kPose) stamps.push_back(r.stamp_ns);
  }
  EXPECT_GT(c.dropped, 0u);
  EXPECT_EQ(c.frames, static_cast<uint64_t>(kFrames));
  EXPECT_EQ(stamps.size() + c.dropped, static_cast<size_t>(kFrames));
  EXPECT_TRUE(std::is_sorted(stamps.begin(), stamps.end()));
  ASSERT_FALSE(stamps.empty());
  EXPECT_EQ(stamps.back(), frame(kFrames - 1).stamp_ns);  // the newest is never the one dropped
}

TEST(DdsLoopback, InvalidFramesAreRefusedAndCountedInStatus) {
  Publisher publisher(publisher_options(202));
  Subscriber subscriber(subscriber_options(202));
  ASSERT_EQ(publisher.wait_for_subscribers(1, 10.0), 1);
  FrameSample nan = frame(1);
  nan.T_odom_base.translation().y() = std::numeric_limits<double>::quiet_NaN();
  FrameSample scaled = frame(2);
  scaled.T_odom_base.linear() *= 2.0;
  publisher.publish_frame(frame(0));
  publisher.publish_frame(nan);
  publisher.publish_frame(scaled);
  publisher.publish_frame(frame(3));
  StatusSample status;
  status.stamp_ns = frame(3).stamp_ns;
  status.initialized = true;
  status.fusion_mode = "imu_wheel";
  status.tracking_state = "tracking";
  publisher.publish_status(status);
  const std::vector<Received> all = take_until(subscriber, 10.0, [](const auto& a) {
    return count(a, Topic::kPose) == 2 && count(a, Topic::kStatus) >= 1;
  });
  std::vector<int64_t> stamps;
  const Received* last_status = nullptr;
  for (const Received& r : all) {
    if (r.topic == Topic::kPose) stamps.push_back(r.stamp_ns);
    if (r.topic == Topic::kStatus) last_status = &r;
  }
  EXPECT_EQ(stamps, (std::vector<int64_t>{frame(0).stamp_ns, frame(3).stamp_ns}));
  ASSERT_NE(last_status, nullptr);
  EXPECT_EQ(last_status->status.refused_samples, 2u);
  EXPECT_EQ(last_status->status.fusion_mode, "imu_wheel");
  EXPECT_TRUE(last_status->status.initialized);
  EXPECT_EQ(publisher.counts().refused, 2u);
}

TEST(DdsLoopback, LateJoinerGetsTheCurrentStatusAndMapAtOnce) {
  Publisher publisher(publisher_options(203));
  StatusSample status;
  status.stamp_ns = 5000000000;
  status.initialized = true;
  status.fusion_mode = "wheel";
  status.tracking_state = "finished";
  status.keyframes = 12;
  status.submaps = 2;
  publisher.publish_status(status);
  MapCloud map;
  map.stamp_ns = 5000000000;
  for (int i = 0; i < 1000; ++i) {
    map.points.push_back({0.1f * static_cast<float>(i), 2.0f, 0.0f, static_cast<uint8_t>(i % 5)});
  }
  publisher.publish_map(map);
  publisher.close();  // written; the participant stays for late joiners

  // Joins after everything was written.
  Subscriber late(subscriber_options(203));
  const std::vector<Received> all = take_until(late, 10.0, [](const auto& a) {
    return count(a, Topic::kStatus) >= 1 && count(a, Topic::kMap) >= 1;
  });
  const Received* s = nullptr;
  const Received* m = nullptr;
  for (const Received& r : all) {
    if (r.topic == Topic::kStatus) s = &r;
    if (r.topic == Topic::kMap) m = &r;
  }
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->status.tracking_state, "finished");
  EXPECT_EQ(s->status.keyframes, 12u);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->frame_id, "map");
  EXPECT_EQ(m->width, 1000u);
  EXPECT_EQ(m->point_step, kCloudPointStep);
  EXPECT_EQ(m->field_names, (std::vector<std::string>{"x", "y", "z", "class_id"}));
  ASSERT_EQ(m->data.size(), 1000u * kCloudPointStep);
  float x = 0.0f;
  std::memcpy(&x, m->data.data() + 999 * kCloudPointStep, 4);
  EXPECT_FLOAT_EQ(x, 99.9f);
  EXPECT_EQ(m->data[999 * kCloudPointStep + 12], 999 % 5);
}

TEST(DdsLoopback, StatusIsRepeatedAtItsPeriodWithoutChanges) {
  Publisher publisher(publisher_options(204));  // status period 0.2 s
  Subscriber subscriber(subscriber_options(204));
  ASSERT_EQ(publisher.wait_for_subscribers(1, 10.0), 1);
  StatusSample status;
  status.tracking_state = "waiting";
  status.waiting_for = "imu";
  for (int i = 0; i < 50; ++i) {  // unchanged state: written once, not 50 times
    status.frames = static_cast<uint32_t>(i);
    publisher.publish_status(status);
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Received> all =
      take_until(subscriber, 1.1, [](const auto&) { return false; });
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const size_t n = count(all, Topic::kStatus);
  // One on the first sample, then one per 0.2 s: about 6 in 1.1 s. Loose, for a loaded host.
  EXPECT_GE(n, 2u);
  EXPECT_LE(static_cast<double>(n), 2.0 + waited / 0.2);
  EXPECT_EQ(all.back().status.waiting_for, "imu");
}

}  // namespace
}  // namespace avm::dds
