"""The object layer: a RingDesign's solution (core, bound directly) agrees
with the ring command (the CLI path), its frames are rotations, its
centreline ends where X_e says, its stresses follow the section formulas;
a Motion read once gives the gait command's results for several designs."""
import numpy as np
import pytest

import kneering
from conftest import SOURCE


@pytest.fixture(scope="module")
def design():
    return kneering.RingDesign(material="steel", aspect=10, h_mm=0.635)


def test_solution_agrees_with_the_ring_command(design):
    st = design.solve(60)
    xe_cli = kneering.ring(theta_deg=60, material="steel", aspect=10, h_mm=0.635)["Xe_mm"][0]
    assert st.Xe_m * 1e3 == pytest.approx(xe_cli, rel=1e-9, abs=1e-9)
    assert st.residual < 1e-8


def test_centreline_and_frames(design):
    st = design.solve(45)
    n = len(st.s_m)
    assert st.position_m.shape == (n, 3) and st.frames.shape == (n, 3, 3) and n >= 65
    assert np.all(np.diff(st.s_m) > 0)
    R = design.properties["R_m"]
    assert st.s_m[-1] == pytest.approx(np.pi * R, rel=1e-12)  # L = pi R
    assert st.position_m[-1, 0] - 2 * R == pytest.approx(st.Xe_m, abs=1e-12)
    for F in st.frames:  # columns i_x, i_y, i_z: a rotation
        assert np.allclose(F.T @ F, np.eye(3), atol=1e-9) and np.linalg.det(F) == pytest.approx(1, abs=1e-9)
    # The tangent i_x is the derivative of the centreline (inextensible rod, to the station spacing).
    tangent = np.gradient(st.position_m, st.s_m, axis=0)
    assert np.allclose(tangent[1:-1], st.frames[1:-1, :, 0], atol=5e-3)


def test_section_stresses(design):
    st = design.solve(90)
    vm = np.sqrt(st.normal_stress_Pa ** 2 + 3 * st.shear_stress_Pa ** 2)
    assert np.allclose(st.von_mises_bound_Pa, vm, rtol=1e-12)
    # Thin strip bending about the weak axis dominates: sigma >= E (h/2) |rho2| at every station.
    p = design.properties
    assert np.all(st.normal_stress_Pa >= p["E_Pa"] * p["h_m"] / 2 * np.abs(st.curvature_per_m[:, 1]) * (1 - 1e-12))
    assert st.von_mises_bound_MPa.max() == pytest.approx(st.von_mises_bound_Pa.max() * 1e-6)


def test_stresses_grow_with_flexion(design):
    peaks = [design.solve(t).von_mises_bound_Pa.max() for t in (15, 45, 90)]
    assert peaks[0] < peaks[1] < peaks[2]


def test_design_methods_use_its_options(design):
    res = design.ring(theta_deg="0:30:10")
    assert res.n_rows == 4
    a = design.assess(theta_deg="0:90:30")
    assert a.n_rows >= 1


def test_motion_read_once_run_for_two_designs():
    path = SOURCE / "resources/motions/seated_flexion.mot"
    motion = kneering.Motion(path)
    assert len(motion.t_s) == len(motion.theta_deg) > 4
    assert np.allclose(np.diff(motion.t_s), motion.dt_s, rtol=1e-2)
    for material in ("steel", "titanium"):
        d = kneering.RingDesign(knee="bio", material=material)
        res = motion.run(d)
        cli = kneering.gait(motion=path, material=material)
        assert np.allclose(res["t_s"], cli["t_s"], rtol=0, atol=1e-12)
        assert np.allclose(res["Xe_m"] * 1e3, cli["Xe_mm"], rtol=1e-9, atol=1e-9)
        full = motion.gait(d)
        assert full.columns == cli.columns
