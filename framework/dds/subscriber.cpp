// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/dds/subscriber.h"

#include <stdexcept>

#include "avm_slam_msgs.h"
#include "geometry_msgs.h"
#include "nav_msgs.h"
#include "sensor_msgs.h"
#include "tf2_msgs.h"

namespace avm::dds {
namespace {

std::string str(const char* s) { return s != nullptr ? s : ""; }

int64_t header_stamp(const std_msgs_msg_dds__Header_& h) {
  return stamp_ns(h.stamp.sec, h.stamp.nanosec);
}

template <typename P>
Eigen::Vector3d vec(const P& p) {
  return {p.x, p.y, p.z};
}

Eigen::Quaterniond quat(const geometry_msgs_msg_dds__Quaternion_& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}

Received convert(Topic topic, const void* sample) {
  Received r;
  r.topic = topic;
  switch (topic) {
    case Topic::kPose: {
      const auto* m = static_cast<const geometry_msgs_msg_dds__PoseStamped_*>(sample);
      r.stamp_ns = header_stamp(m->header);
      r.frame_id = str(m->header.frame_id);
      r.position = vec(m->pose.position);
      r.orientation = quat(m->pose.orientation);
      break;
    }
    case Topic::kOdometry: {
      const auto* m = static_cast<const nav_msgs_msg_dds__Odometry_*>(sample);
      r.stamp_ns = header_stamp(m->header);
      r.frame_id = str(m->header.frame_id);
      r.child_frame_id = str(m->child_frame_id);
      r.position = vec(m->pose.pose.position);
      r.orientation = quat(m->pose.pose.orientation);
      for (size_t i = 0; i < 36; ++i) {
        r.pose_covariance[i] = m->pose.covariance[i];
        r.twist_covariance[i] = m->twist.covariance[i];
      }
      r.twist << vec(m->twist.twist.linear), vec(m->twist.twist.angular);
      break;
    }
    case Topic::kTf: {
      const auto* m = static_cast<const tf2_msgs_msg_dds__TFMessage_*>(sample);
      for (uint32_t i = 0; i < m->transforms._length; ++i) {
        const geometry_msgs_msg_dds__TransformStamped_& t = m->transforms._buffer[i];
        ReceivedTransform out;
        out.stamp_ns = header_stamp(t.header);
        out.frame_id = str(t.header.frame_id);
        out.child_frame_id = str(t.child_frame_id);
        out.translation = vec(t.transform.translation);
        out.rotation = quat(t.transform.rotation);
        r.transforms.push_back(std::move(out));
      }
      if (!r.transforms.empty()) {
        r.stamp_ns = r.transforms.front().stamp_ns;
        r.frame_id = r.transforms.front().frame_id;
      }
      break;
    }
    case Topic::kStatus: {
      const auto* m = static_cast<const avm_slam_msgs_msg_dds__Status_*>(sample);
      r.stamp_ns = header_stamp(m->header);
      r.frame_id = str(m->header.frame_id);
      StatusSample& s = r.status;
      s.stamp_ns = r.stamp_ns;
      s.initialized = m->initialized;
      s.waiting_for = str(m->waiting_for);
      s.fusion_mode = str(m->fusion_mode);
      s.tracking_state = str(m->tracking_state);
      s.frames = m->frames;
      s.keyframes = m->keyframes;
      s.submaps = m->submaps;
      s.loops = m->loops;
      s.optimizations = m->optimizations;
      s.last_optimization_stamp_ns =
          stamp_ns(m->last_optimization_stamp.sec, m->last_optimization_stamp.nanosec);
      s.last_optimization_s = m->last_optimization_s;
      s.published_samples = m->published_samples;
      s.dropped_samples = m->dropped_samples;
      s.refused_samples = m->refused_samples;
      break;
    }
    case Topic::kMap: {
      const auto* m = static_cast<const sensor_msgs_msg_dds__PointCloud2_*>(sample);
      r.stamp_ns = header_stamp(m->header);
      r.frame_id = str(m->header.frame_id);
      r.width = m->width;
      r.point_step = m->point_step;
      for (uint32_t i = 0; i < m->fields._length; ++i) {
        r.field_names.push_back(str(m->fields._buffer[i].name));
      }
      r.data.assign(m->data._buffer, m->data._buffer + m->data._length);
      break;
    }
  }
  return r;
}

}  // namespace

Subscriber::Subscriber(const SubscriberOptions& options)
    : participant_(options.domain), topics_(options.topics) {
  const std::string prefix = normalize_prefix(options.topic_prefix);
  waitset_ = dds_create_waitset(participant_.handle());
  for (const Topic topic : topics_) {
    TopicQos q;
    q.transient_local = topic_transient_local(topic);
    q.depth = q.transient_local ? 1 : options.depth;
    const QosPtr qos = make_qos(q);
    const std::string name = topic_name(prefix, topic);
    const dds_entity_t t =
        create_topic(participant_.handle(), topic_descriptor(topic), name, qos.get());
    const dds_entity_t reader = dds_create_reader(participant_.handle(), t, qos.get(), nullptr);
    if (reader < 0) {
      throw std::runtime_error("DDS: cannot create the reader of '" + name +
                               "': " + retcode_text(reader));
    }
    const dds_entity_t cond = dds_create_readcondition(reader, DDS_ANY_STATE);
    dds_waitset_attach(waitset_, cond, reader);
    readers_.push_back(reader);
  }
}

Subscriber::~Subscriber() = default;  // the participant deletes its readers and waitset

std::vector<Received> Subscriber::take(double timeout_s) {
  dds_attach_t triggered[8];
  dds_waitset_wait(waitset_, triggered, 8, static_cast<dds_duration_t>(timeout_s * 1e9));
  std::vector<Received> out;
  constexpr size_t kBatch = 64;
  for (size_t k = 0; k < readers_.size(); ++k) {
    while (true) {
      void* samples[kBatch] = {nullptr};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = dds_take(readers_[k], samples, infos, kBatch, kBatch);
      if (n <= 0) break;
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) out.push_back(convert(topics_[k], samples[i]));
      }
      dds_return_loan(readers_[k], samples, n);
      if (static_cast<size_t>(n) < kBatch) break;
    }
  }
  return out;
}

int Subscriber::matched_writers(Topic topic) const {
  for (size_t k = 0; k < topics_.size(); ++k) {
    if (topics_[k] != topic) continue;
    dds_subscription_matched_status_t st{};
    dds_get_subscription_matched_status(readers_[k], &st);
    return static_cast<int>(st.current_count);
  }
  return 0;
}

}  // namespace avm::dds
