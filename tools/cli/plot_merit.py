#!/usr/bin/python3
"""Fig. 2 of the paper: merit evolution of one (scene, object, method) across the trials of a bench.

Reads DIR/results.jsonl (written by `switchopt bench`), draws the distribution of the instantaneous merit
across trials vs SQP iteration as a shaded quantile band with its median (log y axis), overlays two example
trials, and marks their switches: dashed = decision, dotted = exploration, dash-dot = restart.
Writes DIR/merit_scene<S>_<object without its YCB number>.png unless --out is given.

Run with /usr/bin/python3 (the interpreter that has python3-matplotlib). Exit codes: 0 written,
2 bad arguments, 3 no matching trials.
"""
import argparse
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")  # headless: no display on the bench machines
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SWITCH_STYLES = {"decision": "--", "exploration": ":", "restart": "-."}
ITERATION, MERIT = 0, 2  # columns of a history row: iteration, wall_ms, merit, cost, violation, target


def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dir", help="bench output directory holding results.jsonl")
    p.add_argument("--scene", default="10", help="a shipped scene id, or a scene file's name (bench --scene-files)")
    p.add_argument("--object", default="035_power_drill")
    p.add_argument("--method", default="switchopt")
    p.add_argument("--quantiles", type=float, nargs=2, default=(0.1, 0.9), metavar=("LOW", "HIGH"))
    p.add_argument("--examples", default="", help="seeds of the two example trials, e.g. 3,17 (default: the "
                   "first two seeds with a switch)")
    p.add_argument("--min-running", type=float, default=0.5,
                   help="draw the band only where at least this fraction of the trials (and 2) still run")
    p.add_argument("--out", default="", help="output PNG (default DIR/merit_scene<S>_<object>.png)")
    return p.parse_args()


def read_trials(path, scene, obj, method):
    """The matching trials that ran (no 'error'), with history, keyed by seed; torn lines are skipped."""
    needle = '"object":' + json.dumps(obj)
    trials = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            if needle not in line:  # cheap filter: results.jsonl can be hundreds of MB
                continue
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                continue
            label = str(r.get("scene")) if r.get("scene", -1) >= 0 else r.get("scene_file", "")
            if (label == scene and r.get("method") == method and not r.get("error")
                    and r.get("history")):
                trials.setdefault(r["seed"], r)  # the first line of a key wins, as in `switchopt report`
    return trials


def merit_matrix(trials):
    """Iterations x trials array of merits; NaN once a trial has finished."""
    n_it = max(int(row[ITERATION]) for r in trials for row in r["history"])
    m = np.full((n_it, len(trials)), np.nan)
    for j, r in enumerate(trials):
        for row in r["history"]:
            m[int(row[ITERATION]) - 1, j] = row[MERIT]
    return m


def pick_examples(trials, requested):
    seeds = sorted(trials)
    if requested:
        chosen = [int(s) for s in requested.split(",")]
        missing = [s for s in chosen if s not in trials]
        if missing:
            sys.exit(f"plot_merit: no trial with seed {missing} (have {seeds[:10]}...)")
        return chosen
    with_switch = [s for s in seeds if trials[s]["switches"]]
    return (with_switch + [s for s in seeds if s not in with_switch])[:2]


def plot(trials, examples, args, out):
    runs = [trials[s] for s in sorted(trials)]
    m = merit_matrix(runs)
    floor = np.nanmin(m[m > 0]) / 10 if np.any(m > 0) else 1e-9  # log axis: keep exact zeros visible
    m = np.where(np.isnan(m) | (m > 0), m, floor)  # NaN = the trial has ended: it must stay NaN
    running = np.sum(~np.isnan(m), axis=1)
    enough = running >= max(2, args.min_running * len(runs))
    it = np.arange(1, m.shape[0] + 1)
    lo, med, hi = (np.full(m.shape[0], np.nan) for _ in range(3))
    if np.any(enough):
        lo[enough], med[enough], hi[enough] = np.nanquantile(m[enough], [args.quantiles[0], 0.5, args.quantiles[1]], axis=1)

    fig, ax = plt.subplots(figsize=(7, 4), dpi=150)
    q = f"{100 * args.quantiles[0]:.0f}–{100 * args.quantiles[1]:.0f} %"
    ax.fill_between(it, lo, hi, color="tab:blue", alpha=0.25, linewidth=0, label=f"{q} of {len(runs)} trials")
    ax.plot(it, med, color="tab:blue", linewidth=1.2, label="median")
    kinds = set()
    for color, seed in zip(("tab:red", "tab:green"), examples):
        r = trials[seed]
        kinds.update(s["kind"] for s in r["switches"])
        hist = np.array(r["history"], dtype=float)
        ax.plot(hist[:, ITERATION], np.maximum(hist[:, MERIT], floor), color=color, linewidth=1.0, label=f"trial seed {seed}")
        for s in r["switches"]:
            ax.axvline(s["iteration"], color=color, linestyle=SWITCH_STYLES.get(s["kind"], "-"), linewidth=0.8, alpha=0.8)
    for kind, style in SWITCH_STYLES.items():  # legend entries for the switch kinds drawn
        if kind in kinds:
            ax.plot([], [], color="gray", linestyle=style, linewidth=0.8, label=f"{kind} switch")
    ax.set_yscale("log")
    ax.set_xlabel("iteration")
    ax.set_ylabel("merit")
    ax.set_title(f"Scene {args.scene}, {args.object}, {args.method}")
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def main():
    args = parse_args()
    path = os.path.join(args.dir, "results.jsonl")
    if not os.path.exists(path):
        print(f"plot_merit: no {path}", file=sys.stderr)
        return 2
    trials = read_trials(path, args.scene, args.object, args.method)
    if not trials:
        print(f"plot_merit: no trials with history for scene {args.scene}, {args.object}, {args.method} in {path}",
              file=sys.stderr)
        return 3
    short = re.sub(r"^\d+_", "", args.object)
    out = args.out or os.path.join(args.dir, f"merit_scene{args.scene}_{short}.png")
    plot(trials, pick_examples(trials, args.examples), args, out)
    print(f"plot_merit: {len(trials)} trials -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
