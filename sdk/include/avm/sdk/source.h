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

#include "avm/sdk/abi.h"
#include "avm/sdk/plugin.h"
#include "avm/sdk/status.h"

namespace avm::sdk {

class SourcePlugin : public Plugin {
 public:
  static constexpr avm_family kFamily = AVM_FAMILY_SOURCE;
  using Table = avm_source_table;
  using Plugin::Plugin;

  // Bit mask of avm_sensor_kind.
  virtual uint32_t provided_sensors() const = 0;
  // Fills the next event; false at the end of the data.
  virtual bool next(avm_source_event* event) = 0;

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

 private:
  avm_instance* instance_;
  const avm_source_table* table_;
};

}  // namespace avm::sdk

#endif  // AVM_SDK_SOURCE_H_
