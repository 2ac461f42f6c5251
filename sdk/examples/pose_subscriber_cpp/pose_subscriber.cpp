// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Subscribes to avm-slam's pose (rt/avm_slam/pose) and status (rt/avm_slam/status,
// transient-local: the current one arrives at once) and prints one line per pose — stamp in
// nanoseconds, x, y [m], yaw [deg] — and one "# status ..." line per status.
//   pose_subscriber_cpp [domain id, default 0] [poses to wait for, default 0 = forever]
//                       [timeout in s, default 60]
// Cyclone DDS's C API from C++, with RAII for the entities; unicast discovery to 127.0.0.1
// like avm-slam's default (output.dds.peers).
#include <dds/dds.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "avm_slam_msgs.h"
#include "geometry_msgs.h"

namespace {

const char* kUnicast =
    "<CycloneDDS><Domain id=\"any\"><General><AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

// Deletes an entity and its children.
class Entity {
 public:
  explicit Entity(dds_entity_t e, const char* what) : e_(e) {
    if (e < 0) throw std::runtime_error(std::string(what) + ": " + dds_strretcode(e));
  }
  ~Entity() { dds_delete(e_); }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  dds_entity_t get() const { return e_; }

 private:
  dds_entity_t e_;
};

// avm-slam's QoS (docs/dds.md): reliable, keep-last, plain CDR (XCDR1) like ROS 2; status is
// transient-local.
dds_qos_t* qos_for(bool transient_local) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, transient_local ? 1 : 100);
  if (transient_local) dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  return qos;
}

dds_entity_t make_reader(dds_entity_t participant, const dds_topic_descriptor_t* type,
                         const char* name, bool transient_local) {
  dds_qos_t* qos = qos_for(transient_local);
  const dds_entity_t topic = dds_create_topic(participant, type, name, qos, nullptr);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  if (reader < 0) throw std::runtime_error(std::string(name) + ": " + dds_strretcode(reader));
  return reader;
}

}  // namespace

int main(int argc, char** argv) try {
  const auto domain = static_cast<dds_domainid_t>(argc > 1 ? std::atoi(argv[1]) : 0);
  const long wanted = argc > 2 ? std::atol(argv[2]) : 0;
  const double timeout_s = argc > 3 ? std::atof(argv[3]) : 60.0;

  const Entity domain_entity(dds_create_domain(domain, kUnicast), "domain");
  const Entity participant(dds_create_participant(domain, nullptr, nullptr), "participant");
  const dds_entity_t poses = make_reader(
      participant.get(), &geometry_msgs_msg_dds__PoseStamped__desc, "rt/avm_slam/pose", false);
  const dds_entity_t status = make_reader(
      participant.get(), &avm_slam_msgs_msg_dds__Status__desc, "rt/avm_slam/status", true);
  const dds_entity_t waitset = dds_create_waitset(participant.get());
  dds_waitset_attach(waitset, dds_create_readcondition(poses, DDS_ANY_STATE), 0);
  dds_waitset_attach(waitset, dds_create_readcondition(status, DDS_ANY_STATE), 1);

  const dds_time_t deadline = dds_time() + static_cast<dds_duration_t>(timeout_s * 1e9);
  long received = 0;
  while ((wanted == 0 || received < wanted) && dds_time() < deadline) {
    dds_waitset_wait_until(waitset, nullptr, 0, deadline);
    void* samples[16] = {nullptr};
    dds_sample_info_t infos[16];
    int n = dds_take(poses, samples, infos, 16, 16);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* p = static_cast<const geometry_msgs_msg_dds__PoseStamped_*>(samples[i]);
      const auto& q = p->pose.orientation;
      const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
      std::printf("%lld %.3f %.3f %.2f\n",
                  static_cast<long long>(p->header.stamp.sec) * 1000000000LL + p->header.stamp.nanosec,
                  p->pose.position.x, p->pose.position.y, yaw * 180.0 / M_PI);
      ++received;
    }
    if (n > 0) dds_return_loan(poses, samples, n);
    n = dds_take(status, samples, infos, 16, 16);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* s = static_cast<const avm_slam_msgs_msg_dds__Status_*>(samples[i]);
      std::printf("# status %s %s: %u keyframes, %u submaps, %u loops\n", s->fusion_mode,
                  s->tracking_state, s->keyframes, s->submaps, s->loops);
    }
    if (n > 0) dds_return_loan(status, samples, n);
    std::fflush(stdout);
  }
  return wanted == 0 || received >= wanted ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "pose_subscriber_cpp: %s\n", e.what());
  return 1;
}
