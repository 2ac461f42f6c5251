// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/dds_names.h"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace avm::config {

std::string normalize_topic_prefix(const std::string& prefix) {
  if (prefix.empty()) {
    return prefix;
  }
  std::string p = prefix;
  while (!p.empty() && p.back() == '/') p.pop_back();
  while (!p.empty() && p.front() == '/') p.erase(p.begin());
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("'" + prefix + "' is not a ROS 2 name: " + why);
  };
  if (p.empty()) throw bad("no name between the slashes");
  size_t start = 0;
  while (start <= p.size()) {
    const size_t end = std::min(p.find('/', start), p.size());
    const std::string token = p.substr(start, end - start);
    if (token.empty()) throw bad("empty token (\"//\")");
    if (std::isdigit(static_cast<unsigned char>(token.front()))) {
      throw bad("token '" + token + "' starts with a digit");
    }
    for (const char c : token) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) {
        throw bad(std::string("character '") + c + "' (letters, digits, '_' and '/' only)");
      }
    }
    start = end + 1;
  }
  return p + "/";
}

std::string dds_peer_problem(const std::string& peer) {
  unsigned char buf[16];
  if (inet_pton(AF_INET, peer.c_str(), buf) == 1 || inet_pton(AF_INET6, peer.c_str(), buf) == 1) {
    return "";
  }
  const bool host_name =
      !peer.empty() && peer.size() <= 253 && std::all_of(peer.begin(), peer.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.';
      });
  return host_name ? "" : "'" + peer + "' is not an IP address or host name";
}

}  // namespace avm::config
