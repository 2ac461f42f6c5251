// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Reading avm-slam's topics (docs/dds.md), for `avm-slam echo` and the tests: one reader per
// chosen topic with QoS matching the publisher's (reliable; transient-local for status and
// map so a late joiner gets the current values at once), samples converted to plain C++.
#ifndef AVM_FRAMEWORK_DDS_SUBSCRIBER_H_
#define AVM_FRAMEWORK_DDS_SUBSCRIBER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "framework/dds/domain.h"
#include "framework/dds/messages.h"

namespace avm::dds {

struct ReceivedTransform {
  int64_t stamp_ns = 0;
  std::string frame_id;
  std::string child_frame_id;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

// One sample of any topic; the fields of its topic are set.
struct Received {
  Topic topic = Topic::kPose;
  int64_t stamp_ns = 0;  // header stamp (status: of the newest frame)
  std::string frame_id;
  // pose and odometry
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  // odometry
  std::string child_frame_id;
  Covariance pose_covariance{};
  Vector6d twist = Vector6d::Zero();
  Covariance twist_covariance{};
  // tf
  std::vector<ReceivedTransform> transforms;
  // status
  StatusSample status;
  // map
  uint32_t width = 0;
  uint32_t point_step = 0;
  std::vector<std::string> field_names;
  std::vector<uint8_t> data;
};

struct SubscriberOptions {
  DomainOptions domain;
  std::string topic_prefix = "avm_slam";
  std::vector<Topic> topics = {Topic::kPose, Topic::kOdometry, Topic::kTf, Topic::kStatus,
                               Topic::kMap};
  int depth = 10000;  // keep-last depth of the streaming readers
};

class Subscriber {
 public:
  // Throws like Publisher's constructor.
  explicit Subscriber(const SubscriberOptions& options);
  ~Subscriber();
  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;

  // Waits up to timeout_s for data on any reader, then takes everything there, topic by topic
  // in kTopics order, each topic's samples in order.
  std::vector<Received> take(double timeout_s);
  // Writers matched on `topic`'s reader now.
  int matched_writers(Topic topic) const;

 private:
  Participant participant_;
  std::vector<Topic> topics_;
  std::vector<dds_entity_t> readers_;
  dds_entity_t waitset_ = 0;
};

}  // namespace avm::dds

#endif  // AVM_FRAMEWORK_DDS_SUBSCRIBER_H_
