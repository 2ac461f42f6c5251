#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# Installs avm-slam into a temporary prefix, builds sdk/examples/pose_subscriber_c and
# pose_subscriber_cpp OUT OF TREE against it (find_package(AvmSlamSdk) for the IDL, Cyclone's
# idlc), then runs the installed avm-slam publishing on its own domain while both subscribers
# listen, and checks that each printed every stamp of the run's trajectory.tum, in order.
# Usage: out_of_tree_subscribers_test.sh <build dir> <source dir> <domain id>
set -euo pipefail
build=$1 src=$2 domain=$3
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" || {
  cat "$work/install.log"; fail "cmake --install"; }
test -f "$work/prefix/share/avm-slam/idl/geometry_msgs.idl" || fail "IDL not installed"
for lang in c cpp; do
  example="$src/sdk/examples/pose_subscriber_$lang"
  cmake -S "$example" -B "$work/$lang" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure_$lang.log" 2>&1 || {
    cat "$work/configure_$lang.log"; fail "configuring $example against the installed SDK"; }
  cmake --build "$work/$lang" >"$work/build_$lang.log" 2>&1 || {
    cat "$work/build_$lang.log"; fail "building $example"; }
done

# Both subscribe first; the run waits for two pose subscribers before its first frame.
"$work/c/pose_subscriber_c" "$domain" 0 120 >"$work/c.txt" &
c_pid=$!
"$work/cpp/pose_subscriber_cpp" "$domain" 0 120 >"$work/cpp.txt" &
cpp_pid=$!
"$work/prefix/bin/avm-slam" run --config "$src/tests/data/sim/sim_tracking.yaml" --threads 2 \
  --run-dir "$work/run" --set source.params.max_duration_s=5 \
  --set output.save_label_images_every=0 --set output.dds.enabled=true \
  --set output.dds.domain_id="$domain" --set output.dds.wait_for_subscribers=2 \
  --set output.dds.linger_s=1 >"$work/run.log" 2>&1 || { cat "$work/run.log"; fail "avm-slam run"; }
# "s.nnnnnnnnn" as integer nanoseconds, by text (awk's doubles would round real stamps).
expected=$(grep -v '^#' "$work/run/trajectory.tum" |
  awk '{split($1, s, "."); v = s[1] s[2]; sub(/^0+/, "", v); print (v == "" ? "0" : v)}')
n=$(echo "$expected" | wc -l)
[ "$n" -gt 20 ] || fail "only $n poses in trajectory.tum"
# Each subscriber has everything once the run is done; give delivery a moment, then stop them.
for i in $(seq 50); do
  [ "$(grep -vc '^#' "$work/c.txt" || true)" -ge "$n" ] &&
    [ "$(grep -vc '^#' "$work/cpp.txt" || true)" -ge "$n" ] && break
  sleep 0.1
done
kill "$c_pid" "$cpp_pid" 2>/dev/null || true
for lang in c cpp; do
  got=$(grep -v '^#' "$work/$lang.txt" | awk '{print $1}')
  [ "$got" = "$expected" ] || {
    diff <(echo "$expected") <(echo "$got") | head; fail "pose_subscriber_$lang: stamps differ"; }
done
grep -q '^# status imu_wheel' "$work/cpp.txt" || { cat "$work/cpp.txt" | tail; fail "no status"; }
echo "out-of-tree subscribers: built against the installed SDK; C and C++ each got all $n poses"
