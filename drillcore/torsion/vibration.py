"""The torsional vibration of chapter 6 (sections 6.2-6.4, eq 6.6; eq 6.11 with a coupling twist).

:func:`simulate` integrates

    J theta'' + C_d theta' + K_s(t) (theta + theta_c(t)) = T (1 - lambda sin wt)

(eq 6.6 with theta_c = 0; eq 6.11, i.e. eq 6.13 as intended, with the bending-induced twist theta_c = S / R
of eqs 6.9-6.10: eq 6.13 repeats the K_c term on theta_c where the first should act on theta, so we integrate
K_s(t) (theta + theta_c)). :func:`simulate_exact` is the independent, closed-form route for
piecewise-constant stiffness (linear, bilinear), :func:`quasi_static` the limit J, C_d -> 0 (the torsional
natural frequency is thousands of times the spindle frequency), and :func:`response_extremes` the largest
and smallest twist resolved through the ringing that follows every switch of K_s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from ..numerics.axes import axes_or_new
from ..params import require_finite, require_int, require_nonnegative, require_positive
from .cutting import torque
from .integrators import (
    dense_windows,
    hermite_extreme,
    merge_windows,
    oscillator,
    run_magnus,
    run_radau,
    switch_times,
)
from .parameters import Solver, TorsionParams
from .stiffness import stiffness_and_derivatives, system_stiffness

__all__ = [
    "quasi_static",
    "ENGAGEMENT_READINGS",
    "quasi_static_peak_suppression",
    "TorsionResult",
    "simulate",
    "Extremes",
    "response_extremes",
    "simulate_exact",
]

_MAGNUS = Solver()


@dataclass(frozen=True, eq=False)
class TorsionResult:
    """Torsional response of eq 6.6 / 6.11 on an evenly spaced time grid (SI).

    ``theta`` is the drill's twist [rad] (positive in the sense of the mean cutting torque), ``dtheta`` its
    rate [rad/s], ``stiffness`` K_s(t), ``applied`` the torque T (1 - lambda sin wt), ``theta_c`` the
    bending-induced twist (zeros when uncoupled) and ``quasi_static`` the limit of :func:`quasi_static`.
    """

    params: TorsionParams
    t: np.ndarray
    theta: np.ndarray
    dtheta: np.ndarray
    stiffness: np.ndarray
    applied: np.ndarray
    theta_c: np.ndarray
    quasi_static: np.ndarray
    coupled: bool
    method: str  #: "magnus", "radau" or "exact"
    nsteps: int = 0
    segments: int = 0  #: stretches between switches of K_s
    theta0: float = math.nan  #: the initial twist used [rad]
    solver: Solver | None = None  #: None for the closed form

    @property
    def model(self) -> str:
        return self.params.model

    @property
    def natural_frequency(self) -> float:
        """sqrt(K_t / J) [rad/s]."""
        return self.params.natural_frequency

    @property
    def omega(self) -> float:
        """Spindle speed [rad/s]."""
        return self.params.omega

    def after(self, t0: float) -> np.ndarray:
        """Boolean mask of the samples at t >= t0."""
        return self.t >= t0

    def quasi_static_deviation(self, t_from: float, clear_of_switches: float | None = None) -> float:
        """max |theta - theta_qs| / max |theta_qs| over t > ``t_from`` (and, when given, more than
        ``clear_of_switches`` [s] after every half revolution)."""
        late = self.t > t_from
        if clear_of_switches is not None:
            late &= np.mod(self.t, math.pi / self.omega) > clear_of_switches
        return float(np.max(np.abs(self.theta - self.quasi_static)[late]) / np.max(np.abs(self.quasi_static)))

    def to_record(self) -> dict:
        """Plain numbers: model, method, steps, and the sampled max, min and mean of theta [rad]."""
        return {
            "model": self.model,
            "coupled": self.coupled,
            "method": self.method,
            "nsteps": self.nsteps,
            "max_rad": float(self.theta.max()),
            "min_rad": float(self.theta.min()),
            "mean_rad": float(self.theta.mean()),
        }

    def plot_response(self, ax=None, linear: TorsionResult | None = None, label: str = "θ(t), eq 6.6") -> None:
        """Figures 6.6-6.9: theta(t) [mrad], its quasi-static limit dashed, the static twist T/K_t dotted, and
        (``linear``) the linear-stiffness response thin for comparison; head room for the legend."""
        ax = axes_or_new(ax)
        if linear is not None:
            ax.plot(self.t, 1e3 * linear.theta, color="0.7", lw=0.9, label="linear stiffness (for comparison)")
        ax.plot(self.t, 1e3 * self.theta, color="tab:blue", label=label)
        ax.plot(
            self.t, 1e3 * self.quasi_static, "--", color="tab:orange", lw=1, label="quasi-static T(1 − λ sin ωt)/K_s(t)"
        )
        ax.axhline(1e3 * self.params.static_twist, color="0.5", ls=":", lw=1, label="static twist T/K_t")
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("angular displacement θ [mrad]")
        lo, hi = ax.get_ylim()
        ax.set_ylim(lo, hi + 0.3 * (hi - lo))
        ax.legend(loc="upper center", fontsize=7.5, ncol=2)

    def plot_theta(self, ax=None, color: str = "tab:blue", label: str = "θ(t)") -> None:
        """Figures 6.12, 6.13: theta(t) [mrad] alone, with the static twist T/K_t dotted."""
        ax = axes_or_new(ax)
        ax.plot(self.t, 1e3 * self.theta, color=color, label=label)
        ax.axhline(1e3 * self.params.static_twist, color="0.5", ls=":", lw=1, label="static twist T/K_t")
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("angular displacement θ [mrad]")
        ax.legend(loc="lower right", fontsize=7.5)


def quasi_static(p: TorsionParams, t, theta_c=None, first_order: bool = False):
    """The limit of eq 6.6 (6.11) when the torsional natural frequency is far above the forcing.

    Order 0: theta_qs = T (1 - lambda sin wt) / K_s(t) - theta_c(t). ``first_order`` (uncoupled only): the
    first correction theta_qs - (J theta_qs'' + C theta_qs') / K_s, valid inside each half cycle.
    ``theta_c`` is an array on ``t`` (coupled case) or None.
    """
    mean_torque, lam, omega, kt, kc, model = p.mean_torque, p.lam, p.omega, p.kt, p.kc, p.model
    t = np.asarray(t, dtype=float)
    F = torque(t, mean_torque, lam, omega)
    K = system_stiffness(t, omega, kt, kc, model)
    th = F / K
    if theta_c is not None:
        th = th - np.asarray(theta_c, dtype=float)
    if not first_order:
        return th
    if theta_c is not None:
        raise ValueError("the first-order correction is available for the uncoupled case only (theta_c=None)")
    J, C = p.J, p.C
    wt = omega * t
    F1 = -mean_torque * lam * omega * np.cos(wt)
    F2 = mean_torque * lam * omega**2 * np.sin(wt)
    K, K1, K2 = stiffness_and_derivatives(t, omega, kt, kc, model)
    d1 = F1 / K - F * K1 / K**2
    d2 = F2 / K - 2.0 * F1 * K1 / K**2 - F * K2 / K**2 + 2.0 * F * K1**2 / K**3
    return th - (J * d2 + C * d1) / K


ENGAGEMENT_READINGS = ("phase", "rate")


def quasi_static_peak_suppression(p: TorsionParams, engage: str = "phase", n_phase: int = 200001) -> float:
    """1 - max theta_qs(nonlinear) / max theta_qs(linear) of the quasi-static twist T (1 - lam sin wt) / K_s.

    ``engage="phase"`` (our reading, eqs 6.2-6.5): K_c acts on pi < wt <= 2 pi, and the
    result is the closed form 1 - K_t max(1 / K_t, (1 + lam) / (K_t + K_c)) / (1 + lam)
    (T (1 + lam s) / (K_t + K_c s) is monotone in s = -sin wt in [0, 1]), the same for the
    bilinear and the half-sine models. ``engage="rate"`` reads "the direction of drill
    torsional vibration coincides with the cutting direction" as the sign of theta-dot
    of the quasi-static response: theta' = -T lam w cos(wt) / K_t > 0 on pi/2 < wt < 3 pi/2,
    where K_c (a step, or a half sine K_c |cos wt|) then acts; evaluated on ``n_phase``
    phases. Independent of T and of the speed (``p``'s lam, kt, kc, model are used).
    """
    lam, kt, kc, model = p.lam, p.kt, p.kc, p.model
    if engage not in ENGAGEMENT_READINGS:
        raise ValueError(f"engage must be one of {ENGAGEMENT_READINGS}, got {engage!r}")
    if model == "linear":
        return 0.0
    if engage == "phase":
        return float(1.0 - kt * max(1.0 / kt, (1.0 + lam) / (kt + kc)) / (1.0 + lam))
    ph = np.linspace(0.0, 2.0 * np.pi, require_int("n_phase", n_phase, minimum=101))
    on = (ph > 0.5 * np.pi) & (ph < 1.5 * np.pi)
    shape = np.ones_like(ph) if model == "bilinear" else np.abs(np.cos(ph))
    K = kt + kc * np.where(on, shape, 0.0)
    return float(1.0 - np.max((1.0 - lam * np.sin(ph)) / K) * kt / (1.0 + lam))


def _coupling_callable(coupling):
    """Turn ``coupling`` (None, callable, or (t, theta_c) arrays) into theta_c(t) and a name."""
    if coupling is None:
        return None
    if callable(coupling):
        return coupling
    try:
        tc, thc = coupling
    except (TypeError, ValueError):
        raise ValueError("coupling must be None, a callable theta_c(t), or a pair of arrays (t, theta_c)") from None
    tc = np.asarray(tc, dtype=float)
    thc = np.asarray(thc, dtype=float)
    if tc.ndim != 1 or tc.shape != thc.shape or tc.size < 4:
        raise ValueError("coupling arrays (t, theta_c) must be 1-d, of equal length >= 4")
    if not (np.all(np.isfinite(tc)) and np.all(np.isfinite(thc))):
        raise ValueError("coupling arrays (t, theta_c) must be finite (is the orbit unbounded?)")
    if np.any(np.diff(tc) <= 0):
        raise ValueError("coupling times must increase strictly")
    return CubicSpline(tc, thc)


def _initial_twist(theta0, T, K0, thc0):
    if isinstance(theta0, str):
        if theta0 == "static":
            return T / K0 - thc0
        if theta0 == "rest":
            return 0.0
        raise ValueError(f"theta0 must be 'static', 'rest' or a number [rad], got {theta0!r}")
    return require_finite("theta0", theta0)


def _k0(p: TorsionParams, t_end: float) -> float:
    """K_s(0+)."""
    return float(system_stiffness(min(1e-9 * math.pi / p.omega, t_end / 2), p.omega, p.kt, p.kc, p.model))


def simulate(
    p: TorsionParams,
    t_end: float,
    coupling=None,
    theta0="static",
    dtheta0: float = 0.0,
    n_out: int = 4001,
    solver: Solver = _MAGNUS,
) -> TorsionResult:
    """Integrate J theta'' + C theta' + K_s(t) (theta + theta_c(t)) = T (1 - lambda sin wt) on [0, ``t_end``] s.

    Eq 6.6 when ``coupling`` is None; eq 6.11 (6.13 as intended) when ``coupling`` gives the bending-induced
    twist theta_c [rad] as a callable of t [s] or as sampled arrays (t, theta_c), which are interpolated by a
    cubic spline (see :func:`~drillcore.coupling.coupling_twist`).

    The torsional natural frequency omega_t = sqrt(K_t / J) is thousands of times the spindle frequency: the
    problem is stiff and lightly damped. Two integrators (``solver``, :class:`Solver`):

    * ``method="magnus"`` (default): a fourth-order Magnus exponential integrator with exact treatment of the
      forcing (:func:`~drillcore.numerics.magnus.magnus_steps`), step h <= ``step_factor`` / omega_t,
      with every half-revolution instant (where K_s jumps or kinks) and every output time a step boundary,
      and h <= 2 pi / (omega MIN_STEPS_PER_REV) so that a step never spans more than 1/128 of a revolution
      when omega_t is not >> omega. Fourth order in h for every model: the homogeneous propagator is exact
      for piecewise-constant stiffness, but the forcing is interpolated linearly over each step, so against
      :func:`simulate_exact` the error is ~2e-11 of theta at h omega_t = 1 (2e-10 at 2, 2e-9 at 4, 2e-8 at
      8; bilinear, 100 rpm); ~2e-8 at h omega_t = 1 for the half-sine model.
    * ``method="radau"``: scipy's Radau in scaled variables with the analytic Jacobian, segment by segment,
      ``max_step`` one ``steps_per_rev``-th of a revolution (the independent check; slower).

    theta0 = "static" (the twist under the mean torque, T / K_s(0+) - theta_c(0): the thesis's "initial
    displacement"), "rest" (0) or a number [rad]; dtheta0 [rad/s]; n_out output samples evenly spaced.
    """
    t_end = require_positive("t_end", t_end)
    n_out = require_int("n_out", n_out, minimum=2)
    dtheta0 = require_finite("dtheta0", dtheta0)
    thc = _coupling_callable(coupling)
    T = p.mean_torque
    t_out = np.linspace(0.0, t_end, n_out)
    theta_c_out = np.zeros(n_out) if thc is None else np.asarray(thc(t_out), dtype=float)
    if not np.all(np.isfinite(theta_c_out)):
        raise ValueError("theta_c(t) must be finite on [0, t_end]")
    th0 = _initial_twist(theta0, T, _k0(p, t_end), float(theta_c_out[0]))
    edges = switch_times(t_end, p.omega, p.model)
    if solver.method == "magnus":
        theta, dtheta, nsteps = run_magnus(p, t_out, edges, thc, (th0, dtheta0), solver.max_step(p))
    else:
        scale = max(abs(T) / p.kt, float(np.max(np.abs(theta_c_out))), abs(th0), 1e-300)
        theta, dtheta, nsteps = run_radau(p, t_out, edges, thc, (th0, dtheta0), solver, scale)
    qs = quasi_static(p, t_out, theta_c=None if thc is None else theta_c_out)
    return TorsionResult(
        p,
        t_out,
        theta,
        dtheta,
        p.stiffness(t_out),
        p.torque(t_out),
        theta_c_out,
        qs,
        thc is not None,
        solver.method,
        nsteps,
        len(edges) - 1,
        th0,
        solver,
    )


@dataclass(frozen=True, eq=False)
class Extremes:
    """Largest and smallest twist of a response, resolved through the ringing (see :func:`response_extremes`)."""

    max: float
    t_max: float
    min: float
    t_min: float
    t: np.ndarray  #: merged samples: the output grid plus the dense windows [s]
    theta: np.ndarray  #: theta at ``t`` [rad]

    def to_record(self) -> dict:
        return {"max_rad": self.max, "t_max_s": self.t_max, "min_rad": self.min, "t_min_s": self.t_min}


def response_extremes(
    p: TorsionParams,
    t_end: float,
    t_from: float = 0.0,
    coupling=None,
    theta0="static",
    n_out: int = 4001,
    solver: Solver = _MAGNUS,
) -> Extremes:
    """max and min of theta(t) on [t_from, t_end] of :func:`simulate`, not limited by the output spacing.

    The torsional ringing (period 2 pi / omega_t ~ 0.1 ms for the thesis drill) that follows every switch of
    the stiffness (bilinear: a jump; half-sine: a kink) and the start is far shorter than the output spacing,
    so sampled extremes alias. The response is re-integrated at ``solver.samples_per_period`` steps per period
    of sqrt((K_t + K_c)/J) over a window of ``solver.window_decays`` decay times 1/(zeta omega_t) after the
    start and every switch (the whole half cycle if undamped), and around the sampled extremes; each extreme
    is then refined by cubic Hermite interpolation (theta, theta') between the dense samples.
    ``Extremes.t, .theta`` hold the merged samples (the envelope of the ringing for a plot).
    """
    r = simulate(p, t_end, coupling=coupling, theta0=theta0, n_out=n_out, solver=solver)
    t_from = require_nonnegative("t_from", t_from)
    if t_from >= t_end:
        raise ValueError(f"t_from must be below t_end = {t_end} s, got {t_from!r}")
    kt, kc, J, C, omega = p.kt, p.kc, p.J, p.C, p.omega
    w_hi = math.sqrt((kt + kc) / J)
    dt = 2.0 * math.pi / w_hi / solver.samples_per_period
    zeta_t = C / (2.0 * math.sqrt(kt * J))
    edges = switch_times(t_end, omega, p.model)
    span = (
        math.pi / omega
        if zeta_t == 0.0
        else min(solver.window_decays / (zeta_t * r.natural_frequency), math.pi / omega)
    )
    windows = [(e, min(e + span, t_end)) for e in edges[:-1]]
    late = r.t >= t_from
    for k in (int(np.flatnonzero(late)[np.argmax(r.theta[late])]), int(np.flatnonzero(late)[np.argmin(r.theta[late])])):
        windows.append((float(r.t[max(k - 1, 0)]), float(r.t[min(k + 1, r.t.size - 1)])))
    osc = oscillator(p, _coupling_callable(coupling))
    tt, th, dth = dense_windows(osc, (r.t, r.theta, r.dtheta), merge_windows(windows), edges, dt)
    sel = np.flatnonzero(tt >= t_from)
    kmax, kmin = sel[np.argmax(th[sel])], sel[np.argmin(th[sel])]
    tmax, vmax = hermite_extreme(tt, th, dth, kmax, +1)
    tmin, vmin = hermite_extreme(tt, th, dth, kmin, -1)
    return Extremes(vmax, tmax, vmin, tmin, tt, th)


def simulate_exact(p: TorsionParams, t_end: float, theta0="static", dtheta0: float = 0.0, n_out: int = 4001):
    """Closed-form response of eq 6.6 for piecewise-constant stiffness ("linear", "bilinear"), uncoupled.

    On each half revolution K_s is constant, so theta = T/K + Im(-T lambda H e^{i w t})
    (H = 1 / (K - J w^2 + i C w)) plus the damped free vibration that matches theta and
    theta' at the segment start. Exact to rounding: the independent route for
    :func:`simulate`. Needs an underdamped system (zeta < 1 at every K_s).
    """
    t_end = require_positive("t_end", t_end)
    n_out = require_int("n_out", n_out, minimum=2)
    T, lam, omega, kt, kc, J, C, model = p.mean_torque, p.lam, p.omega, p.kt, p.kc, p.J, p.C, p.model
    if model == "half-sine":
        raise ValueError("simulate_exact needs piecewise-constant stiffness: model must be 'linear' or 'bilinear'")
    dtheta0 = require_finite("dtheta0", dtheta0)
    t_out = np.linspace(0.0, t_end, n_out)
    edges = switch_times(t_end, omega, model)
    th = _initial_twist(theta0, T, _k0(p, t_end), 0.0)
    th_start = th
    dth = dtheta0
    theta = np.empty(n_out)
    dtheta = np.empty(n_out)
    theta[0], dtheta[0] = th, dth

    def particular(t, K):
        H = 1.0 / (K - J * omega**2 + 1j * C * omega)
        e = np.exp(1j * omega * t)
        return T / K + np.imag(-T * lam * H * e), np.imag(-T * lam * H * 1j * omega * e)

    for a, b in zip(edges[:-1], edges[1:]):
        K = float(system_stiffness(0.5 * (a + b), omega, kt, kc, model))
        ws = math.sqrt(K / J)
        zeta = C / (2.0 * math.sqrt(K * J))
        if zeta >= 1.0:
            raise ValueError(f"simulate_exact needs an underdamped system, got zeta = {zeta:z.3g} at K = {K} Nm/rad")
        sig, wd = zeta * ws, ws * math.sqrt(1.0 - zeta**2)
        pa, pda = particular(a, K)
        A = th - pa
        B = (dth - pda + sig * A) / wd

        def state(t, a=a, sig=sig, wd=wd, K=K, A=A, B=B):  # this segment's constants, bound
            tau = np.asarray(t) - a
            e = np.exp(-sig * tau)
            c, s = np.cos(wd * tau), np.sin(wd * tau)
            pt, pd = particular(t, K)
            return pt + e * (A * c + B * s), pd + e * ((-sig * A + wd * B) * c + (-sig * B - wd * A) * s)

        sel = (t_out > a) & (t_out <= b)
        if np.any(sel):
            theta[sel], dtheta[sel] = state(t_out[sel])
        th, dth = (float(v) for v in state(b))
    return TorsionResult(
        p,
        t_out,
        theta,
        dtheta,
        p.stiffness(t_out),
        p.torque(t_out),
        np.zeros(n_out),
        quasi_static(p, t_out),
        False,
        "exact",
        0,
        len(edges) - 1,
        th_start,
        None,
    )
