#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
"""Flare statistics of one bird's-eye-view (BEV) image, for judging the garage simulator's
specular floor reflections ("flares") against a real indoor AVM picture (docs/simulator.md).

Usage: flare_statistics.py IMAGE [--mask MASK.png] [--valid VALID.png] [--crop x,y,w,h]
           [--exclude x,y,w,h ...] [--cameras u,v;u,v;...] [--mpp M] [--json OUT]
           [--overlay OUT.png]

Prints one JSON object (sorted keys, floats rounded to 4 significant digits). Every rule below
is fixed, so a rerun on the same input prints the same bytes. Needs only numpy (Debian's
python3-numpy, which loads only in /usr/bin/python3); PNG files are read and written here with
zlib (8-bit grey, grey+alpha, RGB, RGBA or palette; not interlaced).

Rules (lengths in metres are turned into pixels with --mpp, metres per BEV pixel):
- Luminance Y = 0.299 R + 0.587 G + 0.114 B (BT.601, OpenCV's grey), 0..255.
- Valid pixels: not in an --exclude rectangle, not zero in --valid, and not in a "black" region:
  a 4-connected component of pixels with max(R, G, B) <= 20 covering at least 0.2 % of the
  image (the ego-vehicle rectangle, the black border outside every camera); black regions are
  grown by 2 px to drop their resampling halo. Small dark spots (tyres, shadows) stay valid.
- Floor level F(u, v): the 30th percentile of valid Y in a 1.5 m square window (--floor-window),
  evaluated on a grid of half that step and interpolated bilinearly. It stands in for the
  diffuse floor term.
- Flare mask, when no --mask is given (the estimate used for a real picture): a grey opening
  of Y (3x3-smoothed) with a 0.2 m square removes what is narrower than 0.2 m -- painted slot
  lines (0.15 m), text, noise; cores are pixels where the opened Y exceeds 1.2 F, i.e. where
  the excess over the floor ("specular") is more than 20 % of the floor ("diffuse"): the
  simulator's ground-truth definition with F standing in for the diffuse term. The cores are
  grown back by 0.2 m into pixels whose smoothed Y also exceeds 1.2 F (the opening shaves
  streak tips), and components under 0.05 m^2 are dropped. A flare crossing paint is flare.
  Limits: a glow broader than the floor window is folded into F (so the fraction is a lower
  bound; --floor-window 3 shows the sensitivity), where flares cover most of a window F rises
  and the fraction is underestimated, and paint brighter than 1.2 F and wider than 0.2 m
  (arrows, zebra bars) counts as flare. Non-floor objects (parked cars, pillars) must be
  excluded with --exclude: their highlights pass the rule.
- Paint: outside the flare mask grown by 0.1 m, pixels whose white top-hat (Y minus its
  opening with a 0.4 m square) exceeds max(12, 0.15 F) and whose Y exceeds 1.15 F.
- Floor pixels: valid, not flare (grown by 0.1 m), not paint (grown by 1 px), and
  0.6 F < Y < 1.2 F (drops dark objects and residual highlights).
- Components: 8-connected components of the flare mask within the valid area, >= 0.05 m^2.
  Per component: area, centroid, principal axis (eigenvectors of the pixel-coordinate
  covariance), length and width = 4 sqrt(eigenvalue) (the full axes of an ellipse with the
  same second moments), elongation = length / width. "Elongated" = elongation >= 2.
  Angle to camera = the acute angle between the principal axis and the line from the centroid
  to the nearest camera: 0 deg for a streak pointing at the camera, 45 deg median for random
  orientations.
- Cameras: --cameras in pixel coordinates of the (cropped) image. Without it, they are put on
  the ego rectangle (the largest black region not touching the image border): front and rear
  at the middle of its short edges, left and right at the middle of its long edges, which is
  where an AVM rig's bumper and mirror cameras sit to within a few tenths of a metre (the
  front cannot be told from the rear, hence "top"/"bottom"). Also reported: per
  camera, the point that the axes of its elongated components point at in the least-squares
  sense ("convergence"), a check of the assumed positions.
- Peak brightness relative to paint: the 99th percentile of flare-pixel Y divided by the median
  Y of paint pixels; also relative to the floor median.
- Noise: sigma of floor pixels' high-pass residual Y - mean3x3(Y), robust (1.4826 MAD) and
  divided by sqrt(8/9) (white noise of sigma s leaves s sqrt(8/9) there); and the median
  standard deviation of 9x9 patches lying wholly on the floor (includes shading).
"""
import argparse
import json
import struct
import sys
import zlib

