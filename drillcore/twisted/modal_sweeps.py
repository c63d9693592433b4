"""Both models' frequencies swept over pitch and phase, the tip receptance, and where the single-plane model holds.

The vibration counterparts of :mod:`.sweeps` (eq 3.1 with and without the product term, eqs 3.6-3.9),
each a frozen result with ``to_record()`` ({record key: plain data}) and ``plot*`` methods for the ch08
figures.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import modal
from ..numerics.axes import axes_or_new
from ..numerics.printing import pct
from ..numerics.records import fields_record
from ..params import MM, Drill, to_deg
from .compare import first_crossing, uniform_frequencies
from .statics import tip_displacement, tip_displacement_vs_phase
from .vibration import natural_frequencies, tip_receptance

__all__ = [
    "FrequencySweep",
    "frequency_sweep",
    "PitchFrequencies",
    "pitch_frequencies",
    "PhaseRanges",
    "phase_ranges",
    "Receptance",
    "receptance",
    "AnisotropyLimits",
    "PhaseShare",
    "SinglePlaneError",
    "single_plane_error",
    "TwoPlaneComparison",
    "two_plane_comparison",
]


@dataclass(frozen=True)
class FrequencySweep:
    """Frequencies [Hz] against pitch [mm]: two-plane (``n_modes``), single-plane f1, f2 at one phase, and the
    band of the single-plane f1 over ``band_phases``; the many-turn and untwisted limits beside them."""

    drill: Drill
    mass_per_length: float
    pitch_mm: np.ndarray
    two: np.ndarray
    single: np.ndarray
    band_mm: np.ndarray
    band: np.ndarray

    def limits(self, I: float, n: int) -> np.ndarray:
        """:func:`uniform_frequencies` of this drill and mass with second moment I."""
        return uniform_frequencies(self.drill, self.mass_per_length, I, n)

    @property
    def many_turn(self) -> tuple[np.ndarray, np.ndarray]:
        """Many-turn limits: single-plane I = sqrt(Izz Iyy), two-plane I = 2 / (1/Izz + 1/Iyy) (f1, f2 each)."""
        d = self.drill
        return self.limits(math.sqrt(d.Izz * d.Iyy), 2), self.limits(2.0 / (1 / d.Izz + 1 / d.Iyy), 2)

    def plot(self, ax=None, phase_deg: float = 0.0) -> None:
        """Log-log frequencies against pitch; limits dotted, the untwisted strip's marked at the right."""
        ax = axes_or_new(ax)
        d, P = self.drill, self.pitch_mm
        f_geo, f_harm = self.many_turn
        for i in range(self.two.shape[1]):
            ax.loglog(P, self.two[:, i], "-", color="tab:red", lw=1.3, label="two-plane" if i == 0 else None)
        ax.fill_between(
            self.band_mm,
            self.band.min(axis=1),
            self.band.max(axis=1),
            color="tab:blue",
            alpha=0.2,
            label="single-plane f1, range over Φ",
        )
        for i in range(2):
            label = f"single-plane, Φ = {phase_deg:zg}°" if i == 0 else None
            ax.loglog(P, self.single[:, i], "--", color="tab:blue", label=label)
        for f in f_geo:
            ax.axhline(f, color="tab:blue", lw=0.6, ls=":")
        for f in f_harm:
            ax.axhline(f, color="tab:red", lw=0.6, ls=":")
        for f in np.sort(np.r_[self.limits(d.Izz, 3), self.limits(d.Iyy, 2)]):
            ax.plot(P[-1] * 1.12, f, "<", color="0.3", ms=5)
        ax.axvline(d.pitch / MM if d.twisted else P[-1], color="0.7", lw=0.8)
        ax.set_xlabel("pitch P [mm]")
        ax.set_ylabel("natural frequency [Hz]")
        ax.set_xlim(P[0], P[-1] * 1.25)
        ax.legend(fontsize=7.5, loc="upper left")

    def __str__(self) -> str:
        return self.table()

    def table(self) -> str:
        (g1, g2), (h1, h2) = self.many_turn
        weak, strong = self.limits(self.drill.Izz, 1)[0], self.limits(self.drill.Iyy, 1)[0]
        return (
            f"many-turn limits: single-plane {g1:z.2f}, {g2:z.2f} Hz; two-plane {h1:z.2f}, {h2:z.2f} Hz (pairs)\n"
            f"untwisted strip: weak {weak:z.2f} Hz, strong {strong:z.2f} Hz"
        )

    def to_record(self) -> dict:
        f_geo, f_harm = self.many_turn
        return {
            "frequency_sweep": {
                "pitch_mm": self.pitch_mm,
                "two_plane_Hz": self.two,
                "single_plane_Hz": self.single,
                "band_pitch_mm": self.band_mm,
                "single_plane_f1_band_Hz": [self.band.min(axis=1), self.band.max(axis=1)],
            },
            "many_turn_limits_Hz": {"single_plane": f_geo, "two_plane": f_harm},
        }


