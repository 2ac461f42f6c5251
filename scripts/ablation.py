#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
"""Runs the paper's ablation; writes the ablation section of docs/results.md (never edit by hand).

Usage: scripts/ablation.py [--avm-slam build/release/bin/avm-slam] [--plugin-dir DIR ...]
                           [--out docs/results.md] [--work runs/ablation] [--jobs 2]
                           [--layouts 1,2,3] [--noise-seeds 1,2,3] [--resume] [--quick]
                           [--perception-from DIR]

Datasets: garage layouts (source.params.seed and the run's seed) × sensor-noise seeds
(source.params.noise_seed) of the drive of configs/loop_1km.yaml on the small rig
(rigs/sim_garage_small.yaml, no truth images). Per dataset, perception runs twice, with flare
removal (the config's `specular`) and without: `avm-slam run` records the back-end's input
(output.save_mapping_input) and the per-frame semantic points (output.save_perception,
RUN/perception.avmpc). From the flare-on recording `avm-slam map` replays the back-end without
loops (VIWFusion) and with `ordinary` (the paper's sim. AVP-SLAM) and `spq`, each with the
kinematic constraints (the paper's "Add.") off and on; SPQ + Add. + flare removal is the
flare-on recording itself (its back-end is the config's), the same without flare removal the
flare-off one. The fusion modes imu, wheel and imu_wheel then track (back-end off) with and
without icp_line from the cached perception. `avm-slam eval` scores every run directory
(eval.json; plots for the first dataset only) and `avm-slam eval-perception` the segmenter per
layout on the flared, flare-removed and flare-free BEV (the paper's Table I). The section gives
each figure's median and range over the datasets, the simulator's difficulty, the wall time of
each phase, the paper's claims set against the figures, and every command verbatim.

A failing run stops the script with its command and stderr; so does a written section that
lacks one of its tables.

--jobs N runs N independent runs at once, each with --threads 1 when N > 1. Every command that
succeeds leaves a marker beside its output (RUN/.ablation-done, FILE.ablation-done: the command
and its seconds); --resume skips a command whose marker holds the same command and is newer than
the build (avm-slam and its plugins) and than the markers of the runs it reads, so an
interrupted ablation goes on where it stopped and noise seeds can be added later; the wall-time
table then counts the reused commands and their run time apart.

--perception-from DIR replays each recording's perception from DIR's caches instead of perceiving
the BEV again (DIR/L<l>_N<n>/rec_flare/perception.avmpc and rec_no_flare/, an earlier ablation's
work folder; the perception cache is exact, docs/frontend.md), for changes behind perception
(fusion, tracking, the back-end): the recordings then take a minute or two instead of five to
seven. Table I (eval-perception) still perceives. The section says so.

--quick is the CI smoke test: the first layout and noise seed, a ~260 m drive with one revisit,
fewer scored frames, a temporary --work unless given, the section to --out (default
WORK/ablation.md, never docs/results.md) and to stdout.
"""
import argparse
import collections
import concurrent.futures
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time

from results_sections import shell, write_section

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "docs/results.md")
CONFIG = "configs/loop_1km.yaml"
RIG = "source.params.rig=rigs/sim_garage_small.yaml"
RECORD_STREAMS = "source.params.streams=[bev, imu, wheels, ground_truth]"
REPLAY_STREAMS = "source.params.streams=[imu, wheels, ground_truth]"  # perception from a cache
QUICK_DRIVE = ["source.params.target_length_m=200", "source.params.revisits=1",
               "source.params.revisit_detour_m=60"]
NO_FLARE_REMOVAL = "frontend.flare_remover.plugin="
TRACK_ONLY = ["backend.enabled=false", "backend.loop_detector.plugin=",
              "output.save_mapping_input=false"]
MODES = ["imu", "wheel", "imu_wheel"]
SPQ_ADD, SPQ_ADD_NO_FLARE = "SPQ + Add. + flare removal", "SPQ + Add., no flare removal"
# Back-end rows: (name, run directory, --set overrides of the replay or None for a recording).
BACKEND = [("no loops (VIWFusion)", "map_no_loops", ["backend.loop_detector.plugin="]),
           ("ordinary (sim. AVP-SLAM)", "map_ordinary",
            ["backend.loop_detector.plugin=ordinary", "backend.kinematic_constraints=false"]),
           ("ordinary + Add.", "map_ordinary_add",
            ["backend.loop_detector.plugin=ordinary", "backend.kinematic_constraints=true"]),
           ("SPQ", "map_spq",
            ["backend.loop_detector.plugin=spq", "backend.kinematic_constraints=false"]),
           (SPQ_ADD, "rec_flare", None),
           (SPQ_ADD_NO_FLARE, "rec_no_flare", None)]
