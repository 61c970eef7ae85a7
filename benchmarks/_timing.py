"""Timing helpers shared by the benchmarks (ratios against baselines in one process)."""

import os
import platform
import time

import numpy as np
import scipy


def machine():
    """One line naming the platform, CPU, core count and numerical library versions."""
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return (f"{platform.platform()}; {cpu}; {os.cpu_count()} CPUs; Python {platform.python_version()}, "
            f"numpy {np.__version__}, scipy {scipy.__version__}")


def best_interleaved(funcs, repeat):
    """Best wall time (s) of each function, running them in turn ``repeat`` times.

    Interleaving makes a busy machine slow the workload and its baseline alike.
    """
    best = [np.inf] * len(funcs)
    for _ in range(repeat):
        for i, f in enumerate(funcs):
            t0 = time.perf_counter()
            f()
            best[i] = min(best[i], time.perf_counter() - t0)
    return best
