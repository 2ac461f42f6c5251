// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The source family [provisional, ABI 0.x]: a stream of sensor events in non-decreasing time
// per sensor (the garage simulator, a dataset reader). The event's views stay valid until the
// next call to next() on the same instance. A source may provide ground truth; only the run
// directory's truth/ and framework/eval read it.
#ifndef AVM_SDK_SOURCE_H_
#define AVM_SDK_SOURCE_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/plugin.h"
#include "avm/sdk/status.h"

namespace avm::sdk {

class SourcePlugin : public Plugin {
 public:
  static constexpr avm_family kFamily = AVM_FAMILY_SOURCE;
  using Table = avm_source_table;
  using Plugin::Plugin;

  // A static ground-truth file: its path under truth/ and its bytes.
  struct TruthFile {
    std::string relative_path;
    std::string bytes;
  };

  // Bit mask of avm_sensor_kind.
  virtual uint32_t provided_sensors() const = 0;
  // Fills the next event; false at the end of the data.
  virtual bool next(avm_source_event* event) = 0;
  // The rig the data was recorded with as rig.yaml text; empty when the source has none.
  virtual const std::string& rig_yaml() const {
    static const std::string none;
    return none;
  }
  // Counts and stamps known before streaming; -1 where unknown. (Not named info(): a plugin
  // class already has the static info() that AVM_REGISTER_PLUGIN reads, and a static and a
  // non-static member of the same name and parameters cannot coexist.)
  virtual avm_source_info source_info() const { return {-1, -1, -1, -1, -1, -1, -1}; }
  // Static ground truth (vector map, surveyed points ...); must stay unchanged for the
  // instance's life (the host keeps pointers into it).
  virtual const std::vector<TruthFile>& truth_files() const {
    static const std::vector<TruthFile> none;
    return none;
  }

  static void fill_table(Table* table) {
    table->provided_sensors = [](avm_instance* instance) -> uint32_t {
      uint32_t mask = 0;
      if (guard(nullptr, [&] { mask = family_of<SourcePlugin>(instance).provided_sensors(); }) !=
          AVM_OK) {
        return 0;
      }
      return mask;
    };
    table->next = [](avm_instance* instance, avm_source_event* out, avm_error* error) {
      bool more = false;
      const avm_status status =
          guard(error, [&] { more = family_of<SourcePlugin>(instance).next(out); });
      if (status == AVM_OK && !more) {
        return AVM_ERROR_END_OF_DATA;
      }
      return status;
    };
    table->rig_yaml = [](avm_instance* instance) -> const char* {
      const char* text = nullptr;
      guard(nullptr, [&] {
        const std::string& yaml = family_of<SourcePlugin>(instance).rig_yaml();
        text = yaml.empty() ? nullptr : yaml.c_str();
      });
      return text;
    };
    table->info = [](avm_instance* instance, avm_source_info* out, avm_error* error) {
      return guard(error, [&] { *out = family_of<SourcePlugin>(instance).source_info(); });
    };
    table->truth_file_count = [](avm_instance* instance) -> size_t {
      size_t count = 0;
      guard(nullptr, [&] { count = family_of<SourcePlugin>(instance).truth_files().size(); });
      return count;
    };
    table->truth_file = [](avm_instance* instance, size_t index, const char** relative_path,
                           const uint8_t** data, size_t* size, avm_error* error) {
      return guard(error, [&] {
        const auto& files = family_of<SourcePlugin>(instance).truth_files();
        if (index >= files.size()) {
          throw invalid_argument("truth file " + std::to_string(index) + " of " +
                                 std::to_string(files.size()));
        }
        *relative_path = files[index].relative_path.c_str();
        *data = reinterpret_cast<const uint8_t*>(files[index].bytes.data());
        *size = files[index].bytes.size();
      });
    };
  }
};

class Source {
 public:
  Source(avm_instance* instance, const avm_source_table* table)
      : instance_(instance), table_(table) {}
  uint32_t provided_sensors() const { return table_->provided_sensors(instance_); }
  // False at the end of the data; throws Error on a failure.
  bool next(avm_source_event* event) const {
    avm_error error{};
    const avm_status status = table_->next(instance_, event, &error);
    if (status == AVM_ERROR_END_OF_DATA) {
      return false;
    }
    throw_on_error(status, error, "source next");
    return true;
  }
  // The entries of API minor 2; a minor-1 source has no rig, no info and no truth files.
  bool has_minor2() const {
    return table_->api_minor >= 2 && table_->struct_size >= sizeof(avm_source_table);
  }
  // The source's rig.yaml text; empty when it carries none.
  std::string rig_yaml() const {
    const char* text = has_minor2() ? table_->rig_yaml(instance_) : nullptr;
    return text == nullptr ? std::string() : std::string(text);
  }
  avm_source_info info() const {
    avm_source_info out{-1, -1, -1, -1, -1, -1, -1};
    if (has_minor2()) {
      avm_error error{};
      throw_on_error(table_->info(instance_, &out, &error), error, "source info");
    }
    return out;
  }
  struct TruthFileView {
    std::string relative_path;
    const uint8_t* data = nullptr;
    size_t size = 0;
  };
  std::vector<TruthFileView> truth_files() const {
    std::vector<TruthFileView> files;
    const size_t count = has_minor2() ? table_->truth_file_count(instance_) : 0;
    for (size_t i = 0; i < count; ++i) {
      const char* path = nullptr;
      TruthFileView view;
      avm_error error{};
      throw_on_error(table_->truth_file(instance_, i, &path, &view.data, &view.size, &error),
                     error, "source truth file");
      view.relative_path = path == nullptr ? std::string() : std::string(path);
      files.push_back(std::move(view));
    }
    return files;
  }

 private:
  avm_instance* instance_;
  const avm_source_table* table_;
};

}  // namespace avm::sdk

#endif  // AVM_SDK_SOURCE_H_
