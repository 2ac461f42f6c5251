#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
"""Writes the front-end section of docs/results.md from measured figures (never edit by hand).

Usage: scripts/frontend_results.py [--avm-slam build/release/bin/avm-slam] [--out docs/results.md]
                                   [--quick]

Runs `avm-slam eval-perception` (framework/app/perception_evaluation.h) on held-out garages,
seeds and layouts that no plugin was tuned on (the plugins' tests name their training seeds,
3 to 5 of tests/data/sim/sim_small.yaml): segmentation IoU on the flared BEV, after flare
removal and on the flare-free BEV, the flare-mask IoU, and, with the fisheyes streamed, the
stitcher's tile alignment against the simulator's BEV with the true and the perturbed rig.
Every figure in the file comes from these commands, which the file lists verbatim. --quick
scores fewer frames (a smoke test of the script).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

from results_sections import write_section

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Held-out garages: (name, --set overrides). The demo rig (1354 x 1632 BEV, 1280 x 960
# fisheyes), three seeds, three layouts.
GARAGES = [
    ("seed 31, default layout (220 x 110 m)", ["source.params.seed=31"]),
    ("seed 32, 160 x 90 m, half the aisles angled",
     ["source.params.seed=32", "source.params.garage_length_m=160",
      "source.params.garage_width_m=90", "source.params.angled_aisle_fraction=0.5"]),
    ("seed 33, 120 x 70 m, repetition 0.9",
     ["source.params.seed=33", "source.params.garage_length_m=120",
      "source.params.garage_width_m=70", "source.params.repetition=0.9"]),
]
CHAIN = ["frontend.flare_remover.plugin=specular", "frontend.segmenter.plugin=classical",
         "source.params.streams=[bev, truth_images]"]
# The stitcher: the fisheyes of seed 31's drive, with the simulator's true rig and with the
# dataset's rig (its calibration errors: 0.5 deg, 1 cm, 0.3 % focal per camera).
STITCH = [
    ("true rig (configs/rigs/sim_garage.yaml)", ["rig.file=rigs/sim_garage.yaml"]),
    ("dataset's perturbed rig", []),
]
STITCH_SETS = ["source.params.seed=31", "source.params.streams=[cameras, bev, truth_images]",
               "source.params.camera_rate_hz=1",  # one frame a second: 10 views over 30 s
               "frontend.flare_remover.plugin=\"\"", "frontend.segmenter.plugin=classical"]
CLASSES = ["lane_line", "parking_slot_line", "zebra_crossing", "arrow", "other_paint"]


def run(command):
    print("+ " + " ".join(command), file=sys.stderr, flush=True)
    subprocess.run(command, check=True, cwd=ROOT, stdout=sys.stderr)


def fmt(value, digits=3):
    return "–" if value is None else f"{value:.{digits}f}"


def shell(command):
    """The command as a user types it from the repository root."""
    words = [os.path.relpath(c, ROOT) if c.startswith(ROOT + os.sep) else c for c in command]
    return " ".join(w if " " not in w and "[" not in w else f"'{w}'" for w in words)


def segmentation_table(results, subset):
    lines = ["| garage | input | mIoU | " + " | ".join(CLASSES) + " |",
             "| --- | --- | --- |" + " --- |" * len(CLASSES)]
    for name, r in results:
        for variant in ("flared", "flare_removed", "flare_free"):
            if variant not in r[subset]:
                continue
            s = r[subset][variant]
            ious = [fmt(s["iou"][k]) for k in range(1, 1 + len(CLASSES))]
            lines.append(f"| {name} | {variant.replace('_', ' ')} | {fmt(s['miou'])} | "
                         + " | ".join(ious) + " |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--avm-slam", default=os.path.join(ROOT, "build/release/bin/avm-slam"))
    parser.add_argument("--out", default=os.path.join(ROOT, "docs/results.md"))
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    frames, every = ("60", "6") if args.quick else ("400", "8")

    results, commands, stitch, stitch_commands = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i, (name, sets) in enumerate(STITCH):
            out = os.path.join(tmp, f"stitch_{i}.json")
            command = [args.avm_slam, "eval-perception", "--max-frames",
                       "6" if args.quick else "30", "--every", "3", "--threads", "2"]
            for s in STITCH_SETS + sets:
                command += ["--set", s]
            run(command + ["--json", out])
            stitch_commands.append(shell(command))
            with open(out) as f:
                stitch.append((name, json.load(f)["stitch_alignment"]))
        for i, (name, sets) in enumerate(GARAGES):
            out = os.path.join(tmp, f"perception_{i}.json")
            command = [args.avm_slam, "eval-perception", "--max-frames", frames, "--every", every,
                       "--flare-heavy", "0.5", "--threads", "2"]
            for s in CHAIN + sets:
                command += ["--set", s]
            run(command + ["--json", out])
            commands.append(shell(command))
            with open(out) as f:
                results.append((name, json.load(f)))

    lines = [
        "Written by `scripts/frontend_results.py` from runs on garages no plugin was tuned on",
        "(the plugins' tests tune on seeds 3 to 5 of `tests/data/sim/sim_small.yaml`;",
        "`specular`'s radial cue was tuned on seeds 11 to 13 of the layouts below).",
        "",
        "## Stitcher",
        "",
        "`lut_stitcher` on the demo rig's four 1280 × 960 fisheyes into the 1354 × 1632 BEV, seed",
        "31, against the simulator's BEV of the same frame (which it renders from the world, not",
        "from the fisheyes): textured 64 × 64 tiles within 5 m of `base_link`, the shift that",
        "maximizes normalized cross-correlation (`framework/eval/bev_alignment.h`).",
        "",
        "| rig | textured tiles | within 2 px | median shift | p95 shift |",
        "| --- | --- | --- | --- | --- |",
    ] + [f"| {n} | {a['tiles']} | {fmt(100 * a['fraction_within_2px'], 1)} % | "
         f"{fmt(a['median_px'], 2)} px | {fmt(a['p95_px'], 2)} px |" for n, a in stitch] + [
        "",
        "The views are one a second over the first 30 s of the drive (the first 3 s standing",
        "still). The issue's bound (≥ 95 % within 2 px with the true rig) is asserted by",
        "`avm_lut_stitcher_test`; the perturbed rig's figure is reported, not bounded: a 0.5°",
        "tilt moves floor points 3 m out by about 8 cm (8 px) for a camera 1 m up. Commands:",
        "",
        "```sh",
    ] + stitch_commands + [
        "```",
        "",
        "## Segmentation and flare removal (the paper's Table I analogue)",
        "",
        "The `classical` segmenter on the demo rig's BEV (1354 × 1632 px, 1.05 cm per pixel),",
        "three ways: on the BEV as the simulated AVM gives it (*flared*), after the `specular`",
        "flare remover (*flare removed*), and on the simulator's flare-free BEV (*flare free*, the",
        "ceiling flare removal can reach). Flare-heavy frames are the half of the scored frames",
        "whose truth flare mask covers the most floor.",
        "",
        "### Flare-heavy frames",
        "",
        segmentation_table(results, "flare_heavy"),
        "",
        "| garage | scored frames | flare-heavy | mean flare coverage | flare-mask IoU | gap closed |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for name, r in results:
        lines.append(f"| {name} | {r['sampled_frames']} | {r['flare_heavy_frames']} | "
                     f"{fmt(100 * r['mean_flare_fraction_heavy'], 1)} % | "
                     f"{fmt(r['flare_mask_iou'])} | "
                     f"{fmt(None if r['gap_closed'] is None else 100 * r['gap_closed'], 1)} % |")
    lines += [
        "",
        "*Gap closed*: (mIoU after removal − mIoU flared) / (mIoU flare-free − mIoU flared), on",
        "the flare-heavy frames. The issue asks for at least 50 %; `specular` does not reach it",
        "yet ([front-end](frontend.md#flare-remover-specular-pluginsflarespecular)). mIoU",
        "averages the marking classes present in the truth or the prediction of that input, so a",
        "class that only one input predicts (a lane line where the truth has none) counts as 0",
        "for that input alone.",
        "",
        "### All scored frames",
        "",
        segmentation_table(results, "all_frames"),
        "",
        "Per-frame cost (two threads, wall clock, from the same runs): " + "; ".join(
            f"{n.split(',')[0]}: flare removal {fmt(r['timing_ms']['flare_removal'], 1)} ms, "
            f"segmentation {fmt(r['timing_ms']['segmentation'], 1)} ms" for n, r in results)
        + ". One-core figures are in the benchmarks (docs/frontend.md).",
        "",
        "Commands:",
        "",
        "```sh",
    ] + commands + ["```", ""]
    write_section(args.out, "frontend", lines)
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
