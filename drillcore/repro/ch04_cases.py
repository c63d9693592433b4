"""The chapter-4 reproduction: the cases of section 4.6, their run cache, tables and the text's claims.

Reproduction bookkeeping for ``notebooks/ch04_orbit.ipynb`` (it imports :mod:`drillcore.repro.thesis`, so :mod:`drillcore.orbit` does not import it): the simulation parameters of
section 4.5 against Table 4.1, the sweeps of section 4.6 (:func:`thesis_cases`), :class:`CaseRunner` (each
orbit once, with its convergence check at tol/10), the hole-metric rows and tables, and the claims of
sections 4.6.4-4.6.6 in :mod:`drillcore.repro.ch04_claims`.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ..lumped import LumpedParameters
from ..numerics.records import fields_record
from ..orbit import (
    OrbitParams,
    OrbitResult,
    UnboundedOrbitWarning,
    hole_history,
    model_frequencies,
    revolutions,
    simulate,
    simulate_reference,
    unbounded_cause,
)
from ..params import MM
from . import thesis

__all__ = [
    "CONV_TARGET",
    "SWEEP_F",
    "SWEEP_LAM",
    "SWEEP_COMB",
    "SPEEDS",
    "THESIS_CASES",
    "thesis_marks",
    "WINDOWS",
    "is_thesis_drill",
    "warn_outside_table",
    "derived_table",
    "check_derived",
    "simulation_values",
    "check_table_4_1",
    "frequencies_text",
    "Cases",
    "thesis_cases",
    "Convergence",
    "CaseRunner",
    "second_route",
    "bounded_scan",
    "lips_along_force",
]

#: x, y change by less than this when the tolerance is made 10x tighter (issue 4)
CONV_TARGET = 1e-6
#: the force sweep (section 4.6.1; F [N], first figure) and the lambda sweep (4.6.2; lambda, first figure)
SWEEP_F = tuple((F, "4.%d" % n0) for F, n0 in zip((0.2, 0.5, 1.0, 1.5, 2.0, 3.0), (6, 10, 14, 18, 22, 26)))
SWEEP_LAM = tuple((L, "4.%d" % n0) for L, n0 in zip((1.0, 2.0, 3.0, 4.0, 5.0), (30, 34, 38, 42, 46)))
#: the combined sweep at lambda = 3 (section 4.6.3) [N]
SWEEP_COMB = (0.4, 0.7, 1.0)
#: the speed sweep (section 4.6.6) [rpm], and 1200 rpm of figure 4.98
SPEEDS = (100.0, 300.0, 500.0, 1000.0, 3000.0, 6000.0, 10000.0, 14000.0, 18000.0, 20000.0, 25000.0, 1200.0)
#: the thesis's 25 figure cases of section 4.6 (rpm, force [N], lambda), each once: the force sweep (figs 4.6-4.29),
#: the lambda sweep (4.30-4.49; its lambda = 1 case is the force sweep's first), the combined sweep (4.50-4.57) and
#: the speed sweep (4.62-4.98) in increasing speed
THESIS_CASES = tuple(
    dict.fromkeys(
        [(100.0, F, 1.0) for F, _ in SWEEP_F]
        + [(100.0, 0.2, L) for L, _ in SWEEP_LAM]
        + [(100.0, F, 3.0) for F in SWEEP_COMB]
        + [(N, 1.0, 1.0) for N in sorted(SPEEDS)]
    )
)


def thesis_marks(y: str) -> tuple:
    """(on, off) for :meth:`drillcore.regimes.RegimeMap.plot_panels`: the thesis's figure cases
    (:data:`THESIS_CASES`) on the plane of a map over rpm x ``y`` ('force', 'lam', 'delta' [um] or 'mu'; the speed
    sweep's F = 1 N, lambda = 1 and Table 4.1's delta, mu elsewhere) and, for the lambda map, the cases at another
    force drawn at their own speed and lambda; points in the drawn units."""
    cases = THESIS_CASES
    if y == "force":
        return [(N, F) for N, F, L in cases if L == 1.0], []
    if y == "lam":
        return [(N, L) for N, F, L in cases if F == 1.0], [(N, L) for N, F, L in cases if F != 1.0]
    at = {"delta": thesis.value("T4.1-delta") * 1e3, "mu": thesis.value("T4.1-mu")}[y]  # delta: mm -> um
    return [(N, at) for N, F, L in cases if (F, L) == (1.0, 1.0)], []


#: the tau windows of figures 4.85.1-4.85.8 (14000 rpm) and 4.96 (20000 rpm): (t0, t1, the caption's shape)
WINDOWS = {
    "4.85.1": (10, 20, "circular"),
    "4.85.2": (40, 50, "circular"),
    "4.85.3": (20, 30, "three-lobed"),
    "4.85.4": (70, 80, "three-lobed"),
    "4.85.5": (30, 40, "elliptical"),
    "4.85.6": (50, 60, "elliptical"),
    "4.85.7": (60, 70, "elliptical"),
    "4.85.8": (80, 90, "elliptical"),
    "4.96": (50, 60, "three-lobed"),
}


def is_thesis_drill(run) -> bool:
    """True unless one of the run's drill parameters differs from the thesis's (:attr:`Run.own_drill`)."""
    return not run.own_drill


def warn_outside_table(rpm: float, force_N: float, lam: float) -> None:
    """Warn for a speed, force or lambda outside Table 4.1's ranges (0-10 N for the force): the orbits are
    computed, but the thesis says nothing about them."""
    for name, v, lo, hi in (
        ("rpm", rpm, thesis.value("T4.1-N", 0), thesis.value("T4.1-N", 1)),
        ("imbalance_N", force_N, 0.0, 10.0),
        ("lam", lam, thesis.value("T4.1-lambda", 0), thesis.value("T4.1-lambda", 1)),
    ):
        if not lo <= v <= hi:
            warnings.warn(
                f"{name} = {v:zg} is outside {lo:zg}-{hi:zg} (Table 4.1 / the range the model was exercised "
                "over): the orbits are computed, but the thesis says nothing about them",
                stacklevel=2,
            )


# --- section 4.5: the simulation parameters ------------------------------------------------------
def _derived_rows(der: LumpedParameters, thesis_drill: bool):
    wn = der.omega_n
    if not thesis_drill:
        return [
            ("K_t [N m/rad] (eq 4.42)", der.Kt),
            ("K_d [N/mm] (eq 4.43)", der.Kd / 1e3),
            ("K_w [N/mm] (eq 4.6)", der.Kw / 1e3),
            ("alpha = K_w/K_d (eq 4.26)", der.alpha),
            ("k [N/mm] (eq 4.27)", der.k / 1e3),
            ("omega_n [rad/s] (ch. 3)", wn),
        ]
    v = thesis.value
    return [
        ("K_t [N m/rad] (eq 4.42)", der.Kt, v("4.42", 1), None),
        ("K_d [N/mm] (eq 4.43)", der.Kd / 1e3, v("4.43"), None),
        ("K_w [N/mm] (eq 4.6, 4.44)", der.Kw / 1e3, v("4.44") / 1e3, None),
        ("alpha = K_w/K_d (eq 4.26, 4.46)", der.alpha, v("4.46"), v("T4.1-alpha")),
        ("k [N/mm] (eq 4.27, 4.47)", der.k / 1e3, v("4.47"), v("T4.1-k")),
        ("omega_n [rad/s] (ch. 3, 4.45)", wn, v("4.45"), v("T4.1-wn")),
    ]


def derived_table(der: LumpedParameters, thesis_drill: bool, kt_note: str = "") -> str:
    """The derived parameters of section 4.5, beside section 4.5's and Table 4.1's values at the thesis drill."""
    if thesis_drill:
        lines = [f"{'quantity':<34s} {'derived':>14s} {'section 4.5':>14s} {'Table 4.1':>11s}"]
        for name, ours, sec, tab in _derived_rows(der, True):
            lines.append(f"{name:<34s} {ours:z14.6g} {sec:z14.6g} {('' if tab is None else f'{tab:z11.6g}'):>11s}")
    else:
        lines = [
            kt_note,
            f"{'quantity (this drill)':<34s} {'derived':>14s}   (section 4.5 and Table 4.1 are the thesis drill's)",
        ]
        lines += [f"{name:<34s} {ours:z14.6g}" for name, ours in _derived_rows(der, False)]
    if thesis_drill:
        a41, w41, w45 = thesis.value("T4.1-alpha"), thesis.value("T4.1-wn"), thesis.value("4.45")
        lines.append(
            f"Table 4.1 rounds alpha {der.alpha:z.3f} -> {a41:zg} ({(a41 / der.alpha - 1) * 100:+z.2f} %), "
            f"and omega_n {w45:z.1f} -> {w41:zg} ({(w41 / w45 - 1) * 100:+z.2f} %)"
        )
    return "\n".join(lines)


def check_derived(rec, der: LumpedParameters) -> None:
    """The thesis checks of section 4.5 (eqs 4.42-4.47) and of Table 4.1's rounded alpha, k, omega_n."""
    rec.check("4.42", der.Kt, 1e-4, number_id="4.42", ref=thesis.value("4.42", 1), label="4.42  K_t [N m/rad]")
    rec.check("4.43", der.Kd / 1e3, 1e-4, label="4.43  K_d [N/mm]")
    rec.check("4.44", der.Kw, 1e-4, label="4.44  K_w [N/m]")
    rec.check("4.46", der.alpha, 1e-4, label="4.46  alpha")
    rec.check("4.47", der.k / 1e3, 1e-4, label="4.47  k [N/mm]")
    rec.check("4.45", der.omega_n, 1e-3, label="4.45  omega_n [rad/s] (chapter 3)")
    # Table 4.1: the rounded values against the derived ones (rounding, not recomputation)
    rec.check("T4.1-alpha", der.alpha, 0.05, label="T4.1  alpha (table rounds)")
    rec.check("T4.1-k", der.k / 1e3, 1e-3, label="T4.1  k [N/mm]")
    rec.check("T4.1-wn", der.omega_n, 0.05, label="T4.1  omega_n [rad/s] (table rounds)")