MAP_ATE = "trajectory.map.ate_se2.rmse_m"
TRACKED_ATE = "trajectory.tracked.ate_se2.rmse_m"
# (column, eval.json key, digits)
BACKEND_FIGURES = [("map ATE [m]", MAP_ATE, 3), ("loops accepted", "loops.accepted", 0),
                   ("false loops", "false_loops", 0), ("loop precision", "loops.precision", 3),
                   ("loop recall", "loops.recall", 3),
                   ("Table II MAE [m]", "surveyed_points.map.mae_m", 3),
                   ("dense precision", "dense_map.overall.precision", 3),
                   ("dense recall", "dense_map.overall.recall", 3),
                   ("Chamfer [m]", "dense_map.overall.chamfer_m", 3)]
FUSION_FIGURES = [("ATE [m]", TRACKED_ATE, 3), ("RPE/100 m [m]", "rpe100", 3),
                  ("drift [%]", "trajectory.tracked.drift.percent", 2)]
# The simulator's source.params shown beside the figures (docs/simulator.md).
SETTINGS = ["noise_seed", "garage_length_m", "garage_width_m", "repetition", "paint_wear",
            "missing_fraction", "moving_vehicles", "lamp_intensity", "floor_gloss",
            "floor_roughness", "read_noise", "shot_noise", "wheel_radius_error",
            "wheel_slip_per_lateral_accel", "gyroscope_noise_density",
            "accelerometer_noise_density", "calibration_rotation_deg", "calibration_translation_m",
            "target_length_m", "revisits", "revisit_detour_m"]

Dataset = collections.namedtuple("Dataset", "name dir sets")


def path(p):
    """A path as the commands name it: relative to the repository root when inside it."""
    p = os.path.abspath(p)
    return os.path.relpath(p, ROOT) if p.startswith(ROOT + os.sep) else p


def at(d, key):
    for part in key.split("."):
        d = d.get(part) if isinstance(d, dict) else None
    return d


def sets(values):
    return [w for v in values for w in ("--set", v)]


def defined(values):
    return [v for v in values if v is not None]


def median(values):
    return statistics.median(defined(values)) if defined(values) else None


def spread(values, digits):
    """'median [min–max]' over the defined values; '(k of n)' when some are undefined."""
    d = defined(values)
    if not d:
        return "–"
    text = f"{statistics.median(d):.{digits}f}"
    if len(d) > 1:
        text += f" [{min(d):.{digits}f}–{max(d):.{digits}f}]"
    return text + (f" ({len(d)} of {len(values)})" if len(d) < len(values) else "")


def fewer(a, b):
    """(the datasets where a < b, the datasets where both are defined)."""
    pairs = [(x, y) for x, y in zip(a, b) if x is not None and y is not None]
    return sum(x < y for x, y in pairs), len(pairs)


def fmt(value, digits=3):
    return "–" if value is None else f"{value:.{digits}f}"


