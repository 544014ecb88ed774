"""Loading run folders (timeseries.csv, metrics.json, scenario.yaml) and studies."""

import json
import os

import numpy as np

try:  # scenario.yaml is only needed to tell ILOS/ALOS apart from older metrics files
    import yaml
except ImportError:  # pragma: no cover
    yaml = None

# The fixed leading and trailing columns of timeseries.csv; F_<thruster> columns sit between.
LEADING_COLUMNS = (
    "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,x_d,y_d,z_d,phi_d,theta_d,psi_d,"
    "e_x,e_y,e_z,e_phi,e_theta,e_psi,x_E,y_E,z_E").split(",")
TRAILING_COLUMNS = (
    "tau_X,tau_Y,tau_Z,tau_K,tau_M,tau_N,u_c,v_c,w_c,p_c,q_c,r_c,saturated").split(",")


class RunFormatError(ValueError):
    """A run folder that does not follow the format of docs/figures.md."""


def controller_key(metrics, scenario):
    """The colour key of a run: H_p, H_r, no-H, H_q, LOS, ILOS, ALOS, SMC or other.

    Taken from metrics.json's controller and solution; a LOS run with an integral or adaptive
    law (solution los-ilos or los-alos, or controller.integral: ilos or alos in its scenario)
    gets ILOS or ALOS.
    """
    kind = str(metrics.get("controller", "")).lower()
    solution = str(metrics.get("solution", "")).lower()
    if kind == "handy":
        return {"roll": "H_p", "yaw": "H_r", "pitch": "H_q", "none": "no-H"}.get(solution, "other")
    if kind == "los":
        for law in ("ilos", "alos"):
            if solution.endswith(law):
                return law.upper()
        ctrl = (scenario or {}).get("controller", {}) or {}
        for field in ("law", "mode", "variant", "integral"):
            value = str(ctrl.get(field, "")).lower()
            if value in ("ilos", "alos"):
                return value.upper()
        return "LOS"
    if kind == "smc":
        return "SMC"
    return "other"


class Run:
    """One run: its columns as numpy arrays, metrics, scenario, label and colour key."""

    def __init__(self, path, label=None):
        self.path = os.path.abspath(path)
        csv_path = os.path.join(path, "timeseries.csv")
        if not os.path.isfile(csv_path):
            raise RunFormatError(f"{csv_path}: missing (not a run folder)")
        with open(csv_path, encoding="utf-8") as f:
            header = f.readline().strip().split(",")
        n_lead, n_trail = len(LEADING_COLUMNS), len(TRAILING_COLUMNS)
        # The columns a run writes only when on (the measured state, `reconfiguration`) follow
        # `saturated`; the commanded forces F_cmd_<name> follow the F_<name>.
        end = header.index("saturated") + 1 if "saturated" in header else len(header)
        if (header[:n_lead] != LEADING_COLUMNS or header[end - n_trail:end] != TRAILING_COLUMNS
                or end < n_lead + n_trail + 1):
            raise RunFormatError(
                f"{csv_path}: header does not match the timeseries.csv format "
                f"(expected {','.join(LEADING_COLUMNS[:4])},... then F_<thruster> columns, "
                f"then {','.join(TRAILING_COLUMNS[:2])},...)")
        data = np.loadtxt(csv_path, delimiter=",", skiprows=1, ndmin=2)
        if data.shape[0] < 2 or data.shape[1] != len(header):
            raise RunFormatError(f"{csv_path}: expected at least 2 rows of {len(header)} values")
        self.columns = {name: data[:, i] for i, name in enumerate(header)}
        self.thrusters = [name[2:] for name in header[n_lead:end - n_trail]
                          if not name.startswith("F_cmd_")]
        self.metrics = _read_json(os.path.join(path, "metrics.json"))
        self.scenario = _read_yaml(os.path.join(path, "scenario.yaml"))
        self.label = label or self.metrics.get("scenario") or os.path.basename(self.path)
        self.key = controller_key(self.metrics, self.scenario)

    def __getitem__(self, name):
        return self.columns[name]

    @property
    def t(self):
        return self.columns["t"]

    @property
    def failed(self):
        return self.metrics.get("status", "finished") != "finished"

    @property
    def legend(self):
        """Legend text: the label, with the end time when the run failed."""
        if self.failed:
            return f"{self.label} (failed at t = {self.t[-1]:.1f} s)"
        return self.label

    def thrust(self, name):
        return self.columns["F_" + name]

    def index_at(self, time):
        """Index of the sample nearest to `time` [s]."""
        return int(np.argmin(np.abs(self.t - time)))


def _read_json(path):
    if not os.path.isfile(path):
        return {}
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def _read_yaml(path):
    if yaml is None or not os.path.isfile(path):
        return None
    with open(path, encoding="utf-8") as f:
        return yaml.safe_load(f)


def load_run(path, label=None):
    return Run(path, label)


def load_study(out_dir):
    """The runs of a `handy compare` output folder, in the study's order, and the summary.

    Reads comparison.json (its "runs" list gives each run's label and folder); without it, every
    sub-folder holding a timeseries.csv, sorted by name. Runs that left no timeseries.csv (a
    setup failure) are skipped: they are reported in comparison.md instead.
    """
    summary_path = os.path.join(out_dir, "comparison.json")
    summary = _read_json(summary_path)
    if summary:
        entries = [(r["label"], os.path.join(out_dir, r.get("folder", r["label"])))
                   for r in summary.get("runs", [])]
    else:
        entries = sorted((name, os.path.join(out_dir, name)) for name in os.listdir(out_dir)
                         if os.path.isfile(os.path.join(out_dir, name, "timeseries.csv")))
    runs = [Run(folder, label) for label, folder in entries
            if os.path.isfile(os.path.join(folder, "timeseries.csv"))]
    return runs, summary
