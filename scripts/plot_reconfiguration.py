#!/usr/bin/python3
"""Draws the reconfiguration figure of runs after a thruster failure (docs/reconfiguration.md).

usage: /usr/bin/python3 scripts/plot_reconfiguration.py RUN_DIR [OTHER_RUN_DIR ...] [--out DIR]
           [--label TEXT ...]

RUN_DIR is a run folder of a scenario with controller.reconfiguration (its failures and switches
are marked); the other runs (e.g. the same scenario with --set
controller.reconfiguration.policy=off) are drawn over it. Writes reconfiguration.png and .pdf
into DIR (default RUN_DIR/figures) and prints their paths.
"""

import argparse
import os
import sys

_here = os.path.dirname(os.path.abspath(__file__))
for _dir in (os.path.join(_here, "..", "python"),
             os.path.join(_here, "..", "..", "..", "lib", "python3", "dist-packages")):
    if os.path.isdir(os.path.join(_dir, "handy_plots")):
        sys.path.insert(0, _dir)
        break

from handy_plots import load_run, save_figure  # noqa: E402
from handy_plots.reconfiguration import reconfiguration_figure  # noqa: E402
from handy_plots.runs import RunFormatError  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("run_dirs", nargs="+")
    parser.add_argument("--out", help="folder for the figure (default RUN_DIR/figures)")
    parser.add_argument("--label", action="append", default=[],
                        help="legend text of each run, in order (default: the scenario name)")
    parser.add_argument("--title", default="Reconfiguration after a thruster failure")
    args = parser.parse_args(argv)
    try:
        labels = args.label + [None] * (len(args.run_dirs) - len(args.label))
        runs = [load_run(d, label) for d, label in zip(args.run_dirs, labels)]
    except (RunFormatError, ValueError) as err:
        print(f"plot_reconfiguration: {err}", file=sys.stderr)
        return 2
    out = args.out or os.path.join(args.run_dirs[0], "figures")
    for path in save_figure(reconfiguration_figure(runs, args.title), out, "reconfiguration"):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
