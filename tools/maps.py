"""`make maps`: the full-resolution regime maps of the chapter-9 notebook, cached in zarr stores.

Writes build/maps/<name>.zarr for every map of drillcore.regimes.standard_maps (rpm x force, lambda, clearance,
friction; rpm x force with the single-plane and the two-plane stiffness), chunk by chunk: an interrupted run
resumes where it stopped, a finished map is not recomputed. The ch09_regime_maps notebook reads a complete
store instead of computing its small map. Usage:

    python tools/maps.py [--maps rpm_force rpm_lam ...] [--n-rpm 100] [--n-force 100] [--n-other 40] [--n-model 40]
                         [--workers N | --dask N] [--out build/maps]
"""

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parent.parent


def main(argv=None) -> int:
    from drillcore import regimes

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    names = list(regimes.standard_maps(2, 2))
    ap.add_argument("--maps", nargs="+", choices=names, default=names)
    ap.add_argument("--n-rpm", type=int, default=100, help="speeds 100-25000 rpm (geometric)")
    ap.add_argument("--n-force", type=int, default=100, help="forces 0.1-3 N of the rpm x force map (+ 1 N)")
    ap.add_argument(
        "--n-other", type=int, default=40, help="values of the lambda, clearance, friction axes (+ thesis's)"
    )
    ap.add_argument("--n-model", type=int, default=40, help="forces of the single/two-plane maps (+ 1 N)")
    ap.add_argument("--workers", type=int, default=None, help="process-pool workers (default: every core)")
    ap.add_argument("--dask", type=int, default=0, metavar="N", help="run on a dask LocalCluster of N workers")
    ap.add_argument(
        "--out", default=None, help="where the stores go (default build/maps/, at a drill build/maps/<name>/)"
    )
    ap.add_argument("--drill", metavar="FILE", help="the maps at a drill file's drill (what ch09 reads at that drill)")
    a = ap.parse_args(argv)
    drill = kt = None
    out = Path(a.out or ROOT / "build" / "maps")
    if a.drill:
        from drillcore.repro import drills

        try:
            df = drills.read_drill_file(a.drill)
        except ValueError as e:
            ap.error(str(e))
        if not df.is_thesis:
            drill, kt = drills.drill_of(df.parameters), df.parameters.get("kt_Nm_per_rad")
            out = Path(a.out or ROOT / "build" / "maps" / df.name)
    out.mkdir(parents=True, exist_ok=True)
    client = None
    if a.dask:
        from distributed import Client, LocalCluster

        client = Client(LocalCluster(n_workers=a.dask, threads_per_worker=1, dashboard_address=None))
    maps = regimes.standard_maps(a.n_rpm, a.n_other, a.n_model, a.n_force, drill=drill, kt=kt)
    for name in a.maps:
        grid, base, caption = maps[name]
        t0 = time.perf_counter()
        ds = regimes.sweep(grid, base, client=client, store=out / f"{name}.zarr", workers=a.workers)
        shape = " x ".join(str(v.size) for v in grid.values())
        print(
            f"{name:<18s} {shape:>9s} = {ds.attrs['n_orbits']:6d} orbits ({ds.attrs['computed_orbits']} computed now), "
            f"{ds.sizes['boundary']} boundary points; {time.perf_counter() - t0:z7.1f} s wall "
            f"(map {ds.attrs['map_wall_s']:z.1f} s)  [{caption}] -> {out / (name + '.zarr')}",
            flush=True,
        )
    if client is not None:
        client.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
