// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/dds/domain.h"

#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>

#include "framework/config/dds_names.h"

namespace avm::dds {
namespace {

// Domains this process created, with the participants on each.
struct DomainEntry {
  dds_entity_t domain = 0;
  int participants = 0;
};
std::mutex& domains_mutex() {
  static std::mutex m;
  return m;
}
std::map<int, DomainEntry>& domains() {
  static std::map<int, DomainEntry> d;
  return d;
}

}  // namespace

int resolve_domain_id(int configured) {
  if (configured >= 0) {
    return configured;
  }
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (env == nullptr || *env == '\0') {
    return 0;
  }
  char* end = nullptr;
  const long id = std::strtol(env, &end, 10);
  if (*end != '\0' || id < 0 || id > kMaxDomainId) {
    throw std::invalid_argument("ROS_DOMAIN_ID='" + std::string(env) +
                                "' is not a domain id in [0, " + std::to_string(kMaxDomainId) +
                                "] (output.dds.domain_id -1 takes it from there)");
  }
  return static_cast<int>(id);
}

std::string unicast_config_xml(const std::vector<std::string>& peers) {
  std::string xml =
      "<CycloneDDS><Domain id=\"any\"><General><AllowMulticast>false</AllowMulticast></General>"
      "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
      "<MaxAutoParticipantIndex>100</MaxAutoParticipantIndex><Peers>";
  for (const std::string& p : peers) {
    xml += "<Peer address=\"" + p + "\"/>";
  }
  xml += "</Peers></Discovery></Domain></CycloneDDS>";
  return xml;
}

dds_entity_t create_topic(dds_entity_t participant, const dds_topic_descriptor_t* type,
                          const std::string& name, const dds_qos_t* qos) {
  const dds_entity_t t = dds_create_topic(participant, type, name.c_str(), qos, nullptr);
  if (t < 0) {
    throw std::runtime_error("DDS: cannot create topic '" + name + "': " + retcode_text(t));
  }
  return t;
}

std::string retcode_text(dds_return_t rc) {
  return std::string(dds_strretcode(rc)) + " (" + std::to_string(rc) + ")";
}

Participant::Participant(const DomainOptions& options)
    : domain_id_(resolve_domain_id(options.domain_id)) {
  for (const std::string& peer : options.peers) {
    const std::string why = config::dds_peer_problem(peer);
    if (!why.empty()) throw std::invalid_argument("DDS peer " + why);
  }
  if (domain_id_ > kMaxDomainId) {
    throw std::invalid_argument("DDS domain id " + std::to_string(domain_id_) +
                                " is outside [0, " + std::to_string(kMaxDomainId) + "]");
  }
  {
    std::lock_guard<std::mutex> lock(domains_mutex());
    DomainEntry& entry = domains()[domain_id_];
    if (entry.participants == 0 && !options.peers.empty()) {
      const std::string xml = unicast_config_xml(options.peers);
      const dds_entity_t domain =
          dds_create_domain(static_cast<dds_domainid_t>(domain_id_), xml.c_str());
      // PRECONDITION_NOT_MET: another library in this process made the domain already.
      if (domain < 0 && domain != DDS_RETCODE_PRECONDITION_NOT_MET) {
        domains().erase(domain_id_);
        throw std::runtime_error("DDS: cannot create domain " + std::to_string(domain_id_) +
                                 ": " + retcode_text(domain));
      }
      entry.domain = domain > 0 ? domain : 0;
    }
    ++entry.participants;
    owns_domain_ref_ = true;
  }
  participant_ =
      dds_create_participant(static_cast<dds_domainid_t>(domain_id_), nullptr, nullptr);
  if (participant_ < 0) {
    const dds_return_t rc = participant_;
    participant_ = 0;
    release_domain();
    throw std::runtime_error("DDS: cannot create a participant on domain " +
                             std::to_string(domain_id_) + ": " + retcode_text(rc));
  }
}

Participant::~Participant() {
  if (participant_ > 0) {
    dds_delete(participant_);
    participant_ = 0;
  }
  release_domain();
}

void Participant::release_domain() {
  if (!owns_domain_ref_) {
    return;
  }
  owns_domain_ref_ = false;
  std::lock_guard<std::mutex> lock(domains_mutex());
  auto it = domains().find(domain_id_);
  if (it != domains().end() && --it->second.participants == 0) {
    if (it->second.domain > 0) {
      dds_delete(it->second.domain);
    }
    domains().erase(it);
  }
}

QosPtr make_qos(const TopicQos& q) {
  QosPtr qos(dds_create_qos());
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE,
                       static_cast<dds_duration_t>(q.max_blocking_s * 1e9));
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, q.depth);
  dds_qset_durability(qos.get(), q.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL
                                                   : DDS_DURABILITY_VOLATILE);
  if (q.deadline_s > 0.0) {
    dds_qset_deadline(qos.get(), static_cast<dds_duration_t>(q.deadline_s * 1e9));
  }
  dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos.get(), 1, &xcdr1);
  return qos;
}

}  // namespace avm::dds
