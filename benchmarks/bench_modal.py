"""Timings of the chapter-3 routes (drillcore.modal): eigen route, sweep, peak refinement, solve_bvp.

Plain script (``make bench``). The eigen route must give f1, f2 converged to 1e-4 in well
under a second; the table shows the error against a 640-element reference beside the time.
BLAS threading matters for these small dense matrices on a shared machine: the thread
setting is printed.
"""

import os

import numpy as np
from _timing import best_of  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from drillcore import Drill, modal
from drillcore.params import MM


def main():
    d = Drill(length=100 * MM)
    m = d.mass_per_length()
    print(
        f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}, "
        f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', 'unset')}"
    )
    ref = modal.natural_frequencies(d, m, 2, n_elements=640)
    print("\neigen route, thesis drill (L = 100 mm, P = 56 mm, strip mass): f1, f2")
    print(f"{'stiffness':>12s} {'elements':>9s} {'time [ms]':>10s} {'f1 rel err':>11s} {'f2 rel err':>11s}")
    for stiffness, meshes in (("flexibility", (20, 40, None, 160, 320)), ("cubic", (40, 80, 160, 320))):
        for ne in meshes:
            t, f = best_of(
                lambda ne=ne, stiffness=stiffness: modal.natural_frequencies(
                    d, m, 2, n_elements=ne, stiffness=stiffness
                )
            )
            e = np.abs(f / ref - 1)
            label = "default" if ne is None else str(ne)
            print(f"{stiffness:>12s} {label:>9s} {1e3 * t:10.2f} {e[0]:11.1e} {e[1]:11.1e}")

    print("\nharmonic response (thesis route)")
    t, sw = best_of(lambda: modal.harmonic_sweep(d, m, 3000.0, n=1201, refine=False), repeat=3)
    print(f"  sweep, 1201 frequencies (one vectorised shooting):   {1e3 * t:8.1f} ms")
    t, _ = best_of(lambda: modal.refine_peaks(d, m, [405.0, 2425.0], [410.0, 2430.0]), repeat=3)
    print(f"  refine both peaks to 1e-12 (Illinois, vectorised):   {1e3 * t:8.1f} ms")
    t, _ = best_of(lambda: modal.harmonic_tip_response(d, m, [1000.0], method="bvp"), repeat=3)
    print(f"  solve_bvp on eq 3.9, one frequency:                  {1e3 * t:8.1f} ms")
    t, _ = best_of(lambda: modal.mode_shapes(d, m, 2, n=201))
    print(f"  mode_shapes, 2 modes on 201 stations:                {1e3 * t:8.1f} ms")


if __name__ == "__main__":
    main()