def frequency_sweep(drill: Drill, mass_per_length: float, phase=0.0, n_modes=4, pitch_mm=None, band_phases=None):
    """:class:`FrequencySweep` over ``pitch_mm`` (default 20-2000 mm, 25 geometric steps; the band on every
    second pitch, over ``band_phases``, default 0, 30, ..., 150 deg)."""
    P = np.geomspace(20.0, 2000.0, 25) if pitch_mm is None else np.asarray(pitch_mm, dtype=float)
    band_phases = np.radians(np.arange(0, 180, 30)) if band_phases is None else band_phases
    m = mass_per_length
    two = np.array([natural_frequencies(drill.replace(pitch=p * MM), m, n_modes) for p in P])
    one = np.array([natural_frequencies(drill.replace(pitch=p * MM), m, 2, phase, coupling=False) for p in P])
    band_mm = P[::2]
    band = np.array(
        [
            [natural_frequencies(drill.replace(pitch=p * MM), m, 1, ph, coupling=False)[0] for ph in band_phases]
            for p in band_mm
        ]
    )
    return FrequencySweep(drill, m, P, two, one, band_mm, band)


@dataclass(frozen=True)
class PitchFrequencies:
    """f1, f2 [Hz] of both models at several pitches [mm] (single-plane at one root phase)."""

    pitches_mm: tuple
    two: np.ndarray
    single: np.ndarray

    def table(self) -> str:
        lines = [
            f"{'P [mm]':>6s} {'two-plane f1, f2 [Hz]':>24s} {'single-plane f1, f2 [Hz]':>26s} {'f1 single/two':>14s}"
        ]
        for p, two, one in zip(self.pitches_mm, self.two, self.single):
            lines.append(
                f"{p:6d} {two[0]:z11.3f} {two[1]:z11.3f} {one[0]:z12.3f} {one[1]:z12.3f} {one[0] / two[0]:z14.4f}"
            )
        return "\n".join(lines)

    def to_record(self) -> dict:
        by = {str(p): {"two": two, "single": one} for p, two, one in zip(self.pitches_mm, self.two, self.single)}
        return {"frequencies_by_pitch_Hz": by}

    def differences(self) -> list[tuple]:
        return [
            (f"first natural frequency, P = {p} mm", one[0], two[0], None, "Hz")
            for p, two, one in zip(self.pitches_mm, self.two, self.single)
        ]


def pitch_frequencies(drill: Drill, mass_per_length: float, pitches_mm, phase=0.0) -> PitchFrequencies:
    """:class:`PitchFrequencies` at each pitch in ``pitches_mm`` [mm]."""
    two, one = [], []
    for p in pitches_mm:
        d = drill.replace(pitch=p * MM)
        two.append(natural_frequencies(d, mass_per_length, 2))
        one.append(natural_frequencies(d, mass_per_length, 2, phase, coupling=False))
    return PitchFrequencies(tuple(pitches_mm), np.array(two), np.array(one))


@dataclass(frozen=True)
class PhaseRanges:
    """K_d [N/m] of both models over the root phase (``phases``) and the single-plane f1 [Hz] over every second."""

    phases: np.ndarray
    Kd_single: np.ndarray
    Kd_two: np.ndarray
    f1_single: np.ndarray
    f1_two: float

    def __str__(self) -> str:
        return self.table()

    def table(self) -> str:
        a, b, f = self.Kd_single, self.Kd_two, self.f1_single
        step = to_deg(self.phases[1] - self.phases[0])
        return (
            f"over the root phase ({step:zg} deg steps): single-plane K_d {a.min() * MM:z.4f}..{a.max() * MM:z.4f} N/mm, "
            f"two-plane {b.min() * MM:z.4f}..{b.max() * MM:z.4f} N/mm; single-plane f1 "
            f"{f.min():z.2f}..{f.max():z.2f} Hz ({2 * step:zg} deg steps), "
            f"two-plane f1 {self.f1_two:z.2f} Hz at every phase"
        )

    def to_record(self) -> dict:
        a, b, f = self.Kd_single, self.Kd_two, self.f1_single
        return {
            "Kd_range_over_phase_N_per_m": {"single-plane": [a.min(), a.max()], "two-plane": [b.min(), b.max()]},
            "single_plane_f1_range_over_phase_Hz": [f.min(), f.max()],
        }