def table(header, rows):
    return (["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
            + ["| " + " | ".join(r) + " |" for r in rows])


class RunFailed(Exception):
    pass


MARKER = ".ablation-done"


def output_of(command):
    """Where a command writes: its run directory, RUN/eval for `eval`, the --json file."""
    for flag, suffix in (("--run-dir", ""), ("--run", "eval"), ("--json", None)):
        if flag in command:
            out = command[command.index(flag) + 1]
            return out if suffix is None else os.path.join(out, suffix)
    raise ValueError(f"no output in {shell(command)}")


def marker_of(command):
    out = output_of(command)
    return os.path.join(ROOT, out + MARKER if "--json" in command else os.path.join(out, MARKER))


def inputs_of(command):
    """The markers of the runs a command reads: map --from RUN, eval --run RUN, a cache."""
    runs = [command[command.index(f) + 1] for f in ("--from", "--run") if f in command]
    runs += [os.path.dirname(c.split("=", 1)[1]) for c in command
             if c.startswith("frontend.perception_cache=")]
    return [os.path.join(ROOT, r, MARKER) for r in runs]


class Runner:
    """Runs phases of independent commands, `jobs` at a time; the first failure stops them all
    and the script, with that command and its stderr. Each command that succeeds leaves a marker
    (the command, its seconds); with `resume` a command whose marker holds the same command and
    is newer than the build and the markers of its inputs is not run again."""

    def __init__(self, jobs, resume, built):
        self.jobs, self.resume, self.lock = jobs, resume, threading.Lock()
        self.built = built  # the build's newest file: older markers are stale
        self.procs, self.stopped = set(), False
        # (name, commands, reused, wall seconds, run seconds of all); every command, in order
        self.phases, self.commands = [], []

    def _done(self, command):
        """The seconds a matching earlier run took, or None when it must run."""
        marker = marker_of(command)
        try:
            with open(marker) as f:
                line, seconds = f.read().splitlines()[:2]
            if line != shell(command):
                return None
            newer = os.path.getmtime(marker)
            if newer < self.built or any(not os.path.exists(m) or os.path.getmtime(m) > newer
                   for m in inputs_of(command)):
                return None
            return float(seconds)
        except (OSError, ValueError):
            return None

    def _run(self, command):
        """(seconds it took, whether an earlier run was reused)."""
        if self.resume:
            seconds = self._done(command)
            if seconds is not None:
                with self.lock:
                    print("= reused: " + shell(command), file=sys.stderr, flush=True)
                return seconds, True
        with self.lock:
            if self.stopped:
                return 0.0, False
            print("+ " + shell(command), file=sys.stderr, flush=True)
            start = time.monotonic()
            proc = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.DEVNULL,
                                    stderr=subprocess.PIPE, text=True)
            self.procs.add(proc)
        _, err = proc.communicate()
        seconds = time.monotonic() - start
        with self.lock:
            self.procs.discard(proc)
            if proc.returncode != 0 and not self.stopped:
                raise RunFailed(f"failed ({proc.returncode}): {shell(command)}\n{err}")
        if proc.returncode == 0:
            with open(marker_of(command), "w") as f:
                f.write(f"{shell(command)}\n{seconds:.1f}\n")
        return seconds, False

    def phase(self, name, commands):
        start = time.monotonic()
        self.commands += [shell(c) for c in commands]
        with concurrent.futures.ThreadPoolExecutor(self.jobs) as pool:
            futures = [pool.submit(self._run, c) for c in commands]
            try:
                for f in concurrent.futures.as_completed(futures):
                    f.result()
                results = [f.result() for f in futures]
            except BaseException as e:
                with self.lock:
                    self.stopped = True
                    for proc in self.procs:
                        proc.terminate()  # the runs this script started, by their process
                for f in futures:
                    f.cancel()
                sys.exit(str(e) if isinstance(e, RunFailed) else f"stopped: {e!r}")
        self.phases.append((name, len(commands), sum(reused for _, reused in results),
                            time.monotonic() - start, sum(s for s, _ in results)))


def build_time(exe, plugin_dirs):
    """The modification time of the newest of avm-slam and the plugins it can load."""
    dirs = [os.path.join(os.path.dirname(os.path.dirname(exe)), "lib", "avm-slam", "plugins")]
    files = [exe] + [os.path.join(d, f) for d in dirs + plugin_dirs if os.path.isdir(d)
                     for f in os.listdir(d) if f.endswith(".so")]
    return max(os.path.getmtime(f) for f in files)


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__, usage=argparse.SUPPRESS,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--avm-slam", default=os.path.join(ROOT, "build/release/bin/avm-slam"))
    parser.add_argument("--plugin-dir", action="append", default=[],
                        help="passed to every avm-slam run, map and eval-perception (repeatable)")
    parser.add_argument("--out", help="the results file (default docs/results.md; with --quick "
                        "WORK/ablation.md)")
    parser.add_argument("--work", help="the run directories' folder (default runs/ablation; with "
                        "--quick a temporary folder)")
    parser.add_argument("--jobs", type=int, default=2, help="runs at once (default 2)")
    parser.add_argument("--layouts", default="1,2,3", help="garage_sim seeds (default 1,2,3)")
    parser.add_argument("--noise-seeds", default="1,2,3",
                        help="garage_sim noise seeds (default 1,2,3)")
    parser.add_argument("--resume", action="store_true",
                        help="skip the commands an earlier invocation finished (their markers)")
    parser.add_argument("--quick", action="store_true", help="the CI smoke test")
    parser.add_argument("--perception-from", metavar="DIR",
                        help="replay the recordings' perception from the caches of an earlier "
                        "ablation's work folder DIR (see above)")
    args = parser.parse_args()
    if args.jobs < 1:
        parser.error("--jobs: at least 1")
    try:
        args.layouts = [int(s) for s in args.layouts.split(",") if s]
        args.noise_seeds = [int(s) for s in args.noise_seeds.split(",") if s]
    except ValueError:
        parser.error("--layouts and --noise-seeds take comma-separated integers")
    if not args.layouts or not args.noise_seeds:
        parser.error("--layouts and --noise-seeds need a seed each at least")
    if args.quick:
        args.layouts, args.noise_seeds = args.layouts[:1], args.noise_seeds[:1]
        if args.out and os.path.abspath(args.out) == RESULTS:
            parser.error("--quick measures a smoke test: give --out another file")
    return args