def simulation_values(given: dict, der: LumpedParameters | None, derive: bool, thesis_drill: bool):
    """alpha, k [N/mm], omega_n [rad/s] of the simulations: each as ``given`` (not None); else derived
    (``derive``); else Table 4.1's. Returns ({name: value}, {name: source}, the sentence saying so)."""
    table41 = {
        "alpha": thesis.value("T4.1-alpha"),
        "k_N_per_mm": thesis.value("T4.1-k"),
        "omega_n_rad_per_s": thesis.value("T4.1-wn"),
    }
    sim, source = {}, {}
    for name, v in given.items():
        if v is not None:
            sim[name], source[name] = v, "given"
        elif derive:
            sim[name] = {"alpha": der.alpha, "k_N_per_mm": der.k / 1e3, "omega_n_rad_per_s": der.omega_n}[name]
            source[name] = "derived"
        else:
            sim[name], source[name] = table41[name], "Table 4.1"
    words = set(source.values())
    src_word = next(iter(words)) if len(words) == 1 else ", ".join(f"{n} {w}" for n, w in source.items())
    if thesis_drill and not derive:
        where = "Table 4.1 at the thesis drill"
    elif thesis_drill:
        where = "derived from the thesis drill (use_derived)"
    else:
        where = "derived from this drill (chapters 2, 3 and K_t above)"
    said = {
        "Table 4.1": "Table 4.1 (the thesis drill)",
        "given": "as given",
        "derived": where.replace("Table 4.1 at the thesis drill", "derived"),
    }.get(src_word, f"{src_word}; the others {where}")
    return sim, source, "alpha, k, omega_n: " + said, src_word


