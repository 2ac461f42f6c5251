#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
"""Independent reference for the absolute trajectory error of framework/eval (docs/evaluation.md).

Written from the definitions only, sharing no code with the C++: reads two TUM files, associates
stamps (mutual nearest neighbours within --max-dt), aligns the estimated positions to the
ground truth (SE(3) Umeyama by SVD, SE(2) by a 2x2 SVD, or none), and prints the ATE.

Usage: ate_reference.py [--align se3|se2|none] [--max-dt SECONDS] GROUND_TRUTH ESTIMATE

Output, one "key value" per line, floats in repr() (round-trippable) form:
  matched, unmatched_ground_truth, unmatched_estimate, degenerate (0|1),
  rmse, mean, median, max  [m], and T_world_ref (12 numbers, the 3x4 [R|t] row-major).
Needs numpy, which on Debian loads only in /usr/bin/python3.
"""
import argparse
import sys

import numpy as np


def parse_stamp_ns(text):
    """'[-]sec[.frac]' -> int nanoseconds, exactly (Python integers, no float)."""
    negative = text.startswith("-")
    body = text.lstrip("+-")
    sec, _, frac = body.partition(".")
    if not sec.isdigit() or (frac and not frac.isdigit()) or len(frac) > 9:
        raise ValueError("bad timestamp %r" % text)
    ns = int(sec) * 10**9 + int(frac.ljust(9, "0"))
    return -ns if negative else ns


def read_tum(path):
    stamps, positions = [], []
    with open(path) as f:
        for number, raw in enumerate(f, 1):
            fields = raw.split()
            if not fields or fields[0].startswith("#"):
                continue
            if len(fields) != 8:
                raise ValueError("%s:%d: expected 8 columns" % (path, number))
            stamps.append(parse_stamp_ns(fields[0]))
            positions.append([float(v) for v in fields[1:4]])
    return np.array(stamps, dtype=np.int64), np.array(positions, dtype=np.float64).reshape(-1, 3)


def associate(gt_stamps, est_stamps, max_dt_ns):
    """Pairs (i, j) with j the nearest estimate to i and i the nearest ground truth to j
    (argmin keeps the first, i.e. earlier, of equidistant stamps) and |dt| <= max_dt_ns."""
    dt = np.abs(gt_stamps[:, None] - est_stamps[None, :])  # small fixtures: dense is fine
    gt_to_est = np.argmin(dt, axis=1)
    est_to_gt = np.argmin(dt, axis=0)
    return [(i, int(j)) for i, j in enumerate(gt_to_est)
            if est_to_gt[j] == i and dt[i, j] <= max_dt_ns]


def spreads(points):
    centred = points - points.mean(axis=0)
    return np.linalg.svd(centred, compute_uv=False) / np.sqrt(len(points))


def align(p_world, p_ref, mode, min_spread=1e-6, min_ratio=0.01):
    """Returns (R, t, degenerate) minimizing sum |p_world - (R p_ref + t)|^2."""
    mu_w, mu_r = p_world.mean(axis=0), p_ref.mean(axis=0)
    R = np.eye(3)
    if mode == "none":
        return R, np.zeros(3), False
    if mode == "se3":
        degenerate = len(p_world) < 3
        for pts in (p_ref, p_world):
            if not degenerate:
                s = spreads(pts)
                degenerate = s[0] < min_spread or s[1] < min_ratio * s[0]
        if not degenerate:
            sigma = (p_world - mu_w).T @ (p_ref - mu_r) / len(p_world)
            U, _, Vt = np.linalg.svd(sigma)
            S = np.diag([1.0, 1.0, np.sign(np.linalg.det(U) * np.linalg.det(Vt))])
            R = U @ S @ Vt
    else:  # se2: rotation about z from x-y, z offset = mean difference
        degenerate = len(p_world) < 2
        for pts in (p_ref[:, :2], p_world[:, :2]):
            if not degenerate:
                degenerate = spreads(pts)[0] < min_spread
        if not degenerate:
            sigma = (p_world[:, :2] - mu_w[:2]).T @ (p_ref[:, :2] - mu_r[:2])
            U, _, Vt = np.linalg.svd(sigma)
            S = np.diag([1.0, np.sign(np.linalg.det(U) * np.linalg.det(Vt))])
            R[:2, :2] = U @ S @ Vt
    return R, mu_w - R @ mu_r, degenerate


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("ground_truth")
    parser.add_argument("estimate")
    parser.add_argument("--align", choices=("se3", "se2", "none"), default="se3")
    parser.add_argument("--max-dt", default="0.01", help="association window [s], default 0.01")
    args = parser.parse_args()

    gt_stamps, gt_p = read_tum(args.ground_truth)
    est_stamps, est_p = read_tum(args.estimate)
    pairs = associate(gt_stamps, est_stamps, parse_stamp_ns(args.max_dt))
    if not pairs:
        sys.exit("no associated pose pairs")
    gi = np.array([i for i, _ in pairs])
    ei = np.array([j for _, j in pairs])
    p_world, p_ref = gt_p[gi], est_p[ei]
    R, t, degenerate = align(p_world, p_ref, args.align)
    errors = np.linalg.norm(p_world - (p_ref @ R.T + t), axis=1)

    out = [("matched", len(pairs)),
           ("unmatched_ground_truth", len(gt_stamps) - len(pairs)),
           ("unmatched_estimate", len(est_stamps) - len(pairs)),
           ("degenerate", int(degenerate)),
           ("rmse", repr(float(np.sqrt(np.mean(errors**2))))),
           ("mean", repr(float(np.mean(errors)))),
           ("median", repr(float(np.median(errors)))),
           ("max", repr(float(np.max(errors)))),
           ("T_world_ref", " ".join(repr(float(v)) for v in np.hstack([R, t[:, None]]).ravel()))]
    for key, value in out:
        print(key, value)


if __name__ == "__main__":
    main()
