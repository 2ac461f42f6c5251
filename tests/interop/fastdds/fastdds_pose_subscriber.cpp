// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// avm_fastdds_pose_subscriber <domain_id> <max_samples> <timeout_s>
//
// A subscriber to avm-slam's poses built on eProsima Fast DDS instead of Cyclone DDS, from the
// same IDL (sdk/idl/geometry_msgs.idl): the second DDS implementation of the interop test
// (fastdds_interop_test.cpp). It reads geometry_msgs::msg::dds_::PoseStamped_ on
// rt/avm_slam/pose, reliable and volatile, and prints each sample's header stamp as one line of
// int64 nanoseconds on standard output, flushed at once.
//
// Discovery mirrors avm-slam's Cyclone configuration on a loopback without multicast
// (DESIGN.md §7): UDPv4 only, initial peer 127.0.0.1. Fast DDS listens on the well-known
// metatraffic unicast port of its participant id, where Cyclone's unicast discovery sends.
//
// It ends with exit code 0 when `max_samples` samples were printed (0: no limit) or on SIGINT or
// SIGTERM, after printing every sample already received; with 1 after `timeout_s` seconds; with
// 2 on bad arguments or a failed setup. Not when the writer leaves: Fast DDS 2.9 ignores the
// key-only DATA by which Cyclone announces a deleted writer or participant (a serialized key,
// no PID_KEY_HASH) and notices only when the participant's lease expires, 10 s later.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <memory>

#include "geometry_msgsPubSubTypes.h"

namespace {

// Not `dds`: Fast DDS's Topic.hpp declares a global namespace of that name.
namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

// Set by SIGINT and SIGTERM: print what was received, then exit.
volatile std::sig_atomic_t stop_requested = 0;
void request_stop(int /*signal*/) { stop_requested = 1; }

// Parses all of `text` as an integer in [min, max], or fails with a message naming `what`.
bool parse_int(const char* text, long min, long max, const char* what, long* value) {
  char* end = nullptr;
  *value = std::strtol(text, &end, 10);
  if (*text == '\0' || *end != '\0' || *value < min || *value > max) {
    std::fprintf(stderr, "avm_fastdds_pose_subscriber: %s '%s' is not an integer in [%ld, %ld]\n",
                 what, text, min, max);
    return false;
  }
  return true;
}

fdds::DomainParticipantQos participant_qos() {
  fdds::DomainParticipantQos qos;
  qos.name("avm_fastdds_pose_subscriber");
  // UDPv4 only: the shared-memory transport is Fast DDS's own and Cyclone does not speak it.
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(
      std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  // Port 0: Fast DDS sends SPDP to the well-known metatraffic unicast ports of participant ids
  // 0..maxInitialPeersRange on this address, as Cyclone's <Peer> does.
  eprosima::fastrtps::rtps::Locator_t peer;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  return qos;
}

fdds::DataReaderQos reader_qos(const fdds::Subscriber& subscriber) {
  fdds::DataReaderQos qos = subscriber.get_default_datareader_qos();
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  // Keep-all: a keep-last reader would overwrite samples not yet taken, and every stamp counts.
  qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  return qos;
}

}  // namespace

int main(int argc, char** argv) {
  long domain_id = 0, max_samples = 0, timeout_s = 0;
  if (argc != 4) {
    std::fprintf(stderr,
                 "usage: avm_fastdds_pose_subscriber <domain_id> <max_samples> "
                 "<timeout_s>\n");
    return 2;
  }
  // 232: the largest domain id whose RTPS ports fit in 16 bits.
  if (!parse_int(argv[1], 0, 232, "domain_id", &domain_id) ||
      !parse_int(argv[2], 0, 1000000000, "max_samples", &max_samples) ||
      !parse_int(argv[3], 1, 86400, "timeout_s", &timeout_s)) {
    return 2;
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);

  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* participant =
      factory->create_participant(static_cast<fdds::DomainId_t>(domain_id), participant_qos());
  if (participant == nullptr) {
    std::fprintf(stderr, "avm_fastdds_pose_subscriber: cannot create a participant on domain %ld\n",
                 domain_id);
    return 2;
  }
  fdds::TypeSupport type(new geometry_msgs::msg::dds_::PoseStamped_PubSubType());
  fdds::Topic* topic = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::DataReader* reader = nullptr;
  if (type.register_type(participant) == ReturnCode::RETCODE_OK) {
    topic = participant->create_topic("rt/avm_slam/pose", type.get_type_name(),
                                      fdds::TOPIC_QOS_DEFAULT);
  }
  if (topic != nullptr) {
    subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  }
  if (subscriber != nullptr) {
    reader = subscriber->create_datareader(topic, reader_qos(*subscriber));
  }
  if (reader == nullptr) {
    std::fprintf(stderr,
                 "avm_fastdds_pose_subscriber: cannot create the reader of "
                 "rt/avm_slam/pose\n");
    participant->delete_contained_entities();
    factory->delete_participant(participant);
    return 2;
  }

  const auto end = Clock::now() + std::chrono::seconds(timeout_s);
  geometry_msgs::msg::dds_::PoseStamped_ pose;
  fdds::SampleInfo info;
  long printed = 0;
  int exit_code = 1;
  while (Clock::now() < end) {
    // Read before taking: whatever arrived before the signal is taken below.
    const bool stopping = stop_requested != 0;
    while (reader->take_next_sample(&pose, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) {
        continue;
      }
      const auto& stamp = pose.header().stamp();
      std::printf("%lld\n", static_cast<long long>(stamp.sec()) * 1000000000LL +
                                static_cast<long long>(stamp.nanosec()));
      std::fflush(stdout);
      if (++printed == max_samples) {
        break;
      }
    }
    if (stopping || (max_samples > 0 && printed == max_samples)) {
      exit_code = 0;
      break;
    }
    reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100000000));
  }
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return exit_code;
}
