"""The robustness study's tables and degradation curves (docs/robustness.md), from the
summary.json of `handy sweep` run on studies/sweep-robustness-*.yaml.

Each sweep has a grid of controllers (a `controller` map per value) and error levels
(monte_carlo.levels, the grid axis "level"); summary.json gives per group (controller, level)
the success rate and nearest-rank percentiles over every run, a failed run counted as +inf
(written "inf"). Nothing here recomputes statistics: the figures and tables show summary.json's
numbers, so that they are the sweep's (tests/io/sweep_test.cc checks those against runs.csv).
"""

import math

import yaml

from .colors import CONTROLLER_COLORS

# The quantities of the table and the figures: summary.json stats key, label, unit.
POSITION = ("max_abs_e_xyz_mm", "peak position error of E", "mm")
YAW = ("max_abs_e_psi_deg", "peak yaw error", "deg")
ROLL = ("max_abs_phi_deg", "peak roll", "deg")
EFFORT = ("thrust_effort_N2s", "thrust effort", "N^2 s")

# The three axes: sweep name, figure stem, x label.
AXES = {
    "model": ("sweep-robustness-model", "robustness-model",
              "model error level l (factors in [1 - l, 1 + l], CG within l x 1 cm)",
              "Model error: the plant's mass, inertia, added mass, damping and CG"),
    "lag": ("sweep-robustness-lag", "robustness-lag", "thruster time constant T [s]",
            "Thruster lag: each thruster's time constant in [0.75 T, 1.25 T]"),
    "noise": ("sweep-robustness-noise", "robustness-noise",
              "noise level l (l x 5 mm, 2 mrad; l x 5 mm/s, 2 mrad/s)",
              "Sensor noise on the state the controllers are given"),
}

INNER_LOOPS = {"feedback_linearizing": "FL", "sliding_mode": "SM", "super_twisting": "ST"}
# Line style per inner loop; the colour is the solution's (colors.CONTROLLER_COLORS).
LOOP_STYLES = {"FL": "-", "SM": "--", "ST": ":"}


def controller_label(value):
    """'{kind: handy, solution: roll, inner_loop: sliding_mode}' -> 'H_p SM'; LOS, SMC."""
    c = yaml.safe_load(value) if isinstance(value, str) else value
    if not isinstance(c, dict):
        raise ValueError(f"not a controller map: {value!r}")
    kind = c.get("kind", "handy")
    if kind != "handy":
        return kind.upper()
    solution = {"roll": "H_p", "yaw": "H_r"}.get(str(c.get("solution")), str(c.get("solution")))
    return f"{solution} {INNER_LOOPS[c.get('inner_loop', 'feedback_linearizing')]}"


def number(x):
    """A summary.json statistic as a float: "inf" is +inf, null is nan."""
    if x is None:
        return math.nan
    if isinstance(x, str):
        if x == "inf":
            return math.inf
        raise ValueError(f"not a statistic: {x!r}")
    return float(x)


def curves(summary):
    """{controller label: {"levels": [...], "success": [...], KEY: {"p05", "p50", "p95"}}}, the
    controllers in the grid's order and the levels ascending, from one summary.json."""
    if summary.get("grid_keys") != ["controller", "level"]:
        raise ValueError("expected a sweep over controller and level (grid_keys "
                         f"[controller, level]), got {summary.get('grid_keys')}")
    out = {}
    for g in summary["groups"]:
        label = controller_label(g["values"]["controller"])
        c = out.setdefault(label, {"levels": [], "success": [], "runs": []})
        c["levels"].append(float(g["values"]["level"]))
        c["success"].append(float(g["success_rate"]))
        c["runs"].append(int(g["runs"]))
        for key, _, _ in (POSITION, YAW, ROLL, EFFORT):
            s = c.setdefault(key, {"p05": [], "p50": [], "p95": []})
            for p in ("p05", "p50", "p95"):
                s[p].append(number(g["stats"][key][p]))
    for c in out.values():
        order = sorted(range(len(c["levels"])), key=lambda i: c["levels"][i])
        for k in ("levels", "success", "runs"):
            c[k] = [c[k][i] for i in order]
        for key, _, _ in (POSITION, YAW, ROLL, EFFORT):
            for p in ("p05", "p50", "p95"):
                c[key][p] = [c[key][p][i] for i in order]
    return out


def _cell(x, decimals=1):
    return "fail" if math.isinf(x) else ("-" if math.isnan(x) else f"{x:.{decimals}f}")


