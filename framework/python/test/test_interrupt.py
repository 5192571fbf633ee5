"""Ctrl-C: a signal stops a long plan within a second and raises KeyboardInterrupt."""
import os
import signal
import threading
import time

import pytest

import dexplan


def test_a_signal_from_a_thread_stops_a_long_plan_within_a_second(far_goal_task):
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    started = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        dexplan.plan(far_goal_task, time_budget=60, threads=1)
    interrupted_after = time.monotonic() - started - 0.5
    timer.join()
    assert interrupted_after < 1.0, f"the plan went on {interrupted_after:.2f} s after the signal"
    # The module is still usable after the interrupt.
    assert not dexplan.plan(far_goal_task, time_budget=0.2, threads=1).found
