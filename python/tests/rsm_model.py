"""RSM's model terms of paper eq. (7) written out here in numpy from Table 1 and
docs/conventions.md section 3 (not computed by the module under test), for the Python tests
to check the module's equations against: M_RB (Fossen 2021 eq. 3.44), M_A, C(nu) nu from the
mass matrix (Fossen 2021 Thm 3.2), the quadratic damping, and g(eta) (Fossen 2021 eq. 4.6)."""

import math

import numpy as np

MASS = 18.7                                                    # [kg] Table 1
R_G = np.array([0.0, 0.0, 0.0125])                             # [m] Table 1
R_B = np.zeros(3)                                              # body origin at the CB
LENGTH, RADIUS = 0.6, 0.1                                      # [m] hull cylinder
ADDED_MASS = np.array([-1.88, -18.8, -18.8, 0.0, -0.564, -0.564])        # X_udot..N_rdot
QUADRATIC_DAMPING = np.array([-20.4, -156.0, -156.0, -0.388, -8.41, -8.41])  # X_uu..N_rr
WEIGHT = MASS * 9.81                                           # [N]
BUOYANCY = 1025.0 * math.pi * RADIUS**2 * LENGTH * 9.81        # [N] 189.54


def skew(a):
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def rsm_mass_matrices():
    """(M_RB, M_A): the solid cylinder's inertia about the CG moved to the origin."""
    m, r, L = MASS, RADIUS, LENGTH
    I_G = np.diag([m * r * r / 2, m * (3 * r * r + L * L) / 12, m * (3 * r * r + L * L) / 12])
    S = skew(R_G)
    M_RB = np.block([[m * np.eye(3), -m * S], [m * S, I_G - m * S @ S]])
    return M_RB, -np.diag(ADDED_MASS)


def coriolis_force(M, nu):
    """C(nu) nu = [w x a; v x a + w x b] with [a; b] = M nu."""
    ab = M @ nu
    v, w, a, b = nu[:3], nu[3:], ab[:3], ab[3:]
    return np.concatenate([np.cross(w, a), np.cross(v, a) + np.cross(w, b)])


def damping_force(nu):
    """D(nu) nu = -diag(X_uu..N_rr) nu |nu| (Table 1 has no linear terms)."""
    return -QUADRATIC_DAMPING * nu * np.abs(nu)


def restoring_force(eta):
    """g(eta) for weight W at r_G and buoyancy B at r_B, ZYX Euler angles."""
    phi, theta = eta[3], eta[4]
    W, B = WEIGHT, BUOYANCY
    (xg, yg, zg), (xb, yb, zb) = R_G, R_B
    st, ct, sp, cp = math.sin(theta), math.cos(theta), math.sin(phi), math.cos(phi)
    return np.array([
        (W - B) * st,
        -(W - B) * ct * sp,
        -(W - B) * ct * cp,
        -(yg * W - yb * B) * ct * cp + (zg * W - zb * B) * ct * sp,
        (zg * W - zb * B) * st + (xg * W - xb * B) * ct * cp,
        -(xg * W - xb * B) * ct * sp - (yg * W - yb * B) * st,
    ])
