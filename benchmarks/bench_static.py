"""Chapter-2 static bending: time and accuracy of the two routes (quadrature, solve_bvp).

    python benchmarks/bench_static.py

Errors are relative to the quadrature at 8x the default panels and order 32.
"""

import numpy as np
from _timing import best_of  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from drillcore import Drill, static


def main():
    d = Drill()
    phase = 0.3
    ref = static.tip_deflection_quadrature(d, phase, n_panels=8 * static.panel_count(d, 0.0, d.length), order=32)
    rows = [
        ("quadrature (default panels, order 16)", lambda: static.tip_deflection(d, phase)),
        ("solve_bvp, tol 1e-8 (default)", lambda: static.tip_deflection(d, phase, method="bvp")),
        ("solve_bvp, tol 1e-10", lambda: static.tip_deflection_bvp(d, phase, tol=1e-10)),
    ]
    print(f"{'route':<40s} {'time [ms]':>10s} {'rel err':>9s}")
    for name, f in rows:
        t, v = best_of(f)
        print(f"{name:<40s} {1e3 * t:10.3f} {abs(v / ref - 1):9.1e}")
    phases = np.linspace(0.0, np.pi, 181)
    t, _ = best_of(lambda: static.tip_deflection_vs_phase(d, phases))
    print(f"{'181 phases, vectorised quadrature':<40s} {1e3 * t:10.3f}")
    t, _ = best_of(lambda: static.deflection_curve(d, phase, n=401))
    print(f"{'deflection curve, 401 stations (quad)':<40s} {1e3 * t:10.3f}")
    t, _ = best_of(lambda: static.phase_extremes(d.replace(pitch=80e-3)), repeat=3)
    print(f"{'phase extremes, P = 80 mm':<40s} {1e3 * t:10.3f}")


if __name__ == "__main__":
    main()