def check_table_4_1(rec, base: OrbitParams) -> str:
    """Table 4.1's F/(k delta) and omega ranges recomputed (recorded as ``F_over_k_delta``), and its input rows."""
    fn = [base.replace(force=F).f0 for F in (0.2, 3.0)]
    w = [base.replace(rpm=N).omega for N in (100.0, 25000.0)]
    rec.set("F_over_k_delta", fn)
    for key, ours, i, what in (
        ("Fn-lo", fn[0], 0, "F/(k delta) at 0.2 N"),
        ("Fn-hi", fn[1], 1, "F/(k delta) at 3.0 N"),
    ):
        rec.check(f"T4.1-{key}", ours, 0.02, number_id="T4.1-Fn", ref=thesis.value("T4.1-Fn", i), label=f"T4.1  {what}")
    for key, ours, i, what in (("w-lo", w[0], 0, "100 rpm"), ("w-hi", w[1], 1, "25000 rpm")):
        rec.check(
            f"T4.1-{key}",
            ours,
            0.01,
            number_id="T4.1-w",
            ref=thesis.value("T4.1-w", i),
            label=f"T4.1  omega at {what} [rad/s]",
        )
    # the remaining rows of Table 4.1 are the inputs the notebook runs with
    for nid, ours in (
        ("T4.1-xi", base.xi),
        ("T4.1-delta", base.delta / MM),
        ("T4.1-mu", base.mu),
        ("T4.1-phi", base.phi),
    ):
        rec.check(nid, ours, 1e-12, label=f"T4.1  input {nid[5:]}")
    for nid, vals in (("T4.1-F", (0.2, 3.0)), ("T4.1-N", (100.0, 25000.0)), ("T4.1-lambda", (0.2, 5.0))):
        for i, ours in enumerate(vals):
            rec.check(
                f"{nid}-{i}", ours, 1e-12, number_id=nid, ref=thesis.value(nid, i), label=f"T4.1  range of {nid[5:]}"
            )
    return (
        f"F/(k delta) for 0.2 N and 3.0 N: {fn[0]:z.4f}, {fn[1]:z.4f}  (Table 4.1: 0.035 - 0.8956)\n"
        f"omega for 100 and 25000 rpm: {w[0]:z.3f}, {w[1]:z.1f} rad/s  (Table 4.1: 10.5 - 2620.0)"
    )