import numpy as np

BLACK_LEVEL = 20            # max(R,G,B) at or below this is "black"
BLACK_MIN_AREA = 0.002      # fraction of the image a black region must cover to be invalid
BLACK_HALO_PX = 2
FLOOR_WINDOW_M = 1.5
FLOOR_PERCENTILE = 30.0
SPECULAR_RATIO = 0.2        # flare: excess over floor > 20 % of floor
OPEN_M = 0.2                # wider than a slot line (0.15 m)
PAINT_TOPHAT_M = 0.4
MIN_COMPONENT_M2 = 0.05
ELONGATED = 2.0
FLARE_HEAVY = 0.05          # issue 5: a flare-heavy frame has >= 5 % of valid pixels in the mask


# ---------------------------------------------------------------------------- PNG input/output

def _unfilter(raw, w, h, bpp):
    stride = w * bpp
    out = np.zeros((h, stride), np.uint8)
    prev = np.zeros(stride, np.int64)
    pos = 0
    for y in range(h):
        ftype = raw[pos]
        line = np.frombuffer(raw, np.uint8, stride, pos + 1).astype(np.int64)
        pos += stride + 1
        if ftype == 0:
            cur = line
        elif ftype == 1:
            cur = np.cumsum(line.reshape(w, bpp), axis=0).reshape(-1) & 255
        elif ftype == 2:
            cur = (line + prev) & 255
        elif ftype in (3, 4):
            b_all = prev.tolist()
            l_all = line.tolist()
            res = [0] * stride
            for x in range(stride):
                a = res[x - bpp] if x >= bpp else 0
                b = b_all[x]
                if ftype == 3:
                    p = (a + b) >> 1
                else:
                    c = b_all[x - bpp] if x >= bpp else 0
                    pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                    p = a if (pa <= pb and pa <= pc) else (b if pb <= pc else c)
                res[x] = (l_all[x] + p) & 255
            cur = np.array(res, np.int64)
        else:
            raise ValueError("bad PNG filter type %d in row %d" % (ftype, y))
        out[y] = cur
        prev = cur
    return out


