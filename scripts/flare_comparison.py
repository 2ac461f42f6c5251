#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
"""Side-by-side flare statistics: simulated BEV frames against the reference picture.

Runs scripts/flare_statistics.py on every STEP-th BEV frame of a dataset written by
`avm-slam simulate` (docs/dataset.md), once with the ground-truth flare mask and once with
the mask estimated by the same rule as for the reference picture (panel (c) of
ChulhoonJang/avm_dataset's images/avm_image_samples.png, whose figures are quoted in
docs/simulator.md). Prints a Markdown table of medians over the flare-heavy frames (>= 5 % of
valid pixels under the ground-truth mask) beside the reference's figures.

The cameras' BEV pixels come from the dataset's rig.yaml (T_base_cam translations through the
BEV geometry of DESIGN.md section 5: u = c_u - y / m, v = c_v - x / m).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# Panel (c), estimated mask, 0.0379 m/px: docs/simulator.md "Flares: the reference picture's
# statistics" (command there).
REFERENCE = {
    "flare fraction of valid pixels": 0.129,
    "flare p99 / paint median": 1.43,
    "flare p99 / floor median": 1.79,
    "paint / floor": 1.25,
    "floor luminance, median": 134,
    "floor noise sigma (high-pass)": 1.5,
    "streak length, median [m]": 1.25,
    "streak width, median [m]": 0.30,
    "angle to the nearest camera, median [deg]": 19.0,
    "elongated streaks within 20 deg": 0.50,
}


def camera_pixels(rig_path):
    """BEV pixels of the rig's cameras, parsed from rig.yaml without a YAML library."""
    text = open(rig_path).read().splitlines()
    mpp, base, cams = None, None, []
    for i, line in enumerate(text):
        s = line.strip()
        if s.startswith("metres_per_pixel:"):
            mpp = float(s.split(":")[1].split("#")[0])
        if s.startswith("base_link_px:"):
            base = [float(v) for v in s.split("[")[1].split("]")[0].split(",")]
        if s.startswith("translation:") and any("T_base_cam" in t for t in text[i - 2:i + 1]):
            xyz = [float(v) for v in s.split("[")[1].split("]")[0].split(",")]
            cams.append(xyz)
    if mpp is None or base is None or not cams:
        sys.exit(f"{rig_path}: no BEV geometry or camera translations found")
    return ";".join(f"{base[0] - y / mpp:.1f},{base[1] - x / mpp:.1f}" for x, y, _ in cams)


def statistics_of(image, mask, cameras):
    command = [os.path.join(HERE, "flare_statistics.py"), image, "--cameras", cameras]
    if mask:
        command += ["--mask", mask]
    out = subprocess.run(command, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def figures(s):
    c, lum = s["components"], s["luminance"]
    return {
        "flare fraction of valid pixels": s["flare_fraction_of_valid"],
        "flare p99 / paint median": lum["flare_p99_over_paint"],
        "flare p99 / floor median": lum["flare_p99_over_floor"],
        "paint / floor": lum["paint_over_floor"],
        "floor luminance, median": lum["floor_median"],
        "floor noise sigma (high-pass)": s["noise"]["floor_highpass_sigma"],
        "streak length, median [m]": c["length_m"]["p50"],
        "streak width, median [m]": c["width_m"]["p50"],
        "angle to the nearest camera, median [deg]":
            s["orientation"]["median_abs_angle_to_camera_deg"],
        "elongated streaks within 20 deg": s["orientation"]["fraction_within_20deg"],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dataset", help="a dataset folder from avm-slam simulate")
    parser.add_argument("--step", type=int, default=10, help="every STEP-th BEV frame")
    args = parser.parse_args()
    stamps = [l.strip() for l in open(os.path.join(args.dataset, "bev.csv")).readlines()[1:]]
    cameras = camera_pixels(os.path.join(args.dataset, "rig.yaml"))
    rows_truth, rows_estimated = [], []
    for stamp in stamps[::args.step]:
        image = os.path.join(args.dataset, "bev", stamp + ".png")
        mask = os.path.join(args.dataset, "truth", "flare_mask", stamp + ".png")
        truth = statistics_of(image, mask, cameras)
        if truth["flare_fraction_of_valid"] < 0.05:
            continue
        rows_truth.append(figures(truth))
        rows_estimated.append(figures(statistics_of(image, None, cameras)))
    if not rows_truth:
        sys.exit("no flare-heavy frame among the frames sampled")
    print(f"{len(rows_truth)} flare-heavy frames of {len(stamps[::args.step])} sampled "
          f"(every {args.step}th of {len(stamps)})\n")
    print("| quantity | reference panel (c), estimated mask | simulated, estimated mask "
          "| simulated, ground-truth mask |")
    print("| --- | --- | --- | --- |")
    for key, ref in REFERENCE.items():
        est = statistics.median(r[key] for r in rows_estimated)
        tru = statistics.median(r[key] for r in rows_truth)
        print(f"| {key} | {ref:g} | {est:.3g} | {tru:.3g} |")


if __name__ == "__main__":
    main()
