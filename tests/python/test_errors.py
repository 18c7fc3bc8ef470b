"""Bad input raises ValueError with the CLI's own message (naming the option
and its range), for each kind of bad value; a solve that does not converge
raises kneering.ConvergenceError with its residual, never a result."""
import math

import numpy as np
import pytest

import kneering
from conftest import SOURCE, cli_error, run_cli

# (python keyword arguments, the same on the command line)
BAD = [
    ("out of range", "ring", {"h_mm": -1.0}, ["--h-mm", "-1.0"]),
    ("out of range angle", "ring", {"theta_deg": 200}, ["--theta-deg", "200"]),
    ("not a number", "ring", {"h_mm": "thick"}, ["--h-mm", "thick"]),
    ("malformed range", "ring", {"theta_deg": "90:0:10"}, ["--theta-deg", "90:0:10"]),
    ("non-finite in a list", "knee", {"theta_deg": [0.0, math.nan]}, ["--theta-deg", "0.0,nan"]),
    ("unknown choice", "ring", {"material": "gold"}, ["--material", "gold"]),
    ("unknown option", "ring", {"colour": "red"}, ["--colour", "red"]),
    ("missing required", "gait", {}, []),
    ("missing file", "rod", {"problem": "/nonexistent/problem.json"}, ["--problem", "/nonexistent/problem.json"]),
    ("two options that exclude each other", "ring", {"aspect": 5, "b_mm": 3}, ["--aspect", "5", "--b-mm", "3"]),
    ("knee model", "knee", {"model": 7}, ["--model", "7"]),
]


@pytest.mark.parametrize("kind,command,kwargs,args", BAD, ids=[b[0] for b in BAD])
def test_bad_value_raises_value_error_with_the_cli_message(kind, command, kwargs, args):
    want = cli_error(command, *args)
    with pytest.raises(ValueError) as e:
        getattr(kneering, command)(**kwargs)
    assert str(e.value) == want


def test_message_names_the_option_and_range():
    with pytest.raises(ValueError, match=r"--h-mm.*-1.*\[") as e:
        kneering.ring(h_mm=-1.0)
    assert "kneering-cli" not in str(e.value)


def test_flag_needs_a_boolean():
    with pytest.raises(ValueError, match="--self-weight is a flag"):
        kneering.ring(self_weight="yes")


def test_empty_sequence_is_refused():
    with pytest.raises(ValueError, match="--theta-deg"):
        kneering.ring(theta_deg=np.array([]))


def test_format_is_not_an_argument():
    with pytest.raises(ValueError, match="format"):
        kneering.ring(format="csv")


def test_ring_design_and_motion_refuse_bad_values():
    with pytest.raises(ValueError, match="--radius-mm"):
        kneering.RingDesign(radius_mm=0.01)
    with pytest.raises(ValueError, match="out of range"):
        kneering.RingDesign().solve(151)
    with pytest.raises(ValueError, match="nonexistent"):
        kneering.Motion("/nonexistent.mot")


# One Newton iteration from a cold start at a large angle cannot reach a 1e-13 residual.
NOT_CONVERGED = {"theta_deg": 120, "max_iterations": 1, "tolerance": 1e-13}


def test_not_converged_raises_convergence_error_with_residual():
    code, _, err = run_cli("ring", "--theta-deg", 120, "--max-iterations", 1, "--tolerance", 1e-13)
    assert code == 3, err
    with pytest.raises(kneering.ConvergenceError) as e:
        kneering.ring(**NOT_CONVERGED)
    assert isinstance(e.value, RuntimeError)
    assert e.value.residual > 1e-13 and math.isfinite(e.value.residual)
    assert "residual" in str(e.value)


def test_not_converged_ring_design_raises():
    d = kneering.RingDesign(max_iterations=1, tolerance=1e-13)
    with pytest.raises(kneering.ConvergenceError) as e:
        d.solve(120)
    assert e.value.residual > 1e-13
