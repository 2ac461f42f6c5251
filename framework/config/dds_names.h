// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The names output.dds takes (docs/dds.md), checked when the configuration loads so that a bad
// one is a configuration error at its file:line:col; framework/dds uses the same rules.
#ifndef AVM_FRAMEWORK_CONFIG_DDS_NAMES_H_
#define AVM_FRAMEWORK_CONFIG_DDS_NAMES_H_

#include <string>

namespace avm::config {

// "avm_slam" → "avm_slam/", "/car1/avm_slam/" → "car1/avm_slam/", "" stays "". Throws
// std::invalid_argument ("'a//b' is not a ROS 2 name: ...") for a prefix that is not one:
// letters, digits and '_' in tokens separated by '/', no empty or digit-leading token.
std::string normalize_topic_prefix(const std::string& prefix);

// Why `peer` is not an IPv4 or IPv6 address or a host name; "" when it is one.
std::string dds_peer_problem(const std::string& peer);

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_DDS_NAMES_H_
