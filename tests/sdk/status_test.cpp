// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "avm/sdk/status.h"

#include <gtest/gtest.h>

#include <string>

namespace avm::sdk {
namespace {

TEST(Guard, MapsEachKindOfExceptionOntoAStatusAndMessage) {
  avm_error error{};
  EXPECT_EQ(guard(&error, [] {}), AVM_OK);
  EXPECT_EQ(guard(&error, [] { throw invalid_argument("parameter 'fx': negative"); }),
            AVM_ERROR_INVALID_ARGUMENT);
  EXPECT_STREQ(error.message, "parameter 'fx': negative");
  EXPECT_EQ(guard(&error, [] { throw std::runtime_error("boom"); }), AVM_ERROR_EXCEPTION);
  EXPECT_STREQ(error.message, "boom");
  EXPECT_EQ(guard(&error, [] { throw 42; }), AVM_ERROR_EXCEPTION);
  EXPECT_STREQ(error.message, "unknown exception (not derived from std::exception)");
  EXPECT_EQ(guard(nullptr, [] { throw std::runtime_error("no buffer"); }), AVM_ERROR_EXCEPTION);
}

TEST(Guard, TruncatesLongMessagesToCapacity) {
  avm_error error{};
  guard(&error, [] { throw std::runtime_error(std::string(5000, 'x')); });
  EXPECT_EQ(std::string(error.message).size(), size_t{AVM_ERROR_MESSAGE_CAPACITY - 1});
}

TEST(ThrowOnError, PrefixesWhatFailed) {
  avm_error error{};
  write_error(&error, "stride too small");
  try {
    throw_on_error(AVM_ERROR_INVALID_ARGUMENT, error, "segment");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), AVM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(e.what(), "segment: stride too small");
  }
  avm_error empty{};
  try {
    throw_on_error(AVM_ERROR_CAPACITY, empty, "detect");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "detect: buffer too small");
  }
}

}  // namespace
}  // namespace avm::sdk
