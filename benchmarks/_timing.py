"""Shared timing helper for the benchmark scripts (each is run as `python benchmarks/bench_<topic>.py`)."""

import statistics
import time


def best_of(fn, repeat=5):
    """Median wall time [s] of ``repeat`` calls (after one warm-up call) and the last result."""
    out = fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def fastest_of(fn, repeat=5):
    """Shortest wall time [s] of ``repeat`` calls (no warm-up) and the last result."""
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out
