#!/usr/bin/env python3
"""Independent cross-check of the ring solver (developer tool, not run by CI).

A third formulation of the Kirchhoff rod of MODEL.md §5-6, written without
reference to the C++ code: global position p, director matrix D (columns
i_x, i_y, i_z), global internal force n and moment m, solved as a BVP by
SciPy's collocation solver solve_bvp. Needs Debian's python3-scipy:

    /usr/bin/python3 scripts/crosscheck_ring.py --theta-deg 45 --aspect 2
    /usr/bin/python3 scripts/crosscheck_ring.py --theta-deg 90 --knee bio --tol 1e-6

(For the b/h = 10 ring beyond about 20 deg, --tol 1e-10 runs out of mesh
nodes; 1e-6 agrees with kneering to about 1e-7. Results: docs/SOLVER.md.)

Prints X_e, Y_e, Z_e (mm), n(L) (N), m(L) (N m) and M_t R/(E I33), in the
columns of `kneering-cli ring`, for comparison.
"""
import argparse
import math

import numpy as np
from scipy.integrate import solve_bvp

MATERIALS = {"steel": (193e9, 0.25), "titanium": (116e9, 0.34),
             "aluminum": (70e9, 0.30), "delrin": (3.1e9, 0.35)}


def saint_venant_j(b, h):
    p, q = max(b, h), min(b, h)
    s = sum(math.tanh(n * math.pi * p / (2 * q)) / n**5 for n in range(1, 200, 2))
    return p * q**3 / 3 * (1 - 192 / math.pi**5 * (q / p) * s)


def model3(theta, a):
    s_slide = a * (0.113 * theta**4 - 0.358 * theta**3 + 0.098 * theta**2 + 0.876 * theta)
    h = a * (-0.107 * theta**3 + 0.493 * theta**2 + 0.146 * theta)
    return h, s_slide


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--theta-deg", type=float, default=45)
    ap.add_argument("--material", default="steel")
    ap.add_argument("--aspect", type=float, default=10)
    ap.add_argument("--h-mm", type=float, default=0.635)
    ap.add_argument("--radius-mm", type=float, default=76.2)
    ap.add_argument("--knee", choices=["pin", "bio"], default="pin")
    ap.add_argument("--offsets", choices=["paper", "kinematic", "none"], default="paper")
    ap.add_argument("--torsion", choices=["saint-venant", "polar"], default="saint-venant")
    ap.add_argument("--tol", type=float, default=1e-10)
    args = ap.parse_args()

    E, nu = MATERIALS[args.material]
    G = E / (2 * (1 + nu))
    R = args.radius_mm * 1e-3
    h = args.h_mm * 1e-3
    b = args.aspect * h
    A, I22, I33 = b * h, b * h**3 / 12, h * b**3 / 12
    J = saint_venant_j(b, h) if args.torsion == "saint-venant" else I22 + I33
    EA, C = E * A, np.array([G * J, E * I22, E * I33])
    k = np.array([0.0, 0.0, 1.0 / R])
    L = math.pi * R
    th = math.radians(args.theta_deg)

    if args.knee == "pin" or args.offsets == "none":
        Ye = Ze = 0.0
    else:
        hh, ss = model3(th, 0.0253)
        if args.offsets == "paper":   # (9)
            Ye, Ze = hh * math.cos(th) - ss * math.sin(th), hh * math.sin(th)
        else:                         # h e_r + s_slide e_theta, e_r = (cos, sin) in (Y, Z)
            Ye = hh * math.cos(th) - ss * math.sin(th)
            Ze = hh * math.sin(th) + ss * math.cos(th)

    # Scaled variables: lengths by R, forces by E I33/R^2, moments by E I33/R.
    Fs, Ms = E * I33 / R**2, E * I33 / R
    Cn, EAn, kn, Ln = C / (E * I33), EA / Fs, k * R, math.pi

    def frame0(s):  # undeformed directors at normalized arc length s
        ix = np.array([math.sin(s), 0, -math.cos(s)])
        iy = np.array([math.cos(s), 0, math.sin(s)])
        return np.column_stack([ix, iy, np.cross(ix, iy)])

    def rhs(s, Y):
        N = Y.shape[1]
        D = Y[3:12].reshape(3, 3, N, order="F")          # D[:, i, j] = director i at node j
        n, m = Y[12:15], Y[15:18]
        rho = kn[:, None] + np.einsum("kij,kj->ij", D, m) / Cn[:, None]   # (17)
        e = np.einsum("kj,kj->j", D[:, 0, :], n) / EAn                   # (17)
        kap = np.einsum("kij,ij->kj", D, rho)                           # Darboux vector
        dp = (1 + e) * D[:, 0, :]
        dD = np.stack([np.cross(kap.T, D[:, i, :].T).T for i in range(3)], axis=1)
        return np.vstack([dp, dD.reshape(9, N, order="F"), np.zeros((3, N)),
                          -np.cross(dp.T, n.T).T])                      # n' = 0, m' = -p' x n

    # Continuation in theta from the undeformed ring.
    s_mesh = np.linspace(0, Ln, 81)
    Y0 = np.zeros((18, s_mesh.size))
    for j, s in enumerate(s_mesh):
        Y0[0:3, j] = [1 - math.cos(s), 0, -math.sin(s)]
        Y0[3:12, j] = frame0(s).reshape(9, order="F")
    steps = max(1, int(math.ceil(abs(args.theta_deg) / 5)))
    sol = None
    for i in range(1, steps + 1):
        f = i / steps
        t = th * f
        cc, ssn = math.cos(t), math.sin(t)
        RX = np.array([[1, 0, 0], [0, cc, -ssn], [0, ssn, cc]])
        Dt = RX @ frame0(Ln)
        Ye_i, Ze_i = Ye * f, Ze * f  # ramp the offsets with theta
        if i == steps:
            Ye_i, Ze_i = Ye, Ze

        def bc_i(Ya, Yb, Dt=Dt, Ye_i=Ye_i, Ze_i=Ze_i):
            D0 = Ya[3:12].reshape(3, 3, order="F")
            DL = Yb[3:12].reshape(3, 3, order="F")
            Wm = Dt.T @ DL
            W = 0.5 * (Wm - Wm.T)
            return np.concatenate([Ya[0:3], (D0 - frame0(0)).reshape(9, order="F"),
                                   [W[2, 1], W[0, 2], W[1, 0]],
                                   [Yb[1] - Ye_i / R, Yb[2] - Ze_i / R, Yb[12]]])
        sol = solve_bvp(rhs, bc_i, s_mesh, Y0, tol=args.tol, max_nodes=30000)
        if sol.status != 0:
            raise SystemExit(f"solve_bvp failed at theta = {math.degrees(t):.3f} deg: {sol.message}")
        s_mesh, Y0 = sol.x, sol.y
    YL = sol.y[:, -1]
    nL, mL = YL[12:15] * Fs, YL[15:18] * Ms
    print("theta_deg,Xe_mm,Ye_mm,Ze_mm,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm,Mt_norm")
    vals = [args.theta_deg, (YL[0] - 2) * R * 1e3, YL[1] * R * 1e3, YL[2] * R * 1e3,
            *nL, *mL, mL[0] * R / (E * I33)]
    print(",".join(f"{v:.12g}" for v in vals))
    print(f"# solve_bvp nodes={sol.x.size} max_residual={np.max(sol.rms_residuals):.3g}")


if __name__ == "__main__":
    main()
