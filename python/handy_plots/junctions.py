"""What happens at the rail/turn junctions of a seabed scan: the junction times of a run, the
peak thrust and the peak thrust rate near them, and a figure of the first junction.

With the paper's semicircular turns the reference's yaw rate jumps at a junction and the
controllers answer with a step of thrust; with eased junctions (trajectory.junctions: eased,
docs/configuration.md) the curvature and its rate are continuous and the step goes away.
"""

import numpy as np

import matplotlib.pyplot as plt

from .colors import color_for


def junction_times(run):
    """[s] the times where the reference starts or stops turning: the first samples whose
    reference yaw differs from the previous one's after a constant stretch, and the last ones
    before it is constant again (the yaw reference of a rail is exactly constant)."""
    turning = np.diff(run["psi_d"]) != 0.0
    edges = np.flatnonzero(np.diff(turning.astype(int))) + 1
    return run.t[edges]


def junction_effects(run, window=2.0):
    """Peak thruster force [N] and peak thrust rate [N/s] (largest |F_k(t_{i+1}) - F_k(t_i)| / dt
    over the thrusters) within `window` seconds of a junction, and the peak rate elsewhere
    (after the first second, whose start transient is not a junction's). The last sample's
    force (never applied) is left out, as in metrics.json."""
    t = run.t[:-1]
    forces = np.column_stack([run.thrust(name) for name in run.thrusters])[:-1]
    times = junction_times(run)
    near = np.zeros(t.size, dtype=bool)
    for tj in times:
        near |= np.abs(t - tj) <= window
    force = np.abs(forces).max(axis=1)
    rate = np.abs(np.diff(forces, axis=0)).max(axis=1) / np.diff(t)  # from sample i to i + 1
    rate_near = near[:-1] | near[1:]
    rate_away = ~rate_near & (t[:-1] > t[0] + 1.0)

    def peak(values, mask):
        return float(values[mask].max()) if mask.any() else float("nan")

    return {
        "junctions_s": times,
        "peak_thrust_near_N": peak(force, near),
        "peak_thrust_rate_near_N_s": peak(rate, rate_near),
        "peak_thrust_rate_away_N_s": peak(rate, rate_away),
    }


def junctions_kind(run):
    """'arc' or 'eased': the run's trajectory.junctions (its resolved scenario.yaml)."""
    trajectory = (run.scenario or {}).get("trajectory", {}) or {}
    return str(trajectory.get("junctions", "arc"))


def first_junction(runs, before=3.0, after=5.0, title="At the first rail/turn junction"):
    """The reference's yaw rate (once per kind of junction: semicircles dashed, eased solid)
    and the largest thruster force |F| of each run around its first junction, against the time
    from that junction."""
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    references = set()
    for run in runs:
        times = junction_times(run)
        if times.size == 0:
            continue
        tj = times[0]
        shown = (run.t >= tj - before) & (run.t <= tj + after)
        kind = junctions_kind(run)
        style = "-" if kind == "eased" else "--"
        if kind not in references:
            references.add(kind)
            rate = np.gradient(run["psi_d"], run.t)
            axes[0].plot(run.t[shown] - tj, np.degrees(rate[shown]), style, color="black",
                         label="eased junctions" if kind == "eased" else "semicircles")
        force = np.column_stack([run.thrust(n) for n in run.thrusters])
        axes[1].plot(run.t[shown] - tj, np.abs(force[shown]).max(axis=1), style,
                     color=color_for(run.key), label=run.label)
    axes[0].set_ylabel("reference yaw rate [deg/s]")
    axes[1].set_ylabel("largest |thruster force| [N]")
    axes[1].set_xlabel("time from the junction [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=7, ncol=2)
    fig.suptitle(title)
    return fig
