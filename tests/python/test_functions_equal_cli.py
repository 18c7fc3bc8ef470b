"""Every function equals its CLI command's --format json: the same columns in
the same order and every value to 1e-12 (relative, or absolute below 1). The
Python side passes ranges as NumPy arrays or lists where the CLI gets
"A:B:STEP", so the conversion of values is checked too."""
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

import kneering
from conftest import SOURCE, cli_json, run_cli

# Columns and summary entries that measure time: never equal between runs.
TIMED = ("wall_time_ms", "wall_s", "wall_time_s", "solve_ms", "solve_time_ms")
# Reports such as "converged in 4 iterations, residual 1e-11, 5.7 ms" carry a time too.
MS = re.compile(r"[0-9.]+ ms")


def close(a, b):
    return a == b or (isinstance(a, float) and isinstance(b, float) and
                      (math.isnan(a) and math.isnan(b) or abs(a - b) <= 1e-12 * max(1.0, abs(b))))


def assert_values_equal(got, want, where):
    if isinstance(want, dict):
        assert isinstance(got, dict) and list(got) == list(want), where
        for k in want:
            if k not in TIMED:
                assert_values_equal(got[k], want[k], f"{where}.{k}")
    elif isinstance(want, list):
        assert len(got) == len(want), where
        for i, (g, w) in enumerate(zip(got, want)):
            assert_values_equal(g, w, f"{where}[{i}]")
    elif isinstance(want, (int, float)) and not isinstance(want, bool):
        assert close(float(got), float(want)), (where, got, want)
    elif isinstance(want, str):
        assert MS.sub("ms", got) == MS.sub("ms", want), (where, got, want)
    else:
        assert got == want, (where, got, want)


def as_python(value):
    """A Result cell back as JSON would hold it (NaN: the CLI's null)."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, float)):
        return None if math.isnan(value) else float(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


def assert_table_equal(res, doc):
    assert res.columns == doc["columns"]
    assert res.n_rows == len(doc["rows"])
    for c in doc["columns"]:
        if c in TIMED:
            continue
        got = [as_python(v) for v in res[c]]
        want = [row[c] for row in doc["rows"]]
        assert_values_equal(got, want, c)
    assert_values_equal(json.loads(json.dumps(res.summary)), doc["summary"], "summary")


def test_knee_equals_cli():
    res = kneering.knee(model=3, theta_deg=np.arange(0.0, 121.0, 15.0))
    assert_table_equal(res, cli_json("knee", "--model", 3, "--theta-deg", "0:120:15"))


def test_dynamics_equals_cli():
    res = kneering.dynamics(theta_deg=[0, 30, 60, 90], ring="on", omega_rad_s=2.5)
    assert_table_equal(res, cli_json("dynamics", "--theta-deg", "0:90:30", "--ring", "on", "--omega-rad-s", 2.5))


def test_ring_equals_cli():
    res = kneering.ring(theta_deg=np.linspace(0, 90, 7), material="titanium", aspect=8.0, h_mm=0.5)
    doc = cli_json("ring", "--theta-deg", "0:90:15", "--material", "titanium", "--aspect", 8, "--h-mm", 0.5)
    assert_table_equal(res, doc)
    assert "Xe_mm" in res.columns and res["Xe_mm"].dtype == np.float64


def test_ring_full_precision_option_values():
    # 1/3 mm passed as a float must reach the CLI as the same double (repr), not a rounded one.
    h = 0.6 + 0.1 / 3.0
    res = kneering.ring(theta_deg=45, h_mm=h)
    assert_table_equal(res, cli_json("ring", "--theta-deg", 45, "--h-mm", repr(h)))


def test_study_equals_cli():
    res = kneering.study(figure="fig7")  # the ring at 45 deg: no theta axis
    doc = cli_json("study", "fig7")
    points = [(p["title"], s["name"], x, y) for p in doc["panels"] for s in p["series"] for x, y in zip(s["x"], s["y"])]
    assert res.columns == ["panel", "series", "x", "y"]
    assert res.n_rows == len(points)
    for i, (panel, series, x, y) in enumerate(points):
        assert res["panel"][i] == panel and res["series"][i] == series
        assert close(float(res["x"][i]), x) and close(float(res["y"][i]), y)
    assert res.summary["id"] == doc["id"]


def test_sensor_equals_cli():
    res = kneering.sensor(xe_mm=-2.0, calibration_deg="0:120:2")
    assert_table_equal(res, cli_json("sensor", "--xe-mm", -2.0, "--calibration-deg", "0:120:2"))


def test_assess_equals_cli():
    res = kneering.assess(material="steel", aspect=10, theta_deg="0:90:10")
    assert_table_equal(res, cli_json("assess", "--material", "steel", "--aspect", 10, "--theta-deg", "0:90:10"))


def test_gait_equals_cli():
    motion = SOURCE / "resources/motions/seated_flexion.mot"
    res = kneering.gait(motion=motion, material="titanium")
    assert_table_equal(res, cli_json("gait", "--motion", motion, "--material", "titanium"))


def test_rod_equals_cli():
    problem = SOURCE / "resources/problems/cantilever_tip_load.json"
    res = kneering.rod(problem=problem)
    code, out, err = run_cli("rod", "--problem", problem)
    assert code == 0, err
    doc = json.loads(out)
    assert res.columns == list(doc["shape"][0].keys())
    for c in res.columns:
        assert_values_equal(res[c].tolist(), [row[c] for row in doc["shape"]], c)
    assert_values_equal(json.loads(json.dumps(res.summary)), {k: v for k, v in doc.items() if k != "shape"}, "summary")
    assert res["position"].shape == (len(doc["shape"]), 3)


def test_explore_equals_cli_designs_csv(tmp_path):
    grid = dict(material="steel,delrin", aspect="4:8:2", h_mm=[0.4, 0.6], theta_deg="0:60:20")
    res = kneering.explore(**grid, jobs=2)
    out = tmp_path / "cli"
    out.mkdir()
    code, _, err = run_cli("explore", "--material", "steel,delrin", "--aspect", "4:8:2", "--h-mm", "0.4,0.6",
                           "--theta-deg", "0:60:20", "--jobs", 1, "--no-maps", "--out", out)
    assert code == 0, err
    want = kneering.Result.from_csv_text("explore", (out / "designs.csv").read_text())
    assert res.columns == want.columns and res.n_rows == want.n_rows == 2 * 3 * 2
    for c in want.columns:
        if c in TIMED:
            continue
        for g, w in zip(res[c], want[c]):
            assert g == w or close(float(g), float(w)), (c, g, w)
    assert res.summary["designs"] == 12


def test_result_interface():
    res = kneering.ring(theta_deg="0:30:10")
    assert list(res) == res.columns and len(res) == len(res.columns)
    with pytest.raises(KeyError, match="Xe_mm"):
        res["no_such_column"]
    pd = pytest.importorskip("pandas")
    df = res.to_pandas()
    assert isinstance(df, pd.DataFrame) and list(df.columns) == res.columns
    assert np.array_equal(df["Xe_mm"].to_numpy(), res["Xe_mm"])


def test_help_lists_the_cli_options():
    doc = kneering.ring.__doc__
    code, out, _ = run_cli("ring", "--help")
    assert code == 0
    for flag in [w for w in out.split() if w.startswith("--") and w != "--help" and w != "--format"]:
        key = flag.strip(",=").split("=")[0][2:].replace("-", "_")
        assert f"    {key} (" in doc, key
    assert "mm" in doc and "deg" in doc
