"""Tests of handy_plots.robustness and scripts/robustness.py (docs/robustness.md): the curves,
tables and figures show summary.json's numbers per controller and level (a failed run's
infinite percentile as 'fail', clipped to the top of a panel), and the one command runs the
three sweeps with small counts, its tables equal to the nearest-rank statistics of runs.csv.

Run:  HANDY_BUILD_DIR=build-test /usr/bin/python3 -m pytest python/tests/test_robustness.py
(the end-to-end test needs the handy executable of that build folder, default build-test)."""

import csv
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest
import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from handy_plots.robustness import (POSITION, compact_table, controller_label,  # noqa: E402
                                    curves, degradation_figure, table)

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
BUILD = os.environ.get("HANDY_BUILD_DIR", "build-test")
HANDY = os.path.join(BUILD if os.path.isabs(BUILD) else os.path.join(ROOT, BUILD), "handy")
KEYS = ("max_abs_e_xyz_mm", "max_abs_e_psi_deg", "max_abs_phi_deg", "thrust_effort_N2s")


def stat(p05, p50, p95):
    return {"p05": p05, "p50": p50, "p95": p95, "mean": 0, "std": 0, "min": 0, "max": 0}


def group(controller, level, success, p50, p95="inf"):
    return {"values": {"controller": controller, "level": level}, "success_rate": success,
            "runs": 4, "stats": {k: stat(1.0, p50, p95) for k in KEYS}}


def summary():
    # Levels out of order on purpose: the curves sort them.
    return {"grid_keys": ["controller", "level"], "samples_per_point": 4, "sweep": "s",
            "groups": [group("{kind: handy, solution: roll}", "0.5", 0.25, "inf"),
                       group("{kind: handy, solution: roll}", "0", 1.0, 5.0, 7.0),
                       group("{kind: handy, solution: yaw, inner_loop: super_twisting}", "0",
                             1.0, 6.0, 8.0),
                       group("{kind: handy, solution: yaw, inner_loop: super_twisting}", "0.5",
                             0.75, 9.0),
                       group("{kind: los}", "0", 0.5, 12.0, 30.0),
                       group("{kind: los}", "0.5", 0.0, "inf")]}


def test_labels_name_the_solution_and_the_inner_loop():
    assert controller_label("{kind: handy, solution: roll}") == "H_p FL"
    assert controller_label("{kind: handy, solution: yaw, inner_loop: sliding_mode}") == "H_r SM"
    assert controller_label({"kind": "smc"}) == "SMC"
    with pytest.raises(ValueError):
        controller_label("[1, 2]")


def test_curves_are_the_summary_numbers_by_level():
    c = curves(summary())
    assert list(c) == ["H_p FL", "H_r ST", "LOS"]
    assert c["H_p FL"]["levels"] == [0.0, 0.5]
    assert c["H_p FL"]["success"] == [1.0, 0.25]
    assert c["H_p FL"][POSITION[0]]["p50"] == [5.0, math.inf]
    assert c["H_r ST"][POSITION[0]]["p95"] == [8.0, math.inf]
    with pytest.raises(ValueError):
        curves({"grid_keys": ["trajectory.speed"], "groups": []})


def test_tables_write_fail_for_an_infinite_percentile():
    t = table(summary())
    assert "| H_p FL | 0 | 100 % | 5.0 / 7.0 |" in t
    assert "| H_p FL | 0.5 | 25 % | fail / fail |" in t
    assert "| LOS | 0.5 | 0 % | fail / fail |" in t
    compact = compact_table(summary())
    assert "| controller | 0 | 0.5 |" in compact
    assert "| H_r ST | 100 % / 6.0 | 75 % / 9.0 |" in compact


def test_figure_lines_carry_the_medians_and_clip_failures_to_the_top():
    fig = degradation_figure(summary(), "level")
    success, position = fig.axes[0], fig.axes[1]
    lines = {line.get_label(): line for line in success.get_lines()}
    np.testing.assert_array_equal(lines["H_r ST"].get_ydata(), [100.0, 75.0])
    lines = {line.get_label(): line for line in position.get_lines()
             if not line.get_label().startswith("_")}
    y = lines["H_p FL"].get_ydata()
    assert y[0] == 5.0
    top = position.get_ylim()[1]
    assert math.isfinite(y[1]) and 30.0 < y[1] <= top  # the failure drawn at the top


def nearest_rank(values, p):
    v = sorted(values)
    return v[max(1, math.ceil(p / 100.0 * len(v))) - 1]


@pytest.mark.skipif(not os.path.isfile(HANDY), reason=f"no handy executable at {HANDY}")
def test_one_command_runs_the_three_axes_with_small_counts(tmp_path):
    out = tmp_path / "robustness"
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "robustness.py"),
                        "--handy", HANDY, "--out", str(out), "--samples", "2"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-2000:]
    md = (out / "robustness.md").read_text()
    for axis, levels in (("model", [0, 0.1, 0.2, 0.3, 0.5]), ("lag", [0, 0.05, 0.1, 0.2, 0.3]),
                         ("noise", [0, 0.5, 1, 2, 4])):
        # The copy of the sweep file differs from the shipped one by its samples only.
        shipped = yaml.safe_load(open(os.path.join(ROOT, "studies",
                                                   f"sweep-robustness-{axis}.yaml")))
        copy = yaml.safe_load(open(out / "sweeps" / f"sweep-robustness-{axis}.yaml"))
        assert copy["monte_carlo"]["samples"] == 2
        copy["monte_carlo"]["samples"] = shipped["monte_carlo"]["samples"]
        copy["base"] = shipped["base"]
        assert copy == shipped
        s = json.load(open(out / axis / "summary.json"))
        assert s["runs"] == 8 * 5 * 2
        assert s["success_max_error_m"] == 0.05
        rows = {int(row["index"]): row
                for row in csv.DictReader(open(out / axis / "runs.csv", newline=""))}
        c = curves(s)
        assert len(c) == 8
        for label, v in c.items():
            assert v["levels"] == levels
        # Every group's success and median peak position error recomputed from runs.csv, as
        # the docs define them (finished and within 5 cm; a failed run infinite).
        for g in s["groups"]:
            members = [rows[2 * g["point"]], rows[2 * g["point"] + 1]]
            assert {m["level"] for m in members} == {g["values"]["level"]}
            peaks = [1e3 * max(float(m[f"max_abs_e_{a}_m"]) for a in "xyz")
                     if m["status"] == "finished" else math.inf for m in members]
            assert g["succeeded"] == sum(p <= 50.0 for p in peaks)
            p50 = nearest_rank(peaks, 50)
            stats = g["stats"]["max_abs_e_xyz_mm"]
            assert (stats["p50"] == "inf") if math.isinf(p50) else stats["p50"] == p50
            cell = "fail" if math.isinf(p50) else f"{p50:.1f}"
            label = controller_label(g["values"]["controller"])
            level = float(g["values"]["level"])
            assert (f"| {label} | {level:g} | {100 * g['success_rate']:.0f} % | {cell} /"
                    in md), (label, level)
        for ext in ("png", "pdf"):
            assert (out / "figures" / f"robustness-{axis}.{ext}").stat().st_size > 1000


def test_script_refuses_bad_arguments(tmp_path):
    script = os.path.join(ROOT, "scripts", "robustness.py")
    r = subprocess.run([sys.executable, script, "--axes", "model,wind", "--out", str(tmp_path)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "unknown axis 'wind'" in r.stderr
    r = subprocess.run([sys.executable, script, "--samples", "0", "--out", str(tmp_path)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "--samples: expected an integer >= 1" in r.stderr
