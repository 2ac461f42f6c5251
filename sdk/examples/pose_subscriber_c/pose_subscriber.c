/* SPDX-License-Identifier: Apache-2.0
 * Copyright 2026 The avm-slam Authors
 *
 * Subscribes to avm-slam's pose (rt/avm_slam/pose, geometry_msgs/PoseStamped: base_link in
 * map) and prints one line per pose: the stamp in nanoseconds, x, y [m] and yaw [deg].
 *   pose_subscriber_c [domain id, default 0] [poses to wait for, default 0 = forever]
 *                     [timeout in s, default 60]
 * Discovery is unicast to 127.0.0.1 like avm-slam's default (output.dds.peers); drop the
 * configuration string to use Cyclone's own ($CYCLONEDDS_URI, else multicast). */
#include <dds/dds.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "geometry_msgs.h"

static const char* kUnicast =
    "<CycloneDDS><Domain id=\"any\"><General><AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

int main(int argc, char** argv) {
  const dds_domainid_t domain = argc > 1 ? (dds_domainid_t)atoi(argv[1]) : 0;
  const long wanted = argc > 2 ? atol(argv[2]) : 0;
  const double timeout_s = argc > 3 ? atof(argv[3]) : 60.0;

  const dds_entity_t domain_entity = dds_create_domain(domain, kUnicast);
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "pose_subscriber_c: no participant on domain %u: %s\n", (unsigned)domain,
            dds_strretcode(participant));
    return 1;
  }
  /* avm-slam's pose QoS (docs/dds.md): reliable, keep-last, plain CDR (XCDR1) like ROS 2. */
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 100);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const dds_entity_t topic = dds_create_topic(
      participant, &geometry_msgs_msg_dds__PoseStamped__desc, "rt/avm_slam/pose", qos, NULL);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) {
    fprintf(stderr, "pose_subscriber_c: no reader: %s\n", dds_strretcode(reader));
    return 1;
  }

  const dds_entity_t waitset = dds_create_waitset(participant);
  dds_waitset_attach(waitset, dds_create_readcondition(reader, DDS_ANY_STATE), 0);
  const dds_time_t deadline = dds_time() + (dds_duration_t)(timeout_s * 1e9);
  long received = 0;
  while ((wanted == 0 || received < wanted) && dds_time() < deadline) {
    dds_waitset_wait_until(waitset, NULL, 0, deadline);
    void* samples[16] = {NULL};
    dds_sample_info_t infos[16];
    const int n = dds_take(reader, samples, infos, 16, 16);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const geometry_msgs_msg_dds__PoseStamped_* p = samples[i];
      const geometry_msgs_msg_dds__Quaternion_* q = &p->pose.orientation;
      const double yaw = atan2(2.0 * (q->w * q->z + q->x * q->y),
                               1.0 - 2.0 * (q->y * q->y + q->z * q->z));
      const long long stamp = (long long)p->header.stamp.sec * 1000000000LL +
                              (long long)p->header.stamp.nanosec;
      printf("%lld %.3f %.3f %.2f\n", stamp, p->pose.position.x, p->pose.position.y,
             yaw * 180.0 / M_PI);
      ++received;
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    fflush(stdout);
  }
  dds_delete(domain_entity > 0 ? domain_entity : participant);
  return wanted == 0 || received >= wanted ? 0 : 1;
}
