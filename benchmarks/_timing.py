"""Timing helpers shared by the benchmarks (ratios against baselines in one process): the machine, best
interleaved times, the NdBSpline baseline of a height, and points where a surface has rail to time it at."""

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


def ndbspline_like(n_S, n_v, n, rng):
    """A baseline of the cost of a surface's height: a cubic tensor NdBSpline of n_S × n_v coefficients.

    Returns a callable that evaluates it, its value and both first
    derivatives, at n random points drawn from ``rng``.
    """
    from scipy.interpolate import NdBSpline

    tS = np.concatenate([[0.0] * 3, np.linspace(0, 1, n_S - 2), [1.0] * 3])
    tv = np.concatenate([[0.0] * 3, np.linspace(0, 1, n_v - 2), [1.0] * 3])
    spl = NdBSpline((tS, tv), rng.standard_normal((n_S, n_v)), 3)
    xi = rng.uniform(0, 1, (n, 2))
    return lambda: (spl(xi), spl(xi, nu=(1, 0)), spl(xi, nu=(0, 1)))


def points_on_rail(surface, n, rng):
    """Up to n random points (S, y) of ``surface`` where there is rail, for timing its height.

    S is drawn uniformly over its sections and y between the surface's outer
    segment boundaries there; points without a height are dropped. Returns
    the arrays ``(S, y)``.
    """
    S = rng.uniform(surface.S_sections[0], surface.S_sections[-1], 4 * n)
    b = surface.segment_boundaries(S)
    y = rng.uniform(np.nanmin(b, axis=1), np.nanmax(b, axis=1))
    keep = np.isfinite(surface.height(S, y))
    return S[keep][:n], y[keep][:n]
