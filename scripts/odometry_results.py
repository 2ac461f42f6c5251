#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
"""Writes the odometry section of docs/results.md from measured figures (never edit by hand).

Usage: scripts/odometry_results.py [--avm-slam build/release/bin/avm-slam] [--out docs/results.md]
                                   [--threads 2] [--modes wheel,imu,imu_wheel] [--quick]

Runs `avm-slam run --config configs/odometry_500m.yaml` for each fusion mode (wheel, imu,
imu_wheel), once with the fusion prediction alone (no segmenter, so no matching) and once
tracked (the prediction refined by icp_line), and tabulates the accuracy line `avm-slam run`
prints (framework/eval/run_accuracy.h: SE(2)-aligned ATE, end-point drift, RPE over 100 m of
ground-truth path). Every figure in the section comes from the commands it lists verbatim.
--modes runs a subset (the table then says which modes were not run); --quick drives 60 s
instead of the whole route (a smoke test of the script).
"""
import argparse
import os
import re
import sys
import tempfile

from results_sections import run_in, shell, write_section

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONFIG = "configs/odometry_500m.yaml"
MODES = ["wheel", "imu", "imu_wheel"]
VARIANTS = [("prediction alone", ["frontend.segmenter.plugin=", "frontend.matcher.plugin="]),
            ("+ icp_line", [])]
ACCURACY = re.compile(
    r"accuracy: ATE \(SE\(2\)-aligned\) RMSE (?P<ate>\S+) m, max \S+ m over (?P<poses>\d+) poses; "
    r"drift (?P<drift>\S+) % of (?P<length>\S+) m \(end-point error (?P<end>\S+) m\)"
    r"(; RPE/100 m (?P<rpe>\S+) m \((?P<rpe_pct>\S+) %, (?P<rpe_deg>\S+) deg\))?")
TRACKING = re.compile(r"tracking: (\d+) frames, (\d+) matched by (\S+) \((\d+) degenerate[,)]")


def fmt(value, digits):
    return "–" if value is None else f"{float(value):.{digits}f}"


def run(command):
    return run_in(ROOT, command)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--avm-slam", default=os.path.join(ROOT, "build/release/bin/avm-slam"))
    parser.add_argument("--out", default=os.path.join(ROOT, "docs/results.md"))
    parser.add_argument("--threads", default="2")
    parser.add_argument("--modes", default=",".join(MODES))
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    modes = [m for m in args.modes.split(",") if m]
    if not modes or any(m not in MODES for m in modes):
        sys.exit(f"--modes: expected a comma-separated subset of {','.join(MODES)}")

    rows, commands = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for mode in modes:
            for name, sets in VARIANTS:
                command = [os.path.relpath(args.avm_slam, ROOT), "run", "--config", CONFIG,
                           "--threads", args.threads, "--set", f"fusion.plugin={mode}"]
                for s in sets + (["source.params.max_duration_s=60"] if args.quick else []):
                    command += ["--set", s]
                commands.append(shell(command))
                out = run(command + ["--run-dir", os.path.join(tmp, f"{mode}_{len(rows)}")])
                accuracy = ACCURACY.search(out)
                if accuracy is None:
                    sys.exit(f"no accuracy line in the output of {shell(command)}:\n{out}")
                tracking = TRACKING.search(out)
                rows.append((mode, name, accuracy.groupdict(), tracking))

    def rpe(mode, name):
        for m, n, a, _ in rows:
            if m == mode and n == name:
                return None if a["rpe"] is None else float(a["rpe"])
        return None

    base, tracked = rpe("imu_wheel", "prediction alone"), rpe("imu_wheel", "+ icp_line")
    ratio = None if base in (None, 0.0) or tracked is None else tracked / base
    lines = [
        "## Odometry",
        "",
        "Written by `scripts/odometry_results.py`. `configs/odometry_500m.yaml`: seed 1, the",
        "default garage, a generated route of about 510 m, the tests' reduced-resolution rig (677",
        "× 816 BEV, 2.1 cm per pixel) with the simulator's calibration errors and its systematic",
        "wheel errors (radius error, slip in turns) on. Each fusion mode alone (its prediction at",
        "every BEV frame) and tracked (the prediction refined by `icp_line` against the local map",
        "of the last 10 keyframes, [front-end](frontend.md#keyframes-and-tracking)). ATE after",
        "SE(2) alignment; drift is the end-point error over the path length; RPE/100 m is the",
        "translation RMSE over 100 m segments of ground-truth path (`framework/eval`).",
        "",
        "| fusion mode | tracking | path | ATE RMSE | end-point drift | RPE/100 m | RPE/100 m rotation | matched frames |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for mode, name, a, t in rows:
        matched = f"{t.group(2)} of {t.group(1)} ({t.group(4)} degenerate)" if t and \
            t.group(3) != "matcher" and int(t.group(2)) > 0 else "–"
        lines.append(f"| `{mode}` | {name} | {fmt(a['length'], 1)} m | {fmt(a['ate'], 3)} m | "
                     f"{fmt(a['drift'], 2)} % | {fmt(a['rpe'], 3)} m ({fmt(a['rpe_pct'], 2)} %) | "
                     f"{fmt(a['rpe_deg'], 2)}° | {matched} |")
    not_run = [m for m in MODES if m not in modes]
    lines += [
        "",
        ("Not run this time: " + ", ".join(f"`{m}`" for m in not_run) + ".") if not_run else "",
        "RPE/100 m of `imu_wheel` + `icp_line` over `imu_wheel` alone: "
        + ("–" if ratio is None else f"{ratio:.2f}") + " (the issue asks ≤ 0.5).",
        "`imu` alone is strapdown integration of the accelerometer (no wheels, no corrections),",
        "reported for completeness; tracked, its translation comes from the matched poses.",
        "",
        "Commands:",
        "",
        "```sh",
    ] + commands + ["```"]
    write_section(args.out, "odometry", lines)
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