def frequencies_text(base: OrbitParams, thesis_drill: bool) -> str:
    """The model's own natural frequencies (eq 4.36 scales by k) and resonant speeds, as printed in chapter 4."""
    mf = model_frequencies(base)
    ratio = (
        f"(omega_n came from 333 Hz; ratio {mf.free_Hz / 333.0:z.3f})"
        if thesis_drill
        else f"(omega_n / 2 pi = {base.omega_n / (2 * math.pi):z.1f} Hz; ratio {mf.free_tau:z.3f})"
    )
    return "\n".join(
        [
            f"free drill: sqrt(K_d/k) = {mf.free_tau:z.5f} in tau  ->  {mf.free_rad_s:z.1f} rad/s = {mf.free_Hz:z.1f} Hz "
            + ratio,
            f"in contact: sqrt((K_d+K_w)/k) = {mf.contact_tau:z.4f} in tau -> {mf.contact_rad_s:z.0f} rad/s",
            mf.table(),
            "sustained contact, deep-contact limit (r >> 1): backward-whirl growth rate mu b / (2 sqrt(a+b)) - xi = "
            f"{mf.whirl_growth_tau:+z.4f} per tau",
        ]
    )


# --- the cases of section 4.6 and their runs -----------------------------------------------------
@dataclass(frozen=True)
class Cases:
    """The parameter sets of section 4.6: ``force`` {F: params}, ``lam`` {lambda: params}, ``comb``
    {F: params} at lambda = 3, ``speed`` {rpm: params}, and ``whirl`` (9000 rpm, beyond the thesis)."""

    force: dict
    lam: dict
    comb: dict
    speed: dict
    whirl: OrbitParams

    def to_record(self) -> dict:
        return fields_record(self)

    def all(self) -> list:
        return (
            list(self.force.values())
            + list(self.lam.values())
            + list(self.comb.values())
            + list(self.speed.values())
            + [self.whirl]
        )

    def by_speed(self) -> list:
        """The speed sweep in increasing rpm."""
        return [self.speed[N] for N in sorted(self.speed)]


