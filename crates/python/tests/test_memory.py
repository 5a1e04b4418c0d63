"""Memory bounds from Python (issue 24, class 3): an output beyond the
stated 2 GiB limit is a ValueError before the work, and a refused
allocation of the field is a RuntimeError, not an abort of the
interpreter (which gave exit 134 under ``ulimit -v``)."""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

import pipedyn


def test_outputs_beyond_the_limit_are_value_errors_naming_the_arguments():
    case = pipedyn.Case.paper()
    with pytest.raises(ValueError, match=r"10001 τ × 100000 points .*limit of 2 GiB.*tau values or points"):
        case.response(tau=np.linspace(0, 1, 10001), points=100000, field=True)
    big = case.set("solver.modes", 200)
    with pytest.raises(ValueError, match=r"93751 points × 200 orders .*limit of 2 GiB.*gamma_l points, orders"):
        big.sweep(np.linspace(0, 15, 93751), orders=200)


def test_a_refused_allocation_is_a_runtime_error_not_an_abort():
    # The address space is capped 25 MB above what the interpreter holds
    # now; the field (1000 τ × 100000 points, 800 MB) passes the up-front
    # estimate (1.6 GB < 2 GiB) but cannot be allocated.
    script = textwrap.dedent(
        """
        import resource
        import numpy as np
        import pipedyn
        case = pipedyn.Case.paper().set("solver.modes", 4)
        with open("/proc/self/status") as f:
            vm = next(int(l.split()[1]) for l in f if l.startswith("VmSize:"))
        # Headroom (kB) for the run's own threads: a waiting thread and one
        # pool worker per core, each with a 16 MiB stack of address space.
        import os
        cap = (vm + 25_000 + 17_000 * (os.cpu_count() or 1)) * 1024
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
        try:
            case.response(tau=np.linspace(0, 1, 1000), points=100000, field=True, estimate=False)
            print("no error")
        except RuntimeError as e:
            print("RuntimeError:", e)
        """
    )
    if not sys.platform.startswith("linux"):
        pytest.skip("needs /proc and RLIMIT_AS")
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("RuntimeError: out of memory: the field"), r.stdout + r.stderr
