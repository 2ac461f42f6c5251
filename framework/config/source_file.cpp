// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/source_file.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/config/embedded_file.h"
#include "framework/config/problem.h"

namespace avm::config {
namespace {

namespace fs = std::filesystem;

const detail::EmbeddedFile* find_builtin(const std::string& path) {
  if (!is_builtin_path(path)) {
    return nullptr;
  }
  const std::string relative =
      fs::path(path.substr(sizeof(kBuiltinPrefix))).lexically_normal().generic_string();
  for (size_t i = 0; i < detail::kEmbeddedFileCount; ++i) {
    if (relative == detail::kEmbeddedFiles[i].path) {
      return &detail::kEmbeddedFiles[i];
    }
  }
  return nullptr;
}

[[noreturn]] void cannot_read(const std::string& path, const std::string& reason) {
  Problem p;
  p.where.file = path;
  p.message = "cannot read: " + reason;
  throw ConfigError({p});
}

}  // namespace

bool is_builtin_path(const std::string& path) {
  const std::string prefix = std::string(kBuiltinPrefix) + "/";
  return path.compare(0, prefix.size(), prefix) == 0;
}

std::vector<std::string> builtin_file_names() {
  std::vector<std::string> names;
  for (size_t i = 0; i < detail::kEmbeddedFileCount; ++i) {
    names.push_back(std::string(kBuiltinPrefix) + "/" + detail::kEmbeddedFiles[i].path);
  }
  std::sort(names.begin(), names.end());
  return names;
}

bool source_file_exists(const std::string& path) {
  if (is_builtin_path(path)) {
    return find_builtin(path) != nullptr;
  }
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::string read_source_file(const std::string& path) {
  if (is_builtin_path(path)) {
    const detail::EmbeddedFile* file = find_builtin(path);
    if (file == nullptr) {
      std::string known;
      for (const auto& name : builtin_file_names()) {
        known += (known.empty() ? "" : ", ") + name;
      }
      cannot_read(path, "no such built-in file (built in: " + known + ")");
    }
    return std::string(reinterpret_cast<const char*>(file->data), file->size);
  }
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    cannot_read(path, "is a folder, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    cannot_read(path, std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    cannot_read(path, std::strerror(errno));
  }
  return text.str();
}

std::string directory_of(const std::string& file) {
  if (is_builtin_path(file)) {
    return fs::path(file).lexically_normal().parent_path().generic_string();
  }
  std::error_code ec;
  const fs::path absolute = fs::absolute(file, ec);
  return (ec ? fs::path(file) : absolute).lexically_normal().parent_path().generic_string();
}

std::string resolve_path(const std::string& path, const std::string& base_dir) {
  if (path.empty()) {
    return path;
  }
  const fs::path p(path);
  if (p.is_absolute() || is_builtin_path(path)) {
    return p.lexically_normal().generic_string();
  }
  return (fs::path(base_dir) / p).lexically_normal().generic_string();
}

std::string plugin_readable_path(const std::string& resolved) {
  if (!is_builtin_path(resolved) || !source_file_exists(resolved)) {
    return resolved;
  }
  const std::string content = read_source_file(resolved);
  uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a: names the copy by its content
  for (const unsigned char c : content) {
    hash = (hash ^ c) * 0x100000001b3ULL;
  }
  char name[32];
  std::snprintf(name, sizeof name, "%016llx", static_cast<unsigned long long>(hash));
  std::error_code ec;
  const fs::path dir =
      fs::temp_directory_path(ec) / ("avm-slam-builtin-" + std::to_string(::getuid())) / name;
  const fs::path target = dir / fs::path(resolved).filename();
  if (!fs::exists(target, ec)) {
    fs::create_directories(dir, ec);
    const fs::path partial = target.string() + "." + std::to_string(::getpid()) + ".partial";
    {
      std::ofstream out(partial, std::ios::binary | std::ios::trunc);
      out << content;
      if (!out) {
        throw std::runtime_error(resolved + ": cannot copy the built-in file to " +
                                 partial.string());
      }
    }
    fs::rename(partial, target, ec);
  }
  return target.string();
}

}  // namespace avm::config
