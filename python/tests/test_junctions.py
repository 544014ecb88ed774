"""Tests of handy_plots.junctions and scripts/junction_effects.py on a synthetic run folder
whose reference turns between two known times and whose thrust steps at the first junction."""

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from handy_plots import load_run  # noqa: E402
from handy_plots.junctions import first_junction, junction_effects, junction_times  # noqa: E402
from handy_plots.runs import LEADING_COLUMNS, TRAILING_COLUMNS  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
DT = 0.05
T_IN, T_OUT = 8.0, 8.0 + math.pi * 0.5 / 0.25  # rail of 2 m, semicircle of 0.5 m at 0.25 m/s


def write_run(folder, step=2.0, junctions="arc"):
    """Level run on the reference; T1 jumps by `step` N at the first junction, T2 ramps slowly
    (0.1 N/s) all along."""
    os.makedirs(folder, exist_ok=True)
    t = np.round(np.arange(0.0, 20.0 + DT / 2, DT), 10)
    psi_d = np.clip((t - T_IN) / (T_OUT - T_IN), 0.0, 1.0) * math.pi
    cols = {name: 0 * t for name in LEADING_COLUMNS + TRAILING_COLUMNS}
    cols.update({"t": t, "psi_d": psi_d, "psi": psi_d})
    cols["F_T1"] = 1.0 + np.where(t > T_IN, step, 0.0)
    cols["F_T2"] = 0.1 * t
    header = list(LEADING_COLUMNS) + ["F_T1", "F_T2"] + list(TRAILING_COLUMNS)
    np.savetxt(os.path.join(folder, "timeseries.csv"),
               np.column_stack([cols[n] for n in header]), delimiter=",",
               header=",".join(header), comments="", fmt="%.12g")
    with open(os.path.join(folder, "metrics.json"), "w", encoding="utf-8") as f:
        json.dump({"scenario": os.path.basename(folder), "controller": "handy",
                   "solution": "roll", "status": "finished", "max_abs_e_x_m": 0.001,
                   "max_abs_e_y_m": 0.002, "max_abs_e_z_m": 0.003, "max_abs_e_psi_deg": 0.5,
                   "max_thruster_force_N": 3.0}, f)
    with open(os.path.join(folder, "scenario.yaml"), "w", encoding="utf-8") as f:
        f.write(f"trajectory: {{kind: seabed_scan, junctions: {junctions}}}\n")
    return folder


def test_junction_times_are_where_the_reference_starts_and_stops_turning(tmp_path):
    run = load_run(write_run(str(tmp_path / "a")))
    times = junction_times(run)
    assert times.size == 2
    assert times[0] == pytest.approx(T_IN, abs=DT + 1e-9)
    assert times[1] == pytest.approx(T_OUT, abs=DT + 1e-9)


def test_junction_effects_see_the_step_and_not_the_ramp(tmp_path):
    run = load_run(write_run(str(tmp_path / "a"), step=2.0))
    j = junction_effects(run, window=2.0)
    assert j["peak_thrust_near_N"] == pytest.approx(3.0, abs=1e-9)       # 1 + 2 N after the step
    assert j["peak_thrust_rate_near_N_s"] == pytest.approx(2.0 / DT, rel=1e-9)   # 40 N/s
    assert j["peak_thrust_rate_away_N_s"] == pytest.approx(0.1, rel=1e-6)        # T2's ramp
    smooth = load_run(write_run(str(tmp_path / "b"), step=0.0, junctions="eased"))
    assert junction_effects(smooth)["peak_thrust_rate_near_N_s"] == pytest.approx(0.1, rel=1e-6)
    assert first_junction([run, smooth]) is not None


def test_script_prints_the_table_and_writes_the_figure(tmp_path):
    study = tmp_path / "study"
    write_run(str(study / "H_p-arc"), step=2.0)
    write_run(str(study / "H_p-eased"), step=0.0, junctions="eased")
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "junction_effects.py"),
                        str(study)], capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith("| run | peak e_x / e_y / e_z [mm] |")
    assert lines[2] == "| H_p-arc | 1.00 / 2.00 / 3.00 | 0.50 | 3.00 | 3.00 | 40.0 | 0.1 | 20.00 |"
    assert lines[3].startswith("| H_p-eased |") and "| 0.1 | 0.1 |" in lines[3]
    for ext in ("png", "pdf"):
        path = study / "figures" / f"junctions.{ext}"
        assert path.is_file() and path.stat().st_size > 1000
    bad = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "junction_effects.py"),
                          str(tmp_path / "missing")], capture_output=True, text=True, check=False)
    assert bad.returncode == 2 and "not a folder" in bad.stderr
