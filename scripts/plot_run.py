#!/usr/bin/python3
"""Draws the figures of one run folder (as `handy run` writes it).

usage: /usr/bin/python3 scripts/plot_run.py RUN_DIR [--out FIGURES_DIR]

Writes PNG and PDF files into RUN_DIR/figures (or FIGURES_DIR) and prints their paths: the top
view (Fig. 4 style) or, on a straight reference, the parallel-convergence snapshot (Fig. 6
style); the turn snapshot (Fig. 7 style) when the reference turns; position errors of E,
attitude errors, attitude, and thruster forces; and, when the run reconfigured after a thruster
failure (its `reconfiguration` column), the reconfiguration figure (docs/reconfiguration.md).
"""

import argparse
import os
import sys

# handy_plots: in the source tree (scripts/../python), or installed (PREFIX/share/handy/scripts
# -> PREFIX/lib/python3/dist-packages, which /usr/bin/python3 searches anyway for PREFIX=/usr).
_here = os.path.dirname(os.path.abspath(__file__))
for _dir in (os.path.join(_here, "..", "python"),
             os.path.join(_here, "..", "..", "..", "lib", "python3", "dist-packages")):
    if os.path.isdir(os.path.join(_dir, "handy_plots")):
        sys.path.insert(0, _dir)
        break

from handy_plots import figures, load_run, save_figure  # noqa: E402
from handy_plots.reconfiguration import reconfiguration_figure  # noqa: E402
from handy_plots.runs import RunFormatError  # noqa: E402


def run_figures(run):
    plan = [("top_view", figures.top_view)]
    try:
        figures.first_turn_window(run)
        plan.append(("turn_snapshot", figures.turn_snapshot))
    except ValueError:
        plan.append(("parallel_convergence", figures.parallel_convergence))
    plan += [("position_errors", figures.position_errors),
             ("attitude_errors", figures.attitude_errors),
             ("attitude", figures.attitude),
             ("thruster_forces", figures.thruster_forces)]
    if "reconfiguration" in run.columns:
        plan.append(("reconfiguration", reconfiguration_figure))
    return plan


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("run_dir")
    parser.add_argument("--out", help="folder for the figures (default RUN_DIR/figures)")
    args = parser.parse_args(argv)
    try:
        run = load_run(args.run_dir)
    except (RunFormatError, ValueError) as err:
        print(f"plot_run: {err}", file=sys.stderr)
        return 2
    out = args.out or os.path.join(args.run_dir, "figures")
    for stem, function in run_figures(run):
        for path in save_figure(function([run]), out, stem):
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
