"""The chapter-6 response studies: figures 6.2-6.9 and B6.1, and the claims of section 6.4 measured.

:func:`response_study` runs eq 6.6 for two torque types (lambda_A > lambda_B) with the linear and a nonlinear
stiffness and resolves each response's extremes through the ringing; :class:`ResponseStudy` draws figures
6.6-6.9, writes the section-6.4 claims (peak suppression against its quasi-static formula, the theta-dot
reading, the quasi-static limit) and the phase lag. :func:`ringing_study` is figure B6.1 (beyond the thesis):
the bilinear step rings at every switch. :func:`plot_stiffness` and :func:`plot_torque` are figures 6.2-6.5.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..numerics.axes import axes_or_new, axes_row_or_new
from .parameters import TorsionParams
from .stiffness import natural_frequency
from .vibration import Extremes, TorsionResult, quasi_static, quasi_static_peak_suppression, response_extremes, simulate

__all__ = [
    "plot_stiffness",
    "plot_torque",
    "ResponseClaim",
    "ResponseStudy",
    "response_study",
    "RingingStudy",
    "ringing_study",
]


def _half_revolutions(p: TorsionParams, t_end: float) -> int:
    return int(math.floor(t_end * p.omega / math.pi + 1e-9))


def plot_stiffness(ax, p: TorsionParams, t) -> None:
    """Figures 6.2, 6.3: K_s(t) of ``p.model`` on ``t`` [s] (the half sine also as eq 6.5 prints it, dashed),
    a thin line at every half revolution."""
    ax.plot(t, p.stiffness(t), label=f"K_s(t), {p.model}")
    if p.model == "half-sine":
        ax.plot(
            t,
            p.stiffness(t, as_printed=True),
            "--",
            color="0.5",
            lw=1,
            label="eq 6.5 as printed: K_t + K_c sin ωt (falls)",
        )
    for k in range(1, _half_revolutions(p, t[-1]) + 1):
        ax.axvline(k * math.pi / p.omega, color="0.85", lw=0.8, zorder=0)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("system torsional stiffness K_s [Nm/rad]")
    ax.legend(loc="lower right", fontsize=8)


def plot_torque(ax, p: TorsionParams, t, name: str, top: float) -> None:
    """Figures 6.4, 6.5: the torque T (1 - lambda sin wt) of torque type ``name`` and its mean, 0..``top`` N m."""
    ax.plot(t, p.torque(t), label=f"type {name}: T (1 − {p.lam:z.2f} sin ωt)")
    ax.axhline(p.mean_torque, color="0.5", ls="--", lw=1, label="mean cutting torque T")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("torque [N m]")
    ax.set_ylim(0, top)
    ax.legend(loc="lower right", fontsize=8)


@dataclass(frozen=True)
class ResponseClaim:
    """Section 6.4 for one torque type and stiffness model: extremes, peak suppression, quasi-static limit."""

    torque_type: str
    model: str
    max_mrad: float
    min_mrad: float
    mean_mrad: float
    peak_suppression: float  #: 1 - max theta / max theta(linear), extremes resolved through the ringing
    peak_suppression_quasi_static: float  #: its quasi-static formula (phase reading)
    peak_suppression_quasi_static_rate_reading: float  #: the same with K_c engaged by the sign of theta-dot
    quasi_static_deviation: float  #: max |theta - theta_qs| / max |theta_qs| after the start

    def to_record(self) -> dict:
        return {
            "max_mrad": self.max_mrad,
            "min_mrad": self.min_mrad,
            "mean_mrad": self.mean_mrad,
            "peak_suppression": self.peak_suppression,
            "peak_suppression_quasi_static": self.peak_suppression_quasi_static,
            "peak_suppression_quasi_static_rate_reading": self.peak_suppression_quasi_static_rate_reading,
            "quasi_static_deviation": self.quasi_static_deviation,
        }

    def row(self) -> str:
        return (
            f"{self.torque_type:>4s} {self.model:>9s} {self.max_mrad:z13.5f} {self.min_mrad:z13.5f} "
            f"{self.mean_mrad:z14.5f} {100 * self.peak_suppression:z8.2f}% "
            f"{100 * self.peak_suppression_quasi_static:z8.2f}% {self.quasi_static_deviation:z14.2e} "
            f"{100 * self.peak_suppression_quasi_static_rate_reading:z13.2f}%"
        )


@dataclass(frozen=True, eq=False)
class ResponseStudy:
    """Eq 6.6 for each torque type (``lams``: name -> lambda) with the linear and the ``model`` stiffness."""

    params: TorsionParams  #: the common parameters (its lam and model are replaced per run)
    lams: dict  #: torque type -> lambda (e.g. {"A": 0.5, "B": 0.2})
    model: str  #: the nonlinear model
    t_end: float
    responses: dict  #: (type, model) -> TorsionResult
    extremes: dict  #: (type, model) -> Extremes

    @property
    def models(self) -> tuple[str, str]:
        return ("linear", self.model)

    @property
    def decay(self) -> float:
        """1 / (zeta omega_t) [s], or the span when undamped."""
        return self.params.decay_time if self.params.zeta > 0 else self.t_end

    def response(self, torque_type: str, model: str) -> TorsionResult:
        return self.responses[torque_type, model]

    def plot_response(self, ax=None, torque_type: str = "A", model: str = "linear") -> None:
        """Figures 6.6-6.9 (:meth:`TorsionResult.plot_response`, the linear response thin beside a nonlinear one)."""
        ax = axes_or_new(ax)
        linear = None if model == "linear" else self.responses[torque_type, "linear"]
        self.responses[torque_type, model].plot_response(ax, linear)

    def claim(self, torque_type: str, model: str) -> ResponseClaim:
        r, e = self.responses[torque_type, model], self.extremes[torque_type, model]
        decay = self.decay
        clear = min(20 * decay, 0.05 * self.t_end) if model == "bilinear" else None
        dev = r.quasi_static_deviation(min(20 * decay, 0.1 * self.t_end), clear)
        p = self.params.replace(lam=self.lams[torque_type], model=model)
        return ResponseClaim(
            torque_type,
            model,
            1e3 * e.max,
            1e3 * e.min,
            1e3 * float(r.theta.mean()),
            1.0 - e.max / self.extremes[torque_type, "linear"].max,
            quasi_static_peak_suppression(p),
            quasi_static_peak_suppression(p, engage="rate"),
            dev,
        )

    def claims(self) -> list[ResponseClaim]:
        return [self.claim(typ, m) for typ in self.lams for m in self.models]

    @property
    def phase_lag(self) -> float:
        """arg(K_t - J omega^2 + i C_d omega) [rad]: the lag of the linear response behind the torque."""
        p = self.params
        return float(np.angle(p.kt - p.J * p.omega**2 + 1j * p.C * p.omega))

    def table(self) -> str:
        """The claims, one row per run, and the phase lag."""
        head = (
            f"{'type':>4s} {'model':>9s} {'max θ [mrad]':>13s} {'min θ [mrad]':>13s} {'mean θ [mrad]':>14s} "
            f"{'peak cut':>9s} {'expected':>9s} {'max |θ-θqs|/θ':>14s} {'θ̇-reading qs':>14s}"
        )
        p, lag = self.params, self.phase_lag
        tail = (
            f"phase lag of the linear response: {math.degrees(lag):z.3e} deg = {lag / p.omega:z.3e} s "
            f"(2 zeta omega/omega_t = {2 * p.zeta * p.omega / p.natural_frequency:z.3e} rad): invisible on a "
            f"{self.t_end:z.2f} s plot"
        )
        if self.model == "bilinear":
            tail += (
                "\nbilinear: the peak is the overshoot of the ringing after a switch, not the quasi-static peak at 3π/2"
            )
        return "\n".join([head, *(c.row() for c in self.claims()), tail])

    def to_record(self) -> dict:
        """section_6_4 ({"<type>_<model>": claim}), phase_lag_rad, phase_lag_s."""
        return {
            "section_6_4": {f"{c.torque_type}_{c.model}": c.to_record() for c in self.claims()},
            "phase_lag_rad": self.phase_lag,
            "phase_lag_s": self.phase_lag / self.params.omega,
        }


def response_study(p: TorsionParams, lams: dict, model: str, t_end: float, n_out: int = 4001) -> ResponseStudy:
    """Simulate eq 6.6 and resolve its extremes for every torque type of ``lams`` with the linear and ``model``
    stiffness (:class:`ResponseStudy`)."""
    responses, extremes = {}, {}
    for typ, lam in lams.items():
        for m in ("linear", model):
            q = p.replace(lam=lam, model=m)
            responses[typ, m] = simulate(q, t_end, n_out=n_out)
            extremes[typ, m] = response_extremes(q, t_end, n_out=n_out)
    return ResponseStudy(p, dict(lams), model, t_end, responses, extremes)


@dataclass(frozen=True, eq=False)
class RingingStudy:
    """Figure B6.1: the bilinear response over the span with every switch resolved, and the first switch."""

    params: TorsionParams  #: bilinear
    t_end: float
    span: Extremes  #: the whole span, extremes and dense samples
    zoom: TorsionResult  #: from 0 to the first switch at omega t = pi and 8 decay times after it
    after_switch: Extremes  #: extremes after the first switch
    decay: float  #: 1 / (zeta omega_t) [s]

    def to_record(self) -> dict:
        """The span's extremes and the lowest twist after the first switch [rad]."""
        return {"span": self.span.to_record(), "after_switch": self.after_switch.to_record(), "decay_s": self.decay}

    @property
    def t_switch(self) -> float:
        return math.pi / self.params.omega

    def note(self, label: str = "type A") -> str:
        p = self.params
        rpm = p.omega * 60.0 / (2.0 * math.pi)
        f_t = p.natural_frequency / 2 / math.pi
        f_hi = natural_frequency(p.kt + p.kc, p.J) / 2 / math.pi
        return (
            f"{label}, N = {rpm:zg} rpm; ringing at {f_t / 1e3:z.2f} kHz (K_t) and "
            f"{f_hi / 1e3:z.2f} kHz (K_t + K_c), decay time 2J/C_d = {1e3 * self.decay:z.2f} ms"
        )

    def plot(self, axs=None) -> None:
        """On a pair of axes: left, theta over the span with its quasi-static limit; right, the first switch at
        omega t = pi."""
        a1, a2 = axes_row_or_new(axs, 2)
        p, eb, zoom, t_sw = self.params, self.span, self.zoom, self.t_switch
        a1.plot(eb.t, 1e3 * eb.theta, lw=0.6, label="θ(t), bilinear (switches resolved)")
        a1.plot(eb.t, 1e3 * quasi_static(p, eb.t), "--", color="tab:orange", lw=0.9, label="quasi-static")
        n_sw = _half_revolutions(p, self.t_end)
        a1.plot([], [], " ", label=f"{n_sw} switches; max {1e3 * eb.max:z.2f}, min {1e3 * eb.min:z.2f} mrad")
        a1.set_xlabel("time t [s]")
        a1.set_ylabel("θ [mrad]")
        a1.legend(loc="lower right", fontsize=7.5)
        w = zoom.t > t_sw - 0.15 * (8 * self.decay)
        a2.plot(1e3 * (zoom.t[w] - t_sw), 1e3 * zoom.theta[w], lw=0.9)
        a2.plot(1e3 * (zoom.t[w] - t_sw), 1e3 * zoom.quasi_static[w], "--", color="tab:orange", lw=0.9)
        a2.set_xlabel("time after the switch at ωt = π [ms]")
        a2.set_ylabel("θ [mrad]")

    def table(self) -> str:
        p, eb = self.params, self.span
        jump = p.mean_torque * (1 - p.lam * math.sin(math.pi)) * (1 / p.kt - 1 / (p.kt + p.kc))
        over = self.zoom.quasi_static[-1] - self.after_switch.min
        return (
            f"quasi-static jump at the switch {1e3 * jump:z.4f} mrad; overshoot below the new level "
            f"{1e3 * over:z.4f} mrad; over the span, with every switch resolved: max {1e3 * eb.max:z.4f} mrad at "
            f"t = {eb.t_max:z.4f} s, min {1e3 * eb.min:z.4f} mrad at t = {eb.t_min:z.4f} s"
        )


def ringing_study(p: TorsionParams, t_end: float, decay: float, n_out: int = 4001) -> RingingStudy:
    """Figure B6.1 for ``p`` with the bilinear stiffness over [0, ``t_end``]; the zoom spans 8 ``decay`` times
    after the first switch (:class:`RingingStudy`)."""
    q = p.replace(model="bilinear")
    eb = response_extremes(q, t_end, n_out=n_out)
    t_sw = math.pi / q.omega
    span = 8 * decay
    zoom = simulate(q, t_sw + span, n_out=int(400 * (t_sw + span) / span) + 1)
    zx = response_extremes(q, t_sw + span, t_from=t_sw, n_out=zoom.t.size)
    return RingingStudy(q, t_end, eb, zoom, zx, decay)
