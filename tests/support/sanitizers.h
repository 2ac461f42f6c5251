// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// AVM_SKIP_UNDER_ASAN(why): AddressSanitizer intercepts dlopen and fatal signals, so a crash
// inside a plugin's static initializer surfaces differently (the sanitizer's own report and
// exit) and an exception cannot unwind through its dlopen interceptor. Tests of the crash
// probe's exact messages run in the release build and skip themselves here.
#ifndef AVM_TESTS_SUPPORT_SANITIZERS_H_
#define AVM_TESTS_SUPPORT_SANITIZERS_H_

#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#define AVM_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AVM_UNDER_ASAN 1
#endif
#endif

#ifdef AVM_UNDER_ASAN
#define AVM_SKIP_UNDER_ASAN(why) GTEST_SKIP() << "under AddressSanitizer: " << why
#else
#define AVM_SKIP_UNDER_ASAN(why) static_cast<void>(0)
#endif

#endif  // AVM_TESTS_SUPPORT_SANITIZERS_H_
