"""The bending-torsion coupling of chapter 6 (section 6.5, eqs 6.8-6.14): the chapter-4 orbit turned into the
twist theta_c = S / R (eqs 6.9-6.10) and fed to eq 6.11, beside the same run without it.

The coupling is one-way (the text: "twisting does not induce any additional lateral displacement"), so the
orbit (:func:`drillcore.orbit.simulate`, non-dimensional: X = x delta, t = tau / omega_n) is simulated once.
:func:`simulate_coupled` returns a :class:`CoupledResult`, which draws the figures 6.10-6.21 and measures the
claim of sections 6.6-6.7 (:meth:`CoupledResult.summary`, :func:`coupling_difference`).
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from .. import orbit
from ..numerics.axes import axes_or_new, axes_row_or_new
from ..numerics.magnus import ForcedOscillator
from ..params import THESIS_DRILL, require_nonnegative, require_positive, rpm_to_rad_s
from ..torsion.integrators import dense_windows, merge_windows, stiffness_fun, switch_times
from ..torsion.parameters import Solver, TorsionParams
from ..torsion.vibration import TorsionResult, simulate

__all__ = [
    "coupling_twist",
    "coupling_callable",
    "CoupledInputs",
    "CoupledResult",
    "COUPLED_LAYOUT",
    "simulate_coupled",
    "CouplingDifference",
    "coupling_difference",
    "round_up_2sf",
    "CouplingSummary",
    "coupling_table",
]

_MAGNUS = Solver()
#: plotting.figure keywords of each kind of coupled-result figure (:meth:`CoupledResult.plot`)
COUPLED_LAYOUT = {
    "trajectory": {"figsize": (6.4, 6.0)},
    "locus": {"figsize": (6.4, 6.2)},
    "uncoupled": {},
    "coupled": {},
    "overlap": {"nrows": 2, "sharex": True, "figsize": (6.4, 5.6), "gridspec_kw": {"height_ratios": [2, 1]}},
}
TAU_TRANSIENT_DECAYS = 14.0  #: the lip locus is drawn after this many decay times 1/xi of the start-up


def coupling_twist(orbit_result, orbit_params, radius: float = THESIS_DRILL.diameter / 2.0):
    """Bending-induced twist theta_c = S / R (eqs 6.9, 6.10) from a chapter-4 orbit.

    The orbit is non-dimensional (x = X / delta, tau = omega_n t; eqs 4.25, 4.28), so
    t = tau / omega_n, S = delta sqrt(x^2 + y^2) and theta_c = S / R with R the drill
    radius [m]. Returns (t [s], theta_c [rad]).
    """
    radius = require_positive("radius", radius)
    tau = np.asarray(orbit_result.tau, dtype=float)
    x = np.asarray(orbit_result.x, dtype=float)
    y = np.asarray(orbit_result.y, dtype=float)
    t = tau / float(orbit_params.omega_n)
    S = float(orbit_params.delta) * np.hypot(x, y)
    return t, S / radius


def coupling_callable(orbit_result, orbit_params, radius: float = THESIS_DRILL.diameter / 2.0):
    """theta_c(t) = delta |z(omega_n t)| / R as a callable of t [s].

    Exact when the orbit result has ``evaluate(tau)`` (:class:`drillcore.orbit.OrbitResult`:
    closed-form free flight, Runge-Kutta continuous extension in contact); otherwise cubic
    splines of the sampled x(t), y(t) (the components rather than |z|, which has a corner
    whenever the orbit passes close to the hole centre; with 4 orbit samples per unit tau the
    spline error is a few 1e-6 of max theta_c, i.e. ~5e-9 rad, more than the inertial
    excursions :func:`coupling_difference` measures).
    """
    radius = require_positive("radius", radius)
    k = float(orbit_params.delta) / radius
    if callable(getattr(orbit_result, "evaluate", None)):
        wn = float(orbit_params.omega_n)
        tau_stop = float(getattr(orbit_result, "tau_stop", np.inf))

        def exact(tt):
            tau = np.minimum(np.asarray(tt, dtype=float) * wn, tau_stop)
            return k * np.abs(orbit_result.evaluate(tau)[0]).reshape(np.shape(tt))

        return exact
    t = np.asarray(orbit_result.tau, dtype=float) / float(orbit_params.omega_n)
    x = np.asarray(orbit_result.x, dtype=float)
    y = np.asarray(orbit_result.y, dtype=float)
    if t.size < 4 or not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError("the orbit must have >= 4 finite samples to interpolate theta_c")
    sx, sy = CubicSpline(t, x), CubicSpline(t, y)
    return lambda tt: k * np.hypot(sx(tt), sy(tt))


@dataclass(frozen=True)
class CoupledInputs:
    """What :func:`simulate_coupled` ran: the torsional parameters (at the orbit's spindle speed), the span,
    the lip radius, the orbit's parameters, the output samples and the solver."""

    params: TorsionParams
    t_end: float  #: [s]
    radius: float  #: R in theta_c = S / R [m]
    orbit_params: object  #: :class:`drillcore.orbit.OrbitParams`
    n_out: int
    solver: Solver

    def to_record(self) -> dict:
        p = self.orbit_params
        return {
            **self.params.to_record(),
            "t_end_s": self.t_end,
            "radius_m": self.radius,
            "rpm": p.rpm,
            "force_N": p.force,
            "lam": p.lam,
        }


@dataclass(frozen=True, eq=False)
class CoupledResult:
    """The orbit (chapter 4), and the torsional response with and without the coupling."""

    orbit: object  #: :class:`drillcore.orbit.OrbitResult`
    coupled: TorsionResult | None  #: None when the orbit is unbounded
    uncoupled: TorsionResult
    t_c: np.ndarray  #: orbit sample times [s]
    theta_c: np.ndarray  #: theta_c at t_c [rad]
    bounded: bool
    inputs: CoupledInputs

    def to_record(self) -> dict:
        """The inputs, whether the orbit stayed bounded, its largest |z|, and both torsional responses."""
        return {
            "inputs": self.inputs.to_record(),
            "bounded": self.bounded,
            "max_r": self.max_r,
            "max_theta_c_rad": float(np.max(self.theta_c)),
            "uncoupled": self.uncoupled.to_record(),
            "coupled": None if self.coupled is None else self.coupled.to_record(),
        }

    @property
    def max_r(self) -> float:
        """Largest sampled |z| = S / delta of the orbit."""
        return float(np.max(np.hypot(self.orbit.x, self.orbit.y)))

    def case(self) -> str:
        p = self.inputs.orbit_params
        return f"N = {p.rpm:zg} rpm, F = {p.force:zg} N, λ = {p.lam:zg}"

    def _locus(self):

        p, R = self.inputs.orbit_params, self.inputs.radius
        tau_cut = TAU_TRANSIENT_DECAYS / p.xi
        loc = orbit.lip_locus(self.orbit, self.orbit.tau[self.orbit.tau > tau_cut], radius=R)
        return tau_cut, loc

    def figure_note(self, kind: str, torque: str = "torque type A") -> str:
        """The second title line of a :meth:`plot` figure (``torque`` names the torque type)."""
        p, model = self.inputs.orbit_params, self.inputs.params.model
        if kind == "trajectory":
            revs = self.inputs.t_end * p.rpm / 60.0
            return f"{self.case()}; τ = 0–{self.orbit.tau[-1]:z.0f} ({revs:zg} revolutions)"
        if kind == "locus":
            tau_cut, loc = self._locus()
            return (
                f"{self.case()}; t > {tau_cut / p.omega_n:z.2f} s;\n"
                f"largest radial deviation {1e6 * np.max(np.abs(loc.deviation)):z.3f} µm"
            )
        if kind in ("uncoupled", "coupled"):
            how = "no coupling" if kind == "uncoupled" else "with coupling"
            return f"{torque}, {model} stiffness, {how}, N = {p.rpm:zg} rpm"
        if kind == "overlap":
            return f"{self.case()}; {torque}, {model} stiffness"
        raise ValueError(f"kind must be one of {tuple(COUPLED_LAYOUT)}, got {kind!r}")

    def plot(self, ax=None, kind: str = "trajectory") -> None:
        """Draw one figure kind of :data:`COUPLED_LAYOUT` on ``ax`` (a pair of axes for "overlap"; None: a new
        figure's)."""
        if kind != "trajectory" and not self.bounded:
            raise ValueError(f"the orbit is unbounded: no {kind} figure (check CoupledResult.bounded)")
        if kind == "trajectory":
            self.plot_trajectory(ax)
        elif kind == "locus":
            self.plot_lip_locus(ax)
        elif kind in ("uncoupled", "coupled"):
            r = self.coupled if kind == "coupled" else self.uncoupled
            r.plot_theta(ax, color="tab:red" if kind == "coupled" else "tab:blue", label=f"θ(t), {kind}")
        elif kind == "overlap":
            self.plot_overlap(ax)
        else:
            raise ValueError(f"kind must be one of {tuple(COUPLED_LAYOUT)}, got {kind!r}")

    def plot_trajectory(self, ax=None) -> None:
        """Figures 6.10, 6.15, 6.18: the centre orbit (x, y) = (X, Y)/delta with the wall, drawn as chapter 4
        draws its orbits (:meth:`drillcore.orbit.OrbitResult.plot_trajectory`)."""
        ax = axes_or_new(ax)
        self.orbit.plot_trajectory(ax)

    def plot_lip_locus(self, ax=None) -> float:
        """Figures 6.11, 6.16, 6.19: both lips' radial deviation from R = D/2 after the start-up transient
        (14 decay times 1/xi), drawn as chapter 4 draws its loci
        (:meth:`drillcore.orbit.OrbitResult.plot_lip_locus`); returns the magnification."""
        ax = axes_or_new(ax)

        tau_cut = TAU_TRANSIENT_DECAYS / self.inputs.orbit_params.xi
        return self.orbit.plot_lip_locus(ax, radius=self.inputs.radius, lip_angle=orbit.LIP_ANGLE, t0=tau_cut)

    def plot_overlap(self, axs=None) -> None:
        """Figures 6.14, 6.17, 6.20, 6.21 on a pair of axes: theta with and without the coupling (top), their
        difference against -theta_c (bottom) [mrad]."""
        a1, a2 = axes_row_or_new(axs, 2)
        u, c = self.uncoupled, self.coupled
        a1.plot(u.t, 1e3 * u.theta, color="tab:blue", lw=1.1, label="uncoupled (eq 6.6)")
        a1.plot(c.t, 1e3 * c.theta, color="tab:red", lw=1.1, label="coupled (eq 6.11)")
        a1.set_ylabel("θ [mrad]")
        a1.legend(loc="lower right", fontsize=7.5)
        a2.plot(c.t, 1e3 * (c.theta - u.theta), color="k", lw=1, label="θ_coupled − θ_uncoupled")
        a2.plot(c.t, -(1e3 * c.theta_c), "--", color="tab:orange", lw=1, label="−θ_c = −S/R")
        a2.axhline(0, color="0.6", lw=0.8)
        a2.set_xlabel("time t [s]")
        a2.set_ylabel("difference [mrad]")
        a2.legend(loc="lower right", fontsize=7.5)

    def summary(self, t_from: float = 0.02) -> CouplingSummary:
        """The claim of sections 6.6-6.7 measured after ``t_from`` [s] (:class:`CouplingSummary`)."""
        p = self.inputs.orbit_params
        if not self.bounded:
            return CouplingSummary(p.rpm, p.force, p.lam, False)
        c, u = self.coupled, self.uncoupled
        late = c.t > t_from
        d = (c.theta - u.theta)[late]
        return CouplingSummary(
            p.rpm,
            p.force,
            p.lam,
            True,
            self.max_r,
            1e3 * float(np.max(c.theta_c)),
            1e3 * float(d.min()),
            float(-d.mean() / u.theta[late].mean()),
            coupling_difference(self, t_from=t_from),
        )


def simulate_coupled(
    params: TorsionParams,
    orbit_params,
    t_end: float,
    radius: float = THESIS_DRILL.diameter / 2.0,
    n_out: int = 4001,
    warn: bool = True,
    solver: Solver = _MAGNUS,
) -> CoupledResult:
    """The coupled model of section 6.5: eqs 4.40/4.41 (the orbit) with eq 6.11.

    The orbit is simulated once by :func:`drillcore.orbit.simulate` over tau_end = omega_n t_end (the drill
    starting at rest at the hole centre), turned into theta_c(t) = S / R by :func:`coupling_callable`, and fed
    to :func:`~drillcore.torsion.vibration.simulate`. The spindle speed of the torsional model is the orbit's
    (``orbit_params.rpm``, replacing ``params.omega``); ``params.lam`` is the torque's fluctuation factor (the
    orbit's force modulation is ``orbit_params.lam``). An unbounded orbit (chapter 4: friction-driven whirl)
    gives ``coupled = None`` and ``bounded = False``, with one RuntimeWarning (``warn=False``: none).
    """

    t_end = require_positive("t_end", t_end)
    wn = float(orbit_params.omega_n)
    n_orbit = max(2001, int(math.ceil(solver.orbit_samples_per_tau * wn * t_end)) + 1)
    res = orbit.simulate(orbit_params, wn * t_end, n_out=n_orbit, warn=False)
    bounded = bool(getattr(res, "bounded", True))
    p = params.replace(omega=float(rpm_to_rad_s(orbit_params.rpm)))
    unc = simulate(p, t_end, n_out=n_out, solver=solver)
    inputs = CoupledInputs(p, t_end, require_positive("radius", radius), orbit_params, n_out, solver)
    if not bounded and warn:
        warnings.warn(
            f"the orbit is unbounded ({orbit_params}): theta_c grows without limit, so the "
            "coupled torsional response is not computed",
            RuntimeWarning,
            stacklevel=2,
        )
    t_c, th_c = coupling_twist(res, orbit_params, radius)
    if not bounded:
        return CoupledResult(res, None, unc, t_c, th_c, False, inputs)
    cpl = simulate(p, t_end, coupling=coupling_callable(res, orbit_params, radius), n_out=n_out, solver=solver)
    return CoupledResult(res, cpl, unc, t_c, th_c, True, inputs)


@dataclass(frozen=True)
class CouplingDifference:
    """theta_coupled - theta_uncoupled = d(t) after ``t_from``, resolved on a dense grid (SI, rad)."""

    bound: float  #: max |d + theta_c|: how closely d follows -theta_c
    excursion: float  #: max d (> 0: the coupled twist exceeds the uncoupled one there)
    t_excursion: float  #: where [s]
    theta_c_at_excursion: float
    n_positive: int  #: dense samples with d > 0
    min: float  #: min d
    dt: float  #: spacing of the dense windows [s]
    n_windows: int  #: centre passages (local minima of theta_c) resolved

    @property
    def always_smaller(self) -> bool:
        return self.excursion < 0.0

    def to_record(self) -> dict:
        return {**dataclasses.asdict(self), "always_smaller": self.always_smaller}


def coupling_difference(
    cr: CoupledResult, t_from: float = 0.02, dt: float = 1e-6, half_window: float = 2e-4
) -> CouplingDifference:
    """The coupled-minus-uncoupled twist d(t) of a :func:`simulate_coupled` run, on a dense grid.

    By linearity d obeys J d'' + C_d d' + K_s(t) d = -K_s(t) theta_c(t) (eq 6.11 minus eq 6.6), whatever
    the torque, so it is integrated directly (:func:`~drillcore.torsion.vibration.simulate` with T = 0,
    from d(0) = -theta_c(0)) at the Magnus step spacing 1/omega_t, with the exact theta_c of the orbit, then
    re-integrated at ``dt`` over +-``half_window`` around every local minimum of theta_c after ``t_from`` -
    the orbit's passes near the hole centre, where theta_c is smallest and most sharply curved and the
    inertial term (J theta_c'' + C_d theta_c')/K_s can exceed theta_c. Quasi-statically d = -theta_c.
    """
    if not cr.bounded:
        raise ValueError("the orbit is unbounded: there is no coupled response (check CoupledResult.bounded)")
    a = cr.inputs
    p = a.params
    t_from = require_nonnegative("t_from", t_from)
    dt = require_positive("dt", dt)
    half_window = require_positive("half_window", half_window)
    thc = coupling_callable(cr.orbit, a.orbit_params, a.radius)
    n_mid = int(math.ceil(a.t_end * p.natural_frequency)) + 1
    d = simulate(p.replace(mean_torque=0.0, lam=0.0), a.t_end, coupling=thc, n_out=n_mid)
    late = np.flatnonzero(d.t >= t_from)
    th = d.theta_c
    mins = [k for k in late[1:-1] if th[k] <= th[k - 1] and th[k] < th[k + 1]]
    windows = merge_windows([(max(d.t[k] - half_window, 0.0), min(d.t[k] + half_window, a.t_end)) for k in mins])
    Kf = stiffness_fun(p.omega, p.kt, p.kc, p.model)
    osc = ForcedOscillator(Kf, lambda t: -Kf(t) * np.asarray(thc(t), dtype=float), p.J, p.C)
    edges = switch_times(a.t_end, p.omega, p.model)
    tt, dd, _ = dense_windows(osc, (d.t, d.theta, d.dtheta), windows, edges, dt)
    sel = tt >= t_from
    tt, dd = tt[sel], dd[sel]
    tc = np.asarray(thc(tt), dtype=float)
    # the first instant within 1e-6 of the maximum (relative; at least rounding of the largest |d|): in the
    # periodic state the maximum recurs every revolution, and which recurrence np.argmax picks would depend on
    # the last bits of the arithmetic
    top = dd.max()
    k = int(np.flatnonzero(dd >= top - max(1e-6 * abs(top), 1e-12 * np.abs(dd).max()))[0])
    return CouplingDifference(
        float(np.max(np.abs(dd + tc))),
        float(dd[k]),
        float(tt[k]),
        float(tc[k]),
        int(np.count_nonzero(dd > 0)),
        float(dd.min()),
        dt,
        len(windows),
    )


def round_up_2sf(x: float) -> float:
    """``x`` rounded up (away from 0) to two significant figures: the printed bounds of the coupling claim."""
    if x == 0:
        return 0.0
    e = math.floor(math.log10(abs(x))) - 1
    return math.copysign(math.ceil(abs(x) / 10**e) * 10**e, x)


@dataclass(frozen=True)
class CouplingSummary:
    """One coupled case measured (sections 6.6-6.7): is the coupled twist smaller than the uncoupled one?"""

    rpm: float
    force_N: float
    lam: float
    bounded: bool
    max_r: float = math.nan  #: largest |z| of the orbit (< 1: no wall contact)
    max_theta_c_mrad: float = math.nan
    diff_min_mrad: float = math.nan  #: min of theta_coupled - theta_uncoupled (sampled, after t_from)
    mean_shift_relative: float = math.nan  #: -mean difference / mean uncoupled twist
    difference: CouplingDifference | None = None  #: the dense measurement (:func:`coupling_difference`)

    @property
    def always_smaller(self) -> bool:
        return bool(self.difference.always_smaller)

    @property
    def verdict(self) -> str:
        cd = self.difference
        return f"smaller by θ_c to within |Δθ + θ_c| ≤ {round_up_2sf(cd.bound):z.1e} rad" + (
            "; at every instant (dense check)"
            if self.always_smaller
            else f"; not strictly at centre passages (+{round_up_2sf(cd.excursion):z.1e} rad)"
        )

    def to_record(self) -> dict:
        head = {"rpm": self.rpm, "force_N": self.force_N, "lam": self.lam, "bounded": self.bounded}
        if not self.bounded:
            return head
        cd = self.difference
        return {
            **head,
            "max_r": self.max_r,
            "max_theta_c_mrad": self.max_theta_c_mrad,
            "diff_min_mrad": self.diff_min_mrad,
            "bound_rad": cd.bound,
            "excursion_rad": cd.excursion,
            "t_excursion_s": cd.t_excursion,
            "theta_c_at_excursion_rad": cd.theta_c_at_excursion,
            "n_positive_dense": cd.n_positive,
            "always_smaller": self.always_smaller,
            "verdict": self.verdict,
            "mean_shift_relative": self.mean_shift_relative,
        }

    def row(self, number: str) -> str:
        head = f"{number:>5s} {self.rpm:z5.0f} {self.force_N:z6.2f} {self.lam:z4.1f}"
        if not self.bounded:
            return f"{head}  unbounded orbit: no coupled response"
        cd = self.difference
        return (
            f"{head} {self.max_r:z6.3f} {self.max_theta_c_mrad:z14.5f} {self.diff_min_mrad:z14.5f} "
            f"{round_up_2sf(cd.bound):z16.1e} {cd.excursion:+z13.1e} {1e3 * cd.t_excursion:z10.2f} "
            f"{cd.theta_c_at_excursion:z15.1e} {100 * self.mean_shift_relative:z10.2f}%"
        )


def coupling_table(summaries: dict) -> str:
    """{figure number: :class:`CouplingSummary`} as a table, then one verdict line per bounded case and the
    overall line (the bound over all cases, how many strictly smaller, the mean shifts)."""
    lines = [
        f"{'fig':>5s} {'N':>5s} {'F [N]':>6s} {'λ':>4s} {'max r':>6s} {'max θc [mrad]':>14s} {'Δθ min [mrad]':>14s} "
        f"{'|Δθ+θc| ≤ [rad]':>16s} {'max Δθ [rad]':>13s} {'at t [ms]':>10s} {'θc there [rad]':>15s} {'mean shift':>11s}"
    ]
    lines += [s.row(n) for n, s in summaries.items()]
    ok = {n: s for n, s in summaries.items() if s.bounded}
    lines += [f"fig {n}: {s.verdict}" for n, s in ok.items()]
    if ok:
        lines.append(
            "coupled twist after 20 ms: smaller than uncoupled by θ_c to within "
            f"{round_up_2sf(max(s.difference.bound for s in ok.values())):z.1e} rad; strictly smaller at every "
            f"instant in {sum(s.always_smaller for s in ok.values())} of {len(ok)} cases; mean shift "
            + ", ".join(f"{100 * s.mean_shift_relative:z.2f} % (fig {n})" for n, s in ok.items())
        )
    return "\n".join(lines)
