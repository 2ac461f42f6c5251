// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The registration machinery in-process: the descriptor and table AVM_REGISTER_PLUGIN builds,
// parameter validation before the constructor, and exceptions stopped at the boundary.
#include "avm/sdk/register.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "avm/sdk/image_families.h"

namespace {

class InvertSegmenter final : public avm::sdk::SegmenterPlugin {
 public:
  explicit InvertSegmenter(const avm::sdk::PluginContext& context) : SegmenterPlugin(context) {
    if (params().get_string("fail") == "constructor") {
      throw std::runtime_error("refused");
    }
  }
  static avm::sdk::PluginInfo info() {
    using avm::sdk::ParamSpec;
    return {"invert",
            "2.1.0",
            "test",
            {ParamSpec::Enum("fail", "never", {"never", "constructor", "call"}, "where to fail")}};
  }
  avm_image_view segment(const avm_image_view& bev) override {
    if (params().get_string("fail") == "call") {
      throw avm::sdk::invalid_argument("bad frame");
    }
    out_.reset(bev.width, bev.height, AVM_PIXEL_LABEL8);
    for (int32_t r = 0; r < bev.height; ++r) {
      for (int32_t c = 0; c < bev.width; ++c) {
        out_.row(r)[c] = 255 - bev.data[r * bev.stride_bytes + c];
      }
    }
    return out_.view();
  }

 private:
  avm::sdk::Image out_;
};

}  // namespace

AVM_REGISTER_PLUGIN(InvertSegmenter)

namespace avm::sdk {
namespace {

avm_status create(const avm_plugin_descriptor* d, const ParamSet& params, avm_instance** out,
                  avm_error* error) {
  avm_create_args args{};
  args.struct_size = sizeof args;
  args.api_minor = AVM_ABI_MINOR;
  args.params = params.view();
  args.thread_budget = 1;
  return static_cast<const avm_table_common*>(d->family_table)->create(&args, out, error);
}

TEST(Register, BuildsTheDescriptorAndTable) {
  const avm_plugin_descriptor* d = avm_plugin_query_v0();
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->struct_size, sizeof(avm_plugin_descriptor));
  EXPECT_EQ(d->abi_major, 0u);
  EXPECT_EQ(d->family, AVM_FAMILY_SEGMENTER);
  EXPECT_STREQ(d->name, "invert");
  EXPECT_STREQ(d->version, "2.1.0");
  ASSERT_EQ(d->param_count, 1u);
  EXPECT_STREQ(d->params[0].default_value.string_value, "never");
  ASSERT_EQ(d->params[0].enum_count, 3u);
  EXPECT_STREQ(d->params[0].enum_values[2], "call");
  const auto* table = static_cast<const avm_segmenter_table*>(d->family_table);
  EXPECT_EQ(table->struct_size, sizeof(avm_segmenter_table));
  EXPECT_EQ(table->api_minor, static_cast<uint32_t>(AVM_ABI_MINOR));
  EXPECT_EQ(avm_plugin_query_v0(), d);  // built once
}

TEST(Register, CreatesCallsAndDestroys) {
  const avm_plugin_descriptor* d = avm_plugin_query_v0();
  avm_instance* instance = nullptr;
  avm_error error{};
  ASSERT_EQ(create(d, ParamSet(), &instance, &error), AVM_OK) << error.message;
  const auto* table = static_cast<const avm_segmenter_table*>(d->family_table);
  const uint8_t pixels[6] = {0, 10, 20, 30, 40, 50};
  const avm_image_view in{7, 3, 2, 3, AVM_PIXEL_GRAY8, pixels};
  const Segmenter segmenter(instance, table);
  const avm_image_view out = segmenter.segment(in);
  EXPECT_EQ(out.format, AVM_PIXEL_LABEL8);
  EXPECT_EQ(out.data[4], 255 - 40);
  table->destroy(instance);
}

TEST(Register, ValidatesParametersBeforeTheConstructor) {
  avm_instance* instance = nullptr;
  avm_error error{};
  EXPECT_EQ(create(avm_plugin_query_v0(), ParamSet().set("fail", ParamValue::Enum("sometimes")),
                   &instance, &error),
            AVM_ERROR_INVALID_ARGUMENT);
  EXPECT_STREQ(error.message,
               "parameter 'fail': expected enum {never, constructor, call}, got \"sometimes\"");
  EXPECT_EQ(instance, nullptr);
}

TEST(Register, StopsExceptionsAtTheBoundary) {
  const avm_plugin_descriptor* d = avm_plugin_query_v0();
  avm_instance* instance = nullptr;
  avm_error error{};
  EXPECT_EQ(create(d, ParamSet().set("fail", ParamValue::Enum("constructor")), &instance, &error),
            AVM_ERROR_EXCEPTION);
  EXPECT_STREQ(error.message, "refused");

  ASSERT_EQ(create(d, ParamSet().set("fail", ParamValue::Enum("call")), &instance, &error), AVM_OK);
  const auto* table = static_cast<const avm_segmenter_table*>(d->family_table);
  const uint8_t pixel = 1;
  const avm_image_view in{0, 1, 1, 1, AVM_PIXEL_GRAY8, &pixel};
  avm_image_view out{};
  EXPECT_EQ(table->segment(instance, &in, &out, &error), AVM_ERROR_INVALID_ARGUMENT);
  EXPECT_STREQ(error.message, "bad frame");
  const avm_image_view empty{0, 0, 0, 0, AVM_PIXEL_GRAY8, nullptr};
  EXPECT_EQ(table->segment(instance, &empty, &out, &error), AVM_ERROR_INVALID_ARGUMENT);
  EXPECT_STREQ(error.message, "segmenter input: empty image (0x0)");
  table->destroy(instance);
}

}  // namespace
}  // namespace avm::sdk