def table(summary):
    """The full markdown table of one axis: a row per controller and level with the success
    rate, the median and 95th percentile of the peak position error [mm] (a failed run is
    infinite: 'fail'), the median peak yaw error and roll [deg] and the median effort."""
    rows = ["| controller | level | success | peak position error median / p95 [mm] | "
            "peak yaw error median / p95 [deg] | peak roll median [deg] | effort median "
            "[N^2 s] |", "|---|---:|---:|---:|---:|---:|---:|"]
    for label, c in curves(summary).items():
        for i, level in enumerate(c["levels"]):
            rows.append(
                f"| {label} | {level:g} | {100 * c['success'][i]:.0f} % | "
                f"{_cell(c[POSITION[0]]['p50'][i])} / {_cell(c[POSITION[0]]['p95'][i])} | "
                f"{_cell(c[YAW[0]]['p50'][i], 2)} / {_cell(c[YAW[0]]['p95'][i], 2)} | "
                f"{_cell(c[ROLL[0]]['p50'][i])} | {_cell(c[EFFORT[0]]['p50'][i], 0)} |")
    return "\n".join(rows)


def compact_table(summary):
    """One row per controller, one column per level: 'success % / median peak position error
    [mm]' (the README's table)."""
    c = curves(summary)
    levels = next(iter(c.values()))["levels"]
    rows = ["| controller | " + " | ".join(f"{lv:g}" for lv in levels) + " |",
            "|---|" + "---:|" * len(levels)]
    for label, v in c.items():
        cells = [f"{100 * v['success'][i]:.0f} % / {_cell(v[POSITION[0]]['p50'][i])}"
                 for i in range(len(levels))]
        rows.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(rows)


def _style(label):
    solution, _, loop = label.partition(" ")
    return CONTROLLER_COLORS.get(solution, CONTROLLER_COLORS["other"]), LOOP_STYLES.get(loop, "-")


def degradation_figure(summary, xlabel, title=None):
    """Four panels against the level: success rate, and the median with the 5-95 % band of the
    peak position error (log scale), peak yaw error and peak roll; one line per controller
    (colour: solution, style: inner loop FL -, SM --, ST :). A band or median that is infinite
    (failed runs at that rank) is drawn up to the top of the panel, and a median that is
    infinite is marked with x there."""
    import matplotlib.pyplot as plt
    import numpy as np

    c = curves(summary)
    fig, axes = plt.subplots(2, 2, figsize=(12, 8.2), constrained_layout=True)
    ax = axes[0][0]
    for label, v in c.items():
        color, ls = _style(label)
        ax.plot(v["levels"], [100 * s for s in v["success"]], color=color, linestyle=ls,
                marker="o", markersize=3, label=label)
    ax.set_ylabel("success rate [%] (finished, E within the sweep's bound)")
    ax.set_ylim(-5, 105)
    ax.legend(fontsize=8, ncol=2)
    for ax, (key, name, unit) in zip((axes[0][1], axes[1][0], axes[1][1]), (POSITION, YAW, ROLL)):
        finite = [x for v in c.values() for p in ("p05", "p50", "p95") for x in v[key][p]
                  if math.isfinite(x) and x > 0]
        top = max(finite) * (3.0 if key == POSITION[0] else 1.15) if finite else 1.0
        for label, v in c.items():
            color, ls = _style(label)
            x = np.array(v["levels"])
            lo, mid, hi = (np.minimum(np.array(v[key][p]), top) for p in ("p05", "p50", "p95"))
            ax.fill_between(x, lo, hi, color=color, alpha=0.10, linewidth=0)
            ax.plot(x, mid, color=color, linestyle=ls, marker="o", markersize=3, label=label)
            failed = np.isinf(np.array(v[key]["p50"]))
            if failed.any():
                ax.plot(x[failed], np.full(failed.sum(), top), "x", color=color, markersize=7)
        if key == POSITION[0]:
            ax.set_yscale("log")
            ax.set_ylim(top=top * 1.05)
        else:
            ax.set_ylim(0, top * 1.02)
        ax.set_ylabel(f"{name} [{unit}]: median, 5-95 % band")
    for ax in axes.flat:
        ax.set_xlabel(xlabel)
        ax.grid(True, alpha=0.3)
    runs = summary.get("samples_per_point", "?")
    fig.suptitle(f"{title or summary.get('sweep', '')}: {runs} runs per controller and level, "
                 "paper task", fontsize=11)
    return fig
