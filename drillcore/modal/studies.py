"""The verifications and comparisons of chapter 3, each a result that tabulates, records and plots itself.

* :func:`uniform_check`, :func:`square_section_check`: the eigen route against the uniform cantilever
  (an untwisted strip, and a square section at any pitch);
* :func:`mesh_convergence`: the exact-flexibility element against the textbook cubic one;
* :func:`resonance_study`: fig 3.1, the thesis's sweep with its peaks against the eigenfrequencies;
* :func:`mode_comparison`: figs 3.2, 3.3, the eigen route's modes against eq 3.9 at the refined peaks;
* :func:`mass_table`: the missing mass (the strip's, or the m that puts f1 at the thesis's 333 Hz);
* :func:`micro_drill`, :func:`phase_scan`: figs B3.1, B3.3 (the coupled two-plane model beside the single-plane
  one is :func:`drillcore.twisted.two_plane_comparison`).

Plot methods draw on given matplotlib axes (x in mm) and use matplotlib only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import static
from ..numerics.axes import axes_or_new, axes_row_or_new
from ..numerics.printing import rel_err_text
from ..numerics.records import fields_record
from ..params import MM, Drill, to_deg
from ..section import weak_axis_stations
from .closed_form import cantilever_beta_L, uniform_cantilever_frequencies, uniform_cantilever_shape
from .fe import Modes, Segment, cantilever_modes, mass_for_frequency, modes, natural_frequencies, scaled_drill
from .harmonic import Sweep, harmonic_sweep, harmonic_tip_response, resonance_mode_shape

__all__ = [
    "BETA_L_TEXTBOOK",
    "strip_mass",
    "thesis_lengths_mm",
    "plot_weak_axis_lines",
    "UniformCheck",
    "uniform_check",
    "SquareSectionCheck",
    "square_section_check",
    "MeshConvergence",
    "mesh_convergence",
    "ResonanceStudy",
    "resonance_study",
    "ModeComparison",
    "mode_comparison",
    "MassRow",
    "mass_table",
    "mass_table_text",
    "MicroDrill",
    "micro_drill",
    "PhaseScan",
    "phase_scan",
]

#: textbook roots of 1 + cos(bL) cosh(bL) = 0
BETA_L_TEXTBOOK = (1.87510407, 4.69409113, 7.85475744)


def strip_mass(drill: Drill, density: float | None = None, given: float = 0.0) -> tuple[float, str]:
    """(m [kg/m], where it comes from): ``given`` when > 0, else the D x b strip at ``density`` [kg/m^3] (default the
    drill material's)."""
    density = drill.material.density if density is None else density
    if given == 0.0:
        src = f"strip: {density:z.0f} kg/m^3 x {drill.diameter / MM:z.2f} mm x {drill.web / MM:z.2f} mm"
        return drill.mass_per_length(density), src
    return float(given), "given (mass_per_length_kg_per_m)"


def thesis_lengths_mm(drill: Drill) -> list[float]:
    """The lengths chapter 3 compares [mm]: the thesis's 96 and 100 mm and the drill's own."""
    return sorted({96.0, 100.0, round(drill.length / MM, 6)})


def plot_weak_axis_lines(ax, drill: Drill, phase=0.0) -> None:
    """Thin vertical lines at the weak-axis stations beta x + Phi = k pi (where the modes kink), x in mm."""
    for x in weak_axis_stations(drill, phase):
        ax.axvline(x / MM, color="0.85", lw=0.8, zorder=0)


@dataclass(frozen=True)
class UniformCheck:
    """The eigen route on the untwisted strip against f_n = (beta_n L)^2 / (2 pi L^2) sqrt(EI/m)."""

    beta_L: np.ndarray  #: the roots found, 3 modes
    exact_Hz: dict  #: "Izz" / "Iyy" -> the closed form's 3 frequencies
    fe_Hz: dict  #: "Izz" / "Iyy" -> the eigen route's

    @property
    def passed(self) -> bool:
        roots = np.all(np.abs(self.beta_L / BETA_L_TEXTBOOK - 1) < 1e-8)
        return bool(roots and all(np.all(np.abs(self.fe_Hz[k] / self.exact_Hz[k] - 1) < 1e-5) for k in self.fe_Hz))

    def to_record(self) -> dict:
        return {
            k: {
                "exact_Hz": self.exact_Hz[k],
                "fe_Hz": fe,
                "max_rel_err": float(np.max(np.abs(fe / self.exact_Hz[k] - 1))),
            }
            for k, fe in self.fe_Hz.items()
        }

    def table(self) -> str:
        rows = [
            f"{'mode':>4s} {'beta_n L (root)':>16s} {'textbook':>11s} {'I':>5s} {'f exact [Hz]':>13s} "
            f"{'f FE [Hz]':>13s} {'rel err':>9s}"
        ]
        for name, fe in self.fe_Hz.items():
            ex = self.exact_Hz[name]
            for k in range(3):
                rows.append(
                    f"{k + 1:4d} {self.beta_L[k]:z16.8f} {BETA_L_TEXTBOOK[k]:z11.8f} {name:>5s} {ex[k]:z13.4f} "
                    f"{fe[k]:z13.4f} {rel_err_text(fe[k] / ex[k] - 1, 1e-10, 1)}"
                )
        return "\n".join(rows)


def uniform_check(drill: Drill, m: float) -> UniformCheck:
    """The untwisted strip of ``drill``'s section loaded along Izz (Phi = 0) and Iyy (Phi = 90 deg)."""
    strip = drill.replace(pitch=math.inf)
    exact, fe = {}, {}
    for name, ph, I in (("Izz", 0.0, drill.Izz), ("Iyy", np.pi / 2, drill.Iyy)):
        exact[name] = uniform_cantilever_frequencies(drill.length, drill.E * I, m, 3)
        fe[name] = natural_frequencies(strip, m, 3, phase=ph)
    return UniformCheck(cantilever_beta_L(3), exact, fe)


@dataclass(frozen=True)
class SquareSectionCheck:
    """Izz = Iyy: no preferred axis, so the frequencies are the uniform cantilever's at every pitch."""

    I: float  #: the square section's second moment [m^4]
    exact_Hz: np.ndarray
    pitches_mm: tuple
    f_Hz: tuple  #: one array of 3 frequencies per pitch

    def to_record(self) -> dict:
        return fields_record(self)

    @property
    def max_rel_err(self) -> float:
        return max(float(np.max(np.abs(f / self.exact_Hz - 1))) for f in self.f_Hz)

    def table(self) -> str:
        rows = [f"square section I = {self.I:z.4e} m^4: exact f = {self.exact_Hz.round(4)} Hz"]
        rows += [f"  P = {p:z6.1f} mm: f = {f.round(4)} Hz" for p, f in zip(self.pitches_mm, self.f_Hz)]
        rows.append(
            f"largest relative difference from the uniform cantilever: {rel_err_text(self.max_rel_err, 1e-10, 1)}"
        )
        return "\n".join(rows)


def square_section_check(drill: Drill, m: float, pitches_mm=(20.0, 56.0, 112.0, math.inf), phase=0.3):
    """The square section of ``drill``'s mean inertia at each pitch in ``pitches_mm``, root phase ``phase``."""
    I = 0.5 * (drill.Izz + drill.Iyy)
    exact = uniform_cantilever_frequencies(drill.length, drill.E * I, m, 3)
    f = tuple(natural_frequencies(drill.replace(Izz=I, Iyy=I, pitch=p * MM), m, 3, phase=phase) for p in pitches_mm)
    return SquareSectionCheck(I, exact, tuple(pitches_mm), f)


@dataclass(frozen=True)
class MeshConvergence:
    """f1, f2, f3 of both element kinds at several meshes against a 320-element flexibility solution."""

    reference_Hz: np.ndarray
    default_elements: int
    n_elements: tuple
    flexibility_Hz: tuple
    cubic_Hz: tuple
    default_Hz: np.ndarray  #: f1, f2 at the default mesh

    @property
    def default_converged(self) -> bool:
        return bool(np.all(np.abs(self.default_Hz / self.reference_Hz[:2] - 1) < 1e-6))

    def to_record(self) -> list:
        return [
            {"n_elements": ne, "flexibility_Hz": fx, "cubic_Hz": fc}
            for ne, fx, fc in zip(self.n_elements, self.flexibility_Hz, self.cubic_Hz)
        ]

    def table(self) -> str:
        r = self.reference_Hz
        rows = [
            f"reference (320 flexibility elements): f1 = {r[0]:z.4f} Hz, f2 = {r[1]:z.4f} Hz, f3 = {r[2]:z.4f} Hz",
            f"{'elements':>9s} | {'flexibility element: f1, f2, f3 rel diff':^32s} | {'textbook cubic element':^32s}",
        ]
        for ne, fx, fc in zip(self.n_elements, self.flexibility_Hz, self.cubic_Hz):
            ex, ec = fx / r - 1, fc / r - 1
            mark = "*" if ne == self.default_elements else " "
            # the cubic element's eigenproblem is ill-conditioned on fine meshes (its f1 moves by ~1e-6 relative
            # with the rounding of the solve): one significant digit of its difference is determined
            fx_text = " ".join(rel_err_text(e, 1e-10, 1) for e in ex)
            fc_text = " ".join(rel_err_text(e, 1e-10, 0) for e in ec)
            rows.append(f"{ne:8d}{mark} | {fx_text}  | {fc_text}")
        return "\n".join(rows)


def mesh_convergence(drill: Drill, m: float, phase=0.0, meshes=(10, 20, 40, 80, 160), reference=320):
    """Both element kinds at ``meshes`` and at the default mesh (marked), against ``reference`` elements."""
    ref = natural_frequencies(drill, m, 3, phase, n_elements=reference)
    default_ne = modes(drill, m, 2, phase, n=2).n_elements
    ns = tuple(sorted({*meshes, default_ne}))
    fx = tuple(natural_frequencies(drill, m, 3, phase, n_elements=ne) for ne in ns)
    fc = tuple(natural_frequencies(drill, m, 3, phase, n_elements=ne, stiffness="cubic") for ne in ns)
    return MeshConvergence(ref, default_ne, ns, fx, fc, natural_frequencies(drill, m, 2, phase))


@dataclass(frozen=True)
class ResonanceStudy:
    """Fig 3.1: the sweep at m and at the m that puts f1 at ``f1_target``, solve_bvp points, the eigen route."""

    drill: Drill
    m: float
    force: float
    eigen_Hz: np.ndarray  #: f1, f2 of the eigen route
    eigen_all_Hz: np.ndarray  #: as many as the sweep has peaks (at least 3)
    sweep: Sweep
    m_target: float  #: the m that puts f1 at f1_target [kg/m]
    target_Hz: np.ndarray  #: f1, f2 at m_target
    sweep_target: Sweep
    bvp_Hz: np.ndarray  #: the solve_bvp check frequencies
    bvp_tip: np.ndarray  #: solve_bvp on eq 3.9 there [m]
    shooting_tip: np.ndarray  #: shooting there [m]
    static_tip: float  #: chapter 2's tip deflection [m]

    @property
    def f_top(self) -> float:
        return float(self.sweep.freq_Hz[-1])

    @property
    def bvp_diff(self) -> float:
        return float(np.max(np.abs(self.bvp_tip / self.shooting_tip - 1)))

    @property
    def peak_errors(self) -> np.ndarray:
        """|refined peak / eigenfrequency - 1| per peak."""
        return np.abs(self.sweep.peaks_Hz / self.eigen_all_Hz[: self.sweep.peaks_Hz.size] - 1)

    def to_record(self) -> dict:
        return {
            "sweep_peaks_Hz": self.sweep.peaks_Hz,
            "sweep_peaks_grid_Hz": self.sweep.peaks_grid_Hz,
            "sweep_vs_eigen_max_rel_diff": float(max(self.peak_errors)),
            "sweep_bvp_vs_shooting_max_rel_diff": self.bvp_diff,
        }

    def table(self) -> str:
        sw = self.sweep
        rows = [
            f"static limit: |Y(L)| at 0 Hz = {abs(sw.tip[0]):z.5e} m (chapter 2: {abs(self.static_tip):z.5e} m)",
            f"solve_bvp on eq 3.9 vs shooting at {self.bvp_Hz.size} frequencies: largest relative difference "
            f"{rel_err_text(self.bvp_diff, 1e-6, 1)}",
            f"sweep: {sw.freq_Hz.size} frequencies, step {sw.freq_Hz[1] - sw.freq_Hz[0]:z.3f} Hz",
            f"{'peak':>4s} {'grid max [Hz]':>14s} {'refined [Hz]':>14s} {'eigen [Hz]':>14s} {'refined/eigen - 1':>18s}",
        ]
        for k, (fg, fr) in enumerate(zip(sw.peaks_grid_Hz, sw.peaks_Hz)):
            e = fr / self.eigen_all_Hz[k] - 1
            rows.append(
                f"{k + 1:4d} {fg:z14.3f} {fr:z14.6f} {self.eigen_all_Hz[k]:z14.6f} {rel_err_text(e, 1e-7, 1):>18s}"
            )
        if sw.peaks_Hz.size < 2:
            rows.append(
                f"NOTE: the sweep (to {self.f_top:z.0f} Hz) does not reach f2 = {self.eigen_Hz[1]:z.1f} Hz; raise sweep_max_Hz"
            )
        return "\n".join(rows)

    def plot(self, ax=None, thesis_Hz=None, thesis_label="thesis") -> None:
        """Fig 3.1: both sweeps, the solve_bvp points, the eigen route's f1, f2 and the thesis's two peaks
        (``thesis_Hz``: its f1, f2; None: none drawn)."""
        ax = axes_or_new(ax)
        F = self.force
        self.sweep.plot_amplitude(ax, color="tab:blue", label=f"m = {self.m:z.4f} kg/m (D × b strip)")
        lab = f"m = {self.m_target:z.4f} kg/m (f1 = {self.target_Hz[0]:z.0f} Hz)"
        self.sweep_target.plot_amplitude(ax, "--", color="tab:orange", lw=1.1, label=lab)
        ax.semilogy(
            self.bvp_Hz, np.abs(self.bvp_tip) / MM, "o", mfc="none", color="k", ms=6, label="solve_bvp on eq 3.9"
        )
        tr = ax.get_xaxis_transform()
        for k, fk in enumerate(self.eigen_Hz[:2]):
            ax.axvline(fk, color="tab:blue", lw=0.9, alpha=0.6)
            ax.text(fk, 1.02, f" f{k + 1} = {fk:z.1f} Hz", transform=tr, fontsize=7.5, color="tab:blue")
        marks = (
            ()
            if thesis_Hz is None
            else (
                (thesis_Hz[0], 0.86, f" {thesis_label} {{:.0f}} Hz", "left"),
                (thesis_Hz[1], 0.93, f"{thesis_label} {{:.0f}} Hz ", "right"),
            )
        )
        for fk, y_txt, txt, ha in marks:
            ax.axvline(fk, color="0.4", ls=":", lw=1.2)
            ax.text(fk, y_txt, txt.format(fk), transform=tr, fontsize=7.5, color="0.3", ha=ha)
        f2t = self.target_Hz[1]
        ax.axvline(f2t, color="tab:orange", ls="--", lw=0.8, alpha=0.7)
        ax.text(f2t, 0.93, f" f2 = {f2t:z.1f} Hz (dashed)", transform=tr, fontsize=7.5, color="tab:orange")
        if thesis_Hz is not None:
            ax.plot([], [], ":", color="0.4", label=f"{thesis_label}: {thesis_Hz[0]:z.0f}, {thesis_Hz[1]:z.0f} Hz")
        ax.set_xlim(0, self.f_top)
        ax.set_ylim(
            bottom=1e-3 * abs(self.static_tip) / MM
        )  # the antiresonance dips are as deep as the grid lets them be
        ax.set_xlabel("forcing frequency [Hz]")
        ax.set_ylabel(f"tip displacement amplitude |Y(L)| [mm] for F = {F:z.0f} N")
        ax.legend(loc="lower left", fontsize=7.5)


def resonance_study(drill: Drill, m, f_top_Hz, n: int, phase, force, f1_target_Hz) -> ResonanceStudy:
    """Fig 3.1's sweep to ``f_top_Hz`` (0: 1.25 x the eigen route's f2) on ``n`` frequencies, at ``m`` and at
    the m giving f1 = ``f1_target_Hz``; four solve_bvp points off the grid; chapter 2's static limit."""
    eig = natural_frequencies(drill, m, 2, phase)
    f_top = f_top_Hz if f_top_Hz > 0 else 1.25 * eig[1]
    sw = harmonic_sweep(drill, m, f_top, n=n, phase=phase, force=force)
    if sw.peaks_Hz.size == 0:
        raise ValueError(
            f"sweep_max_Hz must exceed f1 = {eig[0]:z.1f} Hz (the sweep to {f_top:z.1f} Hz has no peak), "
            f"or be 0 for the automatic range"
        )
    m_t = mass_for_frequency(drill, f1_target_Hz, phase)
    f_t = natural_frequencies(drill, m_t, 2, phase)
    sw_t = harmonic_sweep(drill, m_t, f_top, n=n, phase=phase, force=force)
    f_bvp = (np.arange(1, 5) + 0.37) * f_top / 5  # four frequencies, none on a grid point
    y_bvp = harmonic_tip_response(drill, m, f_bvp, phase, force, method="bvp")
    y_sh = harmonic_tip_response(drill, m, f_bvp, phase, force)
    y_static = static.tip_deflection(drill, phase, force)
    eig_all = natural_frequencies(drill, m, max(3, sw.peaks_Hz.size), phase)
    return ResonanceStudy(drill, m, force, eig, eig_all, sw, m_t, f_t, sw_t, f_bvp, y_bvp, y_sh, y_static)


@dataclass(frozen=True)
class ModeComparison:
    """Figs 3.2, 3.3: the eigen route's first two modes, eq 3.9's at the refined peaks, the static shape."""

    drill: Drill
    phase: float
    modes: Modes
    resonance_x: np.ndarray
    resonance_shapes: np.ndarray  #: (2, n) from eq 3.9
    static_shape: static.DeflectionCurve  #: chapter 2's deflection (normalised to the tip when drawn)

    def to_record(self) -> dict:
        return fields_record(self)

    @property
    def shape_diffs(self) -> list[float]:
        return [float(np.max(np.abs(ys - self.modes.shapes[k]))) for k, ys in enumerate(self.resonance_shapes)]

    @property
    def static_normalised(self) -> np.ndarray:
        c = self.static_shape
        return c.deflection / c.deflection[-1]

    @property
    def static_diff(self) -> float:
        """Largest difference between mode 1 and the normalised static deflection."""
        return float(np.max(np.abs(self.modes.shapes[0] - self.static_normalised)))

    @property
    def node_mm(self) -> float:
        """The node of mode 2 [mm] (the first station past the sign change)."""
        md = self.modes
        return float(md.x[np.nonzero(np.diff(np.sign(md.shapes[1][1:])))[0][0] + 1] / MM)

    def plot_mode(self, ax=None, k: int = 0) -> None:
        """Mode ``k`` (from 0) by both routes, the untwisted strip's mode, (mode 1) the static shape."""
        ax = axes_or_new(ax)
        md, d = self.modes, self.drill
        xs, ys = self.resonance_x, self.resonance_shapes[k]
        ax.plot(md.x / MM, md.shapes[k], color="tab:blue", label=f"mode {k + 1}: eigen route (FE)")
        ax.plot(xs[::8] / MM, ys[::8], "o", mfc="none", color="tab:orange", ms=5, label="eq 3.9 at the refined peak")
        uni = uniform_cantilever_shape(cantilever_beta_L(3)[k], md.x / d.length)
        ax.plot(md.x / MM, uni, ":", color="0.4", lw=1.1, label=f"untwisted strip, mode {k + 1}")
        if k == 0:
            c = self.static_shape
            ax.plot(
                c.x / MM, self.static_normalised, "--", color="tab:green", lw=1.1, label="static deflection (tip load)"
            )
        plot_weak_axis_lines(ax, d, self.phase)
        ax.axhline(0, color="0.6", lw=0.7)
        ax.set_xlabel("distance from the fixed end x [mm]")
        ax.set_ylabel("normalised deflection (max |y| = 1)")
        ax.legend(loc="upper left", fontsize=7.5)


def mode_comparison(drill: Drill, m, phase, peaks_Hz, force=1.0, n=201) -> ModeComparison:
    """The first two modes on ``n`` stations; eq 3.9's at ``peaks_Hz`` (the eigenfrequency past the last)."""
    md = modes(drill, m, 2, phase, n=n)
    shapes = []
    for k in range(2):
        xs, ys = resonance_mode_shape(drill, m, peaks_Hz[k] if k < len(peaks_Hz) else md.frequencies_Hz[k], phase, n=n)
        shapes.append(ys)
    return ModeComparison(drill, phase, md, xs, np.array(shapes), static.deflection_curve(drill, phase, force, n=n))


@dataclass(frozen=True)
class MassRow:
    """f1, f2 of one (mass, length) pair of the missing-mass table."""

    mass: str  #: "strip" or "f1=333Hz"
    length_mm: float
    m_kg_m: float
    f1_Hz: float
    f2_Hz: float

    def to_record(self) -> dict:
        return {
            "mass": self.mass,
            "length_mm": self.length_mm,
            "m_kg_m": self.m_kg_m,
            "f1_Hz": self.f1_Hz,
            "f2_Hz": self.f2_Hz,
            "f2_over_f1": self.f2_Hz / self.f1_Hz,
        }


def mass_table(drill: Drill, density, phase, f1_target_Hz) -> tuple:
    """:class:`MassRow` for the strip's m (``density`` [kg/m^3], None: the drill material's) and for the m of
    f1 = ``f1_target_Hz``, at :func:`thesis_lengths_mm`."""
    density = drill.material.density if density is None else density
    rows = []
    for L_mm in thesis_lengths_mm(drill):
        dL = drill.replace(length=L_mm * MM)
        for label, mL in (
            ("strip", dL.mass_per_length(density)),
            (f"f1={f1_target_Hz:z.0f}Hz", mass_for_frequency(dL, f1_target_Hz, phase)),
        ):
            fL = natural_frequencies(dL, mL, 2, phase)
            rows.append(MassRow(label, L_mm, mL, fL[0], fL[1]))
    return tuple(rows)


def mass_table_text(rows, density, thesis_Hz, thesis_label="thesis", at_thesis=True) -> str:
    """The table of :func:`mass_table` and what it says against the thesis's f1, f2 (or f2/f1 elsewhere)."""
    out = [
        f"{'mass':>9s} {'L [mm]':>7s} {'m [kg/m]':>9s} {'m/rho [mm^2]':>13s} {'f1 [Hz]':>9s} {'f2 [Hz]':>9s} {'f2/f1':>7s}"
    ]
    for r in rows:
        out.append(
            f"{r.mass:>9s} {r.length_mm:z7.1f} {r.m_kg_m:z9.5f} {r.m_kg_m / density / MM**2:z13.3f} {r.f1_Hz:z9.2f} "
            f"{r.f2_Hz:z9.2f} {r.f2_Hz / r.f1_Hz:z7.4f}"
        )
    ratio_t = thesis_Hz[1] / thesis_Hz[0]
    out.append(
        f"{thesis_label:>9s} {'':7s} {'(not stated)':>23s} {thesis_Hz[0]:z9.2f} {thesis_Hz[1]:z9.2f} {ratio_t:z7.4f}"
    )
    f2_t = [r.f2_Hz for r in rows if r.mass != "strip"]
    ratios = [r.f2_Hz / r.f1_Hz for r in rows if r.mass == "strip"]
    bl = cantilever_beta_L(2)
    uni = f"uniform cantilever: {(bl[1] / bl[0]) ** 2:z.4f}"
    if at_thesis:
        out.append(
            f"with f1 at {thesis_Hz[0]:z.0f} Hz, f2 = {min(f2_t):z.1f}-{max(f2_t):z.1f} Hz at L = 96-100 mm, "
            f"{100 * (min(f2_t) / thesis_Hz[1] - 1):+z.1f} to {100 * (max(f2_t) / thesis_Hz[1] - 1):+z.1f} % "
            f"from the thesis's {thesis_Hz[1]:z.0f} Hz"
        )
        out.append(f"f2/f1 = {min(ratios):z.4f}-{max(ratios):z.4f} against the thesis's {ratio_t:z.4f} ({uni})")
    else:
        lengths = ", ".join(format(r.length_mm, "g") for r in rows if r.mass == "strip")
        out.append(
            f"f2/f1 = {min(ratios):z.4f}-{max(ratios):z.4f} for this section at L = {lengths} mm "
            f"({uni}; the thesis drill's 1950/333 = {ratio_t:z.4f})"
        )
    return "\n".join(out)


@dataclass(frozen=True)
class MicroDrill:
    """Fig B3.1: Huang's micro-drill (D = 0.3 mm, L = 5.5 mm) with our scaled section, on its round shank."""

    drill: Drill  #: the flutes
    shank_length: float  #: [m]
    on_shank: Modes
    on_shank_check_Hz: np.ndarray  #: the same at twice the mesh
    rigid: Modes  #: the flutes clamped at the shank end

    @property
    def shank_end_over_tip(self) -> float:
        j = np.searchsorted(self.on_shank.x, self.shank_length)
        return float(abs(self.on_shank.shapes[0][j]))

    @property
    def converged(self) -> bool:
        return bool(np.all(np.abs(self.on_shank.frequencies_Hz / self.on_shank_check_Hz - 1) < 1e-5))

    def to_record(self) -> dict:
        return {
            "f_Hz": self.on_shank.frequencies_Hz,
            "f_rigid_shank_Hz": self.rigid.frequencies_Hz,
            "pitch_mm": self.drill.pitch / MM,
            "shank_end_over_tip_mode1": self.shank_end_over_tip,
        }

    def __str__(self) -> str:
        return self.table()

    def table(self) -> str:
        f = self.on_shank.frequencies_Hz
        return (
            f"micro-drill on its shank: f1 = {f[0]:z.1f} Hz, f2 = {f[1]:z.1f} Hz (steel); deflection at the shank "
            f"end {self.shank_end_over_tip:z.1e} of the tip: the bending is in the flutes"
        )

    def plot(self, axes=None) -> None:
        """Modes 1 and 2, one axes each: on the shank (shaded) and with the flutes clamped at its end."""
        axes = axes_row_or_new(axes, 2)
        Ls = self.shank_length
        for k, ax in enumerate(axes):
            ax.axvspan(0, Ls / MM, color="0.9", zorder=0)
            ax.text(Ls / 2 / MM, 0.93, "shank", ha="center", fontsize=7.5, transform=ax.get_xaxis_transform())
            f, fr = self.on_shank.frequencies_Hz[k], self.rigid.frequencies_Hz[k]
            self.on_shank.plot_shape(ax, k, color="tab:blue", label=f"on its shank: f{k + 1} = {f / 1e3:z.2f} kHz")
            lab = f"flutes clamped at the shank end: {fr / 1e3:z.2f} kHz"
            self.rigid.plot_shape(ax, k, Ls, "--", color="tab:orange", lw=1.1, label=lab)
            ax.axhline(0, color="0.6", lw=0.7)
            ax.set_title(f"({'ab'[k]}) mode {k + 1}", fontsize=9)
            ax.set_xlabel("distance from the clamp x [mm]")
            ax.legend(loc="upper left", fontsize=7)
        axes[0].set_ylabel("normalised deflection")


def micro_drill(proto: Drill, density=None, phase=0.0, shank_diameter=1.0 * MM, shank_length=3.0 * MM) -> MicroDrill:
    """``proto``'s section scaled to D = 0.3 mm, L = 5.5 mm, on a round steel shank clamped at its far end
    (``density`` [kg/m^3]: the drill material's unless given)."""
    density = proto.material.density if density is None else density
    micro = scaled_drill(proto, 0.3 * MM, 5.5 * MM)
    Ds = shank_diameter
    shank = Segment(shank_length, density * math.pi * Ds**2 / 4, EI=micro.E * math.pi * Ds**4 / 64)
    flutes = Segment(micro.length, micro.mass_per_length(density), drill=micro, phase=phase)
    on = cantilever_modes([shank, flutes], 2, n=301)
    check = cantilever_modes([shank, flutes], 2, n_elements=2 * on.n_elements, n=2).frequencies_Hz
    rigid = modes(micro, micro.mass_per_length(density), 2, phase, n=301)
    return MicroDrill(micro, shank_length, on, check, rigid)


@dataclass(frozen=True)
class PhaseScan:
    """Fig B3.3: f1, f2 against the root phase Phi [rad] at several lengths."""

    phases: np.ndarray
    f_Hz: dict  #: length [mm] -> (n_phases, 2) array of f1, f2

    def to_record(self) -> dict:
        return {
            str(L): {"phase_deg": to_deg(self.phases), "f1_Hz": fp[:, 0], "f2_Hz": fp[:, 1]}
            for L, fp in self.f_Hz.items()
        }

    def table(self) -> str:
        rows = []
        for L_mm, fp in self.f_Hz.items():
            rat = fp[:, 1] / fp[:, 0]
            rows.append(
                f"L = {L_mm:z5.1f} mm: f1 from {fp[:, 0].min():z.1f} to {fp[:, 0].max():z.1f} Hz; f2/f1 from {rat.min():z.4f} "
                f"(at Phi = {to_deg(self.phases[np.argmin(rat)]):z.0f} deg, 1-deg grid) to {rat.max():z.4f}"
            )
        return "\n".join(rows)

    def plot(self, axs=None, thesis_Hz=None, thesis_label="thesis") -> None:
        """On a pair of axes: f1 and f2/6 against Phi [deg] on the first, f2/f1 on the second with the thesis's
        ratio (``thesis_Hz``: its f1, f2; None: not drawn) dotted."""
        axf, axr = axes_row_or_new(axs, 2)
        colours = {96.0: "tab:red", 100.0: "tab:blue"}
        ph = to_deg(self.phases)
        for L_mm, fp in self.f_Hz.items():
            col = colours.get(L_mm, "tab:green")
            axf.plot(ph, fp[:, 0], color=col, label=f"f1, L = {L_mm:z.0f} mm")
            axf.plot(ph, fp[:, 1] / 6, "--", color=col, label=f"f2 / 6, L = {L_mm:z.0f} mm")
            axr.plot(ph, fp[:, 1] / fp[:, 0], color=col, label=f"L = {L_mm:z.0f} mm")
        if thesis_Hz is not None:
            f1, f2 = thesis_Hz
            axr.axhline(f2 / f1, color="0.4", ls=":", label=f"{thesis_label} {f2:z.0f}/{f1:z.0f}")
        for ax in (axf, axr):
            ax.set_xlabel("root phase angle Φ [deg]")
            ax.set_xticks(range(-90, 91, 30))
            ax.legend(fontsize=7)
        axf.set_ylabel("frequency [Hz]")
        axr.set_ylabel("f2 / f1")


def phase_scan(drill: Drill, m) -> PhaseScan:
    """f1, f2 over Phi in -90..90 deg (1 deg grid: it resolves the dip near 0) at :func:`thesis_lengths_mm`."""
    phis = np.radians(np.arange(-90.0, 90.1, 1.0))
    out = {}
    for L_mm in thesis_lengths_mm(drill):
        dL = drill.replace(length=L_mm * MM)
        out[L_mm] = np.array([natural_frequencies(dL, m, 2, p) for p in phis])
    return PhaseScan(phis, out)
