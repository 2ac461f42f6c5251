// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/effective_access.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "framework/config/validator.h"

namespace avm::config {
namespace {

using sdk::ParamSpec;

DocNode effective() {
  static const Field schema = section_field(
      "", "",
      {value_field(ParamSpec::Bool("b", true, "")), value_field(ParamSpec::Int("i", 3, "", "")),
       value_field(ParamSpec::Double("d", 0.5, "", "")),
       value_field(ParamSpec::Enum("e", "x", {"x"}, "")),
       value_field(ParamSpec::Array("a", 1, 2, {1, 2}, "", "")),
       value_field(ParamSpec::StringList("l", {"s"}, "")),
       section_field("m", "", {value_field(ParamSpec::Int("j", 1, "", ""))})});
  return validate_document(parse_document("", "f"), schema, ValidationContext{}).effective;
}

TEST(EffectiveAccess, ReadsTypedValues) {
  const DocNode e = effective();
  EXPECT_TRUE(bool_at(e, "b"));
  EXPECT_EQ(int_at(e, "i"), 3);
  EXPECT_EQ(double_at(e, "d"), 0.5);
  EXPECT_EQ(string_at(e, "e"), "x");
  EXPECT_EQ(array_at(e, "a"), (std::vector<double>{1, 2}));
  EXPECT_EQ(string_list_at(e, "l"), std::vector<std::string>{"s"});
  EXPECT_EQ(int_at(map_at(e, "m"), "j"), 1);
}

TEST(EffectiveAccess, AMisreadIsAProgrammingError) {
  const DocNode e = effective();
  EXPECT_THROW(int_at(e, "d"), std::logic_error);
  EXPECT_THROW(int_at(e, "missing"), std::logic_error);
  EXPECT_THROW(map_at(e, "i"), std::logic_error);
}

TEST(EffectiveAccess, ParamSetKeepsOrder) {
  const DocNode e = effective();
  const sdk::ParamSet set = param_set_of(e);  // leaves only; the section has no value
  ASSERT_EQ(set.size(), 6u);
  EXPECT_EQ(set.name(0), "b");
  EXPECT_EQ(set.name(5), "l");
}

}  // namespace
}  // namespace avm::config
