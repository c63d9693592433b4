"""Torsional response of eq 6.6 (100 rpm, 3 revolutions, torque type A): the Magnus exponential integrator
of drillcore.torsion against scipy's Radau, each at the loosest setting that reaches 1e-7 of the response,
for the half-sine model (reference: Radau at rtol 1e-11) and the bilinear one (reference: the closed form,
whose stiffness jumps make Radau resolve the ringing after every switch). Plain script: `make bench` runs it
and prints a small table."""

import math

import numpy as np
from _timing import fastest_of  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from drillcore import torsion
from drillcore.params import rpm_to_rad_s

W = float(rpm_to_rad_s(100.0))
KT, KC, T = torsion.measured_kt(), 100.0, 9.55
J = torsion.tip_inertia()
T_END = 3 * 2 * math.pi / W
GOAL = 1e-7


def timed(p, **kw):
    solver = torsion.Solver(**kw)
    best, r = fastest_of(lambda: torsion.simulate(p, T_END, solver=solver), 3)
    return r, best


print(f"{'model':<10s} {'method':<7s} {'settings':<28s} {'steps':>7s} {'time [s]':>9s} {'max err':>8s}")
for model in ("half-sine", "bilinear"):
    p = torsion.TorsionParams(KT, KC, J, 0.07, T, 0.5, W, model)
    ref = (
        torsion.simulate(p, T_END, solver=torsion.Solver("radau", rtol=1e-11, steps_per_rev=2000))
        if model == "half-sine"
        else torsion.simulate_exact(p, T_END)
    )
    scale = np.max(np.abs(ref.theta))
    rows = []
    for label, settings in (
        ("magnus", [dict(step_factor=s) for s in (8.0, 4.0, 2.0, 1.0, 0.5)]),
        ("radau", [dict(method="radau", rtol=r, steps_per_rev=s) for r in (1e-5, 1e-6, 1e-7, 1e-8) for s in (50, 400)]),
    ):
        for kw in settings:
            r, dt = timed(p, **kw)
            err = float(np.max(np.abs(r.theta - ref.theta)) / scale)
            if err <= GOAL:
                rows.append((label, kw, r.nsteps, dt, err))
                break
    for label, kw, n, dt, err in rows:
        shown = ", ".join(f"{k}={v:g}" for k, v in kw.items() if k != "method")
        print(f"{model:<10s} {label:<7s} {shown:<28s} {n:7d} {dt:9.3f} {err:8.1e}")
    if len(rows) == 2:
        print(f"{model:<10s} speed-up at matched accuracy (<= {GOAL:.0e}): {rows[1][3] / rows[0][3]:.1f}x")