def phase_ranges(drill: Drill, mass_per_length: float, f1_two: float, n=72) -> PhaseRanges:
    """:class:`PhaseRanges` on ``n`` root phases over [0, pi) (the coupled f1 ``f1_two`` does not depend on it)."""
    ph = np.linspace(0.0, np.pi, n, endpoint=False)
    Kd_one = 1.0 / tip_displacement_vs_phase(drill, ph, 1.0, coupling=False)[:, 0]
    Kd_two = 1.0 / tip_displacement_vs_phase(drill, ph, 1.0)[:, 0]
    f1_one = np.array([natural_frequencies(drill, mass_per_length, 1, p, coupling=False)[0] for p in ph[::2]])
    return PhaseRanges(ph, Kd_one, Kd_two, f1_one, float(f1_two))


@dataclass(frozen=True)
class Receptance:
    """Tip receptance [m/N] of both models against forcing frequency [Hz], shape (frequencies, 2)."""

    frequencies_Hz: np.ndarray
    two: np.ndarray
    single: np.ndarray

    def to_record(self) -> dict:
        return fields_record(self)

    def plot(self, ax=None, peaks_two=(), peaks_single=()) -> None:
        """|receptance| [mm/N] on a log scale, the natural frequencies ``peaks_two``, ``peaks_single`` [Hz] as thin
        lines."""
        ax = axes_or_new(ax)
        f = self.frequencies_Hz
        peaks_two, peaks_single = np.asarray(peaks_two, dtype=float), np.asarray(peaks_single, dtype=float)
        ax.semilogy(f, np.abs(self.single[:, 0]) / MM, "--", color="tab:blue", label="single-plane, along")
        ax.semilogy(f, np.abs(self.two[:, 0]) / MM, color="tab:red", label="two-plane, along")
        ax.semilogy(f, np.abs(self.two[:, 1]) / MM, ":", color="tab:red", label="two-plane, across")
        for p in peaks_two[peaks_two < f[-1]]:
            ax.axvline(p, color="tab:red", lw=0.5, alpha=0.5)
        for p in peaks_single[peaks_single < f[-1]]:
            ax.axvline(p, color="tab:blue", lw=0.5, alpha=0.5)
        ax.set_xlabel("forcing frequency [Hz]")
        ax.set_ylabel("|tip displacement| per N [mm/N]")
        ax.legend(fontsize=7.5)

    def __str__(self) -> str:
        return self.table()

    def table(self) -> str:
        return (
            # three digits: the fine FE mesh's (K - lambda M) q = f is ill-conditioned (a relative change of 1e-14 in
            # the drill moves the single-plane value by 3e-6), so its fifth digit depends on the arithmetic
            f"static limits [m/N]: two-plane {self.two[0, 0]:z.2e}, single-plane {self.single[0, 0]:z.2e} "
            f"(at {self.frequencies_Hz[0]:z.0f} Hz)"
        )


def receptance(drill: Drill, mass_per_length: float, phase=0.0, f2_single_Hz=0.0, n=600) -> Receptance:
    """Both models' undamped receptance from 5 Hz to fig 3.1's 3 kHz, or to 1.25 times the single-plane f2
    ``f2_single_Hz`` when that is not well below 3 kHz (``n`` frequencies)."""
    f_top = 3000.0 if f2_single_Hz < 0.9 * 3000.0 else 1.25 * f2_single_Hz
    f = np.linspace(5.0, f_top, n)
    two = tip_receptance(drill, mass_per_length, f, phase)
    one = tip_receptance(drill, mass_per_length, f, phase, coupling=False)
    return Receptance(f, two, one)


@dataclass(frozen=True)
class AnisotropyLimits:
    """The anisotropy Iyy/Izz (sqrt(Izz Iyy) fixed) up to which the single-plane model's error stays within 1 % /
    10 %, for the tip deflection (``static_*``) and the first frequency (``f1_*``); nan where it never does."""

    static_1pct: float
    static_10pct: float
    f1_1pct: float
    f1_10pct: float

    def to_record(self) -> dict:
        return {
            "static_1pct": self.static_1pct,
            "static_10pct": self.static_10pct,
            "f1_1pct": self.f1_1pct,
            "f1_10pct": self.f1_10pct,
        }