class Ablation:
    """The runs of one ablation: their commands, then their figures."""

    def __init__(self, args, work):
        self.args, self.work, self.exe = args, work, path(args.avm_slam)
        self.plugins = [w for d in args.plugin_dir for w in ("--plugin-dir", d)]
        if not os.access(os.path.join(ROOT, self.exe), os.X_OK):
            sys.exit(f"--avm-slam: {self.exe} is not an executable (build avm-slam first)")
        self.threads = "1" if args.jobs > 1 else str(min(os.cpu_count() or 1, 8))
        # The drive starts standing still: --quick scores 20 frames spread over its first 30 s.
        self.frames, self.every = ("300", "15") if args.quick else ("1500", "10")
        drive = [RIG] + (QUICK_DRIVE if args.quick else [])
        self.datasets = [
            Dataset(f"layout {l}, noise {n}", os.path.join(work, f"L{l}_N{n}"),
                    self.seeds(l, n) + drive)
            for l in args.layouts for n in args.noise_seeds]

    def seeds(self, layout, noise_seed):
        return [f"seed={layout}", f"source.params.seed={layout}",
                f"source.params.noise_seed={noise_seed}"]

    def run_dir(self, dataset, name):
        return path(os.path.join(dataset.dir, name))

    def run(self, dataset, name, overrides):
        return ([self.exe, "run", "--config", CONFIG, "--threads", self.threads, "--no-progress"]
                + self.plugins + ["--run-dir", self.run_dir(dataset, name)]
                + sets(dataset.sets + overrides))

    def perception_json(self, layout):
        return path(os.path.join(self.work, f"perception_L{layout}.json"))

    def cache(self, dataset, name):
        """The perception cache a run of `dataset` replays: recording `name`'s own, or with
        --perception-from the one of that folder's same dataset and recording."""
        if not self.args.perception_from:
            return os.path.join(self.run_dir(dataset, name), "perception.avmpc")
        return path(os.path.join(self.args.perception_from, os.path.basename(dataset.dir), name,
                                 "perception.avmpc"))

    def recordings(self):
        if self.args.perception_from:
            missing = [c for d in self.datasets for n in ("rec_flare", "rec_no_flare")
                       if not os.path.isfile(os.path.join(ROOT, c := self.cache(d, n)))]
            if missing:
                sys.exit("--perception-from: no perception cache " + ", ".join(missing))
            keep = ["output.save_mapping_input=true", "output.save_perception=false"]
            replay = lambda d, n: [REPLAY_STREAMS, f"frontend.perception_cache={self.cache(d, n)}"]
        else:
            keep = ["output.save_mapping_input=true", "output.save_perception=true"]
            replay = lambda d, n: [RECORD_STREAMS]
        runs = [self.run(d, name, replay(d, name) + keep + extra) for d in self.datasets
                for name, extra in (("rec_flare", []), ("rec_no_flare", [NO_FLARE_REMOVAL]))]
        scores = [[self.exe, "eval-perception", "--config", CONFIG, "--threads", self.threads]
                  + self.plugins + ["--every", self.every, "--max-frames", self.frames]
                  + sets(self.seeds(l, self.args.noise_seeds[0])
                         + [RIG, "source.params.streams=[bev, truth_images]"])
                  + ["--json", self.perception_json(l)] for l in self.args.layouts]
        return runs + scores

    def replays(self):
        return [[self.exe, "map", "--from", self.run_dir(d, "rec_flare"), "--config", CONFIG,
                 "--threads", self.threads] + self.plugins + ["--run-dir", self.run_dir(d, name)]
                + sets(overrides)
                for d in self.datasets for _, name, overrides in BACKEND if overrides is not None]

    def fusion_runs(self):
        """Tracking alone from each flare-on recording's perception cache."""
        return [self.run(d, fusion_name(mode, icp), [
            REPLAY_STREAMS, f"frontend.perception_cache={self.cache(d, 'rec_flare')}",
            f"fusion.plugin={mode}", f"frontend.matcher.plugin={'icp_line' if icp else ''}"]
            + TRACK_ONLY) for d in self.datasets for mode in MODES for icp in (True, False)]

    def evaluations(self, commands):
        first = self.run_dir(self.datasets[0], "") + os.sep
        return [[self.exe, "eval", "--run", r] + ([] if r.startswith(first) else ["--no-plots"])
                for r in (c[c.index("--run-dir") + 1] for c in commands if "--run-dir" in c)]

    def figures(self, name):
        """eval.json of run directory `name` of every dataset, with the derived figures."""
        out = []
        for d in self.datasets:
            e = load(os.path.join(self.run_dir(d, name), "eval", "eval.json"))
            loops = e.get("loops") or {}
            e["false_loops"] = (loops["accepted"] - loops["true_accepted"]
                                if "accepted" in loops else None)
            rpe = [r for r in at(e, "trajectory.tracked.rpe") or [] if r["segment_m"] == 100.0]
            e["rpe100"] = rpe[0]["translation_rmse_m"] if rpe else None
            out.append(e)
        return out


