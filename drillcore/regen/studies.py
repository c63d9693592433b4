"""The studies of the regenerative drill a notebook shows: the time domain against the linear prediction, and the
two lobing mechanisms side by side.

:func:`linear_checks` runs the linear equation (no wall, no imbalance) from a small offset at a few speeds just past
the stability boundary and measures on the orbit what :func:`~drillcore.regen.stability` predicts: the growth per
revolution (2 ln rho_s), the whirl's signed frequency (the largest component of z, :meth:`RegenResult.whirl_spectrum`)
and the lobes of the hole it cuts (:func:`drillcore.orbit.hole_metrics` of the last revolution, against
:func:`~drillcore.regen.hole_lobes`).

:func:`compare_mechanisms` cuts, at each speed, the thesis model's hole (eqs 4.40/4.41 with Basile's modulated force,
lambda as given, and at lambda = 0) and the regenerative model's (the same drill, force and wall, lambda = 0: no lobe
count assumed), the latter from the centred drill's own instability: the last full revolution before the drill first
reaches the wall, i.e. the hole the growing whirl cuts while the model is still the linear one the prediction
describes. After that revolution the wall's friction takes over (the thesis's friction-driven whirl, discrepancy 4.5);
whether the orbit stays in the hole is reported, not used.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from .. import orbit
from ..numerics.axes import axes_or_new
from ..params import MM, require_int, require_positive
from .chart import stability_boundary, values
from .integrate import simulate
from .linear import LinearStability, stability
from .params import RegenParams

__all__ = [
    "LinearCheck",
    "linear_checks",
    "MechanismRow",
    "MechanismComparison",
    "compare_mechanisms",
    "KC_GRID",
    "ROUND",
]

#: the cutting stiffnesses [N/m] the boundary is searched on (1 to 1000 N/mm)
KC_GRID = np.geomspace(1e3, 1e6, 7)


def _critical(base: RegenParams, rpms) -> np.ndarray:
    crit = stability_boundary(base, rpms, KC_GRID).critical
    if np.isnan(crit).any():
        bad = np.asarray(rpms)[np.isnan(crit)]
        raise ValueError(f"no stability boundary between 1 and 1000 N/mm at {bad.tolist()} rpm")
    return crit


@dataclass(frozen=True, eq=False)
class LinearCheck:
    """One linear run (:func:`linear_checks`): the prediction ``linear`` and the orbit's measured ``growth_per_rev``,
    ``whirl_frequency`` [rad/s] and ``hole_lobes`` (over the last of ``revolutions``)."""

    linear: LinearStability
    growth_per_rev: float
    whirl_frequency: float
    hole_lobes: int
    revolutions: float

    def to_record(self) -> dict:
        return {
            "linear": self.linear.to_record(),
            "growth_per_rev": self.growth_per_rev,
            "whirl_frequency": self.whirl_frequency,
            "hole_lobes": self.hole_lobes,
            "revolutions": self.revolutions,
        }


def linear_checks(base: RegenParams, rpms, kc_factor: float = 1.5, revolutions: int = 16) -> tuple[LinearCheck, ...]:
    """At each speed of ``rpms``: k_c = ``kc_factor`` x the critical one, the linear equation (no wall, no imbalance)
    from z = 1e-6 for ``revolutions``; growth and whirl measured over the second half, the hole over the last
    revolution."""
    rpms = values("rpms", rpms)
    factor = require_positive("kc_factor", kc_factor)
    revs = require_int("revolutions", revolutions, minimum=4)
    out = []
    for rpm, kc in zip(rpms, factor * _critical(base, rpms)):
        p = base.replace(rpm=float(rpm), cutting_stiffness=float(kc), force=0.0)
        T = p.tau_per_rev
        res = simulate(p, revs * T, z0=1e-6, wall=False, r_limit=1e300)
        half = 0.5 * revs * T
        lobes = orbit.hole_metrics(res.hole((revs - 1) * T), minimum_zone_fit=False).lobes
        out.append(
            LinearCheck(
                stability(p, refine=True), res.growth_per_rev(half), res.whirl_spectrum(half).frequency, lobes, revs
            )
        )
    return tuple(out)


@dataclass(frozen=True, eq=False)
class MechanismRow:
    """One speed of :func:`compare_mechanisms`: the regenerative run at ``cutting_stiffness`` [N/m] (its ``linear``
    prediction, the ``first_contact`` [revolutions], the ``hole`` it cut in the revolution before and that hole's
    metrics ``regen``, the whirl over that revolution ``whirl_frequency`` [rad/s], whether the orbit stayed in the
    hole to the end, ``bounded``) and the thesis model's holes at the given lambda and at lambda = 0 (``thesis``,
    ``thesis_round``: metrics; ``thesis_hole``: the profile; None where that orbit left the hole)."""

    rpm: float
    cutting_stiffness: float
    linear: LinearStability
    first_contact: float | None
    whirl_frequency: float
    bounded: bool
    hole: orbit.HoleProfile
    regen: orbit.HoleMetrics
    thesis_hole: orbit.HoleProfile | None
    thesis: orbit.HoleMetrics | None
    thesis_round: orbit.HoleMetrics | None

    def to_record(self) -> dict:
        return {
            "rpm": self.rpm,
            "cutting_stiffness": self.cutting_stiffness,
            "linear": self.linear.to_record(),
            "first_contact_rev": self.first_contact,
            "whirl_frequency": self.whirl_frequency,
            "bounded": self.bounded,
            "regen": self.regen.to_record(),
            "thesis": None if self.thesis is None else self.thesis.to_record(),
            "thesis_lambda0": None if self.thesis_round is None else self.thesis_round.to_record(),
        }


@dataclass(frozen=True, eq=False)
class MechanismComparison:
    """The rows of :func:`compare_mechanisms` and its settings (``lam`` of the thesis model, ``revolutions``)."""

    rows: tuple[MechanismRow, ...]
    lam: float
    revolutions: float

    def table(self) -> str:
        """One line per speed: the thesis model's lobes (lambda and 0) beside the regenerative model's predicted and
        cut lobes, its whirl (signed, in spindle orders) and the revolution it reached the wall."""
        head = (
            f"{'rpm':>7s} {'k_c N/mm':>9s} | thesis: lobes (lam {self.lam:zg})  lobes (lam 0), RON[um] | "
            "regen: n/lip pred  cut amp[um] whirl/Om  wall at rev  stays"
        )
        lines = [head]
        for r in self.rows:
            W = r.linear.spindle_frequency
            contact = f"{r.first_contact:z11.1f}" if r.first_contact is not None else f"{'none':>11s}"
            t1 = f"{r.thesis.lobes:17d}" if r.thesis is not None else f"{'(left the hole)':>17s}"
            t0 = _round_text(r.thesis_round)
            lines.append(
                f"{r.rpm:z7.0f} {r.cutting_stiffness * MM:z9.2f} | {t1} {t0} | {r.linear.lip_lobes:z10.2f} {r.linear.hole_lobes:4d} "
                f"{r.regen.lobes:4d} {r.regen.lobe_amplitude / 1e-6:z7.2f} {r.whirl_frequency / W:+z8.2f} {contact} "
                f"{'yes' if r.bounded else 'no':>6s}"
            )
        return "\n".join(lines)

    def to_record(self) -> dict:
        return {"rows": [r.to_record() for r in self.rows], "lam": self.lam, "revolutions": self.revolutions}

    def plot_lobes(self, ax=None, boundary=None):
        """The lobe count against the speed: the thesis model's (lambda as given: squares; at lambda = 0 its hole is
        round, drawn at 0), the regenerative model's cut in the time domain (red dots) and, from ``boundary``
        (:class:`~drillcore.regen.StabilityBoundary`), predicted at the onset (line: the hole's dominant harmonic;
        thin: n per lip). Returns ``ax``."""
        ax = axes_or_new(ax)
        if boundary is not None:
            ok = np.isfinite(boundary.critical)
            ax.plot(
                boundary.rpm[ok],
                boundary.hole_lobes[ok],
                "-",
                color="C3",
                lw=1.0,
                drawstyle="steps-mid",
                label="regenerative: predicted hole lobes at the onset",
            )
            ax.plot(
                boundary.rpm[ok],
                boundary.lip_lobes[ok],
                "-",
                color="C3",
                lw=0.5,
                alpha=0.6,
                label="regenerative: n = omega_r / Omega per lip",
            )
        rpm = np.array([r.rpm for r in self.rows])
        ax.plot(rpm, [r.regen.lobes for r in self.rows], "o", color="C3", label="regenerative: cut (time domain)")
        thesis = [(r.rpm, r.thesis.lobes) for r in self.rows if r.thesis is not None]
        if thesis:
            ax.plot(*zip(*thesis), "s", mfc="none", color="C0", ms=7, label=f"thesis model, lambda = {self.lam:zg}")
        flat = [
            (r.rpm, 0.0 if r.thesis_round.ron_lsc < ROUND else r.thesis_round.lobes)
            for r in self.rows
            if r.thesis_round is not None
        ]
        if flat:
            ax.plot(*zip(*flat), "v", color="C0", label="thesis model, lambda = 0 (0: round)")
        ax.set_xscale("log")
        ax.set_yscale("symlog", linthresh=10.0)
        ax.set_xlabel("spindle speed [rpm]")
        ax.set_ylabel("lobes")
        ax.legend(loc="upper right", fontsize="x-small")
        return ax

    def plot_holes(self, axes=None, magnification: float | None = None):
        """Each speed's two holes on a polar axes of ``axes`` (one per row; None: a new figure of one row of polar
        axes): the thesis model's (lambda as given, blue) and the regenerative model's (red), radius - D/2 magnified
        about a reference circle (one magnification for all, chosen so the largest deviation spans 40 % of it).
        Returns the magnification."""
        if axes is None:
            import matplotlib.pyplot as plt

            _, axes = plt.subplots(1, len(self.rows), subplot_kw={"projection": "polar"}, squeeze=False)
        devs = [np.ptp(h.deviation) for r in self.rows for h in (r.hole, r.thesis_hole) if h is not None]
        M = magnification or 0.4 / max(max(devs), 1e-30)
        for ax, r in zip(np.ravel(axes), self.rows):
            curves = [(r.hole, "C3", f"regenerative ({r.regen.lobes} lobes)")]
            if r.thesis is not None:
                curves.insert(0, (r.thesis_hole, "C0", f"thesis, lambda {self.lam:zg} ({r.thesis.lobes})"))
            for h, c, label in curves:
                d = h.deviation - h.deviation.mean()
                th = np.append(h.theta, h.theta[0])
                ax.plot(th, 1.0 + M * np.append(d, d[0]), color=c, lw=1.0, label=label)
            ax.plot(np.linspace(0, 2 * math.pi, 181), np.ones(181), color="0.6", lw=0.5, ls=":")
            ax.set_ylim(0.0, 1.5)
            ax.set_yticks([])
            ax.set_xticklabels([])
            ax.set_title(f"{r.rpm:z.0f} rpm", fontsize="small")
            ax.legend(loc="lower center", fontsize="x-small", bbox_to_anchor=(0.5, -0.32))
        return M


#: a hole whose out-of-roundness is below this [m] is round (the lobe count of rounding noise means nothing)
ROUND = 1e-9


def _round_text(m: orbit.HoleMetrics | None) -> str:
    if m is None:
        return f"{'(left the hole)':>22s}"
    if m.ron_lsc < ROUND:
        return f"{'round (RON < 1 nm)':>22s}"
    return f"{m.lobes:14d} {m.ron_lsc / 1e-6:7.2g}"


def _thesis_hole(p: orbit.OrbitParams, revs: int, radius: float, lip_angle: float):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", orbit.UnboundedOrbitWarning)
        res = orbit.simulate(p, revs * p.tau_per_rev)
    if not res.bounded:
        return None, None
    prof = orbit.hole_profile(res, (revs - 1) * p.tau_per_rev, radius=radius, lip_angle=lip_angle)
    return prof, orbit.hole_metrics(prof, minimum_zone_fit=False)


def compare_mechanisms(base: RegenParams, rpms, kc_factor: float = 1.5, revolutions: int = 30) -> MechanismComparison:
    """At each speed of ``rpms``: the thesis model (``base.orbit`` at its lambda, and at lambda = 0) and the
    regenerative model (lambda = 0, k_c = ``kc_factor`` x the critical one) run for ``revolutions`` from rest at the
    centre, their holes cut (module docstring)."""
    rpms = values("rpms", rpms)
    factor = require_positive("kc_factor", kc_factor)
    revs = require_int("revolutions", revolutions, minimum=2)
    rows = []
    for rpm, kc in zip(rpms, factor * _critical(base.replace(lam=0.0), rpms)):
        p = base.replace(rpm=float(rpm), cutting_stiffness=float(kc), lam=0.0)
        T = p.tau_per_rev
        res = simulate(p, revs * T)
        hole = res.hole()
        first = None if res.first_contact is None else res.first_contact / T
        window = (hole.tau0, hole.tau1)
        thesis_hole, thesis = _thesis_hole(base.orbit.replace(rpm=float(rpm)), revs, p.lip_radius, p.lip_angle)
        _, thesis_round = _thesis_hole(base.orbit.replace(rpm=float(rpm), lam=0.0), revs, p.lip_radius, p.lip_angle)
        rows.append(
            MechanismRow(
                float(rpm),
                float(kc),
                stability(p, refine=True),
                first,
                res.whirl_spectrum(*window).frequency,
                res.bounded,
                hole,
                orbit.hole_metrics(hole, minimum_zone_fit=False),
                thesis_hole,
                thesis,
                thesis_round,
            )  # fmt: skip
        )
    return MechanismComparison(tuple(rows), base.orbit.lam, revs)
