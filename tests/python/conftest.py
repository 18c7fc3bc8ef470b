"""Shared fixtures: the kneering-cli executable (the reference the functions
must equal) and the source tree. ctest (tests/python/CMakeLists.txt) sets
KNEERING_CLI, KNEERING_SOURCE_DIR and PYTHONPATH (the build tree's package)."""
import json
import os
import subprocess
from pathlib import Path

import pytest

CLI = os.environ.get("KNEERING_CLI", "kneering-cli")
SOURCE = Path(os.environ.get("KNEERING_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def run_cli(*args):
    """(exit code, stdout, stderr) of kneering-cli ARGS."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    code, out, err = run_cli(*args, "--format", "json")
    assert code == 0, err
    return json.loads(out)


def cli_error(*args):
    """The message of kneering-cli's "error:" line for a refused command line."""
    code, _, err = run_cli(*args)
    assert code == 2, (code, err)
    lines = [l for l in err.splitlines() if l.startswith("kneering-cli: error: ")]
    assert lines, err
    return lines[0][len("kneering-cli: error: "):]


@pytest.fixture
def source():
    return SOURCE
