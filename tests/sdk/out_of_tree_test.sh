#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# Installs the SDK and avm-slam into a temporary prefix, configures and builds
# sdk/examples/camera_plugin OUT OF TREE with find_package(AvmSlamSdk), then checks that the
# installed kernel discovers the plugin, creates it with defaults, describes its parameters,
# and that the conformance suite passes on it.
# Usage: out_of_tree_test.sh <build dir> <source dir> <conformance test binary>
set -euo pipefail
build=$1 src=$2 conformance=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" || {
  cat "$work/install.log"; fail "cmake --install"; }
test -f "$work/prefix/include/avm/sdk/abi.h" || fail "SDK headers not installed"
cmake -S "$src/sdk/examples/camera_plugin" -B "$work/example" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log" || {
  cat "$work/configure.log"; fail "configuring the example against the installed SDK"; }
cmake --build "$work/example" >"$work/build.log" || { cat "$work/build.log"; fail "building"; }
lib="$work/example/plugins/libexample_equidistant.so"
test -f "$lib" || fail "$lib not built"
nm -D --defined-only "$lib" | grep -q ' T avm_plugin_query_v0$' || fail "query symbol not exported"
exported=$(nm -D --defined-only "$lib" | grep -c ' T ' || true)
[ "$exported" -eq 1 ] || fail "expected only the query symbol exported, found $exported"

avm="$work/prefix/bin/avm-slam"
"$avm" plugins --plugin-dir "$work/example/plugins" --check --json >"$work/plugins.json"
/usr/bin/python3 - "$work/plugins.json" "$lib" <<'PY' || fail "plugin not listed as expected"
import json, sys
listing = json.load(open(sys.argv[1]))
found = [p for p in listing["plugins"] if p["name"] == "example_equidistant"]
assert len(found) == 1, listing
p = found[0]
assert p["family"] == "camera_model" and p["library"] == sys.argv[2], p
assert "build=Release" in p["fingerprint"], p
assert not listing["refused"], listing["refused"]
PY
"$avm" plugins --plugin-dir "$work/example/plugins" --describe example_equidistant >"$work/describe.txt"
grep -qF 'max_fov_deg: double in [1, 359] [deg], default 200' "$work/describe.txt" || {
  cat "$work/describe.txt"; fail "--describe output"; }

AVM_CONFORMANCE_DIRS="$work/example/plugins" "$conformance" --gtest_brief=1 || fail "conformance"
echo "out-of-tree plugin: built, discovered, created, described, conformant"
