"""Tests of scripts/paper_yaw.py's distance (docs/paper-yaw.md section 2): zero on the paper's
figures, the relative differences to 25 deg (H_r) and 12.5 deg (H_p), half a unit per baseline
H_r's yaw error is not below, and infinite when a run failed."""

import importlib.util
import math
import os

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
spec = importlib.util.spec_from_file_location("paper_yaw",
                                              os.path.join(ROOT, "scripts", "paper_yaw.py"))
paper_yaw = importlib.util.module_from_spec(spec)
spec.loader.exec_module(paper_yaw)


def test_distance_of_the_papers_figures_is_zero():
    assert paper_yaw.distance({"H_r": 25.0, "H_p": 12.5, "LOS": 26.0, "SMC": 27.0}) == 0.0


def test_distance_terms():
    # handy's defaults (README "Results"): 0.4 + 0.9644 + 0.5 + 0.5.
    d = paper_yaw.distance({"H_r": 15.0, "H_p": 0.445, "LOS": 13.7, "SMC": 14.4})
    assert math.isclose(d, 10.0 / 25.0 + 12.055 / 12.5 + 1.0)
    # H_r below SMC only: one half unit.
    d = paper_yaw.distance({"H_r": 25.0, "H_p": 12.5, "LOS": 20.0, "SMC": 30.0})
    assert d == 0.5
    # Equal counts as not below.
    assert paper_yaw.distance({"H_r": 25.0, "H_p": 12.5, "LOS": 25.0, "SMC": 30.0}) == 0.5
    # Above the paper costs as much as below.
    assert math.isclose(paper_yaw.distance({"H_r": 30.0, "H_p": 15.0, "LOS": 40, "SMC": 40}),
                        0.2 + 0.2)


def test_a_failed_run_makes_the_variant_infinitely_far():
    assert paper_yaw.distance({"H_r": 25.0, "H_p": math.inf, "LOS": 26.0, "SMC": 27.0}) == math.inf
