// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/document_emitter.h"

#include <gtest/gtest.h>

#include <string>

namespace avm::config {
namespace {

DocNode typed(sdk::ParamValue v, bool by_spec = true) {
  DocNode n;
  n.kind = DocNode::Kind::kScalar;
  n.value = std::move(v);
  n.typed_by_spec = by_spec;
  return n;
}

TEST(DocumentEmitter, WritesTypedLeavesCanonically) {
  DocNode root = DocNode::Map(Location{});
  root.entries.push_back({"i", {}, typed(sdk::ParamValue::Int(-3))});
  root.entries.push_back({"d", {}, typed(sdk::ParamValue::Double(2.0))});
  root.entries.push_back({"b", {}, typed(sdk::ParamValue::Bool(true))});
  root.entries.push_back({"s", {}, typed(sdk::ParamValue::String("01"))});
  root.entries.push_back({"e", {}, typed(sdk::ParamValue::Enum("se2"))});
  root.entries.push_back({"m", {}, typed(sdk::ParamValue::Array({1, 0, 0, 1}, 2, 2))});
  root.entries.push_back({"col", {}, typed(sdk::ParamValue::Array({1, 2}, 2, 1))});
  root.entries.push_back({"col_inferred", {}, typed(sdk::ParamValue::Array({1, 2}, 2, 1), false)});
  root.entries.push_back({"l", {}, typed(sdk::ParamValue::StringList({"a", "b c", "x,y"}))});
  root.entries.push_back({"empty", {}, typed(sdk::ParamValue::StringList({}))});
  EXPECT_EQ(emit_document(root),
            "i: -3\n"
            "d: 2.0\n"
            "b: true\n"
            "s: \"01\"\n"
            "e: se2\n"
            "m: [[1.0, 0.0], [0.0, 1.0]]\n"
            "col: [1.0, 2.0]\n"
            "col_inferred: [[1.0], [2.0]]\n"
            "l: [a, b c, \"x,y\"]\n"
            "empty: []\n");
}

TEST(DocumentEmitter, WritesRawTreesInBlockStyleWithFlowLists) {
  const DocNode raw = parse_document(
      "a: {b: 1, c: [x, \"2\"]}\nlist:\n  - {n: 1, m: {k: v}}\n  - plain\n  - [1, [2, 3]]\n"
      "empty: {}\nnothing:\nkey with: space\n",
      "f");
  const std::string text = emit_document(raw);
  EXPECT_EQ(text,
            "a:\n"
            "  b: 1\n"
            "  c: [x, \"2\"]\n"
            "list:\n"
            "  - n: 1\n"
            "    m:\n"
            "      k: v\n"
            "  - plain\n"
            "  - [1, [2, 3]]\n"
            "empty: {}\n"
            "nothing: null\n"
            "key with: space\n");
  EXPECT_TRUE(same_content(parse_document(text, "g"), raw));
}

TEST(DocumentEmitter, NestedListsOfMapsStayReadable) {
  const DocNode raw = parse_document("a:\n  - - {x: 1}\n", "f");
  const std::string text = emit_document(raw);
  EXPECT_TRUE(same_content(parse_document(text, "g"), raw)) << text;
}

}  // namespace
}  // namespace avm::config