def fusion_name(mode, icp):
    return f"fusion_{mode}_{'icp' if icp else 'alone'}"


def load(p):
    with open(os.path.join(ROOT, p)) as f:
        return json.load(f)


def column(rows, key):
    return [at(r, key) for r in rows]


def main():
    args = parse_args()
    start = time.monotonic()
    invocation = "scripts/ablation.py " + shell(
        [path(a) if os.path.exists(a) else a for a in sys.argv[1:]])
    scratch = (tempfile.TemporaryDirectory(prefix="ablation_")
               if args.quick and not args.work else None)
    work = args.work or (scratch.name if scratch else os.path.join(ROOT, "runs/ablation"))
    out_file = args.out or (os.path.join(work, "ablation.md") if args.quick else RESULTS)
    ablation = Ablation(args, work)
    runner = Runner(args.jobs, args.resume,
                    build_time(os.path.join(ROOT, ablation.exe), args.plugin_dir))
    os.makedirs(work, exist_ok=True)
    recordings = ablation.recordings()
    runner.phase("perception: the recordings and Table I", recordings)
    for d in ablation.datasets:
        if not os.path.exists(os.path.join(ROOT, ablation.cache(d, "rec_flare"))):
            sys.exit(f"{ablation.cache(d, 'rec_flare')}: no perception.avmpc although "
                     "output.save_perception was set")
    replays = ablation.replays()
    runner.phase("back-end replays", replays)
    fusion = ablation.fusion_runs()
    runner.phase("fusion modes", fusion)
    runner.phase("evaluation", ablation.evaluations(recordings + replays + fusion))
    runner.phases.append(("total", len(runner.commands), sum(p[2] for p in runner.phases),
                          time.monotonic() - start, sum(p[4] for p in runner.phases)))

    lines = render(ablation, runner, invocation, out_file)
    write_section(out_file, "ablation", lines)
    check(out_file)
    print("\n".join(lines) if args.quick else f"wrote {out_file}")
    total = runner.phases[-1]
    print(f"ran {total[1] - total[2]} commands, reused {total[2]} (--resume), in "
          f"{total[3] / 60:.1f} min", file=sys.stderr)
    if scratch:
        scratch.cleanup()


PLOTS = [("trajectory", "the trajectories against ground truth"),
         ("error_along_path", "the position error along the path"),
         ("map_over_truth", "the map over the ground-truth marking map (the paper's Fig. 6)")]


def figures(ablation, out_file):
    """The first dataset's plots (`avm-slam eval`) of the flare-on and flare-off recordings,
    copied into images/ beside `out_file` and linked."""
    d = ablation.datasets[0]
    images = os.path.join(os.path.dirname(os.path.abspath(out_file)), "images")
    os.makedirs(images, exist_ok=True)
    lines = ["### Figures", "",
             f"`avm-slam eval` of {d.name}'s recordings, with flare removal (SPQ + Add. + flare "
             "removal) and without (SPQ + Add.): " + "; ".join(w for _, w in PLOTS) + ".", ""]
    for run, label in (("rec_flare", "with flare removal"), ("rec_no_flare", "without")):
        for plot, what in PLOTS:
            name = f"ablation_{d.name.replace(', ', '_').replace(' ', '')}_{run}_{plot}.png"
            shutil.copyfile(os.path.join(ROOT, ablation.run_dir(d, run), "eval", plot + ".png"),
                            os.path.join(images, name))
            lines.append(f"![{d.name}, {label}: {what}](images/{name})")
        lines.append("")
    return lines


