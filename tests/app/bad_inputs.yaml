# The regression corpus of bad inputs, run by tests/app/bad_inputs_test.cc (ctest
# bad_inputs_test). Each case runs `handy ARGS` in a fresh folder laid out like the repository:
# the case's files under cases/, and scenarios/, vehicles/, studies/ linking to the
# repository's, so that a file made from a shipped one keeps its relative paths. A case passes
# when handy exits with `exit` (2: bad input; 1: I/O; 3: the run failed numerically), its
# stderr starts with "handy: error: " and holds every `message` text (chosen to name the file
# or option and the key, not the wording around them), and nothing was written: the folder and
# the linked repository folders are the same afterwards.
#
#   - name: unique_snake_case            # the GoogleTest name: Corpus/BadInputs.ExitCode.../NAME
#     args: [run, cases/s.yaml]          # the command line after `handy`
#     files:                             # optional, each written under cases/
#       s.yaml: |                        #   a literal text,
#         name: x
#       t.yaml:                          #   or a repository file with edits
#         from: scenarios/paper-hp.yaml
#         replace: [["speed: 0.25", "speed: -1"]]   # each OLD must occur; first occurrence
#         append: "wind: 3\n"
#       u.yaml: {latin1: "name: caf\xe9\n"}          #   or bytes (each character one byte)
#     exit: 2
#     message: "cases/t.yaml: trajectory.speed"       # or a list of texts
cases:
  - name: set_trajectory_speed_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.speed=-1"]
    exit: 2
    message: "--set trajectory.speed"
  - name: set_trajectory_speed_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.speed=0"]
    exit: 2
    message: "--set trajectory.speed"
  - name: set_trajectory_speed_nan
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.speed=.nan"]
    exit: 2
    message: "--set trajectory.speed"
  - name: set_trajectory_speed_inf
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.speed=.inf"]
    exit: 2
    message: "--set trajectory.speed"
  - name: set_trajectory_speed_fast
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.speed=fast"]
    exit: 2
    message: "--set trajectory.speed"
  - name: set_trajectory_speed_1__2
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.speed=[1, 2]"]
    exit: 2
    message: "--set trajectory.speed"
  - name: set_trajectory_rails_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.rails=0"]
    exit: 2
    message: "--set trajectory.rails"
  - name: set_trajectory_rails_1_5
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.rails=1.5"]
    exit: 2
    message: "--set trajectory.rails"
  - name: set_trajectory_rails_three
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.rails=three"]
    exit: 2
    message: "--set trajectory.rails"
  - name: set_trajectory_rail_length_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.rail_length=0"]
    exit: 2
    message: "--set trajectory.rail_length"
  - name: set_trajectory_rail_length_3
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.rail_length=-3"]
    exit: 2
    message: "--set trajectory.rail_length"
  - name: set_trajectory_turn_radius_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.turn_radius=0"]
    exit: 2
    message: "--set trajectory.turn_radius"
  - name: set_trajectory_first_turn_left
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.first_turn=left"]
    exit: 2
    message: "--set trajectory.first_turn"
  - name: set_trajectory_kind_circle
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.kind=circle"]
    exit: 2
    message: "--set trajectory.kind"
  - name: set_trajectory_depth_nan
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.depth=.nan"]
    exit: 2
    message: "--set trajectory.depth"
  - name: set_trajectory_start_0
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.start=[0]"]
    exit: 2
    message: "--set trajectory.start"
  - name: set_trajectory_start_a__b
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.start=[a, b]"]
    exit: 2
    message: "--set trajectory.start[0]"
  - name: set_trajectory_heading_deg_inf
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.heading_deg=.inf"]
    exit: 2
    message: "--set trajectory.heading_deg"
  - name: set_trajectory_ramp_time_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.ramp_time=-1"]
    exit: 2
    message: "--set trajectory.ramp_time"
  - name: set_trajectory_length_5
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.length=5"]
    exit: 2
    message: ["--set trajectory.length", "unknown key"]
  - name: set_simulation_dt_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.dt=0"]
    exit: 2
    message: "--set simulation.dt"
  - name: set_simulation_dt_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.dt=-0.01"]
    exit: 2
    message: "--set simulation.dt"
  - name: set_simulation_dt_nan
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.dt=.nan"]
    exit: 2
    message: "--set simulation.dt"
  - name: set_simulation_dt_abc
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.dt=abc"]
    exit: 2
    message: "--set simulation.dt"
  - name: set_simulation_dt_inf
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.dt=.inf"]
    exit: 2
    message: "--set simulation.dt"
  - name: set_simulation_duration_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.duration=0"]
    exit: 2
    message: "--set simulation.duration"
  - name: set_simulation_duration_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.duration=-1"]
    exit: 2
    message: "--set simulation.duration"
  - name: set_simulation_duration_inf
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.duration=.inf"]
    exit: 2
    message: "--set simulation.duration"
  - name: set_simulation_duration_never
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.duration=never"]
    exit: 2
    message: "--set simulation.duration"
  - name: set_simulation_metrics_from_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.metrics_from=-1"]
    exit: 2
    message: "--set simulation.metrics_from"
  - name: set_simulation_metrics_from_nan
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.metrics_from=.nan"]
    exit: 2
    message: "--set simulation.metrics_from"
  - name: set_simulation_steps_10
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.steps=10"]
    exit: 2
    message: ["--set simulation.steps", "unknown key"]
  - name: set_environment_current_speed_0_1
    args: ["run", "scenarios/paper-hp.yaml", "--set", "environment.current.speed=-0.1"]
    exit: 2
    message: "--set environment.current.speed"
  - name: set_environment_current_speed_nan
    args: ["run", "scenarios/paper-hp.yaml", "--set", "environment.current.speed=.nan"]
    exit: 2
    message: "--set environment.current.speed"
  - name: set_environment_current_direction_deg_nan
    args: ["run", "scenarios/paper-hp.yaml", "--set", "environment.current.direction_deg=.nan"]
    exit: 2
    message: "--set environment.current.direction_deg"
  - name: set_environment_wind_1
    args: ["run", "scenarios/paper-hp.yaml", "--set", "environment.wind=1"]
    exit: 2
    message: ["--set environment.wind", "unknown key"]
  - name: set_environment_current_3
    args: ["run", "scenarios/paper-hp.yaml", "--set", "environment.current=3"]
    exit: 2
    message: "--set environment.current"
  - name: set_initial_E_offset_0__0
    args: ["run", "scenarios/paper-hp.yaml", "--set", "initial.E_offset=[0, 0]"]
    exit: 2
    message: "--set initial.E_offset"
  - name: set_initial_E_offset_0__0___nan
    args: ["run", "scenarios/paper-hp.yaml", "--set", "initial.E_offset=[0, 0, .nan]"]
    exit: 2
    message: "--set initial.E_offset[2]"
  - name: set_initial_attitude_deg_0__95__0
    args: ["run", "scenarios/paper-hp.yaml", "--set", "initial.attitude_deg=[0, 95, 0]"]
    exit: 2
    message: "--set initial.attitude_deg"
  - name: set_initial_attitude_deg_0__0
    args: ["run", "scenarios/paper-hp.yaml", "--set", "initial.attitude_deg=[0, 0]"]
    exit: 2
    message: "--set initial.attitude_deg"
  - name: set_initial_nu_1__2__3
    args: ["run", "scenarios/paper-hp.yaml", "--set", "initial.nu=[1, 2, 3]"]
    exit: 2
    message: "--set initial.nu"
  - name: set_initial_nu_fast
    args: ["run", "scenarios/paper-hp.yaml", "--set", "initial.nu=fast"]
    exit: 2
    message: "--set initial.nu"
  - name: set_initial_velocity_1
    args: ["run", "scenarios/paper-hp.yaml", "--set", "initial.velocity=1"]
    exit: 2
    message: ["--set initial.velocity", "unknown key"]
  - name: set_controller_kind_pid
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.kind=pid"]
    exit: 2
    message: "--set controller.kind"
  - name: set_controller_solution_sideways
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.solution=sideways"]
    exit: 2
    message: "--set controller.solution"
  - name: set_controller_task_surge__fly
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.task=[surge, fly]"]
    exit: 2
    message: "--set controller.task"
  - name: set_controller_task_empty
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.task=[]"]
    exit: 2
    message: "--set controller.task"
  - name: set_controller_tracking_point_0_2__0
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.tracking_point=[0.2, 0]"]
    exit: 2
    message: "--set controller.tracking_point"
  - name: set_controller_tracking_point_0_2__0___inf
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.tracking_point=[0.2, 0, .inf]"]
    exit: 2
    message: "--set controller.tracking_point[2]"
  - name: set_controller_K_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.K=0"]
    exit: 2
    message: "--set controller.K"
  - name: set_controller_K_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.K=-1"]
    exit: 2
    message: "--set controller.K"
  - name: set_controller_K_1__2
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.K=[1, 2]"]
    exit: 2
    message: "--set controller.K"
  - name: set_controller_Kp_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.Kp=0"]
    exit: 2
    message: "--set controller.Kp"
  - name: set_controller_Ki_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.Ki=-1"]
    exit: 2
    message: "--set controller.Ki"
  - name: set_controller_inner_loop_unknown
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.inner_loop=pid"]
    exit: 2
    message: "--set controller.inner_loop"
  - name: set_controller_sliding_mode_boundary_layer_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.inner_loop=sliding_mode", "--set", "controller.sliding_mode.boundary_layer=0"]
    exit: 2
    message: "--set controller.sliding_mode.boundary_layer"
  - name: set_controller_sliding_mode_gain_negative
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.sliding_mode.gain=[1, 1, 1, -1, 1, 1]"]
    exit: 2
    message: "--set controller.sliding_mode.gain"
  - name: set_controller_sliding_mode_layer_too_thin_for_dt
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.inner_loop=sliding_mode", "--set", "controller.sliding_mode.boundary_layer=0.001"]
    exit: 2
    message: "controller.sliding_mode.gain[3]"
  - name: set_controller_super_twisting_alpha_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.super_twisting.alpha=0"]
    exit: 2
    message: "--set controller.super_twisting.alpha"
  - name: set_controller_super_twisting_epsilon_nan
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.super_twisting.epsilon=.nan"]
    exit: 2
    message: "--set controller.super_twisting.epsilon"
  - name: set_controller_super_twisting_alpha_below_min
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.super_twisting={alpha: 0.1, alpha_min: 0.2}"]
    exit: 2
    message: "--set controller.super_twisting.alpha"
  - name: file_controller_sliding_mode_boundary_layer_zero
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace: [["  exact_H: false", "  inner_loop: sliding_mode\n  sliding_mode: {boundary_layer: 0}"]]
    exit: 2
    message: "cases/s.yaml: controller.sliding_mode.boundary_layer"
  - name: set_controller_bounded_angle_negative
    args: ["run", "scenarios/parallel-hp-0.5-bounded.yaml", "--set", "controller.bounded.angle_deg=-5"]
    exit: 2
    message: "--set controller.bounded.angle_deg"
  - name: set_controller_bounded_barrier_rate_zero
    args: ["run", "scenarios/parallel-hp-0.5-bounded.yaml", "--set", "controller.bounded.barrier_rate=0"]
    exit: 2
    message: "--set controller.bounded.barrier_rate"
  - name: set_controller_bounded_without_compensation
    args: ["run", "scenarios/parallel-hp-0.5-bounded.yaml", "--set", "controller.solution=none"]
    exit: 2
    message: "controller.bounded"
  - name: set_controller_blend_weight_above_one
    args: ["run", "scenarios/paper-blend-0.5.yaml", "--set", "controller.blend.weight=1.5"]
    exit: 2
    message: "--set controller.blend.weight"
  - name: set_controller_blend_second_translation
    args: ["run", "scenarios/paper-blend-0.5.yaml", "--set", "controller.blend.second=sway"]
    exit: 2
    message: "--set controller.blend.second"
  - name: set_controller_blend_second_same
    args: ["run", "scenarios/paper-blend-0.5.yaml", "--set", "controller.blend.second=roll"]
    exit: 2
    message: "controller.blend.second"
  - name: set_controller_blend_policy_unknown
    args: ["run", "scenarios/paper-blend-0.5.yaml", "--set", "controller.blend.policy=random"]
    exit: 2
    message: "--set controller.blend.policy"
  - name: set_controller_blend_weight_rate_zero
    args: ["run", "scenarios/paper-blend-balance.yaml", "--set", "controller.blend.weight_rate=0"]
    exit: 2
    message: "--set controller.blend.weight_rate"
  - name: set_controller_exact_H_maybe
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.exact_H=maybe"]
    exit: 2
    message: "--set controller.exact_H"
  - name: set_controller_gain_1
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.gain=1"]
    exit: 2
    message: ["--set controller.gain", "unknown key"]
  - name: set_vehicle_mass_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.mass=0"]
    exit: 2
    message: "--set vehicle.mass"
  - name: set_vehicle_mass_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.mass=-1"]
    exit: 2
    message: "--set vehicle.mass"
  - name: set_vehicle_mass_nan
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.mass=.nan"]
    exit: 2
    message: "--set vehicle.mass"
  - name: set_vehicle_mass_heavy
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.mass=heavy"]
    exit: 2
    message: "--set vehicle.mass"
  - name: set_vehicle_thrusters_0_direction_0__0__0
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters[0].direction=[0, 0, 0]"]
    exit: 2
    message: "--set vehicle.thrusters[0].direction"
  - name: set_vehicle_thrusters_0_max_x
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters[0].max=x"]
    exit: 2
    message: "--set vehicle.thrusters[0].max"
  - name: set_vehicle_thrusters_9_max_1
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters[9].max=1"]
    exit: 2
    message: ["--set vehicle.thrusters[9].max", "out of range"]
  - name: set_vehicle_thrusters_0_position_0__0
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters[0].position=[0, 0]"]
    exit: 2
    message: "--set vehicle.thrusters[0].position"
  - name: set_vehicle_thrusters_0_color_red
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters[0].color=red"]
    exit: 2
    message: ["--set vehicle.thrusters[0].color", "unknown key"]
  - name: set_vehicle_thrusters_empty
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters=[]"]
    exit: 2
    message: "--set vehicle.thrusters"
  - name: set_vehicle_added_mass_1__2
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.added_mass=[1, 2]"]
    exit: 2
    message: "--set vehicle.added_mass"
  - name: set_vehicle_damping_linear_1__0__0__0__0__0
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.damping.linear=[1, 0, 0, 0, 0, 0]"]
    exit: 2
    message: "--set vehicle.damping.linear[0]"
  - name: set_vehicle_damping_quadratic_0__0__0__0__0__5
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.damping.quadratic=[0, 0, 0, 0, 0, 5]"]
    exit: 2
    message: "--set vehicle.damping.quadratic[5]"
  - name: set_vehicle_gravity_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.gravity=0"]
    exit: 2
    message: "--set vehicle.gravity"
  - name: set_vehicle_water_density_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.water_density=-1"]
    exit: 2
    message: "--set vehicle.water_density"
  - name: set_vehicle_weight_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.weight=-1"]
    exit: 2
    message: "--set vehicle.weight"
  - name: set_vehicle_weight_heavy
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.weight=heavy"]
    exit: 2
    message: "--set vehicle.weight"
  - name: set_vehicle_buoyancy_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.buoyancy=-1"]
    exit: 2
    message: "--set vehicle.buoyancy"
  - name: set_vehicle_buoyancy_volume___1
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.buoyancy={volume: -1}"]
    exit: 2
    message: "--set vehicle.buoyancy.volume"
  - name: set_vehicle_munk_moment_sometimes
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.munk_moment=sometimes"]
    exit: 2
    message: "--set vehicle.munk_moment"
  - name: set_vehicle_inertia_shape_sphere
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.inertia.shape=sphere"]
    exit: 2
    message: "--set vehicle.inertia.shape"
  - name: set_vehicle_inertia_radius_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.inertia.radius=0"]
    exit: 2
    message: "--set vehicle.inertia.radius"
  - name: set_vehicle_center_of_gravity_0__0
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.center_of_gravity=[0, 0]"]
    exit: 2
    message: "--set vehicle.center_of_gravity"
  - name: set_vehicle_name_a__b
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.name=[a, b]"]
    exit: 2
    message: "--set vehicle.name"
  - name: set_name_a__b
    args: ["run", "scenarios/paper-hp.yaml", "--set", "name=[a, b]"]
    exit: 2
    message: "--set name"
  - name: set_speed_3
    args: ["run", "scenarios/paper-hp.yaml", "--set", "speed=3"]
    exit: 2
    message: ["--set speed", "unknown key"]
  - name: set_los_lookahead_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller={kind: los, lookahead: 0}"]
    exit: 2
    message: "--set controller.lookahead"
  - name: set_los_integral_unknown
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller={kind: los, integral: pid}"]
    exit: 2
    message: "--set controller.integral"
  - name: set_los_alos_bound_too_large
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller={kind: los, alos_bound: 2}"]
    exit: 2
    message: "--set controller.alos_bound"
  - name: set_los_min_above_max_speed
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller={kind: los, min_speed: 0.5, max_speed: 0.2}"]
    exit: 2
    message: "--set controller.min_speed"
  - name: set_los_solution_key
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller={kind: los, solution: roll}"]
    exit: 2
    message: ["--set controller.solution", "unknown key"]
  - name: set_smc_yaw_pole_negative
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller={kind: smc, yaw_pole: -1}"]
    exit: 2
    message: "--set controller.yaw_pole"
  - name: set_smc_reaching_gain_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller={kind: smc, reaching_gain: {surge: 0}}"]
    exit: 2
    message: "--set controller.reaching_gain.surge"
  - name: set_smc_boundary_layer_unknown
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller={kind: smc, boundary_layer: {sway: 1}}"]
    exit: 2
    message: ["--set controller.boundary_layer.sway", "unknown key"]
  - name: set_open_loop_forces_count
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller={kind: open_loop, forces: [1, 2]}"]
    exit: 2
    message: "--set controller.forces"
  - name: set_open_loop_steps_not_increasing
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller={kind: open_loop, steps: [{t: 1, forces: [0, 0, 0, 0]}, {t: 0.5, forces: [0, 0, 0, 0]}]}"]
    exit: 2
    message: "--set controller.steps[1].t"
  - name: set_open_loop_both
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller={kind: open_loop, forces: [0, 0, 0, 0], steps: [{t: 0, forces: [0, 0, 0, 0]}]}"]
    exit: 2
    message: "--set controller.steps"
  - name: set_handy_point_breaks_rule
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.tracking_point=[0.2, 0, 0]"]
    exit: 2
    message: ["--set controller.tracking_point", "rule 1"]
  - name: set_handy_task_unreachable
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.task=[surge, sway, heave, roll, pitch, yaw]"]
    exit: 2
    message: ["scenarios/paper-hp.yaml: controller.solution", "rule 2"]
  - name: set_without_equals
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.speed"]
    exit: 2
    message: "--set trajectory.speed"
  - name: set_without_key
    args: ["run", "scenarios/paper-hp.yaml", "--set", "=3"]
    exit: 2
    message: "--set =3"
  - name: set_empty_key_part
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory..speed=1"]
    exit: 2
    message: "--set trajectory..speed"
  - name: set_value_not_yaml
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.speed=[1,"]
    exit: 2
    message: "--set trajectory.speed"
  - name: set_into_a_scalar
    args: ["run", "scenarios/paper-hp.yaml", "--set", "name.x=1"]
    exit: 2
    message: ["--set name.x", "is not a map"]
  - name: set_index_into_a_map
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory[0]=1"]
    exit: 2
    message: ["--set trajectory[0]", "is not a list"]
  - name: set_option_twice_missing_value
    args: ["run", "scenarios/paper-hp.yaml", "--set"]
    exit: 2
    message: "--set"
  - name: run_missing_scenario
    args: ["run", "cases/none.yaml"]
    exit: 2
    message: "cases/none.yaml: cannot read the file"
  - name: run_no_scenario
    args: ["run"]
    exit: 2
    message: "scenario is required"
  - name: run_unknown_option
    args: ["run", "scenarios/paper-hp.yaml", "--jobs", "2"]
    exit: 2
    message: "--jobs"
  - name: run_numerical_failure
    args: ["run", "scenarios/paper-noh.yaml", "--quiet"]
    exit: 3
    message: ["run paper-noh failed: t = 106.670 s", "pitch", "nothing was written"]
  - name: run_output_is_a_file
    args: ["run", "scenarios/paper-hp.yaml", "--out", "cases/file.txt", "--set", "simulation.duration=0.1"]
    files:
      file.txt: |
        x
    exit: 2
    message: ["cases/file.txt", "not a folder"]
  - name: run_output_not_empty
    args: ["run", "scenarios/paper-hp.yaml", "--out", "cases", "--set", "simulation.duration=0.1"]
    files:
      keep.txt: |
        x
    exit: 2
    message: ["cases: the output folder is not empty", "--force"]
  - name: scenario_empty_file
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml: ""
    exit: 2
    message: "cases/s.yaml: expected a map of keys"
  - name: scenario_a_list
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml: |
        - a
        - b
    exit: 2
    message: "cases/s.yaml: expected a map of keys"
  - name: scenario_a_scalar
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml: |
        hello
    exit: 2
    message: "cases/s.yaml: expected a map of keys"
  - name: scenario_syntax_error
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml: |
        name: x
        controller: {kind: handy
    exit: 2
    message: "cases/s.yaml: line 3, column 1"
  - name: scenario_tab_indent
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml: "name: x\ncontroller:\n\tkind: handy\n"
    exit: 2
    message: "cases/s.yaml: line 3, column 6"
  - name: scenario_duplicate_key
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        append: "name: again\n"
    exit: 2
    message: ["cases/s.yaml: name", "duplicate key"]
  - name: scenario_missing_name
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["name: paper-hp\n", ""]
    exit: 2
    message: ["cases/s.yaml: name", "missing required key"]
  - name: scenario_missing_vehicle
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["vehicle: ../vehicles/rsm.yaml\n", ""]
    exit: 2
    message: ["cases/s.yaml: vehicle", "missing required key"]
  - name: scenario_missing_controller
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml: |
        name: x
        vehicle: ../vehicles/rsm.yaml
    exit: 2
    message: ["cases/s.yaml: controller", "missing required key"]
  - name: scenario_vehicle_missing_file
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["../vehicles/rsm.yaml", "../vehicles/none.yaml"]
    exit: 2
    message: "cases/s.yaml: vehicle"
  - name: scenario_vehicle_a_list
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["vehicle: ../vehicles/rsm.yaml", "vehicle: [1, 2]"]
    exit: 2
    message: "cases/s.yaml: vehicle"
  - name: scenario_unknown_key
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        append: "wind: 3\n"
    exit: 2
    message: ["cases/s.yaml: wind", "unknown key"]
  - name: scenario_unknown_nested_key
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["  depth: 2\n", "  depth: 2\n  width: 3\n"]
    exit: 2
    message: ["cases/s.yaml: trajectory.width", "unknown key"]
  - name: scenario_controller_a_list
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["controller:\n", "controller: [1]\nold:\n"]
    exit: 2
    message: "cases/s.yaml: controller"
  - name: scenario_deep_nesting
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml: |
        name: x
        vehicle: ../vehicles/rsm.yaml
        controller: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
    exit: 2
    message: "cases/s.yaml: controller"
  - name: scenario_alias_bomb
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml: |
        a: &a [x, x, x, x, x, x, x, x]
        b: &b [*a, *a, *a, *a, *a, *a, *a, *a]
        c: &c [*b, *b, *b, *b, *b, *b, *b, *b]
        d: &d [*c, *c, *c, *c, *c, *c, *c, *c]
        name: x
        vehicle: ../vehicles/rsm.yaml
        controller: {solution: roll}
    exit: 2
    message: ["cases/s.yaml: a", "unknown key"]
  - name: scenario_speed_string
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["speed: 0.25", "speed: '0.25'"]
    exit: 2
    message: "cases/s.yaml: trajectory.speed"
  - name: scenario_dt_negative
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["dt: 0.01", "dt: -0.01"]
    exit: 2
    message: "cases/s.yaml: simulation.dt"
  - name: scenario_duration_zero
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["duration: auto ", "duration: 0 "]
    exit: 2
    message: "cases/s.yaml: simulation.duration"
  - name: scenario_pitch_beyond_limit
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["attitude_deg: [0, 0, 0]", "attitude_deg: [0, 90, 0]"]
    exit: 2
    message: "cases/s.yaml: initial.attitude_deg"
  - name: scenario_nu_too_short
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["nu: auto", "nu: [0.25, 0]"]
    exit: 2
    message: "cases/s.yaml: initial.nu"
  - name: scenario_inline_vehicle_bad
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["vehicle: ../vehicles/rsm.yaml", "vehicle: {name: v, mass: 1}"]
    exit: 2
    message: ["cases/s.yaml: vehicle.inertia", "missing required key"]
  - name: scenario_task_string_bad
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["task: [surge, sway, heave, yaw]", "task: surge,sway,jump"]
    exit: 2
    message: "cases/s.yaml: controller.task"
  - name: vehicle_mass_negative
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["mass: 18.7", "mass: -18.7"]
    exit: 2
    message: "cases/v.yaml: mass"
  - name: vehicle_mass_missing
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["mass: 18.7", "weight_kg: 18.7"]
    exit: 2
    message: ["cases/v.yaml: mass", "missing required key"]
  - name: vehicle_missing_inertia
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["inertia:", "inertia_old:"]
    exit: 2
    message: ["cases/v.yaml: inertia", "missing required key"]
  - name: vehicle_inertia_two_forms
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["  radius: 0.1 ", "  radius: 0.1\n  matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]"]
    exit: 2
    message: "cases/v.yaml: inertia"
  - name: vehicle_inertia_matrix_not_symmetric
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["  shape: cylinder", "  matrix: [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]"]
          - ["  length: 0.6", "  # length: 0.6"]
          - ["  radius: 0.1", "  # radius: 0.1"]
    exit: 2
    message: "cases/v.yaml: inertia"
  - name: vehicle_inertia_matrix_not_positive
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["  shape: cylinder", "  matrix: [[1, 0, 0], [0, -1, 0], [0, 0, 1]]"]
          - ["  length: 0.6", "  # length: 0.6"]
          - ["  radius: 0.1", "  # radius: 0.1"]
    exit: 2
    message: "cases/v.yaml: inertia.matrix[1][1]"
  - name: vehicle_inertia_shape_unknown
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["shape: cylinder", "shape: sphere"]
    exit: 2
    message: "cases/v.yaml: inertia.shape"
  - name: vehicle_inertia_length_zero
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["length: 0.6", "length: 0"]
    exit: 2
    message: "cases/v.yaml: inertia.length"
  - name: vehicle_added_mass_short
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["added_mass: [-1.88, -18.8, -18.8, 0, -0.564, -0.564]", "added_mass: [-1.88, -18.8]"]
    exit: 2
    message: "cases/v.yaml: added_mass"
  - name: vehicle_added_mass_not_positive_definite
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["added_mass: [-1.88,", "added_mass: [30,"]
    exit: 2
    message: "cases/v.yaml: added_mass"
  - name: vehicle_damping_positive
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["quadratic: [-20.4,", "quadratic: [20.4,"]
    exit: 2
    message: "cases/v.yaml: damping.quadratic[0]"
  - name: vehicle_damping_unknown_key
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["  linear:", "  cubic: [0, 0, 0, 0, 0, 0]\n  linear:"]
    exit: 2
    message: ["cases/v.yaml: damping.cubic", "unknown key"]
  - name: vehicle_gravity_zero
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["gravity: 9.81", "gravity: 0"]
    exit: 2
    message: "cases/v.yaml: gravity"
  - name: vehicle_weight_word
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["weight: auto", "weight: heavy"]
    exit: 2
    message: "cases/v.yaml: weight"
  - name: vehicle_buoyancy_missing
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["buoyancy: {volume: 0.01884955592153876}", ""]
    exit: 2
    message: ["cases/v.yaml: buoyancy", "missing required key"]
  - name: vehicle_buoyancy_volume_negative
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["volume: 0.01884955592153876", "volume: -0.01"]
    exit: 2
    message: "cases/v.yaml: buoyancy.volume"
  - name: vehicle_thrusters_empty
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["thrusters:  ", "thrusters: []\nold_thrusters: "]
    exit: 2
    message: "cases/v.yaml: thrusters"
  - name: vehicle_thruster_missing_position
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["    position: [-0.3, -0.2, 0]\n", ""]
    exit: 2
    message: ["cases/v.yaml: thrusters[0].position", "missing required key"]
  - name: vehicle_thruster_zero_direction
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["    direction: [1, 0, 0]", "    direction: [0, 0, 0]"]
    exit: 2
    message: "cases/v.yaml: thrusters[0].direction"
  - name: vehicle_thruster_min_above_max
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["  - name: T1                        # stern, port\n", "  - name: T1\n    min: 5\n    max: 1\n"]
    exit: 2
    message: "cases/v.yaml: thrusters[0].min"
  - name: vehicle_thruster_unknown_key
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["  - name: T1                        # stern, port\n", "  - name: T1\n    rpm: 100\n"]
    exit: 2
    message: ["cases/v.yaml: thrusters[0].rpm", "unknown key"]
  - name: vehicle_thruster_not_a_map
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        append: "  - T5\n"
    exit: 2
    message: "cases/v.yaml: thrusters[4]"
  - name: vehicle_17_thrusters
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        append: "  - {name: X0, position: [0, 0, 0], direction: [1, 0, 0]}\n  - {name: X1, position: [0, 0, 0], direction: [1, 0, 0]}\n  - {name: X2, position: [0, 0, 0], direction: [1, 0, 0]}\n  - {name: X3, position: [0, 0, 0], direction: [1, 0, 0]}\n  - {name: X4, position: [0, 0, 0], direction: [1, 0, 0]}\n  - {name: X5, position: [0, 0, 0], direction: [1, 0, 0]}\n  - {name: X6, position: [0, 0, 0], direction: [1, 0, 0]}\n  - {name: X7, position: [0, 0, 0], direction: [1, 0, 0]}\n  - {name: X8, position: [0, 0, 0], direction: [1, 0, 0]}\n  - {name: X9, position: [0, 0, 0], direction: [1, 0, 0]}\n  - {name: X10, position: [0, 0, 0], direction: [1, 0, 0]}\n  - {name: X11, position: [0, 0, 0], direction: [1, 0, 0]}\n  - {name: X12, position: [0, 0, 0], direction: [1, 0, 0]}\n"
    exit: 2
    message: "cases/v.yaml: thrusters"
  - name: vehicle_unknown_key
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        append: "color: yellow\n"
    exit: 2
    message: ["cases/v.yaml: color", "unknown key"]
  - name: vehicle_duplicate_key
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        append: "mass: 3\n"
    exit: 2
    message: ["cases/v.yaml: mass", "duplicate key"]
  - name: vehicle_syntax_error
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml: |
        name: x
        mass: [1,
    exit: 2
    message: "cases/v.yaml: line 3, column 1"
  - name: vehicle_a_list
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml: |
        - 1
    exit: 2
    message: "cases/v.yaml: expected a map of keys"
  - name: vehicle_center_of_gravity_nan
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["center_of_gravity: [0, 0, 0.0125]", "center_of_gravity: [0, .nan, 0.0125]"]
    exit: 2
    message: "cases/v.yaml: center_of_gravity[1]"
  - name: vehicle_munk_not_bool
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["munk_moment: true", "munk_moment: sometimes"]
    exit: 2
    message: "cases/v.yaml: munk_moment"
  - name: check_missing_vehicle
    args: ["check", "cases/none.yaml"]
    exit: 2
    message: "cases/none.yaml: cannot read the file"
  - name: check_speed_negative
    args: ["check", "vehicles/rsm.yaml", "--speed", "-1"]
    exit: 2
    message: "--speed"
  - name: check_speed_not_a_number
    args: ["check", "vehicles/rsm.yaml", "--speed", "fast"]
    exit: 2
    message: "Could not convert: --speed = fast (see '"
  - name: check_min_lever_negative
    args: ["check", "vehicles/rsm.yaml", "--min-lever", "-1"]
    exit: 2
    message: ["--min-lever", "expected a length [m] >= 0, got '-1'"]
  - name: check_min_lever_nan
    args: ["check", "vehicles/rsm.yaml", "--min-lever", "nan"]
    exit: 2
    message: ["--min-lever", "got 'nan'"]
  - name: solutions_min_lever_negative
    args: ["solutions", "vehicles/rsm.yaml", "--min-lever", "-0.1"]
    exit: 2
    message: ["--min-lever", "got '-0.1'"]
  - name: set_solution_trailing_plus
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.solution=roll+"]
    exit: 2
    message: ["--set controller.solution", "an empty DOF name in 'roll+'"]
  - name: set_solution_twice
    args: ["run", "scenarios/paper-hp.yaml", "--set", "controller.solution=yaw+yaw"]
    exit: 2
    message: ["--set controller.solution", "'yaw' given twice in 'yaw+yaw'"]
  - name: check_task_empty_name
    args: ["check", "vehicles/rsm.yaml", "--task", "surge,,sway,heave,yaw"]
    exit: 2
    message: ["--task", "an empty DOF name in 'surge,,sway,heave,yaw'"]
  - name: check_point_two_numbers
    args: ["check", "vehicles/rsm.yaml", "--point", "1,2"]
    exit: 2
    message: "--point"
  - name: check_point_nan
    args: ["check", "vehicles/rsm.yaml", "--point", "nan,0,0"]
    exit: 2
    message: "--point"
  - name: check_task_unknown
    args: ["check", "vehicles/rsm.yaml", "--task", "surge,fly"]
    exit: 2
    message: "--task"
  - name: check_no_vehicle
    args: ["check"]
    exit: 2
    message: "vehicle is required"
  - name: matrix_vehicle_missing
    args: ["matrix", "--vehicle", "cases/none.yaml", "--compensate", "roll"]
    exit: 2
    message: "cases/none.yaml: cannot read the file"
  - name: matrix_compensate_unknown
    args: ["matrix", "--vehicle", "vehicles/rsm.yaml", "--compensate", "sideways"]
    exit: 2
    message: "--compensate"
  - name: matrix_task_unknown
    args: ["matrix", "--vehicle", "vehicles/rsm.yaml", "--task", "surge,fly", "--compensate", "roll"]
    exit: 2
    message: "--task"
  - name: matrix_point_bad
    args: ["matrix", "--vehicle", "vehicles/rsm.yaml", "--compensate", "roll", "--point", "a,b,c"]
    exit: 2
    message: "--point"
  - name: matrix_vehicle_and_scenario
    args: ["matrix", "--vehicle", "vehicles/rsm.yaml", "--scenario", "scenarios/paper-hp.yaml"]
    exit: 2
    message: "--vehicle"
  - name: matrix_rule_broken
    args: ["matrix", "--vehicle", "vehicles/rsm.yaml", "--compensate", "roll", "--point", "0.2,0,0"]
    exit: 2
    message: "no Handy matrix for this task: rule 1 (s"
  - name: matrix_scenario_bad_set
    args: ["matrix", "--scenario", "scenarios/paper-hp.yaml", "--set", "controller.K=-1"]
    exit: 2
    message: "--set controller.K"
  - name: matrix_nothing
    args: ["matrix"]
    exit: 2
    message: "--vehicle"
  - name: solutions_missing_vehicle
    args: ["solutions", "cases/none.yaml"]
    exit: 2
    message: "cases/none.yaml: cannot read the file"
  - name: solutions_task_unknown
    args: ["solutions", "vehicles/rsm.yaml", "--task", "surge,fly"]
    exit: 2
    message: "--task"
  - name: solutions_point_bad
    args: ["solutions", "vehicles/rsm.yaml", "--point", "0.2,0"]
    exit: 2
    message: "--point"
  - name: solutions_bad_vehicle
    args: ["solutions", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace:
          - ["mass: 18.7", "mass: 0"]
    exit: 2
    message: "cases/v.yaml: mass"
  - name: study_missing_runs
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml: |
        name: s
        base: ../scenarios/paper-hp.yaml
    exit: 2
    message: ["cases/st.yaml: runs", "missing required key"]
  - name: study_runs_empty
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml: |
        name: s
        base: ../scenarios/paper-hp.yaml
        runs: []
    exit: 2
    message: "cases/st.yaml: runs"
  - name: study_duplicate_labels
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["label: H_r", "label: H_p"]
    exit: 2
    message: ["cases/st.yaml: runs[1].label", "duplicate label"]
  - name: study_set_duplicate_key
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["set: {controller.solution: roll}", "set: {controller.solution: roll, controller.solution: yaw}"]
    exit: 2
    message: ["cases/st.yaml: runs[0].set.controller.solution", "duplicate key"]
  - name: study_label_with_slash
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["label: H_r", "label: a/b"]
    exit: 2
    message: "cases/st.yaml: runs[1].label"
  - name: study_label_dotdot
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["label: H_r", "label: '..'"]
    exit: 2
    message: "cases/st.yaml: runs[1].label"
  - name: study_label_missing
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["  - label: H_r\n", "  - note: x\n"]
    exit: 2
    message: ["cases/st.yaml: runs[1].label", "missing required key"]
  - name: study_unknown_key
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        append: "plots: true\n"
    exit: 2
    message: ["cases/st.yaml: plots", "unknown key"]
  - name: study_run_unknown_key
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["    expect: failed", "    expect: failed\n    color: red"]
    exit: 2
    message: ["cases/st.yaml: runs[4].color", "unknown key"]
  - name: study_base_missing
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["../scenarios/paper-hp.yaml", "../scenarios/none.yaml"]
    exit: 2
    message: "cases/st.yaml: base"
  - name: study_expect_unknown
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["expect: failed", "expect: maybe"]
    exit: 2
    message: "cases/st.yaml: runs[4].expect"
  - name: study_set_not_a_map
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["set: {controller.solution: roll}", "set: roll"]
    exit: 2
    message: "cases/st.yaml: runs[0].set"
  - name: study_set_bad_value
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["set: {controller.solution: roll}", "set: {controller.solution: sideways}"]
    exit: 2
    message: ["cases/st.yaml: 1 of 5 runs are invalid; nothin", "runs[0].set ('H_p'): controller.solution", "nothing was run"]
  - name: study_set_bad_key
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["set: {controller.solution: roll}", "set: {controller.colour: roll}"]
    exit: 2
    message: ["cases/st.yaml: 1 of 5 runs are invalid; nothin", "runs[0].set ('H_p'): controller.colour", "nothing was run"]
  - name: study_name_with_slash
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["name: paper", "name: a/b"]
    exit: 2
    message: "cases/st.yaml: name"
  - name: study_name_missing
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["name: paper\n", ""]
    exit: 2
    message: ["cases/st.yaml: name", "missing required key"]
  - name: study_run_scenario_missing
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml:
        from: studies/paper.yaml
        replace:
          - ["  - label: H_r\n", "  - label: H_r\n    scenario: ../scenarios/none.yaml\n"]
    exit: 2
    message: "cases/st.yaml: runs[1].scenario"
  - name: study_no_base_no_scenario
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml: |
        name: s
        runs:
          - label: a
    exit: 2
    message: "cases/st.yaml: runs[0].scenario"
  - name: study_syntax_error
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml: |
        name: s
        runs: [
    exit: 2
    message: "cases/st.yaml: line 3, column 1"
  - name: compare_jobs_zero
    args: ["compare", "studies/paper.yaml", "--jobs", "0", "--no-plots", "--quiet"]
    exit: 2
    message: "--jobs"
  - name: compare_bad_set
    args: ["compare", "studies/paper.yaml", "--set", "trajectory.speed=-1", "--no-plots", "--quiet"]
    exit: 2
    message: ["studies/paper.yaml: 5 of 5 runs are invalid; nothin", "--set trajectory.speed: expected a number > 0 [m/s", "nothing was run"]
  - name: compare_missing_study
    args: ["compare", "cases/none.yaml"]
    exit: 2
    message: "cases/none.yaml: cannot read the file"
  - name: compare_output_is_a_file
    args: ["compare", "studies/paper.yaml", "--out", "cases/f.txt", "--no-plots", "--quiet"]
    files:
      f.txt: |
        x
    exit: 2
    message: ["cases/f.txt: the output path exists and is n", "not a folder"]
  - name: sweep_neither_grid_nor_mc
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml: |
        name: s
        base: ../scenarios/paper-hr.yaml
    exit: 2
    message: "cases/sw.yaml: grid"
  - name: sweep_grid_empty_list
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["trajectory.speed: [0.15, 0.25, 0.35]", "trajectory.speed: []"]
    exit: 2
    message: "cases/sw.yaml: grid.trajectory.speed"
  - name: sweep_grid_duplicate_value
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["[0.15, 0.25, 0.35]", "[0.15, 0.25, 0.15]"]
    exit: 2
    message: "cases/sw.yaml: grid.trajectory.speed[2]"
  - name: sweep_set_duplicate_key
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["set:\n", "set:\n  simulation.metrics_from: 5\n"]
    exit: 2
    message: ["cases/sw.yaml: set.simulation.metrics_from", "duplicate key"]
  - name: sweep_grid_value_document_marker
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["[0.15, 0.25, 0.35]", "[0.15, 0.25, ... 0.35]"]
    exit: 2
    message: ["cases/sw.yaml: grid.trajectory.speed", "the string '... 0.35'"]
  - name: sweep_set_value_lone_carriage_return
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["simulation.duration: 40", "simulation.duration: 40   \r\r"]
    exit: 2
    message: ["cases/sw.yaml: set.simulation.duration", "control character at byte 5"]
  - name: scenario_value_escape_character
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace:
          - ["speed: 0.25", "speed: \"0.25\\e[31m\""]
    exit: 2
    message: ["cases/s.yaml: trajectory.speed", "control character at byte 4"]
  - name: sweep_grid_value_nul_byte
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml: {latin1: "name: g\nbase: ../scenarios/paper-hp.yaml\ngrid:\n  controller.solution: [roll, yaw]\n  trajectory.speed: [0.2, e\x00_]\n"}
    exit: 2
    message: ["cases/sw.yaml: grid.trajectory.speed[1]", "not UTF-8 at byte 1"]
  - name: sweep_grid_value_control_char_in_a_list_key
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml: {latin1: "name: g\nbase: ../scenarios/paper-hp.yaml\ngrid:\n  controller.K: [[{\"2.\x1d\": 8}]: 1]\n"}
    exit: 2
    message: ["cases/sw.yaml: grid.controller.K[0].?[0]", "control character at byte 2"]
  - name: sweep_grid_value_latin1_in_a_map_key
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml: {latin1: "name: g\nbase: ../scenarios/paper-hp.yaml\ngrid:\n  controller.K: [{[8, \"\xe9\"]: 1}]\n"}
    exit: 2
    message: ["cases/sw.yaml: grid.controller.K[0].?[1]", "not UTF-8 at byte 0"]
  - name: sweep_set_key_too_long
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["simulation.metrics_from: 10", "simulation.xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx: 10"]
    exit: 2
    message: ["cases/sw.yaml: set", "at most 256 bytes", "of 311 bytes"]
  - name: sweep_grid_key_too_long
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["trajectory.speed: [0.15", "trajectory.ssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssss: [0.15"]
    exit: 2
    message: ["cases/sw.yaml: grid", "at most 256 bytes", "of 311 bytes"]
  - name: set_key_too_long
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.ssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssss=1"]
    exit: 2
    message: ["--set", "at most 256 bytes, got 311"]
  - name: sweep_grid_key_bad
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["trajectory.speed: [0.15", "trajectory..speed: [0.15"]
    exit: 2
    message: "cases/sw.yaml: grid.trajectory..speed"
  - name: sweep_grid_value_bad
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["[0.15, 0.25, 0.35]", "[0.15, -0.25, 0.35]"]
    exit: 2
    message: "cases/sw.yaml: grid.trajectory.speed"
  - name: sweep_grid_key_unknown
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["trajectory.speed: [0.15", "trajectory.sped: [0.15"]
    exit: 2
    message: ["cases/sw.yaml: grid.trajectory.sped", "unknown key"]
  - name: sweep_mc_low_above_high
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["speed: [0.0, 0.05]", "speed: [0.05, 0.0]"]
    exit: 2
    message: "cases/sw.yaml: monte_carlo.uniform.environment.current.speed"
  - name: sweep_mc_samples_zero
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["samples: 10 ", "samples: 0 "]
    exit: 2
    message: "cases/sw.yaml: monte_carlo.samples"
  - name: sweep_mc_samples_missing
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["  samples: 10                                 # per speed: 30 runs in all\n", ""]
    exit: 2
    message: ["cases/sw.yaml: monte_carlo.samples", "missing required key"]
  - name: sweep_mc_seed_negative
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["seed: 1 ", "seed: -1 "]
    exit: 2
    message: "cases/sw.yaml: monte_carlo.seed"
  - name: sweep_mc_key_on_grid
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["    environment.current.speed: [0.0, 0.05]", "    trajectory.speed: [0.1, 0.2]"]
    exit: 2
    message: "cases/sw.yaml: monte_carlo.uniform.trajectory.speed"
  - name: sweep_mc_bounds_lengths
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["[[-0.05, -0.05, -0.05], [0.05, 0.05, 0.05]]", "[[-0.05, -0.05], [0.05, 0.05, 0.05]]"]
    exit: 2
    message: "cases/sw.yaml: monte_carlo.uniform.initial.E_offset"
  - name: sweep_mc_bound_nan
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["speed: [0.0, 0.05]", "speed: [.nan, 0.05]"]
    exit: 2
    message: "cases/sw.yaml: monte_carlo.uniform.environment.current.speed"
  - name: sweep_mc_bound_value_bad
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["speed: [0.0, 0.05]", "speed: [-1, 0.05]"]
    exit: 2
    message: "cases/sw.yaml: monte_carlo.uniform.environment.current.speed"
  - name: sweep_mc_uniform_empty
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["    initial.E_offset: [[-0.05, -0.05, -0.05], [0.05, 0.05, 0.05]]   # [m] NED offset of E at t = 0\n    environment.current.speed: [0.0, 0.05]                           # [m/s]\n", "    {}\n"]
    exit: 2
    message: "cases/sw.yaml: monte_carlo.uniform"
  - name: sweep_too_many_runs
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["samples: 10 ", "samples: 400000 "]
    exit: 2
    message: "cases/sw.yaml: monte_carlo.samples"
  - name: sweep_set_semicolon
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["direction_deg: 45", "direction_deg: 'a;b'"]
    exit: 2
    message: "cases/sw.yaml: set.environment.current.direction_deg"
  - name: sweep_base_missing
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["../scenarios/paper-hr.yaml", "../scenarios/none.yaml"]
    exit: 2
    message: "cases/sw.yaml: base"
  - name: sweep_name_bad
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["name: sweep-hr-speed-current", "name: ../x"]
    exit: 2
    message: "cases/sw.yaml: name"
  - name: sweep_unknown_key
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        append: "plots: true\n"
    exit: 2
    message: ["cases/sw.yaml: plots", "unknown key"]
  - name: sweep_set_bad_value
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml:
        from: studies/sweep-hr-speed-current.yaml
        replace:
          - ["simulation.duration: 40 ", "simulation.duration: -40 "]
    exit: 2
    message: "cases/sw.yaml: set.simulation.duration"
  - name: sweep_jobs_zero
    args: ["sweep", "studies/sweep-hr-speed-current.yaml", "--jobs", "0", "--no-plots", "--quiet"]
    exit: 2
    message: "--jobs"
  - name: sweep_bad_cli_set
    args: ["sweep", "studies/sweep-hr-speed-current.yaml", "--set", "simulation.dt=0", "--no-plots", "--quiet"]
    exit: 2
    message: "--set simulation.dt"
  - name: sweep_missing_file
    args: ["sweep", "cases/none.yaml"]
    exit: 2
    message: "cases/none.yaml: cannot read the file"
  - name: cli_no_subcommand
    args: []
    exit: 2
    message: "A subcommand is required"
  - name: run_extra_positional
    args: ["run", "scenarios/paper-hp.yaml", "scenarios/paper-hp.yaml"]
    exit: 2
    message: "The following argument was not expected:"
  # --- the classes fixed with this corpus (each failed before the fix)
  - name: encoding_scenario_name_not_utf8
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml: {latin1: "name: caf\xe9\nvehicle: ../vehicles/rsm.yaml\ncontroller: {solution: roll}\n"}
    message: ["cases/s.yaml: name", "UTF-8"]
  - name: encoding_description_not_utf8
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml: {latin1: "name: x\ndescription: \"\xff\xfe\"\nvehicle: ../vehicles/rsm.yaml\ncontroller: {solution: roll}\n"}
    message: ["cases/s.yaml: description", "UTF-8"]
  - name: encoding_thruster_name_not_utf8
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace: [["  - name: T2 ", "  - name: T\u00e92 "]]
    message: ["cases/v.yaml: thrusters[1].name"]
  - name: encoding_thruster_name_latin1
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml: {latin1: "name: v\nmass: 10\ninertia: {diagonal: [1, 1, 1]}\nadded_mass: [0, 0, 0, 0, 0, 0]\nbuoyancy: 98.1\nthrusters:\n  - {name: \"T\xe9\", position: [0, 0, 0], direction: [1, 0, 0]}\n"}
    message: ["cases/v.yaml: thrusters[0].name", "UTF-8"]
  - name: encoding_sweep_grid_value_not_utf8
    args: ["sweep", "cases/sw.yaml", "--no-plots", "--quiet"]
    files:
      sw.yaml: {latin1: "name: s\nbase: ../scenarios/paper-hp.yaml\ngrid:\n  description: [a, \"\xe9\"]\n"}
    message: ["cases/sw.yaml: grid.description[1]", "UTF-8"]
  - name: encoding_study_note_not_utf8
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml: {latin1: "name: s\nbase: ../scenarios/paper-hp.yaml\nruns:\n  - label: a\n    note: \"\xe9t\xe9\"\n"}
    message: ["cases/st.yaml: runs[0].note", "UTF-8"]
  - name: encoding_set_value_control_char_raw
    args: ["run", "scenarios/paper-hp.yaml", "--set", "description=a\x01b"]
    message: ["--set description", "control character at byte 1"]
  - name: encoding_set_value_control_char_escaped
    args: ["run", "scenarios/paper-hp.yaml", "--set", "description=\"a\\eb\""]
    message: ["--set description", "control character at byte 1"]
  - name: encoding_set_value_control_char_in_a_list_item
    args: ["sweep", "studies/sweep-robustness-lag.yaml", "--no-plots", "--quiet", "--set", "controller.task=[surge, \"\\x02\"]"]
    message: ["--set controller.task[1]", "control character at byte 0"]
  - name: encoding_set_key_control_char
    args: ["compare", "studies/paper.yaml", "--no-plots", "--quiet", "--set", "descr\x01iption=a"]
    message: ["--set 'descr\\x01iption'", "control characters"]
  - name: finite_mass_matrix_overflows
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace: [["mass: 18.7 ", "mass: 1e300 "], ["center_of_gravity: [0, 0, 0.0125]", "center_of_gravity: [0, 0, 1e10]"]]
    message: ["cases/v.yaml: mass", "overflow"]
  - name: finite_mass_matrix_overflows_in_a_run
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.mass=1e300", "--set", "vehicle.center_of_gravity=[0, 0, 1e10]"]
    message: ["vehicle.mass", "overflow"]
  - name: finite_check_speed_overflows
    args: ["check", "vehicles/rsm.yaml", "--speed", "1e200"]
    message: ["--speed", "not finite"]
  - name: finite_path_length_overflows
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.rail_length=1e308", "--set", "trajectory.rails=1000"]
    message: ["trajectory", "overflow"]
  - name: steps_dt_tiny_overflows_the_step_count
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.dt=1e-300"]
    message: ["--set simulation.dt", "steps"]
  - name: steps_dt_tiny_in_a_study
    args: ["compare", "studies/paper.yaml", "--set", "simulation.dt=1e-300", "--no-plots", "--quiet"]
    message: ["--set simulation.dt", "steps", "nothing was run"]
  - name: steps_dt_longer_than_duration
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.duration=0.5", "--set", "simulation.dt=1"]
    message: ["--set simulation.dt", "duration"]
  - name: text_thruster_name_with_comma
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace: [["  - name: T2 ", "  - name: 'T,2' "]]
    message: ["cases/v.yaml: thrusters[1].name", "F_<name>"]
  - name: text_thruster_name_empty
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace: [["  - name: T2 ", "  - name: '' "]]
    message: ["cases/v.yaml: thrusters[1].name"]
  - name: text_thruster_name_with_space
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters[0].name=port stern"]
    message: ["--set vehicle.thrusters[0].name"]
  - name: text_thruster_names_duplicate
    args: ["check", "cases/v.yaml"]
    files:
      v.yaml:
        from: vehicles/rsm.yaml
        replace: [["  - name: T2 ", "  - name: T1 "]]
    message: ["cases/v.yaml: thrusters[1]", "duplicate"]
  - name: text_sweep_cli_set_semicolon
    args: ["sweep", "studies/sweep-hr-speed-current.yaml", "--set", "description=a;b", "--no-plots", "--quiet"]
    message: ["--set description", "';'"]
  - name: minor_vehicle_path_is_a_folder
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace: [["vehicle: ../vehicles/rsm.yaml", "vehicle: ../vehicles"]]
    message: ["cases/s.yaml: vehicle", "not a file"]
  - name: minor_vehicle_path_is_a_folder_with_set
    args: ["run", "cases/s.yaml", "--set", "vehicle.mass=20"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace: [["vehicle: ../vehicles/rsm.yaml", "vehicle: ../vehicles"]]
    message: ["cases/s.yaml: vehicle", "not a file"]
  - name: minor_scenario_is_a_folder
    args: ["run", "scenarios"]
    message: ["scenarios: ", "folder"]
  - name: minor_check_vehicle_is_a_folder
    args: ["check", "vehicles"]
    message: ["vehicles: ", "folder"]
  - name: minor_binary_garbage_not_echoed
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml: {latin1: "\x01\x02\x03garbage\x7f\x10\x11\x12\x13\x14\x15\x16\x17\x18\x19 0123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789"}
    message: ["cases/s.yaml", "bytes)"]
  - name: minor_set_empty_value
    args: ["run", "scenarios/paper-hp.yaml", "--set", "trajectory.speed="]
    message: ["--set trajectory.speed", "value after '='"]
  - name: minor_out_empty
    args: ["run", "scenarios/paper-hp.yaml", "--out", ""]
    message: ["--out", "folder path"]
  - name: minor_out_empty_compare
    args: ["compare", "studies/paper.yaml", "--out", "", "--no-plots"]
    message: ["--out", "folder path"]
  - name: minor_out_empty_sweep
    args: ["sweep", "studies/sweep-hr-speed-current.yaml", "--out", "", "--no-plots"]
    message: ["--out", "folder path"]
  - name: minor_list_index_with_letters
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters[1x].max=5"]
    message: ["--set vehicle.thrusters[1x].max", "digits"]
  - name: minor_list_index_negative
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters[-1].max=5"]
    message: ["--set vehicle.thrusters[-1].max", "digits"]
  - name: minor_unknown_command
    args: ["frobnicate", "scenarios/paper-hp.yaml"]
    message: ["unknown command 'frobnicate'", "run"]
  - name: minor_unknown_option_first
    args: ["--frobnicate"]
    message: ["unknown option '--frobnicate'"]
  # Output paths (docs/configuration.md, "Output folders"): names that would become a path
  # outside out/, folders that --force must never replace, paths that cannot be written. Each
  # run would fail numerically (exit 3) if it started: exit 2 shows the refusal came first.
  - name: output_name_parent_with_force
    args: ["run", "scenarios/paper-hp.yaml", "--set", "name=../cases", "--force", "--set", "controller.K=1e300"]
    files: {keep.txt: "the user's file\n"}
    message: ["--set name", "folder name"]
  - name: output_name_dot_in_file
    args: ["run", "cases/s.yaml", "--force"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        replace: [["name: paper-hp", "name: ."]]
    message: ["cases/s.yaml: name", "folder name"]
  - name: output_name_with_slash
    args: ["run", "scenarios/paper-hp.yaml", "--set", "name=a/b"]
    message: ["--set name", "folder name"]
  - name: output_force_over_a_users_folder
    args: ["run", "scenarios/paper-hp.yaml", "--out", "cases", "--force", "--set", "controller.K=1e300"]
    files: {keep.txt: "the user's file\n"}
    message: ["cases: --force replaces only a folder handy wrote"]
  - name: output_force_over_the_working_folder
    args: ["run", "scenarios/paper-hp.yaml", "--out", ".", "--force", "--set", "controller.K=1e300"]
    message: [".: refusing to write over the working folder"]
  - name: output_force_over_the_parent
    args: ["compare", "studies/paper.yaml", "--out", "..", "--force", "--no-plots"]
    message: ["..: refusing to write over the working folder or a folder above it"]
  - name: output_root
    args: ["sweep", "studies/sweep-hr-speed-current.yaml", "--out", "/", "--force", "--no-plots"]
    message: ["/: refusing to write over /"]
  - name: output_parent_is_a_file
    args: ["run", "scenarios/paper-hp.yaml", "--out", "cases/f.txt/run", "--set", "controller.K=1e300"]
    files: {f.txt: "a file\n"}
    message: ["cases/f.txt/run: cannot create the output folder: cases/f.txt is not a folder"]
  - name: output_in_proc
    args: ["run", "scenarios/paper-hp.yaml", "--out", "/proc/handy-run", "--set", "controller.K=1e300"]
    message: ["/proc/handy-run: cannot create a folder in /proc"]
  # The plant apart from the controller (docs/plant.md): thruster response, noise, control
  # rate, faults, perturbation, plant keys.
  - name: set_thruster_time_constant_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters[0].time_constant=-0.1"]
    exit: 2
    message: ["--set vehicle.thrusters[0].time_constant", ">= 0 [s]"]
  - name: set_thruster_rate_limit_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters[1].rate_limit=0"]
    exit: 2
    message: ["--set vehicle.thrusters[1].rate_limit", "> 0 [N/s]"]
  - name: set_thruster_dead_band_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters[2].dead_band=-1"]
    exit: 2
    message: "--set vehicle.thrusters[2].dead_band"
  - name: set_noise_sigma_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "sensors.noise.eta=[0, 0, -0.1, 0, 0, 0]"]
    exit: 2
    message: ["--set sensors.noise.eta", ">= 0"]
  - name: set_noise_sigma_nan
    args: ["run", "scenarios/paper-hp.yaml", "--set", "sensors.noise.nu=.nan"]
    exit: 2
    message: "--set sensors.noise.nu"
  # A value just outside its range is printed as the text given, not rounded to 0.000000.
  - name: tiny_negative_time_constant_printed_as_given
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle.thrusters[0].time_constant=-1e-9"]
    exit: 2
    message: ["--set vehicle.thrusters[0].time_constant", "got -1e-9"]
  - name: tiny_negative_noise_sigma_printed_as_given
    args: ["run", "scenarios/paper-hp.yaml", "--set", "sensors.noise.eta=[0, 0, -1e-9, 0, 0, 0]"]
    exit: 2
    message: ["--set sensors.noise.eta[2]", "got -1e-9"]
  - name: set_sensors_delay_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "sensors.delay=-1"]
    exit: 2
    message: "--set sensors.delay"
  - name: set_control_every_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.control_every=0"]
    exit: 2
    message: "--set simulation.control_every"
  - name: set_control_every_fraction
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.control_every=2.5"]
    exit: 2
    message: "--set simulation.control_every"
  - name: set_attitude_unknown
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.attitude=quaternions"]
    exit: 2
    message: ["--set simulation.attitude", "euler", "quaternion"]
  - name: set_attitude_number
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.attitude=1"]
    exit: 2
    message: ["--set simulation.attitude", "euler", "quaternion"]
  - name: set_fault_unknown_thruster
    args: ["run", "scenarios/paper-hp.yaml", "--set", "faults=[{thruster: T9, at: 1}]"]
    exit: 2
    message: ["--set faults[0].thruster", "T1, T2, T3, T4", "T9"]
  - name: set_fault_time_neg
    args: ["run", "scenarios/paper-hp.yaml", "--set", "faults=[{thruster: T1, at: -1}]"]
    exit: 2
    message: "--set faults[0].at"
  - name: set_fault_without_time
    args: ["run", "scenarios/paper-hp.yaml", "--set", "faults=[{thruster: T1}]"]
    exit: 2
    message: "faults[0].at"
  - name: set_perturb_mass_indefinite
    args: ["run", "scenarios/paper-hp.yaml", "--set", "plant.perturb.extra_added_mass={Y_rdot: -50}"]
    exit: 2
    message: ["plant.perturb.added_mass", "positive definite"]
  - name: set_perturb_mass_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "plant.perturb.mass=0"]
    exit: 2
    message: "--set plant.perturb.mass"
  - name: set_perturb_unknown_thruster
    args: ["run", "scenarios/paper-hp.yaml", "--set", "plant.perturb.thrusters=[{name: T7, tilt_deg: [0, 0, 5]}]"]
    exit: 2
    message: ["--set plant.perturb.thrusters[0].name", "T7"]
  - name: set_plant_unknown_key
    args: ["run", "scenarios/paper-hp.yaml", "--set", "plant.colour=red"]
    exit: 2
    message: ["--set plant.colour", "unknown key"]
  - name: set_plant_vehicle_missing
    args: ["run", "scenarios/paper-hp.yaml", "--set", "plant.vehicle=../vehicles/none.yaml"]
    exit: 2
    message: ["--set plant.vehicle", "does not exist"]
  - name: plant_vehicle_other_thruster_count
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        append: "plant: {vehicle: ../vehicles/bluerov2.yaml}\n"
    exit: 2
    message: ["cases/s.yaml: plant.vehicle.thrusters", "as many thrusters"]
  - name: sweep_shard_index_not_below_count
    args: ["sweep", "studies/sweep-hr-speed-current.yaml", "--shard", "3/2", "--no-plots"]
    exit: 2
    message: ["--shard: i must be below N", "got '3/2'"]
  - name: sweep_shard_count_zero
    args: ["sweep", "studies/sweep-hr-speed-current.yaml", "--shard", "0/0", "--no-plots"]
    exit: 2
    message: ["--shard: N must be at least 1", "got '0/0'"]
  - name: sweep_shard_not_i_of_n
    args: ["sweep", "studies/sweep-hr-speed-current.yaml", "--shard", "1-2", "--no-plots"]
    exit: 2
    message: "--shard: expected i/N"
  - name: sweep_resume_no_such_folder
    args: ["sweep", "studies/sweep-hr-speed-current.yaml", "--resume", "out/none", "--no-plots"]
    exit: 2
    message: "out/none: --resume: no such folder"
  - name: merge_not_a_sweep_folder
    args: ["merge", "studies", "--no-plots"]
    exit: 2
    message: "studies: not a folder handy wrote"
  # controller.reconfiguration (docs/reconfiguration.md)
  - name: reconfiguration_policy_unknown
    args: ["run", "scenarios/rsm-paper-t4-failure.yaml", "--set", "controller.reconfiguration.policy=always"]
    exit: 2
    message: ["--set controller.reconfiguration.policy", "off", "best"]
  - name: reconfiguration_delay_negative
    args: ["run", "scenarios/rsm-paper-t4-failure.yaml", "--set", "controller.reconfiguration.detection_delay=-0.5"]
    exit: 2
    message: "--set controller.reconfiguration.detection_delay"
  - name: reconfiguration_transition_nan
    args: ["run", "scenarios/rsm-paper-t4-failure.yaml", "--set", "controller.reconfiguration.transition=.nan"]
    exit: 2
    message: "--set controller.reconfiguration.transition"
  - name: reconfiguration_integral_unknown
    args: ["run", "scenarios/rsm-paper-t4-failure.yaml", "--set", "controller.reconfiguration.integral=keep"]
    exit: 2
    message: ["--set controller.reconfiguration.integral", "carry", "reset"]
  - name: reconfiguration_without_faults
    args: ["run", "scenarios/rsm-paper-t4-failure.yaml", "--set", "faults=[]"]
    exit: 2
    message: ["controller.reconfiguration.policy", "faults: is empty"]
  - name: reconfiguration_thruster_twice
    args: ["run", "scenarios/rsm-paper-t4-failure.yaml", "--set", "faults=[{thruster: T4, at: 60}, {thruster: T4, at: 70, force: 1}]"]
    exit: 2
    message: ["faults[1].thruster", "T4 fails twice"]
  - name: reconfiguration_nothing_left
    args: ["run", "scenarios/rsm-paper-t4-failure.yaml", "--set", "faults=[{thruster: T1, at: 10}, {thruster: T2, at: 20}, {thruster: T3, at: 30}]"]
    exit: 2
    message: ["faults[2]", "cannot be controlled"]
  - name: reconfiguration_with_blend
    args: ["run", "scenarios/rsm-paper-t4-failure.yaml", "--set", "controller.blend.policy=constant"]
    exit: 2
    message: ["controller.reconfiguration.policy", "blend"]
  - name: set_output_every_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "output.every=0"]
    exit: 2
    message: "--set output.every"
  - name: set_output_every_fraction
    args: ["run", "scenarios/paper-hp.yaml", "--set", "output.every=1.5"]
    exit: 2
    message: "--set output.every"
  - name: set_output_every_negative
    args: ["run", "scenarios/paper-hp.yaml", "--set", "output.every=-1"]
    exit: 2
    message: "--set output.every"
  - name: set_output_every_word
    args: ["run", "scenarios/paper-hp.yaml", "--set", "output.every=all"]
    exit: 2
    message: "--set output.every"
  - name: set_output_max_samples_zero
    args: ["run", "scenarios/paper-hp.yaml", "--set", "output.max_samples=0"]
    exit: 2
    message: "--set output.max_samples"
  - name: output_unknown_key
    args: ["run", "cases/s.yaml"]
    files:
      s.yaml:
        from: scenarios/paper-hp.yaml
        append: "output:\n  evry: 10\n"
    exit: 2
    message: ["cases/s.yaml: output.evry", "every", "max_samples"]
  # 15,769,912 steps without decimation: 15,769,913 rows over the limit of 10^7, refused at once
  # (the key to raise named, and the every that fits).
  - name: run_over_the_sample_limit
    args: ["run", "scenarios/paper-hp.yaml", "--set", "simulation.dt=0.00001"]
    exit: 2
    message: ["scenarios/paper-hp.yaml: output.max_samples", "15769913 rows to timeseries.csv", "raise output.max_samples", "output.every (every >= 2 fits)"]
  - name: run_over_a_lowered_sample_limit
    args: ["run", "scenarios/paper-hp.yaml", "--set", "output.max_samples=1000"]
    exit: 2
    message: ["--set output.max_samples", "15771 rows", "more than the limit of 1000 rows"]
  - name: compare_over_the_sample_limit
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml: |
        name: s
        base: ../scenarios/paper-hp.yaml
        runs:
          - label: short
            set: {simulation.duration: 1}
          - label: long
            set: {output.max_samples: 100, output.every: 10}
    exit: 2
    message: ["runs[1]", "output.max_samples", "15771 samples in memory"]
  # A vehicle path longer than a file name may be (found by pipeline_fuzzer: the throwing
  # std::filesystem::is_regular_file escaped as a filesystem_error, exit 1).
  - name: vehicle_path_too_long
    args: ["run", "scenarios/paper-hp.yaml", "--set", "vehicle=vvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvv.yaml"]
    exit: 2
    message: ["--set vehicle", "File name too long"]
  - name: study_base_too_long
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml: |
        name: s
        base: vvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvv.yaml
        runs:
          - label: a
    exit: 2
    message: ["cases/st.yaml: base", "no such scenario file"]
  # A path that names a folder (detail::WhyNotAFile, src/io/batch_common.h), where the minor_
  # cases above do not try one: the plant's vehicle, a study's base.
  - name: plant_vehicle_is_a_folder
    args: ["run", "scenarios/paper-hp.yaml", "--set", "plant.vehicle=../vehicles"]
    exit: 2
    message: ["--set plant.vehicle", "vehicles is not a file"]
  - name: study_base_is_a_folder
    args: ["compare", "cases/st.yaml", "--no-plots", "--quiet"]
    files:
      st.yaml: |
        name: s
        base: ../scenarios
        runs:
          - label: a
    exit: 2
    message: ["cases/st.yaml: base", "no such scenario file"]
