#!/usr/bin/python3
"""Draws the figure of a `handy sweep` output folder.

usage: /usr/bin/python3 scripts/plot_sweep.py SWEEP_OUT_DIR [--out FIGURES_DIR]

Reads SWEEP_OUT_DIR/runs.csv and summary.json and writes sweep.png (150 dpi) and sweep.pdf
into SWEEP_OUT_DIR/figures (or FIGURES_DIR), printing their paths. Two panels: the peak
position error of E (the largest of the x, y and z peaks, mm) and the peak thruster force (N)
of each finished run, per grid point: a box plot with the runs as dots, or, for a grid of one
numeric key, the runs as dots against the key's value with the group means joined. Failed runs
are left out (the title counts them).
"""

import argparse
import csv
import json
import os
import sys


def read_table(out_dir):
    """(summary, rows): summary.json and the rows of runs.csv as dicts."""
    with open(os.path.join(out_dir, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    with open(os.path.join(out_dir, "runs.csv"), newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    return summary, rows


def peak_position_error_mm(row):
    return 1e3 * max(float(row["max_abs_e_x_m"]), float(row["max_abs_e_y_m"]),
                     float(row["max_abs_e_z_m"]))


def groups_of(summary, rows):
    """[(label, value or None, [finished rows])] in the order of summary.json's groups; value
    is the number of a one-key numeric grid, else None. Runs of group g are the indices
    g * samples_per_point ... (g + 1) * samples_per_point - 1."""
    samples = int(summary["samples_per_point"])
    keys = summary["grid_keys"]
    numeric = len(keys) == 1
    groups = []
    for g in summary["groups"]:
        value = None
        if numeric:
            try:
                value = float(g["values"][keys[0]])
            except (TypeError, ValueError):
                numeric = False
        first = int(g["point"]) * samples
        members = [r for r in rows[first:first + samples] if r["status"] == "finished"]
        groups.append((g["label"], value, members))
    if not numeric:
        groups = [(label, None, members) for label, _, members in groups]
    return groups


def short_label(label):
    """"trajectory.speed=0.15, controller.solution=roll" -> "speed=0.15\nsolution=roll"."""
    parts = [p.strip() for p in label.split(", ")]
    return "\n".join(p.split("=", 1)[0].split(".")[-1] + "=" + p.split("=", 1)[1]
                     if "=" in p else p for p in parts)


def draw(summary, rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    groups = groups_of(summary, rows)
    panels = (("peak position error of E [mm]", peak_position_error_mm),
              ("peak thruster force [N]", lambda r: float(r["max_thruster_force_N"])))
    numeric = bool(groups) and groups[0][1] is not None
    width = 11.0 if numeric or len(groups) <= 6 else min(4.0 + 0.8 * len(groups), 30.0)
    fig, axes = plt.subplots(1, 2, figsize=(width, 4.2), constrained_layout=True)
    rng = np.random.default_rng(0)  # jitter of the dots only
    for ax, (ylabel, value) in zip(axes, panels):
        if numeric:
            xs = [g[1] for g in groups]
            for x, (_, _, members) in zip(xs, groups):
                ys = [value(r) for r in members]
                ax.plot([x] * len(ys), ys, "o", color="C0", alpha=0.6, markersize=4)
            means = [np.mean([value(r) for r in m]) if m else np.nan for _, _, m in groups]
            ax.plot(xs, means, "-s", color="C1", label="mean over the finished runs")
            ax.set_xlabel(summary["grid_keys"][0])
            ax.legend(loc="best", fontsize=8)
        else:
            data = [[value(r) for r in members] for _, _, members in groups]
            positions = list(range(1, len(groups) + 1))
            non_empty = [(p, d) for p, d in zip(positions, data) if d]
            if non_empty:
                ax.boxplot([d for _, d in non_empty], positions=[p for p, _ in non_empty],
                           widths=0.5, showfliers=False)
            for p, d in non_empty:
                if len(d) <= 500:
                    ax.plot(p + rng.uniform(-0.12, 0.12, len(d)), d, "o", color="C0",
                            alpha=0.5, markersize=3)
            ax.set_xticks(positions)
            ax.set_xticklabels([short_label(g[0]) for g in groups], fontsize=8,
                               rotation=0 if len(groups) <= 6 else 60)
            ax.set_xlim(0.4, len(groups) + 0.6)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    failed = int(summary["failed"])
    title = (f"sweep {summary['sweep']}: {summary['finished']} of {summary['runs']} runs "
             f"finished")
    if failed:
        title += f" ({failed} failed, not shown)"
    fig.suptitle(title, fontsize=10)
    return fig, plt


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("sweep_out_dir")
    parser.add_argument("--out", help="folder for the figure (default SWEEP_OUT_DIR/figures)")
    args = parser.parse_args(argv)
    if not os.path.isdir(args.sweep_out_dir):
        print(f"plot_sweep: {args.sweep_out_dir}: no such folder", file=sys.stderr)
        return 2
    try:
        summary, rows = read_table(args.sweep_out_dir)
    except (OSError, ValueError, KeyError) as err:
        print(f"plot_sweep: {args.sweep_out_dir}: cannot read runs.csv and summary.json: {err}",
              file=sys.stderr)
        return 2
    try:
        fig, plt = draw(summary, rows)
    except ImportError as err:
        print(f"plot_sweep: {err.name or err} is not installed for {sys.executable} (Debian: "
              "apt-get install python3-matplotlib python3-numpy); no figure", file=sys.stderr)
        return 3
    except (KeyError, ValueError) as err:
        print(f"plot_sweep: {args.sweep_out_dir}: unexpected table ({err})", file=sys.stderr)
        return 2
    out = args.out or os.path.join(args.sweep_out_dir, "figures")
    os.makedirs(out, exist_ok=True)
    for ext in (".png", ".pdf"):
        path = os.path.join(out, "sweep" + ext)
        fig.savefig(path, dpi=150)
        print(path)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