def render(ablation, runner, invocation, out_file):
    a, datasets = ablation, ablation.datasets
    backend = {name: a.figures(run_dir) for name, run_dir, _ in BACKEND}
    fusion = {(m, icp): a.figures(fusion_name(m, icp)) for m in MODES for icp in (False, True)}
    perception = {l: load(a.perception_json(l)) for l in a.args.layouts}
    difficulty = [load(os.path.join(a.run_dir(d, "rec_flare"), "truth", "difficulty.json"))
                  for d in datasets]
    first = a.run_dir(datasets[0], "rec_flare")
    with open(os.path.join(ROOT, first, "config.yaml")) as f:
        source = re.split(r"\n(?=\S)", f.read().split("\nsource:\n", 1)[1], 1)[0]
    params = dict(re.findall(r"^    (\w+): (.+)$", source, re.M))
    with open(os.path.join(ROOT, first, "rig.yaml")) as f:
        bev = re.search(r"width_px: (\d+)\s+height_px: (\d+)\s+metres_per_pixel: (\S+)", f.read())

    lines = ["## Ablation", "",
             "Written by `scripts/ablation.py`"
             + (" **with --quick: a smoke test of the script, not the ablation**" if a.args.quick
                else "")
             + f": {len(datasets)} dataset(s) ({', '.join(d.name for d in datasets)}) of the "
             f"drive of `{CONFIG}`" + (f" shortened ({', '.join(QUICK_DRIVE)})" if a.args.quick
                                      else "")
             + f", on the small rig ({bev[1]} × {bev[2]} BEV, {100 * float(bev[3]):.1f} cm per "
             "pixel) without truth images. Each figure is the median over the datasets and, in "
             "brackets, their range; *(k of n)* where it is undefined on some (a precision without "
             "an accepted loop). Metrics: [evaluation](evaluation.md) (`avm-slam eval`; ATE after "
             "SE(2) alignment)."
             + (f" The recordings replay their perception (BEV stitching, flare removal, "
                f"segmentation, extraction) from the caches in `{path(a.args.perception_from)}` "
                "(`--perception-from`: an earlier ablation's recordings of the same datasets; "
                "the cache is exact, [frontend](frontend.md#the-perception-cache)); Table I "
                "perceives again." if a.args.perception_from else ""), ""]

    lines += ["### Simulator difficulty", "",
              "From each flare-on recording's `truth/difficulty.json` "
              "([simulator](simulator.md#difficulty-fixed-here)): the loop figures below depend on "
              "the drift before each revisit and on the look-alike places.", ""]
    lines += table(["dataset", "path", "duration", "revisit events",
                    "wheel-only drift at the revisits", "look-alike pairs",
                    "places with a look-alike"],
                   [[ds.name, f"{d['path_length_m']:.1f} m", f"{d['drive_duration_s']:.1f} s",
                     str(d["revisit_events"]), drift_range(d["wheel_drift_at_revisits_m"]),
                     str(d["lookalike_pairs"]), f"{100 * d['lookalike_place_fraction']:.0f} %"]
                    for ds, d in zip(datasets, difficulty)])
    lines += ["", "The simulator's settings (`source.params` of the first recording's "
              "`config.yaml`): " + ", ".join(f"`{k}` {params[k]}" for k in SETTINGS
                                             if k in params) + ".", ""]

    lines += ["### Back-end (the paper's Table II ablation)", "",
              "Replayed by `avm-slam map` from each flare-on recording (its perception and "
              f"tracking), except the last two rows: {SPQ_ADD} is the flare-on recording itself "
              "(the config's back-end: `spq` with kinematic constraints), and the last row the "
              "flare-off recording. *Add.*: `backend.kinematic_constraints`. The paper adds flare "
              "removal last; here the first five rows all have it, and its effect is the last "
              "two.", ""]
    lines += table(["variant"] + [h for h, _, _ in BACKEND_FIGURES],
                   [[name] + [spread(column(backend[name], k), dg) for _, k, dg in BACKEND_FIGURES]
                    for name, _, _ in BACKEND])
    if len(datasets) > 1:
        lines += ["", "Map ATE [m] per dataset:", ""] + table(
            ["variant"] + [d.name for d in datasets],
            [[name] + [fmt(v) for v in column(backend[name], MAP_ATE)] for name, _, _ in BACKEND])

    lines += ["", "### Fusion modes", "",
              "Tracking alone (`backend.enabled=false`) from each flare-on recording's perception "
              "cache: each fusion mode's prediction at every frame, alone and refined by "
              "`icp_line` against the local map; the trajectory `avm-slam eval` calls *tracked*.",
              ""]
    lines += table(["fusion mode", "tracking"] + [h for h, _, _ in FUSION_FIGURES],
                   [[f"`{mode}`", "+ icp_line" if icp else "prediction alone"]
                    + [spread(column(fusion[(mode, icp)], k), dg) for _, k, dg in FUSION_FIGURES]
                    for mode in MODES for icp in (False, True)])

    def miou(layout, variant):
        return perception[layout]["all_frames"][variant]["miou"]

    lines += ["", "### Segmentation and flare removal (the paper's Table I analogue)", "",
              f"`avm-slam eval-perception` per layout on the same rig, the first {a.frames} BEV "
              f"frames of the drive, every {a.every}th scored: mIoU of the `classical` segmenter "
              "on the BEV as the AVM gives it (*flared*), after `specular` flare removal, and on "
              "the simulator's flare-free BEV (the ceiling flare removal can reach); *gap closed* "
              "= (removed − flared) / (flare-free − flared). The flares come from `lamp_intensity` "
              f"{params.get('lamp_intensity')}, `floor_gloss` {params.get('floor_gloss')} and "
              f"`floor_roughness` {params.get('floor_roughness')}.", ""]
    rows = []
    for l, p in perception.items():
        flared, removed, free = (miou(l, v) for v in ("flared", "flare_removed", "flare_free"))
        gap = (removed - flared) / (free - flared) if free != flared else None
        rows.append([str(l), str(p["sampled_frames"]),
                     f"{100 * p['mean_flare_fraction_heavy']:.1f} %", fmt(flared), fmt(removed),
                     fmt(free), "–" if gap is None else f"{100 * gap:.0f} %",
                     fmt(p["flare_mask_iou_all"])])
    lines += table(["layout", "scored frames", "flare coverage (flare-heavy half)", "mIoU flared",
                    "mIoU flare removed", "mIoU flare free", "gap closed", "flare-mask IoU"], rows)

    def fps(stage, rows):  # stage names have dots: "perception.segmentation"
        return spread([(r.get("stages") or {}).get(stage, {}).get("median_fps") for r in rows], 1)

    on, off = backend[SPQ_ADD], backend[SPQ_ADD_NO_FLARE]
    lines += ["", "Frames per second, the median frame of each recording (every frame of the "
              f"drive; {a.threads} thread(s), {a.args.jobs} run(s) at once): the segmenter "
              f"{fps('perception.segmentation', on + off)}, flare removal "
              f"{fps('perception.flare_removal', on)}, the whole front-end "
              f"{fps('frontend', on)} with flare removal and {fps('frontend', off)} without.", ""]

    lines += ["### Against the paper", "",
              " ".join(verdicts(backend, fusion, perception, miou, difficulty)), ""]
    lines += figures(a, out_file)
    lines += ["### Wall time", ""] + table(
        ["phase", "commands", "reused (--resume)", "wall time", "run time of its commands"],
        [[n, str(k), str(r), f"{w / 60:.1f} min", f"{s / 60:.1f} min"]
         for n, k, r, w, s in runner.phases])
    lines += ["", "Command:", "", "```sh", invocation, "```", "",
              "<details><summary>The commands it ran, in order</summary>", "", "```sh"]
    return lines + runner.commands + ["```", "", "</details>"]