def thesis_cases(base: OrbitParams, rpm: float, force: float, lam: float) -> Cases:
    """The sweeps of section 4.6 about ``base``: force (at ``rpm``, ``lam``), lambda (0.2 N), combined
    (lambda = 3) and speed (``force``, ``lam``), and the 9000 rpm whirl."""
    return Cases(
        force={F: base.replace(rpm=rpm, lam=lam, force=F) for F, _ in SWEEP_F},
        lam={L: base.replace(rpm=rpm, force=0.2, lam=L) for L, _ in SWEEP_LAM},
        comb={F: base.replace(rpm=rpm, force=F, lam=3.0) for F in SWEEP_COMB},
        speed={N: base.replace(rpm=N, force=force, lam=lam) for N in SPEEDS},
        whirl=base.replace(rpm=9000.0, force=1.0, lam=1.0),
    )


def _key(p: OrbitParams):
    return (p.rpm, p.force, p.lam)


@dataclass(frozen=True)
class Convergence:
    """The change of x, y when the tolerance is made 10x tighter: its largest value ``max_dxdy`` over the
    compared span (to ``compared_to_tau``), and ``horizon_tau``, where it first reaches CONV_TARGET (None:
    never)."""

    max_dxdy: float
    horizon_tau: float | None
    compared_to_tau: float

    def to_record(self) -> dict:
        return fields_record(self)

    def word(self) -> str:
        """Pass/fail against CONV_TARGET as a bound (not the rounding-level value)."""
        if self.horizon_tau is None:
            return "< 1e-8" if self.max_dxdy < 1e-8 else "< 1e-6"
        return f"sensitive (chaotic) after tau = {math.floor(self.horizon_tau):z.0f}"


def convergence(res: OrbitResult, fine: OrbitResult, tau_end: float) -> Convergence:
    """Compare ``res`` with the same orbit at tol/10 on a grid of step 0.05 (an unbounded orbit only where
    it is still within 10 clearances)."""
    t = np.linspace(0.0, min(res.tau_stop, fine.tau_stop), int(tau_end / 0.05) + 1)
    if not res.bounded:
        z, _ = res.evaluate(t)
        t = t[: max(2, int(np.argmax(np.abs(z) > 10.0)))]
    za, _ = res.evaluate(t)
    zb, _ = fine.evaluate(t)
    dev = np.maximum(np.abs(za.real - zb.real), np.abs(za.imag - zb.imag))
    bad = np.flatnonzero(dev >= CONV_TARGET)
    return Convergence(float(dev.max()), float(t[bad[0]]) if bad.size else None, float(t[-1]))


