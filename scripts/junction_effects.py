#!/usr/bin/python3
"""What the rail/turn junctions do to each run of a `handy compare` output folder.

usage: /usr/bin/python3 scripts/junction_effects.py STUDY_OUT_DIR [--window 2] [--out FIGURES_DIR]

Prints a markdown table, one row per run: peak position errors of E, peak yaw error and peak
thrust of the whole run (metrics.json), and within WINDOW seconds of each junction the peak
thrust and the peak thrust rate (the largest change of one thruster's force over a step, per
second), with the peak rate elsewhere for comparison. Writes the figure junctions.png and .pdf
(the reference yaw rate and the largest thruster force around the first junction) into
STUDY_OUT_DIR/figures (or FIGURES_DIR) and prints its path. Made for
studies/paper-eased.yaml (docs/trajectory.md).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))

from handy_plots import load_study, save_figure  # noqa: E402
from handy_plots.junctions import first_junction, junction_effects  # noqa: E402
from handy_plots.runs import RunFormatError  # noqa: E402


def table(runs, window):
    rows = [
        f"| run | peak e_x / e_y / e_z [mm] | peak yaw error [deg] | peak thrust [N] | "
        f"peak thrust within {window:g} s of a junction [N] | peak thrust rate there [N/s] | "
        f"elsewhere [N/s] | duration [s] |",
        "|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for run in runs:
        m = run.metrics
        j = junction_effects(run, window)
        errors = " / ".join(f"{1e3 * m.get(f'max_abs_e_{a}_m', float('nan')):.2f}"
                            for a in "xyz")
        rows.append(
            f"| {run.label} | {errors} | {m.get('max_abs_e_psi_deg', float('nan')):.2f} | "
            f"{m.get('max_thruster_force_N', float('nan')):.2f} | {j['peak_thrust_near_N']:.2f} | "
            f"{j['peak_thrust_rate_near_N_s']:.1f} | {j['peak_thrust_rate_away_N_s']:.1f} | "
            f"{run.t[-1]:.2f} |")
    return "\n".join(rows)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("study", help="a handy compare output folder")
    parser.add_argument("--window", type=float, default=2.0,
                        help="seconds either side of a junction (default 2)")
    parser.add_argument("--out", help="folder for the figure (default STUDY/figures)")
    args = parser.parse_args(argv)
    if not os.path.isdir(args.study):
        print(f"junction_effects: {args.study}: not a folder", file=sys.stderr)
        return 2
    if not args.window > 0:
        print(f"junction_effects: --window: expected a number > 0, got {args.window}",
              file=sys.stderr)
        return 2
    try:
        runs, _ = load_study(args.study)
    except RunFormatError as e:
        print(f"junction_effects: {e}", file=sys.stderr)
        return 2
    if not runs:
        print(f"junction_effects: {args.study}: no run folders", file=sys.stderr)
        return 2
    print(table(runs, args.window))
    out = args.out or os.path.join(args.study, "figures")
    for path in save_figure(first_junction(runs), out, "junctions"):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
