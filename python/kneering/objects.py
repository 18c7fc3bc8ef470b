"""Objects for notebooks on top of the functions (docs/PYTHON.md).

RingDesign: one ring (the CLI's ring options, parsed by the CLI's code) whose
solution at a knee angle gives the centreline, frames, internal loads and the
section stresses along s as NumPy arrays (core/ring, core/rod/section_stress).
Motion: a recording read once (core/motion) and run for several designs.
"""
import math

import numpy as np

from . import _kneering
from ._commands import _argv, _call
from ._result import Result


class RingState:
    """The ring solved at one knee angle. SI arrays along the arc length s:

    s_m (n,), position_m (n, 3) the centreline in the thigh frame,
    frames (n, 3, 3) columns = deformed i_x (tangent), i_y, i_z,
    curvature_per_m (n, 3), force_N (n, 3), moment_Nm (n, 3),
    normal_stress_Pa, shear_stress_Pa, von_mises_bound_Pa (n,);
    scalars theta_rad, Xe_m, Ye_m, Ze_m, Mt_Nm, residual, iterations.
    """

    def __init__(self, values):
        self.__dict__.update(values)
        self.theta_deg = math.degrees(self.theta_rad)

    @property
    def centreline_mm(self):
        """position_m in mm, (n, 3)."""
        return 1e3 * self.position_m

    @property
    def von_mises_bound_MPa(self):
        """The von Mises bound along s, MPa."""
        return 1e-6 * self.von_mises_bound_Pa

    def __repr__(self):
        return (f"<kneering.RingState theta={self.theta_deg:g} deg, Xe={1e3 * self.Xe_m:.6g} mm, "
                f"peak von Mises bound {1e-6 * float(np.max(self.von_mises_bound_Pa)):.4g} MPa, "
                f"{len(self.s_m)} stations>")


class RingDesign:
    """A ring design from the CLI's ring options as keyword arguments
    (material, aspect or b_mm, h_mm [mm], radius_mm [mm], knee, offsets, torsion,
    formulation, solver options ...; see help(kneering.ring)), validated by
    the CLI's code (ValueError with its message).

    design = kneering.RingDesign(material="titanium", aspect=10, h_mm=0.5)
    st = design.solve(45)          # theta in deg -> RingState
    st.position_m, st.frames, st.von_mises_bound_Pa
    design.ring(theta="0:90:5")    # kneering.ring with these options
    design.assess()                # kneering.assess with these options
    """

    def __init__(self, **options):
        self.options = {k: v for k, v in options.items() if v is not None}
        self._model = _kneering.RingModel(_argv("ring", self.options)[1:])

    @property
    def properties(self):
        """dict: material, R_m, b_m, h_m, E_Pa, yield_Pa, knee."""
        return self._model.design()

    def solve(self, theta_deg):
        """The ring solved at theta (deg, [0, 150]); raises ConvergenceError when it does not converge."""
        theta = float(theta_deg)
        if not (0.0 <= theta <= 150.0):
            raise ValueError(f"theta_deg = {theta:g} is out of range [0, 150] deg")
        return RingState(self._model.solve(math.radians(theta)))

    def ring(self, **options):
        """kneering.ring with this design's options (e.g. theta="0:90:5")."""
        return _call("ring", {**self.options, **options})

    def assess(self, **options):
        """kneering.assess with this design's options."""
        return _call("assess", {**self.options, **options})

    def __repr__(self):
        p = self.properties
        return (f"<kneering.RingDesign {p['material']} R={1e3 * p['R_m']:g} mm b={1e3 * p['b_m']:g} mm "
                f"h={1e3 * p['h_m']:g} mm knee={p['knee']}>")


class Motion:
    """A recorded knee motion (.mot/.sto/.csv, as gait --motion), read and checked once.

    motion = kneering.Motion("resources/motions/walking_gait2354.mot", flexion_sign=-1)
    motion.t_s, motion.theta_deg
    res = motion.run(RingDesign(knee="bio", material="steel"))   # arrays over time
    res = motion.gait(design)      # the full kneering.gait table for the design
    """

    def __init__(self, path, coordinate=None, flexion_sign=None, out_of_range="clamp"):
        self.path = str(path)
        self.read_options = {"coordinate": coordinate, "flexion_sign": flexion_sign, "out_of_range": out_of_range}
        self._motion = _kneering.Motion(self.path, coordinate, flexion_sign, out_of_range)

    @property
    def t_s(self):
        """Sample times, s."""
        return self._motion.t_s

    @property
    def theta_deg(self):
        """Knee flexion after sign and clamping, deg."""
        return np.degrees(self._motion.theta_rad)

    @property
    def dt_s(self):
        """Mean time step, s."""
        return self._motion.dt_s

    @property
    def warnings(self):
        return list(self._motion.warnings)

    def run(self, design, lowpass_hz=None, shank_inertia_kgm2=0.0):
        """The design over this recording (core run_gait, the gait command's solve): a Result with
        columns t_s, theta_rad, omega_rad_s, alpha_rad_s2, Xe_m, Mt_Nm, sigma_max_Pa, tau_max_Pa,
        von_mises_max_Pa, f_n_with/without_ring_N, tau_a_with/without_ring_Nm and the summary
        yield_safety_factor, von_mises_max_peak_Pa. lowpass_hz None: the gait command's default."""
        kw = {"shank_inertia_kgm2": float(shank_inertia_kgm2)}
        if lowpass_hz is not None:
            kw["lowpass_hz"] = float(lowpass_hz)
        values = self._motion.run(design._model, **kw)
        columns = [k for k, v in values.items() if isinstance(v, np.ndarray)]
        summary = {k: v for k, v in values.items() if not isinstance(v, np.ndarray)}
        return Result("gait", columns, {c: values[c] for c in columns}, summary)

    def gait(self, design, **options):
        """kneering.gait of this recording with the design's options (the CLI's full table)."""
        read = {k: v for k, v in self.read_options.items() if v is not None}
        return _call("gait", {"motion": self.path, **read, **design.options, **options})

    def __repr__(self):
        return f"<kneering.Motion {self.path}: {len(self.t_s)} samples, dt={self.dt_s:g} s, {self._motion.coordinate}>"
