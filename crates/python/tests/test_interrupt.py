"""Issue 24, classes 6 and 7: embedded runs on small thread stacks, and
Ctrl-C during a long run.

The computation runs on a pool of its own with sized stacks
(crates/python/src/run.rs), so the caller's stack does not matter; the
caller waits with the GIL released and looks at Python's signals every
50 ms, and the computation's loops poll the cancellation flag once per
eigen solve or point. The contract is a KeyboardInterrupt within 0.5 s of
the signal; the bound asserted here is 0.5 s plus slack for a loaded
2-core CI machine (five builds at once), and the measured delay is printed
(`pytest -s`).
"""

import _thread
import threading
import time

import numpy as np
import pytest

import pipedyn

# The contract (0.5 s) plus slack for a loaded shared machine.
CONTRACT_S = 0.5
SLACK_S = 1.5


def test_a_64_kib_thread_stack_does_not_crash_critical():
    # Issue 24 class 6: `threading.stack_size(64*1024)` then
    # `Case.paper().critical()` segfaulted (the run used the caller's stack).
    old = threading.stack_size(64 * 1024)
    try:
        out = {}

        def work():
            try:
                out["g"] = pipedyn.Case.paper().critical().gamma_l
            except BaseException as e:  # reported below, not swallowed
                out["e"] = e

        t = threading.Thread(target=work)
        t.start()
        t.join()
    finally:
        threading.stack_size(old)
    assert "e" not in out, out.get("e")
    # Table 1 of Fu et al. 2025 (r1 = r2 = 0.5, eps_g = 0.5): 6.49.
    assert abs(out["g"] - 6.49) < 0.005


def interrupted_after(run, delay=0.3):
    """Runs `run()` with a Ctrl-C delivered after `delay` s; returns the
    seconds from the signal to the KeyboardInterrupt."""
    sent = {}

    def fire():
        sent["t"] = time.monotonic()
        _thread.interrupt_main()

    timer = threading.Timer(delay, fire)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            run()
    finally:
        timer.cancel()
    return time.monotonic() - sent["t"]


# Each run below takes tens of seconds to minutes uninterrupted (issue 24
# class 7 measured 27-178 s late interrupts); interrupted, it must stop
# within the contract.
LONG_RUNS = {
    "critical": lambda: pipedyn.Case.paper()
    .with_(**{"boundary.bottom.model": "free", "solver.modes": 30})
    .critical(gamma_max=5e4, estimate=False),
    "sweep": lambda: pipedyn.Case.paper()
    .set("solver.modes", 40)
    .sweep(np.linspace(0.0, 15.0, 20000), estimate=False),
    "map": lambda: pipedyn.Case.paper().map(
        ("solver.modes", np.arange(20, 60)),
        ("boundary.top.r", np.linspace(0.0, 1.0, 50)),
        estimate=False,
    ),
    "events": lambda: pipedyn.Case.paper()
    .set("solver.modes", 40)
    .events(gamma_max=1000.0, step=0.01, estimate=False),
}


@pytest.mark.parametrize("name", sorted(LONG_RUNS))
def test_ctrl_c_interrupts_a_long_run_within_half_a_second(name):
    delay = interrupted_after(LONG_RUNS[name])
    print(f"{name}: KeyboardInterrupt {delay:.3f} s after the signal")
    assert delay < CONTRACT_S + SLACK_S, f"{name}: {delay:.3f} s"


def test_a_run_after_an_interrupt_is_whole():
    # The flag belongs to the interrupted run only: the next one computes.
    interrupted_after(LONG_RUNS["critical"])
    g = pipedyn.Case.paper().critical(estimate=False).gamma_l
    assert abs(g - 6.49) < 0.005
