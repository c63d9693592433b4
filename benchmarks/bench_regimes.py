"""Throughput of the regime maps (drillcore.regimes.sweep): orbits per second serially, on the process pool
(2 workers) and on a dask LocalCluster (2 workers), the parallel efficiency, and the cost against the map size.

The map is the rpm x force map of the ch09 notebook (rpm 100-25000, F = 0.1-3 N, both geometric, lambda = 1,
Table 4.1), at n x n points: every n samples the same region, so the cost per orbit should not depend on n (the
cost grows linearly with the map size). Boundaries are left out of the throughput (``boundaries=()``) and
timed once separately. Goal (issue 12): the 100 x 100 map in <= 120 s wall on 2 cores at >= 80 % parallel
efficiency; the line "100 x 100 projected" scales the measured per-orbit wall time of the largest map.

The machine's load average is printed first: on a shared machine every number here is pessimistic.
"""

import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from drillcore import regimes  # noqa: E402


def grid(n):
    return regimes.standard_maps(n, n)["rpm_force"][:2]


def timed(n, **kw):
    g, base = grid(n)
    t0, c0 = time.perf_counter(), time.process_time()
    ds = regimes.sweep(g, base, progress=False, boundaries=(), **kw)
    return time.perf_counter() - t0, time.process_time() - c0, ds


def main():
    from distributed import Client, LocalCluster

    print(f"load average (1, 5, 15 min): {', '.join(f'{x:.2f}' for x in os.getloadavg())} on {os.cpu_count()} cores")
    timed(3, workers=1)  # compile / warm the numba kernel cache
    t0 = time.perf_counter()
    timed(2, workers=2)  # start the process pool (reused by later sweeps)
    print(f"process pool start-up (2 workers, forkserver, imports): {time.perf_counter() - t0:.2f} s, once")
    n = 20
    t_s, c_s, ref = timed(n, workers=1)
    t_p, _, pool = timed(n, workers=2)
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None)
    client = Client(cluster)
    client.run(regimes.classify, regimes.OrbitParams())  # every worker warm (imports, numba)
    t_d, _, dsk = timed(n, client=client)
    same = all(
        np.array_equal(ref[v].values, x[v].values, equal_nan=ref[v].dtype.kind == "f")
        for x in (pool, dsk)
        for v in ref.data_vars
    )
    m = n * n
    print(f"\n{n} x {n} map ({m} orbits), identical on every backend: {same}")
    print(f"{'backend':<28s} {'wall [s]':>9s} {'orbits/s':>9s} {'efficiency':>11s}")
    print(
        f"{'serial (1 process)':<28s} {t_s:9.2f} {m / t_s:9.1f} {'':>11s}   (CPU {c_s:.2f} s: {1e3 * c_s / m:.1f} ms/orbit)"
    )
    print(f"{'process pool, 2 workers':<28s} {t_p:9.2f} {m / t_p:9.1f} {t_s / (2 * t_p):10.0%}")
    print(f"{'dask LocalCluster, 2 workers':<28s} {t_d:9.2f} {m / t_d:9.1f} {t_s / (2 * t_d):10.0%}")
    client.close()
    cluster.close()

    print("\ncost against map size (process pool, 2 workers)")
    print(f"{'map':>9s} {'orbits':>7s} {'wall [s]':>9s} {'ms/orbit':>9s}")
    per = None
    for k in (10, 20, 40):
        t, _, _ = timed(k, workers=2)
        per = t / (k * k)
        print(f"{k:>4d} x {k:<3d} {k * k:7d} {t:9.2f} {1e3 * per:9.2f}")
    print(f"100 x 100 projected: {1e4 * per:.0f} s wall (goal <= 120 s)")
    g, base = grid(10)
    t0 = time.perf_counter()
    ds = regimes.sweep(g, base, progress=False, workers=2)
    print(
        f"\n10 x 10 with contact boundaries (4 bisections each): {time.perf_counter() - t0:.2f} s, "
        f"{ds.sizes['boundary']} boundary points"
    )


if __name__ == "__main__":
    main()
