"""Speed of the chapter-4 orbit integrator against scipy's solve_ivp (RK45) at matched accuracy.

Both must reach max |dx|, |dy| <= 1e-6 against a tight, independent reference (solve_ivp DOP853 at
rtol 1e-12 with the switch r = 1 located by events and the integration restarted there). For each
integrator the *loosest* tolerance of the ladder 1e-5, 1e-6, ... that meets the 1e-6 target is used;
its best-of-5 wall time, steps (ours: Runge-Kutta steps in contact; free flight is exact and takes
none) and error are printed with the speed ratio.

Cases: N = 100 rpm (F = 1 N, lambda = 1) over one revolution, tau = 0..1200, and N = 14000 rpm over
tau = 0..100 (the span of figures 4.85.1-4.85.8). RK45 integrates eqs 4.40/4.41 as printed (Heaviside
inside the right-hand side), which is how solve_ivp would be used on them.
"""

import numpy as np
from _timing import fastest_of  # noqa: E402  (benchmarks/ is on sys.path when run as a script)
from scipy.integrate import solve_ivp

from drillcore.orbit import OrbitParams, compiled_available, rhs_4_40, simulate, simulate_reference

TARGET = 1e-6
LADDER = [10.0 ** (-k / 2) for k in range(10, 27)]  # 1e-5 ... 1e-13 in half decades


def err_of(x, y, ref):
    return max(np.max(np.abs(x - ref.x)), np.max(np.abs(y - ref.y)))


def ours(p, tau_end, t_out, tol, compiled=False):
    res = simulate(p, tau_end, n_out=t_out.size, tol=tol, compiled=compiled)
    return res, res.n_steps


def ours_compiled(p, tau_end, t_out, tol):
    return ours(p, tau_end, t_out, tol, compiled=True)


class _Sol:
    def __init__(self, sol, t_out):
        self.y = sol.sol(t_out)
        self.steps = sol.t.size - 1
        self.nfev = sol.nfev


def rk45(p, tau_end, t_out, rtol):
    sol = solve_ivp(
        rhs_4_40(p), (0.0, tau_end), [0.0, 0.0, 0.0, 0.0], method="RK45", rtol=rtol, atol=rtol, dense_output=True
    )
    out = _Sol(sol, t_out)
    return out, out.steps


def loosest(run, p, tau_end, t_out, ref, getxy):
    for tol in LADDER:
        out, _ = run(p, tau_end, t_out, tol)
        e = err_of(*getxy(out), ref)
        if e <= TARGET:
            dt, (out, steps) = fastest_of(lambda tol=tol: run(p, tau_end, t_out, tol))
            return tol, dt, steps, err_of(*getxy(out), ref)
    return None, float("nan"), 0, float("nan")


def main():
    print(f"{'case':<22s} {'integrator':<28s} {'tol':>8s} {'time [s]':>9s} {'steps':>8s} {'max err':>9s}")
    for rpm, tau_end in ((100.0, 1200.0), (14000.0, 100.0)):
        p = OrbitParams(rpm=rpm, force=1.0, lam=1.0)
        t_out = np.linspace(0.0, tau_end, 2001)
        ref = simulate_reference(p, tau_end, t_out, method="DOP853", rtol=1e-12, atol=1e-12)
        case = f"{rpm:.0f} rpm, tau 0-{tau_end:.0f}"
        b = loosest(rk45, p, tau_end, t_out, ref, lambda s: (s.y[0], s.y[1]))
        print(f"{case:<22s} {'solve_ivp RK45 (Heaviside)':<28s} {b[0]:8.0e} {b[1]:9.4f} {b[2]:8d} {b[3]:9.1e}")
        a = loosest(ours, p, tau_end, t_out, ref, lambda r: (r.x, r.y))
        print(
            f"{'':<22s} {'orbit.simulate (Python)':<28s} {a[0]:8.0e} {a[1]:9.4f} {a[2]:8d} {a[3]:9.1e}"
            f"   RK45/ours {b[1] / a[1]:5.1f}x"
        )
        if compiled_available():
            simulate(p, 1.0, compiled=True)  # compile (or load the cache) outside the timing
            c = loosest(ours_compiled, p, tau_end, t_out, ref, lambda r: (r.x, r.y))
            print(
                f"{'':<22s} {'orbit.simulate (numba kernel)':<28s} {c[0]:8.0e} {c[1]:9.4f} {c[2]:8d} {c[3]:9.1e}"
                f"   RK45/ours {b[1] / c[1]:5.1f}x"
            )
        else:
            print(f"{'':<22s} (numba, a dependency, cannot be imported: the compiled kernel is not timed)")


if __name__ == "__main__":
    main()
