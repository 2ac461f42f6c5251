// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The frozen wire test (docs/dds.md): the serialized bytes of a known PoseStamped, written with
// avm-slam's QoS, equal the bytes derived by hand from the CDR rules. frame_id "odom" makes
// the encodings differ: after its 4 + 5 bytes, plain CDR (XCDR1, what ROS 2 speaks) aligns
// the following doubles to 8 and XCDR2 only to 4.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "framework/dds/domain.h"
#include "geometry_msgs.h"

namespace avm::dds {
namespace {

// By hand, little-endian plain CDR:
const std::vector<uint8_t> kExpected = {
    0x00, 0x01, 0x00, 0x00,  // encapsulation CDR_LE (XCDR1), options 0
    0x01, 0x00, 0x00, 0x00,  // header.stamp.sec = 1                        offset 0
    0x00, 0x65, 0xCD, 0x1D,  // header.stamp.nanosec = 500000000 (0x1DCD6500)   4
    0x05, 0x00, 0x00, 0x00,  // frame_id length 5, the NUL included             8
    'o',  'd',  'o',  'm',  0x00,  // "odom\0"                                  12..16
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // 7 bytes: 17 → 24, doubles align to 8
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F,  // position.x = 1.0            24
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xC0,  // position.y = -2.0           32
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE0, 0x3F,  // position.z = 0.5            40
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // orientation.x = 0           48
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // orientation.y = 0           56
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // orientation.z = 0           64
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F,  // orientation.w = 1.0         72
};

TEST(DdsWire, PoseStampedIsPlainCdrAsRos2ExpectsIt) {
  DomainOptions domain;
  domain.domain_id = 205;
  Participant participant(domain);
  const QosPtr qos = make_qos(TopicQos{});
  const dds_entity_t topic =
      dds_create_topic(participant.handle(), &geometry_msgs_msg_dds__PoseStamped__desc,
                       "rt/wire_test/pose", qos.get(), nullptr);
  ASSERT_GT(topic, 0);
  const dds_entity_t reader = dds_create_reader(participant.handle(), topic, qos.get(), nullptr);
  const dds_entity_t writer = dds_create_writer(participant.handle(), topic, qos.get(), nullptr);
  ASSERT_GT(reader, 0);
  ASSERT_GT(writer, 0);
  char frame[] = "odom";
  geometry_msgs_msg_dds__PoseStamped_ pose{};
  pose.header.stamp.sec = 1;
  pose.header.stamp.nanosec = 500000000;
  pose.header.frame_id = frame;
  pose.pose.position = {1.0, -2.0, 0.5};
  pose.pose.orientation = {0.0, 0.0, 0.0, 1.0};
  ASSERT_EQ(dds_write(writer, &pose), DDS_RETCODE_OK);

  struct ddsi_serdata* data = nullptr;
  dds_sample_info_t info;
  int n = 0;
  for (int tries = 0; tries < 500 && n <= 0; ++tries) {
    n = dds_takecdr(reader, &data, 1, &info, DDS_ANY_STATE);
    if (n <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(n, 1);
  std::vector<uint8_t> bytes(ddsi_serdata_size(data));
  ddsi_serdata_to_ser(data, 0, bytes.size(), bytes.data());
  ddsi_serdata_unref(data);
  EXPECT_EQ(bytes, kExpected);
}

}  // namespace
}  // namespace avm::dds
