// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Deliberately broken plugin libraries, one per BROKEN_* definition (see CMakeLists.txt). Each
// is written against the raw C ABI, as a plugin not using the SDK's base classes would be, so
// that it can break the rules the base classes enforce. The loader tests assert the exact
// message the host gives for each.
#include <cstddef>
#include <stdexcept>

#include "avm/sdk/abi.h"

namespace {

avm_status create_nothing(const avm_create_args*, avm_instance** out, avm_error*) {
  static int dummy;
  *out = reinterpret_cast<avm_instance*>(&dummy);
  return AVM_OK;
}
void destroy_nothing(avm_instance*) {}

avm_status project_nothing(avm_instance*, const double*, size_t, double*, uint8_t*, avm_error*) {
  return AVM_OK;
}
avm_status unproject_nothing(avm_instance*, const double*, size_t, double*, uint8_t*, avm_error*) {
  return AVM_OK;
}
avm_status size_nothing(avm_instance*, int32_t* w, int32_t* h, avm_error*) {
  *w = 1;
  *h = 1;
  return AVM_OK;
}

// A camera table of a newer minor: the host's entries plus one it does not know.
struct camera_table_minor2 {
  avm_camera_model_table v1;
  avm_status (*future_entry)(avm_instance*, avm_error*);
};

[[maybe_unused]] camera_table_minor2 make_table(uint32_t struct_size, uint32_t api_minor) {
  camera_table_minor2 t{};
  t.v1.struct_size = struct_size;
  t.v1.api_minor = api_minor;
  t.v1.create = &create_nothing;
  t.v1.destroy = &destroy_nothing;
  t.v1.project = &project_nothing;
  t.v1.unproject = &unproject_nothing;
  t.v1.image_size = &size_nothing;
  return t;
}

[[maybe_unused]] avm_plugin_descriptor make_descriptor(const char* name, avm_family family,
                                                       const void* table) {
  avm_plugin_descriptor d{};
  d.struct_size = sizeof d;
  d.api_minor = AVM_ABI_MINOR;
  d.abi_major = AVM_ABI_MAJOR;
  d.family = family;
  d.name = name;
  d.version = "0.0.1";
  d.description = "deliberately broken test plugin";
  d.build_fingerprint = "test";
  d.family_table = table;
  return d;
}

}  // namespace

#if defined(BROKEN_ABI2_ONLY)
// Built for a future ABI major: exports only avm_plugin_query_v2.
extern "C" AVM_PLUGIN_EXPORT const avm_plugin_descriptor* avm_plugin_query_v2(void) {
  static const camera_table_minor2 table = make_table(sizeof(avm_camera_model_table), 1);
  static const avm_plugin_descriptor d =
      make_descriptor("abi2_camera", AVM_FAMILY_CAMERA_MODEL, &table);
  return &d;
}

#elif defined(BROKEN_SMALL_TABLE)
// Declares API minor 1 but its camera table stops after `create`/`destroy` and one entry.
extern "C" AVM_PLUGIN_EXPORT const avm_plugin_descriptor* avm_plugin_query_v0(void) {
  static const camera_table_minor2 table =
      make_table(offsetof(avm_camera_model_table, unproject), 1);
  static const avm_plugin_descriptor d =
      make_descriptor("small_table_camera", AVM_FAMILY_CAMERA_MODEL, &table);
  return &d;
}

#elif defined(NEWER_MINOR)
// A newer minor's larger table: accepted, the host uses the entries it knows.
extern "C" AVM_PLUGIN_EXPORT const avm_plugin_descriptor* avm_plugin_query_v0(void) {
  static const camera_table_minor2 table =
      make_table(sizeof(camera_table_minor2), AVM_ABI_MINOR + 1);
  static const avm_plugin_descriptor d =
      make_descriptor("newer_minor_camera", AVM_FAMILY_CAMERA_MODEL, &table);
  return &d;
}

#elif defined(BROKEN_UNKNOWN_FAMILY)
extern "C" AVM_PLUGIN_EXPORT const avm_plugin_descriptor* avm_plugin_query_v0(void) {
  static const camera_table_minor2 table = make_table(sizeof(avm_camera_model_table), 1);
  static const avm_plugin_descriptor d =
      make_descriptor("mystery", static_cast<avm_family>(42), &table);
  return &d;
}

#elif defined(BROKEN_MISSING_QUERY)
// A shared object with no query symbol at all.
extern "C" AVM_PLUGIN_EXPORT int avm_not_a_plugin(void) { return 7; }

#elif defined(BROKEN_UNRESOLVED_SYMBOL)
// Linked without -Wl,--no-undefined against a function nothing defines.
extern "C" void avm_test_symbol_nobody_defines(void);
extern "C" AVM_PLUGIN_EXPORT const avm_plugin_descriptor* avm_plugin_query_v0(void) {
  avm_test_symbol_nobody_defines();
  return nullptr;
}

#elif defined(BROKEN_STATIC_SEGFAULT)
// Dereferences null in a static initializer: dlopen itself crashes.
namespace {
volatile int* volatile null_pointer = nullptr;
[[maybe_unused]] const int crash = [] { return *null_pointer; }();
}  // namespace
extern "C" AVM_PLUGIN_EXPORT const avm_plugin_descriptor* avm_plugin_query_v0(void) {
  return nullptr;
}

#elif defined(BROKEN_STATIC_THROW)
// Throws from a static initializer: std::terminate during dlopen (SIGABRT).
namespace {
[[maybe_unused]] const int thrown = []() -> int {
  throw std::runtime_error("static initializer throws");
}();
}  // namespace
extern "C" AVM_PLUGIN_EXPORT const avm_plugin_descriptor* avm_plugin_query_v0(void) {
  return nullptr;
}

#else
#error "broken_plugin.cpp: define one BROKEN_* case"
#endif