def drift_range(drifts):
    return f"{min(drifts):.1f}–{max(drifts):.1f} m" if drifts else "–"


def direction(counts, agree, partly, against):
    """`agree` when a majority of the datasets of every comparison shows the paper's direction,
    `against` when none does, `partly` otherwise; '' when nothing could be compared."""
    counts = [(w, k) for w, k in counts if k]
    if not counts:
        return ""
    if all(w > k / 2 for w, k in counts):
        return agree
    return against if all(w == 0 for w, _ in counts) else partly


def verdicts(backend, fusion, perception, miou, difficulty):
    """Each of the paper's claims set against the measured figures: generated, not written."""
    def b(name, key):
        return column(backend[name], key)

    def med(name, key, digits=3):
        return fmt(median(b(name, key)), digits)

    def negated(values):
        return [None if v is None else -v for v in values]

    prec, recall, mae = "loops.precision", "loops.recall", "surveyed_points.map.mae_m"
    out = ["The paper measures a real garage with a CNN segmenter; what carries over is the "
           "direction of each of its effects, set here against the figures above."]
    pairs = [("without Add.", "SPQ", "ordinary (sim. AVP-SLAM)"),
             ("with Add.", SPQ_ADD, "ordinary + Add.")]
    above = [fewer(negated(b(s, prec)), negated(b(o, prec))) for _, s, o in pairs]
    looks = (f"SPQ is the paper's answer to false loops in a repetitive garage (here a median "
             f"{100 * median([d['lookalike_place_fraction'] for d in difficulty]):.0f} % of the "
             "places with markings have a look-alike)")
    detail = " and ".join(
        f"{label}: precision {med(s, prec)} against {med(o, prec)}, false loops "
        f"{med(s, 'false_loops', 0)} against {med(o, 'false_loops', 0)}, recall {med(s, recall)} "
        f"against {med(o, recall)}" for label, s, o in pairs)
    verdict = direction(above, "as the paper reports", "only in part",
                        "not the paper's gain")
    if verdict:
        out.append(f"{looks}: its loop precision is above ordinary's on " + " and ".join(
            f"{w} of {k} datasets {label}" for (label, _, _), (w, k) in zip(pairs, above))
            + f", {verdict} (medians, SPQ against ordinary, {detail}).")
    else:
        out.append(f"{looks}, but on no dataset did both detectors accept a loop, so their "
                   f"precision cannot be compared here ({detail}).")
    add = [("SPQ", SPQ_ADD), ("ordinary (sim. AVP-SLAM)", "ordinary + Add.")]
    lower = [fewer(b(wi, MAP_ATE), b(wo, MAP_ATE)) for wo, wi in add]
    out.append(
        "The kinematic constraints (Add.) lower the map ATE on " + " and ".join(
            f"{w} of {k} datasets with {wo.split(' ')[0]} (median {med(wo, MAP_ATE)} → "
            f"{med(wi, MAP_ATE)} m)" for (wo, wi), (w, k) in zip(add, lower))
        + ": " + direction(lower, "the paper's direction", "the paper's direction on some "
                           "datasets only", "against the paper's direction") + ".")
    best, none = b(SPQ_ADD, MAP_ATE), b("no loops (VIWFusion)", MAP_ATE)
    w, k = fewer(best, none)
    ratio = median([x / y for x, y in zip(best, none) if x is not None and y])
    tracked = median(b(SPQ_ADD, TRACKED_ATE))
    drift = [v for d in difficulty for v in d["wheel_drift_at_revisits_m"]]
    out.append(
        f"Loop closure: {SPQ_ADD} has a median {fmt(ratio, 2)} × the map ATE of no loops (lower "
        f"on {w} of {k} datasets); it recalls a median {med(SPQ_ADD, recall)} of the revisiting "
        f"keyframes, before which the wheel-only drift is a median {fmt(median(drift), 1)} m, and "
        f"its map ATE is {med(SPQ_ADD, MAP_ATE)} m against {fmt(tracked)} m tracked, with a "
        f"Table II MAE of {med(SPQ_ADD, mae)} m" + (
            ": the map error is metres." if (median(best) or 0) > 1.0 else "."))
    layouts = list(perception)
    raised = sum(miou(l, "flare_removed") > miou(l, "flared") for l in layouts)
    counts = [fewer(b(SPQ_ADD, key), b(SPQ_ADD_NO_FLARE, key)) for key in (MAP_ATE, mae)]
    out.append(
        f"Flare removal raises the segmenter's mIoU on {raised} of {len(layouts)} layouts (median "
        f"{fmt(median([miou(l, 'flared') for l in layouts]))} → "
        f"{fmt(median([miou(l, 'flare_removed') for l in layouts]))}, flare-free ceiling "
        f"{fmt(median([miou(l, 'flare_free') for l in layouts]))}); in the map it lowers the ATE "
        f"on {counts[0][0]} of {counts[0][1]} datasets (median {med(SPQ_ADD, MAP_ATE)} m with, "
        f"{med(SPQ_ADD_NO_FLARE, MAP_ATE)} m without; loops accepted "
        f"{med(SPQ_ADD, 'loops.accepted', 0)} against {med(SPQ_ADD_NO_FLARE, 'loops.accepted', 0)})"
        " and the Table II MAE on "
        f"{counts[1][0]} of {counts[1][1]}: " + (
            direction(counts, "the paper's direction", "the paper's direction in part",
                      "the mIoU gain does not carry over to the map here")
            if raised > len(layouts) / 2 else "against the paper's direction")
        + ". The segmenter is `classical` (thresholds on the BEV), so its mIoU compares with the "
        "paper's CNN in direction only.")
    parts = []
    for m in MODES:
        alone, icp = (median(column(fusion[(m, i)], TRACKED_ATE)) for i in (False, True))
        parts.append(f"`{m}` {fmt(alone)} m alone, {fmt(icp)} m with icp_line")
    text = "Fusion (median tracked ATE): " + "; ".join(parts)
    icp = {m: median(column(fusion[(m, True)], TRACKED_ATE)) for m in MODES}
    if None not in icp.values():
        best_mode = min(icp, key=icp.get)
        text += f". `{best_mode}` tracks best" + (
            ", as the paper's VIWFusion (IMU and wheels together) intends" if
            best_mode == "imu_wheel" else ", not imu_wheel as the paper's VIWFusion would have it")
    out.append(text + ".")
    return out


def check(out_file):
    """Fails unless the written section has each of its tables, with a row at least."""
    with open(out_file) as f:
        text = f.read()
    section = text.split("<!-- begin ablation -->", 1)[-1].split("<!-- end ablation -->", 1)[0]
    for heading in ("### Simulator difficulty", "### Back-end", "### Fusion modes",
                    "### Segmentation and flare removal", "### Wall time"):
        block = section.split(heading, 1)[1].split("\n### ", 1)[0] if heading in section else ""
        if sum(line.startswith("| ") for line in block.splitlines()) < 2:
            sys.exit(f"{out_file}: the ablation section has no table under '{heading}'")


if __name__ == "__main__":
    main()
