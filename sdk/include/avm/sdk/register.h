// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// AVM_REGISTER_PLUGIN(Class): write it once, in one .cpp of a plugin library, after the class.
// It exports the library's query function (avm_plugin_query_v<MAJOR>) returning a descriptor
// built from Class::info() and the family table of Class's base. `Class` must
//   - derive from one family base (CameraModelPlugin, StitcherPlugin, ...),
//   - have a constructor taking `const avm::sdk::PluginContext&` (throw to refuse a config),
//   - have `static avm::sdk::PluginInfo info()`.
// Parameters are validated against info().params before the constructor runs; every problem
// is reported in one message.
#ifndef AVM_SDK_REGISTER_H_
#define AVM_SDK_REGISTER_H_

#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/params.h"
#include "avm/sdk/plugin.h"
#include "avm/sdk/status.h"
#include "avm/sdk/version.h"

#ifndef AVM_PLUGIN_BUILD_TYPE
#ifdef NDEBUG
#define AVM_PLUGIN_BUILD_TYPE "NDEBUG"
#else
#define AVM_PLUGIN_BUILD_TYPE "assertions on"
#endif
#endif

namespace avm::sdk::detail {

inline std::string compiler_id() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown compiler";
#endif
}

inline std::string build_fingerprint() {
  return "compiler=" + compiler_id() + "; sdk=" + AVM_SDK_VERSION + " (git " + AVM_SDK_GIT_SHA +
         "); build=" + AVM_PLUGIN_BUILD_TYPE;
}

template <typename T>
const PluginInfo& plugin_info() {
  static const PluginInfo info = T::info();
  return info;
}

template <typename T>
avm_status create(const avm_create_args* args, avm_instance** out, avm_error* error) {
  return guard(error, [&] {
    if (args == nullptr || out == nullptr) {
      throw invalid_argument("create: null argument");
    }
    const PluginInfo& info = plugin_info<T>();
    const std::vector<std::string> problems = validate_params(info.params, args->params);
    if (!problems.empty()) {
      std::string message;
      for (const auto& p : problems) {
        message += (message.empty() ? "" : "; ") + p;
      }
      throw invalid_argument(message);
    }
    const PluginContext context(args, &info.params);
    Plugin* plugin = new T(context);
    *out = reinterpret_cast<avm_instance*>(plugin);
  });
}

inline void destroy(avm_instance* instance) { delete plugin_of(instance); }

// The C descriptor and everything it points to, built once per library.
template <typename T>
class Registration {
 public:
  Registration() : info_(plugin_info<T>()), fingerprint_(build_fingerprint()) {
    table_ = typename T::Table{};
    table_.struct_size = sizeof(typename T::Table);
    table_.api_minor = AVM_ABI_MINOR;
    table_.create = &create<T>;
    table_.destroy = &destroy;
    T::fill_table(&table_);

    enum_ptrs_.resize(info_.params.size());
    // Own copies: the views below point into them, and nothing else ever rebuilds their views.
    for (const auto& s : info_.params) {
      defaults_.push_back(s.default_value);
    }
    for (size_t i = 0; i < info_.params.size(); ++i) {
      const ParamSpec& s = info_.params[i];
      for (const auto& e : s.enum_values) {
        enum_ptrs_[i].push_back(e.c_str());
      }
      avm_param_spec c{};
      c.name = s.name.c_str();
      c.type = s.type();
      c.default_value = defaults_[i].view();
      c.has_range = s.has_range ? 1 : 0;
      c.min_value = s.min_value;
      c.max_value = s.max_value;
      c.enum_values = enum_ptrs_[i].empty() ? nullptr : enum_ptrs_[i].data();
      c.enum_count = enum_ptrs_[i].size();
      c.shape_rows = s.shape_rows;
      c.shape_cols = s.shape_cols;
      c.unit = s.unit.c_str();
      c.doc = s.doc.c_str();
      specs_.push_back(c);
    }

    descriptor_ = avm_plugin_descriptor{};
    descriptor_.struct_size = sizeof(avm_plugin_descriptor);
    descriptor_.api_minor = AVM_ABI_MINOR;
    descriptor_.abi_major = AVM_ABI_MAJOR;
    descriptor_.family = T::kFamily;
    descriptor_.name = info_.name.c_str();
    descriptor_.version = info_.version.c_str();
    descriptor_.description = info_.description.c_str();
    descriptor_.build_fingerprint = fingerprint_.c_str();
    descriptor_.params = specs_.empty() ? nullptr : specs_.data();
    descriptor_.param_count = specs_.size();
    descriptor_.family_table = &table_;
  }
  const avm_plugin_descriptor* descriptor() const { return &descriptor_; }

 private:
  const PluginInfo& info_;
  std::string fingerprint_;
  typename T::Table table_;
  std::vector<std::vector<const char*>> enum_ptrs_;
  std::vector<ParamValue> defaults_;
  std::vector<avm_param_spec> specs_;
  avm_plugin_descriptor descriptor_;
};

// Null when building the descriptor threw (the host reports "query returned no descriptor").
template <typename T>
const avm_plugin_descriptor* query() noexcept {
  try {
    static const Registration<T> registration;
    return registration.descriptor();
  } catch (...) {
    return nullptr;
  }
}

}  // namespace avm::sdk::detail

#define AVM_SDK_CONCAT_INNER(a, b) a##b
#define AVM_SDK_CONCAT(a, b) AVM_SDK_CONCAT_INNER(a, b)

#define AVM_REGISTER_PLUGIN(Class)                                                                \
  extern "C" AVM_PLUGIN_EXPORT const avm_plugin_descriptor* AVM_SDK_CONCAT(avm_plugin_query_v,    \
                                                                           AVM_ABI_MAJOR)(void) { \
    return ::avm::sdk::detail::query<Class>();                                                    \
  }

#endif  // AVM_SDK_REGISTER_H_
