// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The program that builds the tests' shared precompiled header (cmake/AvmTesting.cmake); it does
// nothing itself.
int main() { return 0; }
