// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/app/run_stages.h"

namespace avm::app {
namespace {

struct Stage {
  const char* name;
  const config::PluginSlot* slot;  // null: a kernel stage
  bool kernel_built = false;       // a kernel stage that exists
  const char* off_reason = "";     // why a built kernel stage does not run ("" = it runs)
};

}  // namespace

std::vector<std::string> stages_not_built(const config::Config& c) {
  const char* backend_off = c.backend.enabled ? "" : "backend.enabled: false";
  const char* dds_off = c.output.dds.enabled ? "" : "output.dds.enabled: false";
  const Stage stages[] = {
      {"source", &c.source},
      {"fusion", &c.fusion},
      {"stitching", &c.frontend.stitcher},
      {"flare removal", &c.frontend.flare_remover},
      {"segmentation", &c.frontend.segmenter},
      {"semantic ICP", &c.frontend.matcher},
      {"submaps", nullptr, true, backend_off},
      {"loop detection", &c.backend.loop_detector},
      {"pose graph", nullptr, true, backend_off},
      {"DDS output", nullptr, true, dds_off},
  };
  std::vector<std::string> out;
  for (const Stage& s : stages) {
    if (s.slot == nullptr) {
      if (!s.kernel_built) {
        out.emplace_back(s.name);
      } else if (*s.off_reason != '\0') {
        out.push_back(std::string(s.name) + " (" + s.off_reason + ")");
      }
    } else if (!s.slot->enabled()) {
      out.push_back(std::string(s.name) + " (no plugin configured)");
    }
  }
  return out;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out.empty() ? "none" : out;
}

}  // namespace avm::app
