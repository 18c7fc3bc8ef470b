"""kneering from Python against the same command in C++ in-process (docs/PYTHON.md, docs/BENCHMARKS.md).

  PYTHONPATH=build/release/python /usr/bin/python3 bench/bench_python.py [--repeats N]

- sweep: kneering.ring(theta_deg="0:120:1") against the same argv run by
  run_cli_captured in C++ (_kneering.time_run: parser, solves, JSON writing,
  no Python), interleaved run by run, median of N; the ratio Python / C++.
- one angle: kneering.ring(theta_deg=30) against the same in C++; the
  difference of the medians is the per-call overhead of the Python layer
  (argv building, the worker thread, JSON to NumPy), in microseconds.
"""
import argparse
import statistics
import time

import kneering
from kneering import _commands, _kneering


def python_seconds(options):
    t0 = time.perf_counter()
    kneering.ring(**options)
    return time.perf_counter() - t0


def side_by_side(options, repeats):
    args = _commands._argv("ring", dict(options, format="json"))
    py, cpp = [], []
    for _ in range(repeats):  # interleaved: both see the same load of the machine
        py.append(python_seconds(options))
        cpp.append(_kneering.time_run(args, 1))
    return statistics.median(py), statistics.median(cpp)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeats", type=int, default=7)
    p.add_argument("--one-angle-repeats", type=int, default=200)
    a = p.parse_args()
    kneering.ring(theta_deg=30)  # warm: imports, first allocation
    sweep = {"theta_deg": "0:120:1"}
    py, cpp = side_by_side(sweep, a.repeats)
    print(f"ring sweep 0:120:1 (121 angles): Python {1e3 * py:.2f} ms, C++ in-process {1e3 * cpp:.2f} ms, "
          f"ratio {py / cpp:.3f} (median of {a.repeats})")
    one = {"theta_deg": 30}
    py1, cpp1 = side_by_side(one, a.one_angle_repeats)
    print(f"ring one angle (30 deg): Python {1e6 * py1:.0f} us, C++ in-process {1e6 * cpp1:.0f} us, "
          f"per-call overhead {1e6 * (py1 - cpp1):.0f} us (median of {a.one_angle_repeats})")


if __name__ == "__main__":
    main()
