"""The GIL is released during a solve (the main thread runs Python meanwhile),
and Ctrl-C (SIGINT, as Jupyter's interrupt sends it) stops a long explore or
gait within a bound of seconds, raising KeyboardInterrupt. The bounds only
catch a hang; they are not timings."""
import os
import signal
import threading
import time

import pytest

import kneering
from conftest import SOURCE

STOP_BOUND_S = 5.0  # the wait loop checks signals every 50 ms; a hang would exceed this by far


def test_gil_released_during_a_solve():
    counter = [0]
    seen = {}

    def worker():
        seen["before"] = counter[0]
        kneering.ring(theta_deg="0:120:0.5")
        seen["after"] = counter[0]

    t = threading.Thread(target=worker)
    t.start()
    while t.is_alive():
        counter[0] += 1
    t.join()
    # Held GIL: the main thread cannot count while the worker is inside the call.
    assert seen["after"] - seen["before"] > 10000


def test_two_threads_each_get_their_own_result():
    out = {}

    def solve(name, h):
        out[name] = kneering.ring(theta_deg=45, h_mm=h)["Xe_mm"][0]

    ts = [threading.Thread(target=solve, args=(f"h{h}", h)) for h in (0.4, 0.8)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert out["h0.4"] == kneering.ring(theta_deg=45, h_mm=0.4)["Xe_mm"][0]
    assert out["h0.8"] == kneering.ring(theta_deg=45, h_mm=0.8)["Xe_mm"][0]


def interrupt_after(seconds):
    sent = {}

    def send():
        sent["t"] = time.monotonic()
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(seconds, send)
    timer.start()
    return timer, sent


def test_ctrl_c_stops_a_long_explore():
    timer, sent = interrupt_after(1.0)
    with pytest.raises(KeyboardInterrupt):
        # 4 x 40 x 27 designs at 0.5 deg steps: minutes of work on this machine.
        kneering.explore(aspect="1:40:1", h_mm="0.2:1.5:0.05", theta_deg="0:120:0.5", jobs=2)
    stopped = time.monotonic()
    timer.join()
    print(f"explore stopped {stopped - sent['t']:.3f} s after SIGINT")
    assert stopped - sent["t"] < STOP_BOUND_S
    # Nothing is left set: the next call runs.
    assert kneering.ring(theta_deg=10).n_rows == 1


def test_ctrl_c_stops_a_long_gait():
    motion = SOURCE / "resources/motions/walking_gait2354.mot"
    timer, sent = interrupt_after(0.5)
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        for _ in range(1000):  # many runs of the recording: longer than the timer by far
            kneering.gait(motion=motion, flexion_sign=-1)
    stopped = time.monotonic()
    timer.join()
    print(f"gait stopped {stopped - sent['t']:.3f} s after SIGINT")
    assert stopped - sent["t"] < STOP_BOUND_S
    assert stopped - start < 120
