"""The time-domain route: x'(t) = A(t) x(t) + B(t) x(t - tau) integrated by the method of steps.

Independent of the semi-discretization: on each delay interval [j tau, (j + 1) tau] the delayed term is known
(the initial history for j = 0, the previous interval's dense output after), so the equation is an ordinary
one, integrated by ``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-10) from the interval's start. Starting every
interval afresh puts a step boundary on each of the solution's derivative jumps, which sit at multiples of tau
(Bellen and Zennaro, Numerical Methods for Delay Differential Equations, Oxford 2003).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from ..numerics.axes import axes_or_new
from ..params import require_int, require_positive
from .system import DelaySystem, as_system

__all__ = ["Trajectory", "method_of_steps", "RTOL"]

RTOL = 1e-10  #: relative tolerance of each interval's DOP853 integration (atol: 1e-12 of the history's size)


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A solution x(t) of the delay equation: ``t`` (m,) [s] from 0, ``x`` (m, n), and the ``delay`` tau [s]."""

    t: np.ndarray
    x: np.ndarray
    delay: float

    def growth_per_period(self, period: float, phases: int = 16) -> float:
        """ln of the solution's growth per ``period`` T, to compare with ln(rho) of the monodromy.

        A pair of multipliers mu, conj(mu) makes the samples s_k = x(t + k T) obey s_{k+1} = a s_k + b s_{k-1}
        with z^2 - a z - b = (z - mu)(z - conj(mu)) (Prony's method). a and b are fitted by least squares to
        every coordinate at ``phases`` times t in one period over the second half of the run (the first is
        left to the transients; x interpolated linearly between samples); ln of the larger root's modulus is
        returned. A real dominant multiplier mu leaves the fit rank-deficient; its minimum-norm solution (singular
        values below 1e-8 of the largest dropped) has mu as a root and the other root smaller, abs(mu) / (mu^2 + 1).
        """
        T = require_positive("period", period)
        t0 = 0.5 * float(self.t[-1]) + T * np.arange(require_int("phases", phases, minimum=1)) / phases
        k = np.arange(int((float(self.t[-1]) - t0[-1]) // T) + 1)
        if k.size < 4:
            raise ValueError(f"period must fit the second half of the run at least 4 times, got {period!r}")
        s = np.stack([np.interp(t0[:, None] + T * k, self.t, xi) for xi in self.x.T])  # (n, phases, k)
        X = np.column_stack([s[..., 1:-1].ravel(), s[..., :-2].ravel()])
        (a, b), *_ = np.linalg.lstsq(X, s[..., 2:].ravel(), rcond=1e-8)
        return float(np.log(np.abs(np.roots([1.0, -a, -b])).max()))

    def to_record(self) -> dict:
        return {"t": self.t.tolist(), "x": self.x.tolist(), "delay": self.delay}

    def plot(self, ax=None, coordinates=(0,), **kwargs):
        """Draw x_i(t) for i in ``coordinates`` on ``ax`` (a new figure when None); ``kwargs`` go to
        ``ax.plot``. Returns ``ax``."""
        ax = axes_or_new(ax)
        for i in coordinates:
            ax.plot(self.t, self.x[:, i], label=f"x_{i}", **kwargs)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("x")
        return ax


def _history(history, n: int):
    """The initial history as a callable of t in [-tau, 0] returning an (n,) array (a constant one if given)."""
    if not callable(history):
        x = np.array(history, dtype=float).ravel()
        if x.shape != (n,) or not np.isfinite(x).all():
            raise ValueError(f"history must be a callable of t or a finite array of shape ({n},), got {history!r}")
        return lambda t: x
    x = np.asarray(history(0.0), dtype=float)
    if x.shape != (n,) or not np.isfinite(x).all():
        raise ValueError(f"history(t) must return a finite array of shape ({n},), got {x!r}")
    return lambda t: np.asarray(history(t), dtype=float)


def _rhs(s: DelaySystem, past):
    """f(t, x) = A(t) x + B(t) past(t - tau) on one interval."""
    if s.constant:
        return lambda t, x: s.A @ x + s.B @ past(t - s.delay)
    return lambda t, x: s.coefficient("A", [t])[0] @ x + s.coefficient("B", [t])[0] @ past(t - s.delay)


def method_of_steps(system, history, t_end, samples=64) -> Trajectory:
    """Integrate the delay equation from ``history`` over [0, ``t_end``] by the method of steps (module docstring).

    Parameters
    ----------
    system : DelaySystem or tuple
        The equation, or (A, B, delay[, period]) (:func:`~drillcore.delay.as_system`).
    history : callable or array_like
        The initial function x(t) on [-tau, 0], ``history(t)`` -> (n,), or a constant (n,) array.
    t_end : float
        The end of the run [s], > 0.
    samples : int
        Output samples per delay interval (>= 2).

    Returns
    -------
    Trajectory
        x at ``samples`` evenly spaced times per interval, from t = 0.
    """
    s = as_system(system)
    t_end = require_positive("t_end", t_end)
    samples = require_int("samples", samples, minimum=2)
    past = _history(history, s.n)
    x0 = past(0.0)
    atol = 1e-12 * max(float(np.abs(x0).max()), float(np.abs(past(-s.delay)).max()), 1e-300)
    ts, xs = [np.zeros(1)], [x0[None, :]]
    for j in range(math.ceil(t_end / s.delay - 1e-12)):
        a, b = j * s.delay, min((j + 1) * s.delay, t_end)
        t_eval = np.linspace(a, b, samples + 1)[1:]
        sol = solve_ivp(_rhs(s, past), (a, b), xs[-1][-1], "DOP853", t_eval, dense_output=True, rtol=RTOL, atol=atol)
        if not sol.success:
            raise RuntimeError(f"solve_ivp failed on [{a:.6g}, {b:.6g}] s: {sol.message}")
        past = sol.sol
        ts.append(sol.t)
        xs.append(sol.y.T)
    return Trajectory(np.concatenate(ts), np.concatenate(xs), s.delay)
