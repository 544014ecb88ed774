"""The figure of a run that reconfigures after a thruster failure (docs/reconfiguration.md).

Four panels against time: the horizontal error of E (what the reduced task keeps), the depth of
E against the reference, roll and yaw error, and the forces the thrusters exert; each fault
(dashed) and each switch (solid, with what it switched to) marked, from metrics.json's
`reconfigurations`. Other runs (e.g. the same failure without reconfiguration) are drawn over it.
"""

import numpy as np
from matplotlib import pyplot as plt


def switches(run):
    """[(t, fault_at, description)] of the switches metrics.json lists, in time order."""
    out = []
    for e in run.metrics.get("reconfigurations", []) or []:
        to = e.get("to", {})
        solution = to.get("solution", "none")
        how = "no compensation" if solution == "none" else f"{solution} compensating"
        out.append((float(e["t"]), float(e.get("fault_at", e["t"])),
                    f"{'+'.join(e.get('failed', [])[-1:])} lost: {to.get('task', '?')} ({how})"))
    return out


def reconfiguration_figure(runs, title="Reconfiguration after a thruster failure"):
    """The four panels for runs[0] (its switches marked) and the other runs over it."""
    fig, axes = plt.subplots(4, 1, figsize=(9, 9.4), sharex=True, constrained_layout=True)
    styles = ["-", "--", ":", "-."]
    for k, run in enumerate(runs):
        ls = styles[k % len(styles)]
        label = run.legend
        axes[0].plot(run.t, 1e3 * np.hypot(run["e_x"], run["e_y"]), ls, lw=1.1, label=label)
        axes[1].plot(run.t, run["z_E"], ls, lw=1.1, label=f"{label}: z_E")
        axes[2].plot(run.t, np.degrees(run["phi"]), ls, lw=1.1, label=f"{label}: roll")
        axes[2].plot(run.t, np.degrees(run["e_psi"]), ls, lw=1.1, label=f"{label}: yaw error")
        if k == 0:
            for name in run.thrusters:
                axes[3].plot(run.t, run.thrust(name), lw=1.0, label=f"F_{name}")
    axes[1].plot(runs[0].t, runs[0]["z_d"], color="0.4", lw=0.8, ls=":", label="z_d")
    axes[1].invert_yaxis()  # NED: depth down
    for n, (t, fault, text) in enumerate(switches(runs[0])):
        for ax in axes:
            ax.axvline(fault, color="0.3", ls="--", lw=0.8,
                       label="failure" if n == 0 and ax is axes[0] else None)
            ax.axvline(t, color="tab:red", lw=0.9,
                       label=f"switch at {t:g} s: {text}" if ax is axes[0] else None)
    if len(runs) > 1:  # a run without reconfiguration can leave the scale: keep the first's
        peak = np.nanmax(1e3 * np.hypot(runs[0]["e_x"], runs[0]["e_y"]))
        axes[0].set_ylim(0.0, 3.0 * peak)
        forces = np.concatenate([runs[0].thrust(n) for n in runs[0].thrusters])
        pad = 0.15 * max(np.ptp(forces), 1e-9)
        axes[3].set_ylim(forces.min() - pad, forces.max() + pad)
    axes[0].set_ylabel("|(e_x, e_y)| of E [mm]")
    axes[1].set_ylabel("depth [m]")
    axes[2].set_ylabel("[deg]")
    axes[3].set_ylabel("thrust [N]")
    axes[3].set_xlabel("time t [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=7)
    fig.suptitle(title)
    return fig
