#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
"""Writes the small TUM fixtures of tests/data/eval (run from anywhere; rerunning rewrites the
same bytes). Pure Python integer hashing for the noise, so the output does not depend on a
library's random-number algorithm.

  garage_loop_{gt,est}.txt  planar loop round a garage aisle, ground truth at 20 Hz from
                            t = 1700000000.000000000 s; the estimate at 10 Hz, 3 ms late, in
                            its own odom frame (yaw 0.4 rad, small roll), with noise and two
                            dropped frames.
  ramp_3d_{gt,est}.txt      a helical ramp between two garage levels, ground truth at 10 Hz;
                            the estimate jittered by up to 2 ms, stamps written with 6 fraction
                            digits, 3-D noise and a short gap.
  straight_drive_{gt,est}.txt  50 m straight at 10 Hz with 2 cm noise: SE(3) alignment is
                            degenerate (roll about the line unobservable), SE(2) is not.
"""
import math
import os

MASK = (1 << 64) - 1


def splitmix64(x):
    x = (x + 0x9E3779B97F4A7C15) & MASK
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & MASK
    return x ^ (x >> 31)


def noise(seed, stream, index, amplitude):
    """Uniform in [-amplitude, amplitude), keyed by (seed, stream, index)."""
    h = splitmix64(splitmix64(splitmix64(seed) ^ stream) ^ index)
    return amplitude * (2.0 * (h >> 11) / float(1 << 53) - 1.0)


def quat_from_rpy(roll, pitch, yaw):
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)


def quat_mul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def rot_from_rpy(roll, pitch, yaw):
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return ((cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
            (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
            (-sp, cp * sr, cp * cr))


def apply(R, t, p):
    return tuple(sum(R[r][c] * p[c] for c in range(3)) + t[r] for r in range(3))


def stamp_text(ns, digits=9):
    sign = "-" if ns < 0 else ""
    sec, frac = divmod(abs(ns), 10**9)
    return "%s%d.%s" % (sign, sec, ("%09d" % frac)[:digits])


def line(stamp, p, q, digits=9):
    return " ".join([stamp_text(stamp, digits)] + [repr(float(v)) for v in p + q]) + "\n"


def write(path, lines, header):
    with open(path, "w", newline="\n") as f:
        f.write("# " + header + "\n# stamp tx ty tz qx qy qz qw\n")
        f.writelines(lines)


def garage_loop(out):
    t0 = 1700000000 * 10**9
    n = 240  # 12 s at 20 Hz
    gt, est = [], []
    R_odom_world = rot_from_rpy(0.02, -0.01, 0.4)
    t_odom_world = (3.0, -2.0, 0.1)
    for k in range(n):
        s = 2.0 * math.pi * k / n
        # A rounded rectangle, 24 m x 10 m.
        x, y = 12.0 * math.cos(s) + 2.0 * math.cos(3 * s), 5.0 * math.sin(s)
        yaw = math.atan2(5.0 * math.cos(s), -12.0 * math.sin(s) - 6.0 * math.sin(3 * s))
        stamp = t0 + k * 50_000_000
        gt.append(line(stamp, (x, y, 0.0), quat_from_rpy(0.0, 0.0, yaw)))
        if k % 2 or k in (40, 162):  # 10 Hz, two frames dropped
            continue
        p = (x + noise(1, 0, k, 0.05), y + noise(1, 1, k, 0.05), noise(1, 2, k, 0.01))
        p_odom = apply(R_odom_world, t_odom_world, p)
        q = quat_mul(quat_from_rpy(0.02, -0.01, 0.4),
                     quat_from_rpy(0.0, 0.0, yaw + noise(1, 3, k, 0.01)))
        est.append(line(stamp + 3_000_000, p_odom, q))
    write(os.path.join(out, "garage_loop_gt.txt"), gt, "ground truth, garage loop")
    write(os.path.join(out, "garage_loop_est.txt"), est, "estimate, garage loop")


def ramp_3d(out):
    t0 = 1700000100 * 10**9 + 123456789
    n = 150
    gt, est = [], []
    R_map_world = rot_from_rpy(-0.05, 0.03, -1.1)
    t_map_world = (-10.0, 4.0, -1.5)
    for k in range(n):
        s = 3.0 * math.pi * k / n  # one and a half turns
        x, y, z = 8.0 * math.cos(s), 8.0 * math.sin(s), 3.0 * k / n
        stamp = t0 + k * 100_000_000
        q_world_body = quat_from_rpy(0.0, -0.05, s + math.pi / 2)
        gt.append(line(stamp, (x, y, z), q_world_body))
        if 60 <= k < 64:  # a short gap in the estimate
            continue
        jitter = int(noise(2, 4, k, 2_000_000))
        p = (x + noise(2, 0, k, 0.08), y + noise(2, 1, k, 0.08), z + noise(2, 2, k, 0.04))
        q = quat_mul(quat_mul(quat_from_rpy(-0.05, 0.03, -1.1), q_world_body),
                     quat_from_rpy(noise(2, 5, k, 0.01), noise(2, 6, k, 0.01), 0.0))
        est.append(line(stamp + jitter, apply(R_map_world, t_map_world, p), q, digits=6))
    write(os.path.join(out, "ramp_3d_gt.txt"), gt, "ground truth, helical ramp")
    write(os.path.join(out, "ramp_3d_est.txt"), est, "estimate, helical ramp")


def straight_drive(out):
    t0 = 1700000200 * 10**9
    gt, est = [], []
    q = quat_from_rpy(0.0, 0.0, 0.3)
    for k in range(100):
        stamp = t0 + k * 100_000_000
        d = 0.5 * k
        gt.append(line(stamp, (d * math.cos(0.3), d * math.sin(0.3), 0.0), q))
        p = (d + noise(3, 0, k, 0.02), noise(3, 1, k, 0.02), noise(3, 2, k, 0.02))
        est.append(line(stamp + 1_000_000, p, (0.0, 0.0, 0.0, 1.0)))
    write(os.path.join(out, "straight_drive_gt.txt"), gt, "ground truth, straight drive")
    write(os.path.join(out, "straight_drive_est.txt"), est, "estimate, straight drive")


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    garage_loop(here)
    ramp_3d(here)
    straight_drive(here)
