// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/io/run_directory.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "framework/io/tum_trajectory.h"

namespace avm::io {
namespace fs = std::filesystem;

RunDirectory RunDirectory::create(const fs::path& path) {
  std::error_code ec;
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec)) {
      throw std::runtime_error("run directory " + path.string() + ": exists and is not a folder");
    }
    const bool empty = fs::is_empty(path, ec);
    if (!empty && !fs::exists(path / kRunManifestFile, ec)) {
      throw std::runtime_error("run directory " + path.string() +
                               ": exists and is not a previous run (no " + kRunManifestFile +
                               "); choose another --run-dir or remove it");
    }
    fs::remove_all(path, ec);
    if (ec) {
      throw std::runtime_error("run directory " + path.string() +
                               ": cannot replace the previous run: " + ec.message());
    }
  }
  fs::create_directories(path, ec);
  if (ec) {
    throw std::runtime_error("run directory " + path.string() + ": cannot create: " + ec.message());
  }
  return RunDirectory(path);
}

void RunDirectory::write_text(const std::string& relative, const std::string& content) const {
  const fs::path target = path_ / relative;
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  const fs::path temporary = target.string() + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) throw std::runtime_error(target.string() + ": cannot write");
  }
  fs::rename(temporary, target, ec);
  if (ec) throw std::runtime_error(target.string() + ": cannot write: " + ec.message());
}

void RunDirectory::write_json(const std::string& relative, const nlohmann::json& value) const {
  // nlohmann::json keeps object keys sorted (std::map), so the text is deterministic.
  write_text(relative, value.dump(2) + "\n");
}

void RunDirectory::write_trajectory(const std::string& relative,
                                    const std::vector<StampedPose>& poses,
                                    const std::vector<std::string>& header_comment) const {
  std::ostringstream text;
  write_tum_trajectory(text, poses, header_comment);
  write_text(relative, text.str());
}

}  // namespace avm::io
