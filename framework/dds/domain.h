// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// A Cyclone DDS participant on a configured domain (docs/dds.md, DESIGN.md §7), and the QoS
// of avm-slam's topics.
//
// Discovery: with peers (the default, 127.0.0.1), the domain is created from a generated
// Cyclone configuration — unicast discovery to those peers, multicast off, participant index
// auto with room for many participants on one host — since these machines' loopback has no
// multicast. With no peers, Cyclone's own configuration applies ($CYCLONEDDS_URI, else
// multicast discovery), which is what a vehicle network usually wants.
//
// Domain id: the configured one, or with -1 $ROS_DOMAIN_ID when it is set, else 0.
//
// One process may hold several participants (a test's publisher and subscriber): the domain
// entity is shared and deleted with the last participant on it.
#ifndef AVM_FRAMEWORK_DDS_DOMAIN_H_
#define AVM_FRAMEWORK_DDS_DOMAIN_H_

#include <dds/dds.h>

#include <memory>
#include <string>
#include <vector>

namespace avm::dds {

// The ids ROS 2 allows (and Cyclone accepts with participant index auto).
constexpr int kMaxDomainId = 232;

struct DomainOptions {
  int domain_id = -1;  // -1: $ROS_DOMAIN_ID when set, else 0
  std::vector<std::string> peers = {"127.0.0.1"};
};

// The domain id `configured` stands for. Throws std::invalid_argument when -1 and
// $ROS_DOMAIN_ID is not an integer in [0, 232], naming the variable.
int resolve_domain_id(int configured);

// The Cyclone configuration (XML) for unicast discovery to `peers`.
std::string unicast_config_xml(const std::vector<std::string>& peers);

class Participant {
 public:
  // Throws std::invalid_argument for a bad domain id or peer (config::dds_peer_problem), and
  // std::runtime_error naming the domain and Cyclone's reason when it cannot be made.
  explicit Participant(const DomainOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds_entity_t handle() const { return participant_; }
  int domain_id() const { return domain_id_; }

 private:
  void release_domain();  // this participant's share of the process's domain entity

  int domain_id_ = 0;
  bool owns_domain_ref_ = false;
  dds_entity_t participant_ = 0;
};

// QoS of a topic (docs/dds.md): always reliable; keep-last `depth`; transient-local or
// volatile; a deadline when deadline_s > 0; automatic liveliness; XCDR1 (plain CDR, what ROS 2
// speaks). `max_blocking_s` bounds a reliable write under flow control.
struct TopicQos {
  bool transient_local = false;
  int depth = 10;
  double deadline_s = 0.0;
  double max_blocking_s = 0.1;
};

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;
QosPtr make_qos(const TopicQos& q);

// A topic of `type` named `name` on `participant`; throws std::runtime_error naming the topic
// and Cyclone's reason when it cannot be made.
dds_entity_t create_topic(dds_entity_t participant, const dds_topic_descriptor_t* type,
                          const std::string& name, const dds_qos_t* qos);

// Cyclone's text for a negative return code, with the code.
std::string retcode_text(dds_return_t rc);

}  // namespace avm::dds

#endif  // AVM_FRAMEWORK_DDS_DOMAIN_H_
