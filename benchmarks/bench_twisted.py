"""Timings of the two-plane routes (drillcore.twisted): statics, the three modal routes, and the side-by-side
results the ch08 notebook draws.

Plain script (``make bench``). Each line gives the median wall time and the error against
the route that is exact to rounding for the quantity (the closed form for statics, the
Legendre-Ritz route with 60 terms for frequencies), so speed and accuracy are read together.
"""

import numpy as np
from _timing import best_of  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from drillcore import Drill
from drillcore import twisted as tw


def main():
    d = Drill()
    m = d.mass_per_length()
    exact = tw.tip_displacement(d, 0.3, method="closed")
    print("statics, thesis drill, phase 0.3 rad: tip displacement (along, across)")
    print(f"{'route':<34s} {'time [ms]':>10s} {'max rel err':>12s}")
    for label, fn in (
        ("quadrature", lambda: tw.tip_displacement(d, 0.3)),
        ("solve_bvp (vector BVP)", lambda: tw.tip_displacement(d, 0.3, method="bvp")),
        ("closed form", lambda: tw.tip_displacement(d, 0.3, method="closed")),
        (
            "181 phases, vectorised quadrature",
            lambda: tw.tip_displacement_vs_phase(d, 0.3 + np.linspace(0, np.pi, 181))[0],
        ),
    ):
        t, u = best_of(fn)
        print(f"{label:<34s} {1e3 * t:10.2f} {np.abs(u - exact).max() / abs(exact[0]):12.1e}")

    ref = tw.natural_frequencies(d, m, 4, method="ritz", n_terms=60)
    print("\nvibration, thesis drill: first four two-plane frequencies")
    print(f"{'route':<34s} {'time [ms]':>10s} {'max rel err':>12s}")
    cases = [(f"FE, {ne} elements", lambda ne=ne: tw.natural_frequencies(d, m, 4, n_elements=ne)) for ne in (48, 96)]
    cases += [
        (f"FE, default ({tw.default_elements(d)} elements)", lambda: tw.natural_frequencies(d, m, 4)),
        (
            f"FE, {2 * tw.default_elements(d)} elements",
            lambda: tw.natural_frequencies(d, m, 4, n_elements=2 * tw.default_elements(d)),
        ),
        ("Legendre-Ritz, default terms", lambda: tw.natural_frequencies(d, m, 4, method="ritz")),
        ("shooting (determinant sweep)", lambda: tw.natural_frequencies(d, m, 4, method="shooting")),
    ]
    for label, fn in cases:
        t, f = best_of(fn, repeat=3)
        print(f"{label:<34s} {1e3 * t:10.2f} {np.abs(f / ref - 1).max():12.1e}")
    t, _ = best_of(lambda: tw.tip_receptance(d, m, np.linspace(5, 3000, 600)), repeat=3)
    print(f"{'receptance, 600 frequencies (FE)':<34s} {1e3 * t:10.2f}")

    print("\nthe ch08 results (one call each, thesis drill)")
    print(f"{'result':<34s} {'time [ms]':>10s}")
    for label, fn in (
        ("verify_routes (every route)", lambda: tw.verify_routes(d, m)),
        (
            "phase_sweep, 7 pitches x 181",
            lambda: tw.phase_sweep(d, (80, 64, 60, 56, 52, 48, 32), np.linspace(0, 3.1, 181)),
        ),
        ("characteristic_curves", lambda: tw.characteristic_curves(d)),
        ("frequency_sweep, 25 pitches", lambda: tw.frequency_sweep(d, m)),
        ("single_plane_error map", lambda: tw.single_plane_error(d, m)),
    ):
        t, _ = best_of(fn, repeat=1)
        print(f"{label:<34s} {1e3 * t:10.2f}")


if __name__ == "__main__":
    main()