@dataclass(frozen=True)
class PhaseShare:
    """Share of root phases [-] where the single-plane tip-deflection error stays within 1 % / 10 %."""

    within_1pct: float
    within_10pct: float

    def to_record(self) -> dict:
        return {"1pct": self.within_1pct, "10pct": self.within_10pct}


@dataclass(frozen=True)
class SinglePlaneError:
    """The single-plane model's relative error against the two-plane one.

    ``err_map[i, j]``: delta_1 / delta_2 - 1 at pitch ``pitch_mm[i]``, root phase ``phases[j]``;
    ``err_static``, ``err_f1``: tip deflection and first frequency against the anisotropy ``ratios``
    Iyy / Izz (with sqrt(Izz Iyy) fixed) at the drill's pitch.
    """

    drill: Drill
    pitch_mm: np.ndarray
    phases: np.ndarray
    err_map: np.ndarray
    ratios: np.ndarray
    err_static: np.ndarray
    err_f1: np.ndarray

    def plot_map(self, ax=None) -> None:
        """log10 |error| over phase and pitch, contours at 1 % (white) and 10 % (black), P = L marked."""
        ax = axes_or_new(ax)
        L_mm = self.drill.length / MM
        cs = ax.contourf(
            to_deg(self.phases),
            self.pitch_mm,
            np.log10(np.abs(self.err_map) + 1e-16),
            levels=np.linspace(-3, 0, 13),
            cmap="viridis",
            extend="both",
        )
        ax.contour(
            to_deg(self.phases),
            self.pitch_mm,
            np.abs(self.err_map),
            levels=[0.01, 0.1],
            colors=["w", "k"],
            linewidths=1.0,
        )
        ax.set_yscale("log")
        ax.axhline(L_mm, color="tab:orange", lw=0.8, ls="--")
        ax.text(3, L_mm * 1.15, "P = L", color="tab:orange", fontsize=7.5)
        ax.set_xlabel("root phase Φ [deg]")
        ax.set_ylabel("pitch P [mm]")
        ax.set_xticks(range(0, 181, 30))
        ax.figure.colorbar(cs, ax=ax, label="log10 |δ_single / δ_two − 1|")

    def plot_anisotropy(self, ax=None) -> None:
        """|error| of the tip deflection and of f1 against Iyy/Izz - 1, log-log; the drill's ratio marked."""
        ax = axes_or_new(ax)
        ax.loglog(self.ratios - 1, np.abs(self.err_static), color="tab:red", label="tip deflection δ₁/δ₂ − 1")
        ax.loglog(self.ratios - 1, np.abs(self.err_f1), "--", color="tab:blue", label="first frequency f₁/f₂ − 1")
        for lev in (0.01, 0.1):
            ax.axhline(lev, color="0.5", lw=0.7, ls=":")
        ax.axvline(self.drill.Iyy / self.drill.Izz - 1, color="0.7", lw=0.8)
        ax.set_xlabel("anisotropy Iyy/Izz − 1 (√(Izz Iyy) fixed)")
        ax.set_ylabel("|relative error of the single-plane model|")
        ax.legend(fontsize=7.5)

    @property
    def holds_to(self) -> AnisotropyLimits:
        """The anisotropies up to which the error stays within 1 % / 10 % (:func:`first_crossing`)."""
        x = self.ratios - 1
        return AnisotropyLimits(
            *(first_crossing(x, e, lev) + 1 for e in (self.err_static, self.err_f1) for lev in (0.01, 0.1))
        )

    @property
    def untwisted_share(self) -> PhaseShare:
        """Share of root phases within 1 % / 10 % for P >= 1 m (nearly untwisted)."""
        nearly = np.abs(self.err_map[self.pitch_mm >= 1000.0])
        return PhaseShare(*(float(np.mean(nearly <= lev)) for lev in (0.01, 0.1)))

    def table(self, tip_error: float, f1_error: float) -> str:
        """The printed text, with the errors at this drill (:attr:`RouteCheck.tip_error`, ``f1_error``)."""
        lines = ["single-plane model within tolerance up to an anisotropy Iyy/Izz of (at this pitch and phase):"]
        lines += [f"  {k:<14s} {v:z9.4f}" for k, v in self.holds_to.to_record().items()]
        frac = self.untwisted_share
        twisted = self.err_map[self.pitch_mm <= 2 * self.drill.length / MM]
        lines += [
            f"error at this drill (Iyy/Izz = {self.drill.Iyy / self.drill.Izz:z.3f}): tip deflection {pct(tip_error)}, "
            f"f1 {pct(f1_error)}",
            f"share of root phases within 1 % / 10 % for P >= 1 m (nearly untwisted): "
            f"{frac.within_1pct:z.3f} / {frac.within_10pct:z.3f}",
            f"over the map's twisted part (P <= 2 L) the single-plane error lies in "
            f"{pct(twisted.min())} .. {pct(twisted.max())}",
        ]
        return "\n".join(lines)

    def to_record(self) -> dict:
        return {
            "single_plane_holds_to_anisotropy": self.holds_to.to_record(),
            "untwisted_phase_share_within": self.untwisted_share.to_record(),
        }


