#!/usr/bin/python3
"""Which of the paper's open choices explain its yaw figures (docs/paper-yaw.md): runs every
variant of studies/paper-yaw-variants.yaml with H_p, H_r, LOS and SMC (one `handy sweep` per
variant, its grid the four controllers) and writes the table paper vs variant with the distance
of docs/paper-yaw.md section 2.

usage: /usr/bin/python3 scripts/paper_yaw.py [--handy PATH] [--out DIR] [--jobs N]

Writes DIR/<label>/ (each sweep's runs.csv, summary.md, summary.json), DIR/paper-yaw.md (the
table, sorted as the candidates are, the closest marked) and DIR/paper-yaw.json, and prints the
closest variant. Default DIR: out/paper-yaw. handy: --handy, $HANDY, build-test/handy,
build/handy, then PATH. Exit codes: 0 done, 2 bad arguments or files, else handy's.
"""

import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import yaml

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
VARIANTS = os.path.join(ROOT, "studies", "paper-yaw-variants.yaml")
CONTROLLERS = ("H_p", "H_r", "LOS", "SMC")
PAPER = {"H_r": 25.0, "H_p": 12.5}  # [deg] the paper's peak yaw errors (section 5)


def find_handy(given):
    for candidate in (given, os.environ.get("HANDY"), os.path.join(ROOT, "build-test", "handy"),
                      os.path.join(ROOT, "build", "handy"), shutil.which("handy")):
        if candidate and os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate
    return None


def distance(psi):
    """docs/paper-yaw.md section 2: the relative differences to 25 deg (H_r) and 12.5 deg (H_p)
    plus half a unit per baseline H_r's yaw error is not below; +inf when a run failed."""
    if any(not math.isfinite(psi[c]) for c in CONTROLLERS):
        return math.inf
    return (abs(psi["H_r"] - PAPER["H_r"]) / PAPER["H_r"]
            + abs(psi["H_p"] - PAPER["H_p"]) / PAPER["H_p"]
            + 0.5 * (psi["H_r"] >= psi["LOS"]) + 0.5 * (psi["H_r"] >= psi["SMC"]))


def choices(label):
    return 0 if label == "baseline" else len(label.split("+"))


def run_variant(handy, spec, variant, out, jobs):
    """The four controllers' metrics in one variant: {controller: row of runs.csv}."""
    base = os.path.normpath(os.path.join(os.path.dirname(VARIANTS), spec["base"]))
    sweep = {"name": f"paper-yaw-{variant['label']}",
             "description": f"docs/paper-yaw.md variant {variant['label']}: {variant['what']}",
             "base": base, "set": variant.get("set") or {},
             "grid": {"controller": [spec["controllers"][c] for c in CONTROLLERS]}}
    os.makedirs(os.path.join(out, "sweeps"), exist_ok=True)
    path = os.path.join(out, "sweeps", variant["label"] + ".yaml")
    with open(path, "w", encoding="utf-8") as f:
        yaml.safe_dump(sweep, f, sort_keys=False, default_flow_style=None, width=1000)
    folder = os.path.join(out, variant["label"])
    r = subprocess.run([handy, "sweep", path, "--out", folder, "--force", "--no-plots",
                        "--quiet", "--jobs", str(jobs)])
    if r.returncode != 0:
        raise RuntimeError(f"{variant['label']}: handy sweep exited with {r.returncode}",
                           r.returncode)
    with open(os.path.join(folder, "runs.csv"), newline="", encoding="utf-8") as f:
        rows = {int(row["index"]): row for row in csv.DictReader(f)}
    return {c: rows[i] for i, c in enumerate(CONTROLLERS)}


def peak(row, key):
    return float(row[key]) if row["status"] == "finished" else math.inf


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--handy", help="the handy executable")
    parser.add_argument("--out", default=os.path.join("out", "paper-yaw"))
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args(argv)
    handy = find_handy(args.handy)
    if not handy:
        print("paper_yaw: no handy executable (--handy, $HANDY, build-test/handy, build/handy, "
              "PATH)", file=sys.stderr)
        return 2
    with open(VARIANTS, encoding="utf-8") as f:
        spec = yaml.safe_load(f)
    results = []
    for variant in spec["variants"]:
        try:
            rows = run_variant(handy, spec, variant, args.out, args.jobs)
        except RuntimeError as e:
            print(f"paper_yaw: {e.args[0]}", file=sys.stderr)
            return e.args[1]
        psi = {c: peak(rows[c], "max_abs_e_psi_deg") for c in CONTROLLERS}
        results.append({
            "label": variant["label"], "what": variant["what"], "psi_deg": psi,
            "roll_deg": {c: peak(rows[c], "max_abs_phi_deg") for c in CONTROLLERS},
            "pitch_deg": {c: peak(rows[c], "max_abs_theta_deg") for c in CONTROLLERS},
            "thrust_N": {c: peak(rows[c], "max_thruster_force_N") for c in CONTROLLERS},
            "status": {c: rows[c]["status"] for c in CONTROLLERS},
            "distance": distance(psi)})
        print(f"paper_yaw: {variant['label']}: d = {results[-1]['distance']:.3f}",
              file=sys.stderr)
    closest = min(results, key=lambda r: (r["distance"], choices(r["label"])))

    def f(x, d=1):
        return "fail" if not math.isfinite(x) else f"{x:.{d}f}"

    md = ["| # | variant | H_r yaw [deg] | H_p yaw [deg] | LOS yaw | SMC yaw | H_r below LOS, SMC "
          "| d | H_p roll / pitch [deg] | H_r roll / pitch [deg] | peak thrust H_p / H_r [N] |",
          "|---:|---|---:|---:|---:|---:|---|---:|---|---|---|",
          "| | paper (section 5) | up to 25 | about 12.5 | above H_r | above H_r | yes, yes | 0 | "
          "\"mechanically stable\" | \"mechanically stable\" | |"]
    for i, r in enumerate(results):
        p = r["psi_deg"]
        below = ", ".join("yes" if p["H_r"] < p[c] else "no" for c in ("LOS", "SMC"))
        mark = " **(closest)**" if r is closest else ""
        md.append(
            f"| {i} | {r['label']}{mark} | {f(p['H_r'], 2)} | {f(p['H_p'], 2)} | "
            f"{f(p['LOS'], 2)} | {f(p['SMC'], 2)} | {below} | "
            f"{'inf' if not math.isfinite(r['distance']) else format(r['distance'], '.3f')} | "
            f"{f(r['roll_deg']['H_p'])} / {f(r['pitch_deg']['H_p'])} | "
            f"{f(r['roll_deg']['H_r'])} / {f(r['pitch_deg']['H_r'])} | "
            f"{f(r['thrust_N']['H_p'], 2)} / {f(r['thrust_N']['H_r'], 2)} |")
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "paper-yaw.md"), "w", encoding="utf-8") as fh:
        fh.write("\n".join(md) + "\n")
    with open(os.path.join(args.out, "paper-yaw.json"), "w", encoding="utf-8") as fh:
        json.dump({"closest": closest["label"], "variants": results}, fh, indent=2,
                  default=str)
    print("\n".join(md))
    print(f"closest: {closest['label']} (d = {closest['distance']:.3f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
