"""handy from Python, for analysis: the Handy matrix H of Degorre, Fossen, Chocron, Delaleau,
"A Model-Based Kinematic Guidance Method for Control of Underactuated AUVs", the vehicle model,
the controller and the plant step by step, and scenario runs as `handy run` does them
(docs/python.md).

    import handy
    result = handy.run_scenario("scenarios/paper-hp.yaml", ["trajectory.speed=0.3"])
    result.metrics["max_abs_e_y_m"], result.timeseries["e_y"]

Arrays are numpy float64 copies; DOF masks and 6-vectors are ordered surge, sway, heave, roll,
pitch, yaw (DOF_NAMES). Bad input files raise ValueError with the message the CLI prints.
The compiled part is handy._handy, built into <build>/python/handy/ (PYTHONPATH=<build>/python).
"""

from ._handy import (
    DOF_NAMES,
    HandyController,
    PathTrajectory,
    Reference,
    RunResult,
    Scenario,
    VehicleModel,
    body_pose_from_tracking_point,
    check_design_rules,
    controlled_at_E,
    dof_list_string,
    exact_handy_matrix,
    handy_matrix,
    handy_matrix_algorithm1,
    kinematic_matrix,
    kinematic_matrix_inverse,
    load_scenario,
    parse_dof_list,
    plant_rk4_step,
    rotation_body_to_ned,
    run,
    run_scenario,
    seabed_scan,
    skew,
    ssa,
    straight_line,
    tracking_point_pose,
    tracking_transform,
    tracking_transform_inverse,
)

__all__ = [
    "DOF_NAMES",
    "HandyController",
    "PathTrajectory",
    "Reference",
    "RunResult",
    "Scenario",
    "VehicleModel",
    "body_pose_from_tracking_point",
    "check_design_rules",
    "controlled_at_E",
    "dof_list_string",
    "exact_handy_matrix",
    "handy_matrix",
    "handy_matrix_algorithm1",
    "kinematic_matrix",
    "kinematic_matrix_inverse",
    "load_scenario",
    "parse_dof_list",
    "plant_rk4_step",
    "rotation_body_to_ned",
    "run",
    "run_scenario",
    "seabed_scan",
    "skew",
    "ssa",
    "straight_line",
    "tracking_point_pose",
    "tracking_transform",
    "tracking_transform_inverse",
]