def read_png(path):
    """Returns an (h, w, 3) uint8 RGB array, or (h, w) for grey images."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("%s: not a PNG file" % path)
    pos, idat, hdr, palette = 8, [], None, None
    while pos < len(data):
        n, = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            hdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            palette = np.frombuffer(body, np.uint8).reshape(-1, 3)
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + n
    w, h, depth, ctype, _, _, interlace = hdr
    if depth != 8 or interlace:
        raise ValueError("%s: only 8-bit, non-interlaced PNG is supported" % path)
    bpp = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[ctype]
    img = _unfilter(zlib.decompress(b"".join(idat)), w, h, bpp).reshape(h, w, bpp)
    if ctype == 3:
        return palette[img[:, :, 0]]
    if ctype in (0, 4):
        return img[:, :, 0].copy()
    return img[:, :, :3].copy()


def write_png(path, img):
    img = np.ascontiguousarray(img, np.uint8)
    if img.ndim == 2:
        img = img[:, :, None]
    h, w, ch = img.shape
    raw = b"".join(b"\x00" + img[y].tobytes() for y in range(h))

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body +
                struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))

    ihdr = struct.pack(">IIBBBBB", w, h, 8, {1: 0, 3: 2}[ch], 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) +
                chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


# ---------------------------------------------------------------------------- image operations

def _slide(img, k, axis, reduce):
    """Running min/max of odd width k along one axis, edges replicated."""
    r = k // 2
    pad = [(0, 0), (0, 0)]
    pad[axis] = (r, r)
    win = np.lib.stride_tricks.sliding_window_view(np.pad(img, pad, mode="edge"), k, axis=axis)
    return reduce(win, axis=-1)


def erode(img, k):
    return _slide(_slide(img, k, 0, np.min), k, 1, np.min) if k > 1 else img


def dilate(img, k):
    return _slide(_slide(img, k, 0, np.max), k, 1, np.max) if k > 1 else img


def opening(img, k):
    return dilate(erode(img, k), k)


def box_mean(img, k):
    """Mean over a k x k square (k odd), edges replicated."""
    r = k // 2
    p = np.pad(img.astype(np.float64), r, mode="edge")
    c = np.cumsum(np.cumsum(p, 0), 1)
    c = np.pad(c, ((1, 0), (1, 0)))
    h, w = img.shape
    return (c[k:k + h, k:k + w] - c[:h, k:k + w] - c[k:k + h, :w] + c[:h, :w]) / (k * k)


def odd(n):
    n = max(1, int(round(n)))
    return n if n % 2 else n + 1


def label(mask, connectivity=8):
    """Connected components by row runs and union-find. Returns (labels, count), 0 = none."""
    h, w = mask.shape
    runs = []  # (row, start, end_exclusive)
    for y in range(h):
        d = np.diff(np.concatenate(([0], mask[y].astype(np.int8), [0])))
        starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
        runs.extend((y, s, e) for s, e in zip(starts.tolist(), ends.tolist()))
    parent = list(range(len(runs)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    slack = 1 if connectivity == 8 else 0
    prev_lo = prev_hi = cur_lo = 0
    row = -1
    for i, (y, s, e) in enumerate(runs):
        if y != row:
            prev_lo, prev_hi = (cur_lo, i) if y == row + 1 else (i, i)
            cur_lo, row = i, y
        for j in range(prev_lo, prev_hi):
            _, ps, pe = runs[j]
            if ps < e + slack and pe + slack > s:
                a, b = find(i), find(j)
                if a != b:
                    parent[max(a, b)] = min(a, b)
    labels = np.zeros((h, w), np.int32)
    ids = {}
    for i, (y, s, e) in enumerate(runs):
        root = find(i)
        if root not in ids:
            ids[root] = len(ids) + 1
        labels[y, s:e] = ids[root]
    return labels, len(ids)


def local_floor(y_img, valid, win, step):
    """FLOOR_PERCENTILE of valid pixels in win x win windows on a step grid, bilinear."""
    h, w = y_img.shape
    gy = np.arange(0, h + step - 1, step)
    gx = np.arange(0, w + step - 1, step)
    grid = np.full((len(gy), len(gx)), np.nan)
    r = win // 2
    for i, cy in enumerate(gy):
        for j, cx in enumerate(gx):
            sl = (slice(max(0, cy - r), cy + r + 1), slice(max(0, cx - r), cx + r + 1))
            v = y_img[sl][valid[sl]]
            if v.size >= 0.1 * win * win:
                grid[i, j] = np.percentile(v, FLOOR_PERCENTILE)
    if np.all(np.isnan(grid)):
        raise ValueError("no valid pixels for the floor level")
    while np.isnan(grid).any():  # fill empty nodes with the mean of their filled neighbours
        pad = np.pad(grid, 1, constant_values=np.nan)
        nb = np.stack([pad[1 + dy:1 + dy + grid.shape[0], 1 + dx:1 + dx + grid.shape[1]]
                       for dy in (-1, 0, 1) for dx in (-1, 0, 1)])
        count = (~np.isnan(nb)).sum(axis=0)
        mean = np.where(count > 0, np.nansum(nb, axis=0) / np.maximum(count, 1), np.nan)
        grid = np.where(np.isnan(grid), mean, grid)
    fy = np.clip(np.arange(h) / step, 0, len(gy) - 1)
    fx = np.clip(np.arange(w) / step, 0, len(gx) - 1)
    y0, x0 = np.floor(fy).astype(int), np.floor(fx).astype(int)
    y1, x1 = np.minimum(y0 + 1, len(gy) - 1), np.minimum(x0 + 1, len(gx) - 1)
    ty, tx = (fy - y0)[:, None], (fx - x0)[None, :]
    top = grid[y0][:, x0] * (1 - tx) + grid[y0][:, x1] * tx
    bot = grid[y1][:, x0] * (1 - tx) + grid[y1][:, x1] * tx
    return top * (1 - ty) + bot * ty


# ---------------------------------------------------------------------------- the statistics

def invalid_black(rgb):
    """Large black regions (ego rectangle, border): mask and the ego rectangle bbox or None."""
    h, w = rgb.shape[:2]
    black = rgb.max(axis=2) <= BLACK_LEVEL
    labels, n = label(black, connectivity=4)
    areas = np.bincount(labels.ravel(), minlength=n + 1)
    big = [k for k in range(1, n + 1) if areas[k] >= BLACK_MIN_AREA * h * w]
    invalid = np.isin(labels, big)
    ego, ego_area = None, 0
    for k in big:
        ys, xs = np.nonzero(labels == k)
        if ys.min() > 0 and xs.min() > 0 and ys.max() < h - 1 and xs.max() < w - 1 \
                and areas[k] > ego_area:
            ego, ego_area = (int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())), areas[k]
    return dilate(invalid, 2 * BLACK_HALO_PX + 1), ego


def cameras_from_ego(ego):
    x0, y0, x1, y1 = ego
    cx, cy = (x0 + x1) / 2.0, (y0 + y1) / 2.0
    # Long edge vertical: front/rear on the short (top/bottom) edges.
    if (y1 - y0) >= (x1 - x0):
        return [("top", (cx, y0)), ("bottom", (cx, y1)), ("left", (x0, cy)), ("right", (x1, cy))]
    return [("left", (x0, cy)), ("right", (x1, cy)), ("top", (cx, y0)), ("bottom", (cx, y1))]


def summary(values, digits=(50, 90)):
    values = np.asarray(values, float)
    if values.size == 0:
        return None
    out = {"p%d" % p: float(np.percentile(values, p)) for p in digits}
    out["mean"] = float(values.mean())
    return out


def components(flare, y_img, cams, mpp):
    labels, n = label(flare)
    min_px = MIN_COMPONENT_M2 / mpp ** 2
    comps = []
    for k in range(1, n + 1):
        ys, xs = np.nonzero(labels == k)
        if ys.size < min_px:
            continue
        cx, cy = xs.mean(), ys.mean()
        cov = np.cov(np.stack([xs - cx, ys - cy]).astype(float)) if ys.size > 1 else np.eye(2)
        evals, evecs = np.linalg.eigh(cov)
        axis = evecs[:, 1]
        length, width = 4 * np.sqrt(max(evals[1], 0)), 4 * np.sqrt(max(evals[0], 1e-12))
        dists = [np.hypot(u - cx, v - cy) for _, (u, v) in cams]
        ci = int(np.argmin(dists))
        to_cam = np.array([cams[ci][1][0] - cx, cams[ci][1][1] - cy])
        cosang = abs(axis @ to_cam) / max(np.linalg.norm(to_cam), 1e-9)
        comps.append({
            "area_px": int(ys.size), "centroid": (float(cx), float(cy)),
            "axis": (float(axis[0]), float(axis[1])),
            "length_px": float(length), "width_px": float(width),
            "elongation": float(length / max(width, 1e-9)),
            "camera": cams[ci][0], "distance_px": float(dists[ci]),
            "angle_to_camera_deg": float(np.degrees(np.arccos(min(1.0, cosang)))),
            "peak_y": float(np.percentile(y_img[ys, xs], 99)),
        })
    return comps


def convergence(comps, cams):
    """Per camera, the least-squares point nearest to the axis lines of its elongated comps."""
    out = {}
    for name, _ in cams:
        sel = [c for c in comps if c["camera"] == name and c["elongation"] >= ELONGATED]
        if len(sel) < 2:
            continue
        a, b = np.zeros((2, 2)), np.zeros(2)
        for c in sel:
            d = np.array(c["axis"])
            p = np.eye(2) - np.outer(d, d)
            wgt = c["area_px"]
            a += wgt * p
            b += wgt * p @ np.array(c["centroid"])
        if np.linalg.cond(a) < 1e6:
            out[name] = [float(v) for v in np.linalg.solve(a, b)]
    return out


def analyse(rgb, args):
    mpp = args.mpp
    h, w = rgb.shape[:2]
    lum = rgb.astype(np.float64) @ np.array([0.299, 0.587, 0.114])
    black, ego = invalid_black(rgb)
    valid = ~black
    for x, y, ew, eh in args.exclude:
        valid[max(0, y):y + eh, max(0, x):x + ew] = False
    if args.valid:
        valid &= grey_like(args.valid, args.crop, rgb) > 0
    if args.cameras:
        cams = [("cam%d" % i, c) for i, c in enumerate(args.cameras)]
        cam_source = "given"
    elif ego is not None:
        cams = cameras_from_ego(ego)
        cam_source = "ego rectangle edge midpoints"
    else:
        raise ValueError("no --cameras given and no ego rectangle found")

    win = odd(args.floor_window / mpp)
    floor = local_floor(lum, valid, win, max(1, win // 2))
    filled = np.where(valid, lum, floor)  # keeps black regions out of the morphology
    smooth = box_mean(filled, 3)
    k_open = odd(OPEN_M / mpp)
    excess_ok = smooth > (1 + args.specular_ratio) * floor
    if args.mask:
        flare = (grey_like(args.mask, args.crop, rgb) >= 128) & valid
        mask_source = "given"
    else:
        core = (opening(smooth, k_open) > (1 + args.specular_ratio) * floor) & valid
        flare = dilate(core, k_open) & excess_ok & valid
        labels, n = label(flare)
        areas = np.bincount(labels.ravel(), minlength=n + 1)
        keep = areas >= MIN_COMPONENT_M2 / mpp ** 2
        keep[0] = False
        flare = keep[labels]
        mask_source = "estimated"

    near_flare = dilate(flare, odd(0.1 / mpp * 2))
    tophat = filled - opening(filled, odd(PAINT_TOPHAT_M / mpp))
    paint = valid & ~near_flare & (tophat > np.maximum(12, 0.15 * floor)) & (lum > 1.15 * floor)
    floor_px = (valid & ~near_flare & ~dilate(paint, 3) &
                (lum > 0.6 * floor) & (lum < (1 + SPECULAR_RATIO) * floor))

    if floor_px.sum() < 100:
        raise ValueError("fewer than 100 floor pixels: nothing to measure against")
    resid = (lum - box_mean(filled, 3))[floor_px]
    mad = np.median(np.abs(resid - np.median(resid))) if resid.size else float("nan")
    patch_ok = erode(floor_px.astype(np.uint8), 9).astype(bool)
    mean9 = box_mean(filled, 9)
    var9 = np.maximum(box_mean(filled ** 2, 9) - mean9 ** 2, 0)
    comps = components(flare, lum, cams, mpp)
    elong = [c for c in comps if c["elongation"] >= ELONGATED]

    n_valid = int(valid.sum())
    floor_med = float(np.median(lum[floor_px]))
    paint_med = float(np.median(lum[paint])) if paint.any() else float("nan")
    flare_p99 = float(np.percentile(lum[flare], 99)) if flare.any() else float("nan")
    rgb_f = rgb.astype(np.float64)

    def chroma(sel):
        if not sel.any():
            return None
        m = rgb_f[sel].mean(axis=0)
        return {"mean_rgb": [float(v) for v in m], "r_over_g": float(m[0] / m[1]),
                "b_over_g": float(m[2] / m[1])}

    dist = np.array([c["distance_px"] for c in elong])
    widths = np.array([c["width_px"] for c in elong])
    by_distance = {}
    if dist.size >= 3:
        edges = np.percentile(dist, [0, 100 / 3, 200 / 3, 100])
        for name, lo, hi in zip(("near", "middle", "far"), edges[:-1], edges[1:]):
            sel = (dist >= lo) & (dist <= hi)
            by_distance[name] = {
                "distance_m": [float(lo * mpp), float(hi * mpp)],
                "median_width_m": float(np.median(widths[sel]) * mpp),
                "median_peak_y": float(np.median([c["peak_y"] for c, s in zip(elong, sel) if s])),
            }
    result = {
        "image": {"width": w, "height": h, "crop": args.crop, "mpp": mpp,
                  "valid_pixels": n_valid, "ego_rectangle_x0y0x1y1": ego},
        "mask_source": mask_source,
        "cameras": {"source": cam_source, "uv": {k: [float(a), float(b)] for k, (a, b) in cams}},
        "flare_fraction_of_valid": float(flare.sum() / max(n_valid, 1)),
        "flare_heavy": bool(flare.sum() >= FLARE_HEAVY * n_valid),
        "luminance": {
            "floor_median": floor_med,
            "floor_p10_p90": [float(np.percentile(lum[floor_px], 10)),
                              float(np.percentile(lum[floor_px], 90))],
            "paint_median": paint_med,
            "paint_fraction_of_valid": float(paint.sum() / max(n_valid, 1)),
            "flare_median": float(np.median(lum[flare])) if flare.any() else None,
            "flare_p99": flare_p99,
            "saturated_fraction_of_flare": float((rgb[flare].min(axis=1) >= 250).mean())
            if flare.any() else None,
            "paint_over_floor": paint_med / floor_med,
            "flare_p99_over_paint": flare_p99 / paint_med,
            "flare_p99_over_floor": flare_p99 / floor_med,
        },
        "noise": {
            "floor_highpass_sigma": float(1.4826 * mad / np.sqrt(8 / 9)),
            "floor_9x9_patch_std_median": float(np.median(np.sqrt(var9[patch_ok])))
            if patch_ok.any() else None,
        },
        "colour": {"floor": chroma(floor_px), "paint": chroma(paint), "flare": chroma(flare)},
        "components": {
            "count": len(comps), "elongated_count": len(elong),
            "area_m2": summary([c["area_px"] * mpp ** 2 for c in comps]),
            "length_m": summary([c["length_px"] * mpp for c in elong]),
            "width_m": summary([c["width_px"] * mpp for c in elong]),
            "elongation": summary([c["elongation"] for c in elong]),
            "largest_area_fraction_of_flare":
                float(max(c["area_px"] for c in comps) / flare.sum()) if comps else None,
        },
        "orientation": {
            "median_abs_angle_to_camera_deg":
                float(np.median([c["angle_to_camera_deg"] for c in elong])) if elong else None,
            "fraction_within_20deg":
                float(np.mean([c["angle_to_camera_deg"] <= 20 for c in elong])) if elong else None,
            "convergence_uv": convergence(comps, cams),
        },
        "width_by_distance_to_camera": by_distance,
    }
    if args.components:
        result["component_list"] = comps
    masks = {"valid": valid, "flare": flare, "paint": paint, "floor": floor_px}
    return result, masks, cams, elong


def draw_line(img, p, q, colour):
    n = int(max(abs(q[0] - p[0]), abs(q[1] - p[1]))) + 1
    us = np.clip(np.round(np.linspace(p[0], q[0], n)).astype(int), 0, img.shape[1] - 1)
    vs = np.clip(np.round(np.linspace(p[1], q[1], n)).astype(int), 0, img.shape[0] - 1)
    img[vs, us] = colour


def overlay(rgb, masks, cams, elong, scale):
    """Side by side: the image | flare red, paint green, invalid dark blue, axes yellow."""
    ov = rgb.astype(np.float64).copy()
    for name, colour in (("flare", (255, 0, 0)), ("paint", (0, 255, 0))):
        m = masks[name]
        ov[m] = 0.45 * ov[m] + 0.55 * np.array(colour)
    ov[~masks["valid"]] = 0.3 * ov[~masks["valid"]] + 0.7 * np.array((0, 0, 120))
    ov = ov.astype(np.uint8)
    for c in elong:
        cx, cy = c["centroid"]
        dx, dy = c["axis"]
        half = c["length_px"] / 2
        draw_line(ov, (cx - dx * half, cy - dy * half), (cx + dx * half, cy + dy * half),
                  (255, 255, 0))
    for _, (u, v) in cams:
        u, v = int(round(u)), int(round(v))
        ov[max(0, v - 2):v + 3, max(0, u - 2):u + 3] = (0, 255, 255)
    gap = np.full((rgb.shape[0], 4, 3), 255, np.uint8)
    both = np.concatenate([rgb, gap, ov], axis=1)
    return np.repeat(np.repeat(both, scale, 0), scale, 1)


def grey_like(path, box, rgb):
    """A mask PNG, cropped like the image and checked to match its size."""
    m = read_png(path)
    m = crop(m if m.ndim == 2 else m.max(axis=2), box)
    if m.shape != rgb.shape[:2]:
        raise ValueError("%s: %dx%d after cropping, the image is %dx%d"
                         % (path, m.shape[1], m.shape[0], rgb.shape[1], rgb.shape[0]))
    return m


def crop(img, box):
    if box is None:
        return img
    x, y, w, h = box
    if x < 0 or y < 0 or x + w > img.shape[1] or y + h > img.shape[0]:
        raise ValueError("crop %s outside the %dx%d image" % (box, img.shape[1], img.shape[0]))
    return img[y:y + h, x:x + w]


def rounded(obj):
    if isinstance(obj, float):
        return float("%.4g" % obj) if np.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: rounded(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [rounded(v) for v in obj]
    return obj


def rect(text):
    vals = [int(v) for v in text.split(",")]
    if len(vals) != 4 or vals[2] <= 0 or vals[3] <= 0:
        raise argparse.ArgumentTypeError("expected x,y,w,h with w, h > 0: %r" % text)
    return vals


def points(text):
    try:
        pts = [tuple(float(v) for v in p.split(",")) for p in text.split(";") if p.strip()]
    except ValueError:
        pts = []
    if not pts or any(len(p) != 2 for p in pts):
        raise argparse.ArgumentTypeError("expected u1,v1;u2,v2;...: %r" % text)
    return pts


def main(argv=None):
    ap = argparse.ArgumentParser(
        description="Flare statistics of a BEV image (fraction, streak orientation, peak "
                    "brightness relative to paint, floor level, noise, colour). The rules are "
                    "in this script's docstring and docs/simulator.md.")
    ap.add_argument("image", help="BEV image, PNG (8-bit RGB/RGBA/grey)")
    ap.add_argument("--mask", help="ground-truth flare mask, GRAY8 PNG, >= 128 = flare; "
                                   "without it the mask is estimated")
    ap.add_argument("--valid", help="optional GRAY8 PNG, 0 = not valid (ego, outside cameras)")
    ap.add_argument("--crop", type=rect, help="x,y,w,h applied to image, mask and valid")
    ap.add_argument("--exclude", type=rect, action="append", default=[],
                    help="x,y,w,h (after cropping) marked not valid, e.g. a caption; repeatable")
    ap.add_argument("--cameras", type=points,
                    help="camera positions u1,v1;u2,v2;... in (cropped) pixels; default: "
                         "midpoints of the ego rectangle's edges")
    ap.add_argument("--mpp", type=float, default=0.010524,
                    help="metres per BEV pixel (default 0.010524, the paper's BEV)")
    ap.add_argument("--specular-ratio", type=float, default=SPECULAR_RATIO,
                    help="estimated mask: excess over the floor level, as a fraction of it, "
                         "that makes a wide region flare (default %(default)s)")
    ap.add_argument("--floor-window", type=float, default=FLOOR_WINDOW_M,
                    help="side of the floor-level window [m] (default %(default)s)")
    ap.add_argument("--components", action="store_true", help="also list every component")
    ap.add_argument("--json", help="also write the JSON here")
    ap.add_argument("--overlay", help="write image | overlay PNG here (x2 for images < 400 px)")
    args = ap.parse_args(argv)
    if args.mpp <= 0:
        ap.error("--mpp must be positive")
    try:
        img = read_png(args.image)
        rgb = np.repeat(img[:, :, None], 3, axis=2) if img.ndim == 2 else img
        rgb = np.ascontiguousarray(crop(rgb, args.crop))
        result, masks, cams, elong = analyse(rgb, args)
    except (OSError, ValueError) as e:
        print("flare_statistics.py: %s" % e, file=sys.stderr)
        return 1
    text = json.dumps(rounded(result), indent=1, sort_keys=True)
    print(text)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text + "\n")
    if args.overlay:
        write_png(args.overlay, overlay(rgb, masks, cams, elong, 2 if max(rgb.shape) < 400 else 1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
