"""The explorer's redraw time (goal: under 0.3 s per slider change), per view and slider state.

    python benchmarks/bench_explore.py

One redraw = compute the view (drillcore.explore.drill_view / orbit_view) and draw it onto the figure's
axes with an Agg render, as the notebook does on every slider change (the widget's own display round
trip is not included). Median of 5 after a warm-up (the numba kernel compiles on the first orbit).
"""

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from _timing import best_of  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from drillcore import Drill, explore  # noqa: E402
from drillcore.orbit import OrbitParams  # noqa: E402
from drillcore.params import MM  # noqa: E402

GOAL_S = 0.3


def redraw_drill(drill, phase_deg):
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    explore.draw_drill(explore.drill_view(drill, math.radians(phase_deg)), ax)
    fig.canvas.draw()
    plt.close(fig)


def redraw_orbit(params):
    fig, axes = plt.subplots(1, 2, figsize=(9.6, 3.6))
    explore.draw_orbit(explore.orbit_view(params), axes)
    fig.canvas.draw()
    plt.close(fig)


def main():
    cases = [
        (
            f"drill P = {p:g} mm, L = {L:g} mm, Phi = {ph:g} deg",
            lambda p=p, L=L, ph=ph: redraw_drill(Drill(pitch=p * MM, length=L * MM), ph),
        )
        for p, L, ph in ((56, 96, 0), (30, 200, 45), (200, 20, 90))
    ]
    cases += [
        (
            f"orbit {rpm:g} rpm, F = {F:g} N, lambda = {lam:g}, delta = {d:g} mm",
            lambda rpm=rpm, F=F, lam=lam, d=d: redraw_orbit(
                OrbitParams.from_thesis_units(rpm=rpm, imbalance_N=F, lam=lam, delta_mm=d)
            ),
        )
        for rpm, F, lam, d in (
            (100, 1, 1, 0.04),
            (100, 10, 5, 0.01),
            (1000, 1, 3, 0.04),
            (8000, 1, 1, 0.04),
            (14000, 2, 1, 0.04),
            (25000, 1, 1, 0.2),
        )
    ]
    print(f"{'slider state':<52s} {'redraw [ms]':>11s}  goal < {GOAL_S * 1e3:.0f} ms")
    worst = 0.0
    for name, fn in cases:
        t, _ = best_of(fn)
        worst = max(worst, t)
        print(f"{name:<52s} {1e3 * t:11.1f}  {'ok' if t < GOAL_S else 'SLOW'}")
    print(f"slowest redraw {1e3 * worst:.1f} ms: {'within' if worst < GOAL_S else 'ABOVE'} the {GOAL_S:g} s goal")


if __name__ == "__main__":
    main()