class CaseRunner:
    """Each case's orbit over tau = 0 ... ``tau_end`` once (keyed by rpm, force, lambda), with (with
    ``check_convergence``) its :class:`Convergence` at tol/10, and its per-revolution hole history."""

    def __init__(self, tau_end: float, tol: float, check_convergence: bool, radius: float, lip_angle: float):
        self.tau_end, self.tol, self.check = tau_end, tol, check_convergence
        self.radius, self.lip_angle = radius, lip_angle
        self.results, self.conv, self.holes = {}, {}, {}

    def __getitem__(self, p: OrbitParams) -> OrbitResult:
        return self.run(p)

    def run(self, p: OrbitParams) -> OrbitResult:
        if _key(p) in self.results:
            return self.results[_key(p)]
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", UnboundedOrbitWarning)
            res = simulate(p, self.tau_end, n_out=2, tol=self.tol)
            if self.check:
                fine = simulate(p, self.tau_end, n_out=2, tol=self.tol / 10)
                self.conv[_key(p)] = convergence(res, fine, self.tau_end)
        for wmsg in caught:
            print("warning:", wmsg.message)
        self.results[_key(p)] = res
        return res

    def run_all(self, plist) -> str:
        """Run every case; the table of contact share, switches, boundedness and convergence."""
        lines = [f"{'case':<38s} {'contact':>8s} {'switches':>9s} {'bounded':>8s}  change of x, y at tol/10"]
        for p in plist:
            res = self.run(p)
            c = self.conv.get(_key(p))
            lines.append(
                f"{p.label():<38s} {res.contact_fraction():z8.3f} {res.events.size:9d} {str(res.bounded):>8s}  "
                f"{'-' if c is None else c.word()}"
            )
        return "\n".join(lines)

    def convergence_record(self, plist) -> dict:
        """{case label: max_dxdy, horizon_tau, compared_to_tau, n_steps} (the record's ``convergence``)."""
        return {
            p.label(): {
                "max_dxdy": self.conv[_key(p)].max_dxdy,
                "horizon_tau": self.conv[_key(p)].horizon_tau,
                "compared_to_tau": self.conv[_key(p)].compared_to_tau,
                "n_steps": self.results[_key(p)].n_steps,
            }
            for p in plist
        }

    def convergence_text(self, rows: dict) -> str:
        sensitive = [lab for lab, c in rows.items() if c["horizon_tau"] is not None]
        lines = [f"every case within {CONV_TARGET:z.0e} of the tol/10 run over its whole span: {not sensitive}"]
        for lab in sensitive:
            lines.append(
                f"  {lab}: sensitive (chaotic) after tau = {math.floor(rows[lab]['horizon_tau']):z.0f}; "
                "later parts of its figures show one orbit of a sensitive system, not a converged one"
            )
        return "\n".join(lines)

    def hole(self, p: OrbitParams, max_revs: int = 60):
        """The :class:`~drillcore.orbit.metrics.HoleHistory` of the case (None: under one revolution)."""
        if _key(p) not in self.holes:
            res = self.run(p)
            h = None
            if revolutions(res):
                h = hole_history(res, radius=self.radius, lip_angle=self.lip_angle, max_revolutions=max_revs)
            self.holes[_key(p)] = h
        return self.holes[_key(p)]

    def summary(self, p: OrbitParams) -> dict:
        """The record row of one case: contact, switches and the hole metrics of its last revolution and
        their spread over the revolutions (all, after the first, and the second half of the span)."""
        h, res = self.hole(p), self.run(p)
        out = {
            "rpm": p.rpm,
            "force_N": p.force,
            "lam": p.lam,
            "bounded": res.bounded,
            "contact_fraction": res.contact_fraction(),
            "switches": int(res.events.size),
        }
        if not res.bounded:
            out["tau_stop"] = res.tau_stop  # where the orbit left the hole (r > r_limit) and integration stopped
        if h is None:
            out["note"] = f"less than one revolution before the orbit left r = {res.r_limit:g} clearances"
            return out
        L = h.last
        n = h.lobes.size
        later = slice(1, None) if n > 1 else slice(None)
        steady = slice(n // 2, None)  # the second half of the span: after the start-up transient
        out.update(
            {
                "revolutions": int(n),
                "lobes_last": L.lobes,
                "a3_um": L.harmonics[3] / 1e-6,
                "lobe_amp_um": L.lobe_amplitude / 1e-6,
                "ron_lsc_um": L.ron_lsc / 1e-6,
                "ron_mz_um": L.ron_mz / 1e-6,
                "offset_um": L.offset / 1e-6,
                "polygonality": L.polygonality,
                "lobes_over_revs": sorted({int(v) for v in h.lobes[later]}),
                "ron_spread": float(np.std(h.ron_lsc[later]) / max(np.mean(h.ron_lsc[later]), 1e-30)),
                "offset_max_um": float(h.offset[later].max() / 1e-6),
                "offset_first_um": float(h.offset[0] / 1e-6),
                "lobes_steady": sorted({int(v) for v in h.lobes[steady]}),
                "ron_spread_steady": float(np.std(h.ron_lsc[steady]) / max(np.mean(h.ron_lsc[steady]), 1e-30)),
                "offset_max_steady_um": float(h.offset[steady].max() / 1e-6),
                "harmonics_um": [a / 1e-6 for a in L.harmonics[:8]],
            }
        )
        return out

    def table(self, title: str, plist) -> list:
        """Print the hole-metric table of ``plist``; returns their :meth:`summary` rows."""
        print(title)
        print(
            f"{'case':<38s} {'lobes':>5s} {'A3 um':>8s} {'RON lsc':>8s} {'RON mz':>8s} {'off um':>7s} {'poly':>5s} "
            f"{'lobes/rev':>10s} {'RON spread':>10s} {'max off':>8s}"
        )
        rows = []
        for p in plist:
            s = self.summary(p)
            rows.append(s)
            if "lobes_last" not in s:
                print(f"{p.label():<38s}  {s['note']}")
                continue
            lr = ",".join(str(v) for v in s["lobes_over_revs"])
            print(
                f"{p.label():<38s} {s['lobes_last']:5d} {s['a3_um']:z8.4f} {s['ron_lsc_um']:z8.4f} {s['ron_mz_um']:z8.4f} "
                f"{s['offset_um']:z7.3f} {s['polygonality']:z5.3f} {lr:>10s} {s['ron_spread']:z10.3f} {s['offset_max_um']:z8.3f}"
            )
        return rows

    def single_record(self, p: OrbitParams, source: dict, lip_angle_deg: float) -> tuple[dict, str]:
        """The record's ``single`` entry of the one-orbit run and its one-line description."""
        res = self.run(p)
        s = self.summary(p)
        s.update(
            {
                "alpha": p.alpha,
                "k_N_per_mm": p.k / 1e3,
                "omega_n_rad_per_s": p.omega_n,
                "source": source,
                "lip_radius_mm": self.radius / MM,
                "lip_angle_deg": lip_angle_deg,
                "tau_end": self.tau_end,
                "tau_stop": res.tau_stop,
                "F_over_k_delta": p.f0,
            }
        )
        line = (
            f"{p.label()}: bounded = {res.bounded}"
            + ("" if res.bounded else f" (unbounded: {unbounded_cause(res)}, stopped at tau = {res.tau_stop:z.2f})")
            + f", in contact {res.contact_fraction():z.3f} of tau = 0-{res.tau_stop:zg} "
            f"({res.tau_stop / p.tau_per_rev:z.3g} revolutions), {res.events.size} switches"
        )
        return s, line


def second_route(res: OrbitResult, tau_end: float = 600.0) -> float:
    """Largest |dx|, |dy| of ``res`` against ``solve_ivp`` (DOP853, rtol 1e-11) on eqs 4.40/4.41 over the first
    ``tau_end`` (where an unbounded orbit is still within 10 clearances)."""
    t_end2 = min(tau_end, res.tau_stop)
    t = np.linspace(0.0, t_end2, 6001)
    z, _ = res.evaluate(t)
    ref = simulate_reference(res.params, t_end2, t, rtol=1e-11, atol=1e-12)
    n = min(z.size, ref.x.size)
    r_ok = np.abs(z[:n]) < 10.0
    return max(np.abs(z[:n].real - ref.x[:n])[r_ok].max(), np.abs(z[:n].imag - ref.y[:n])[r_ok].max())


def bounded_scan(base: OrbitParams, speeds, tau_end: float = 600.0, tol: float = 1e-9) -> list:
    """[(rpm, bounded over tau = 0 ... tau_end)] for each speed (``base`` at that rpm)."""
    scan = []
    for N in speeds:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UnboundedOrbitWarning)
            r_ = simulate(base.replace(rpm=float(N)), tau_end, n_out=2, tol=tol)
        scan.append((float(N), bool(r_.bounded)))
    return scan


def lips_along_force(runner: CaseRunner, plist) -> dict:
    """The other reading of section 4.2 (lips along R, lip_angle = 0): {case: lobes, a3_um, ron_lsc_um,
    polygonality} of the last revolution (at most 20 revolutions measured), printed as a table."""
    alt = {}
    print(f"{'case':<38s} {'lobes':>5s} {'A3 um':>8s} {'RON lsc':>8s} {'poly':>6s}   (lips along R)")
    for p in plist:
        res = runner.run(p)
        if not revolutions(res):
            print(f"{p.label():<38s} less than one revolution before the orbit left r = {res.r_limit:g} clearances")
            continue
        h0 = hole_history(res, radius=runner.radius, lip_angle=0.0, max_revolutions=20).last
        alt[p.label()] = {
            "lobes": h0.lobes,
            "a3_um": h0.harmonics[3] / 1e-6,
            "ron_lsc_um": h0.ron_lsc / 1e-6,
            "polygonality": h0.polygonality,
        }
        print(
            f"{p.label():<38s} {h0.lobes:5d} {h0.harmonics[3] / 1e-6:z8.4f} {h0.ron_lsc / 1e-6:z8.4f} {h0.polygonality:z6.3f}"
        )
    return alt