def single_plane_error(drill: Drill, mass_per_length: float, phase=0.0, force=1.0) -> SinglePlaneError:
    """:class:`SinglePlaneError` on pitches 20 mm-100 m (60, geometric) x phases 0-180 deg (181), and 30
    anisotropies 1 + 1e-4 to 200 (geometric) at the drill's pitch and root phase ``phase``."""
    pitch_mm = np.geomspace(20.0, 1e5, 60)
    phases = np.linspace(0.0, np.pi, 181)
    err_map = np.empty((pitch_mm.size, phases.size))
    for i, p in enumerate(pitch_mm):
        d = drill.replace(pitch=p * MM)
        err_map[i] = (
            tip_displacement_vs_phase(d, phases, force, coupling=False)[:, 0]
            / tip_displacement_vs_phase(d, phases, force)[:, 0]
            - 1.0
        )
    ratios = np.geomspace(1.0 + 1e-4, 200.0, 30)
    Iref = math.sqrt(drill.Izz * drill.Iyy)
    err_static, err_f1 = [], []
    m = mass_per_length
    for r in ratios:
        d = drill.replace(Izz=Iref / math.sqrt(r), Iyy=Iref * math.sqrt(r))
        err_static.append(
            tip_displacement(d, phase, force, coupling=False)[0] / tip_displacement(d, phase, force)[0] - 1
        )
        err_f1.append(
            natural_frequencies(d, m, 1, phase, coupling=False)[0] / natural_frequencies(d, m, 1, phase)[0] - 1
        )
    return SinglePlaneError(drill, pitch_mm, phases, err_map, ratios, np.array(err_static), np.array(err_f1))


@dataclass(frozen=True)
class TwoPlaneComparison:
    """Single-plane f1, f2 (eq 3.1) against the coupled two-plane model's f1..f4 (drillcore.twisted)."""

    single_Hz: dict  #: length [mm] -> f1, f2
    coupled_Hz: dict  #: length [mm] -> f1..f4

    def to_record(self) -> dict:
        return {str(L): {"single_plane_Hz": self.single_Hz[L], "two_plane_Hz": f} for L, f in self.coupled_Hz.items()}

    def table(self) -> str:
        rows = [
            f"{'L [mm]':>7s} {'single-plane f1, f2 [Hz]':>26s} {'coupled f1..f4 [Hz]':>40s} {'coupled f1 / single f1':>23s}"
        ]
        for L, tp in self.coupled_Hz.items():
            sp = self.single_Hz[L]
            rows.append(
                f"{L:z7.1f} {sp[0]:z12.2f} {sp[1]:z12.2f}   {'  '.join(f'{v:z8.2f}' for v in tp)}   {tp[0] / sp[0]:z21.4f}"
            )
        return "\n".join(rows)


def two_plane_comparison(drill: Drill, m, phase=0.0) -> TwoPlaneComparison:
    """Both models at chapter 3's lengths (:func:`drillcore.modal.thesis_lengths_mm`) with the same mass per
    length ``m`` [kg/m] and root phase ``phase`` [rad] (ch03's figure B3.4)."""
    single, coupled = {}, {}
    for L_mm in modal.thesis_lengths_mm(drill):
        dL = drill.replace(length=L_mm * MM)
        single[L_mm] = modal.natural_frequencies(dL, m, 2, phase)
        coupled[L_mm] = natural_frequencies(dL, m, n_modes=4, phase=phase)
    return TwoPlaneComparison(single, coupled)
