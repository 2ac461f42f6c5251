// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/validator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fake_plugin_schemas.h"

namespace avm::config {
namespace {

using sdk::ParamSpec;
using ::testing::ElementsAre;

const Field& schema() {
  static const Field root = section_field(
      "", "test",
      {value_field(ParamSpec::Int("version", 1, "", "").range(1, 1), Presence::kRequired),
       value_field(ParamSpec::Path("file", "default.bin", "")),
       path_list_field("dirs", "", PathBase::kWorkingDirectory),
       section_field("opt", "", {value_field(ParamSpec::Int("x", 0, "", ""), Presence::kRequired)},
                     Presence::kOptional),
       section_field("sec", "", {value_field(ParamSpec::Double("y", 0.5, "", ""))}),
       plugin_slot_field("matcher", AVM_FAMILY_MATCHER, ""),
       section_field("cam", "",
                     {plugin_name_field("model", AVM_FAMILY_CAMERA_MODEL, "", false),
                      plugin_params_field("params", "model", "")}),
       records_field("items", "",
                     {value_field(ParamSpec::String("name", "", ""), Presence::kRequired),
                      value_field(ParamSpec::Int("id", 0, "", ""))},
                     "name", {"name", "id"}, 1, "[{name: a, id: 1}]"),
       free_map_field("free", "")});
  return root;
}

ValidationResult check(const std::string& yaml, const PluginSchemas* schemas,
                       std::vector<avm_family> lenient = {}) {
  ValidationContext c;
  c.schemas = schemas;
  c.base_dir = "/base";
  c.working_dir = "/cwd";
  c.lenient_families = std::move(lenient);
  return validate_document(parse_document(yaml, "f"), schema(), c);
}

std::vector<std::string> lines(const std::vector<Problem>& problems) {
  std::vector<std::string> out;
  out.reserve(problems.size());
  for (const auto& p : problems) {
    out.push_back(p.to_string());
  }
  return out;
}

TEST(Validator, FillsDefaultsInSchemaOrderAndResolvesPaths) {
  const testing::FakePluginSchemas schemas;
  const ValidationResult r =
      check("cam: {model: pinhole}\ndirs: [d]\nversion: 1\nfree: {a.b: 1}\n", &schemas);
  ASSERT_TRUE(r.problems.empty()) << lines(r.problems)[0];
  const DocNode& e = r.effective;
  std::vector<std::string> keys;
  for (const auto& entry : e.entries) {
    keys.push_back(entry.key);
  }
  EXPECT_THAT(keys,
              ElementsAre("version", "file", "dirs", "sec", "matcher", "cam", "items", "free"));
  EXPECT_EQ(e.at("file").value->as_string(), "/base/default.bin");
  EXPECT_TRUE(e.at("file").defaulted);
  EXPECT_EQ(e.at("dirs").value->as_string_list(), std::vector<std::string>{"/cwd/d"});
  EXPECT_FALSE(e.at("dirs").defaulted);
  EXPECT_EQ(e.at("sec").at("y").value->as_double(), 0.5);
  EXPECT_EQ(e.at("matcher").at("plugin").value->as_string(), "");
  EXPECT_TRUE(e.at("matcher").at("params").entries.empty());
  EXPECT_EQ(e.at("cam").at("params").entries.size(), 12u);  // pinhole's declared defaults
  EXPECT_EQ(e.at("items").items.size(), 1u);                // the default list
  EXPECT_EQ(e.at("free").at("a.b").scalar, "1");            // kept as given
}

TEST(Validator, ReportsEveryProblemInReadingOrder) {
  const testing::FakePluginSchemas schemas;
  const ValidationResult r = check(
      "opt: {}\nitems:\n  - {name: a, id: 1}\n  - {name: a, id: 2}\n  - {id: 2}\n  - 5\n"
      "cam: {model: pinhole, params: {fx: 0}}\nfree: 3\n",
      &schemas);
  EXPECT_THAT(lines(r.problems),
              ElementsAre("f:1:1: version: missing; expected integer in [1, 1]",
                          "f:1:6: opt.x: missing; expected integer",
                          "f:4:12: items.a.name: duplicate name \"a\" (also given at f:3:12)",
                          "f:5:5: items[2].name: missing; expected string",
                          "f:5:10: items[2].id: duplicate id 2 (also given at f:4:19)",
                          "f:6:5: items[3]: expected a map, got \"5\"",
                          "f:7:36: cam.params.fx: expected double in [1, 100000] [px], got 0",
                          "f:8:7: free: expected a map, got \"3\""));
}

TEST(Validator, RequiredPluginNameAndTooFewRecords) {
  const testing::FakePluginSchemas schemas;
  const ValidationResult r = check("version: 1\ncam: {model: \"\"}\nitems: []\n", &schemas);
  EXPECT_THAT(lines(r.problems),
              ElementsAre("f:2:14: cam.model: expected a camera_model plugin name, got \"\"",
                          "f:3:8: items: expected at least 1 item, got 0"));
}

TEST(Validator, LenientFamiliesWarnAndInferParameters) {
  const testing::FakePluginSchemas schemas;
  const std::string yaml = "version: 1\ncam: {model: fisheye62, params: {fx: 300}}\n";
  const ValidationResult strict = check(yaml, &schemas);
  EXPECT_THAT(lines(strict.problems),
              ElementsAre("f:2:14: cam.model: unknown camera_model plugin \"fisheye62\"; "
                          "available: kannala_brandt, pinhole"));
  const ValidationResult lenient = check(yaml, &schemas, {AVM_FAMILY_CAMERA_MODEL});
  EXPECT_TRUE(lenient.problems.empty());
  EXPECT_THAT(lines(lenient.warnings),
              ElementsAre("f:2:14: cam.model: unknown camera_model plugin \"fisheye62\"; "
                          "available: kannala_brandt, pinhole; its parameters are not checked"));
  EXPECT_EQ(lenient.effective.at("cam").at("params").at("fx").value->type(), AVM_PARAM_INT64);
}

TEST(Validator, WithoutSchemasPluginsAreNotChecked) {
  const ValidationResult r =
      check("version: 1\ncam: {model: anything, params: {a: x, b: [1, 2]}}\n", nullptr);
  EXPECT_TRUE(r.problems.empty());
  EXPECT_EQ(r.effective.at("cam").at("params").entries.size(), 2u);
}

TEST(Validator, TopLevelMustBeAMap) {
  EXPECT_THAT(lines(check("[1, 2]", nullptr).problems),
              ElementsAre("f:1:1: expected a map of keys, got a list"));
}

TEST(Validator, NamesRecordsByTheirKey) {
  const DocNode items = parse_document("[{name: front}, {name: \"a b\"}, {id: 3}]", "f");
  EXPECT_EQ(record_path("cameras", items.items[0], 0, "name"), "cameras.front");
  EXPECT_EQ(record_path("cameras", items.items[1], 1, "name"), "cameras[1]");
  EXPECT_EQ(record_path("cameras", items.items[2], 2, "name"), "cameras[2]");
}

}  // namespace
}  // namespace avm::config
