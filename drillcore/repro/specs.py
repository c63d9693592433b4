"""The papermill parameters of every notebook, checked once, by name, in the units you typed.

:data:`SPECS` holds each notebook's parameters with the thesis's values as defaults;
:func:`check_parameters` checks a run's values against them *before any computation* (a string for a
number is ``ValueError: length_mm must be a number, got 'abc'``, a value out of range
``length_mm must be > 0, got -80``, an unknown name is reported with the names the notebook takes).
The parameters of one drill (:data:`DRILL_PARAMETERS`) have one meaning in every chapter, so one set
of ``-p`` flags describes one drill everywhere. :mod:`drillcore.repro.runs` starts a run from them.
"""

from __future__ import annotations

import dataclasses
import re
import warnings

from .parameters import Param, as_typed, choice, flag, integer, number, renamed, table, text

__all__ = [
    "Param",
    "number",
    "integer",
    "flag",
    "choice",
    "text",
    "table",
    "as_typed",
    "renamed",
    "SPECS",
    "DRILL_PARAMETERS",
    "DRILL_FIELDS",
    "LUMPED_PARAMETERS",
    "DRILL_FILE",
    "FLUTE_FORMS",
    "aliases",
    "unused_parameters",
    "check_parameters",
]

# --- the parameter specification (its kinds: drillcore.repro.parameters) -------------------------


def _same(a, b) -> bool:
    """Two checked parameter values alike (None, numbers to the last bit, inf, texts, tables)."""
    return a == b or (a is None and b is None)


RUN_NAME = text("run_name", "", doc="name of your run: outputs go to build/runs/<run_name>/ (empty: automatic)")
DRILL_FILE = text(
    "drill_file",
    "",
    neutral=True,  # what it changes are the drill parameters it sets, which count themselves
    doc="a drill file (drills/<name>.toml, drillcore.repro.drills): its values set the drill parameters",
)
#: the flute forms of :mod:`drillcore.fluted` (its FLUTES; tests check they agree), named here so that checking
#: a parameter does not import the finite-element section
FLUTE_FORMS = ("circular", "straight-lip")

# The one drill, the same names and meanings in every chapter (thesis section 2.3).
DRILL_PARAMETERS = {
    "length_mm": number("length_mm", 96.0, gt=0, doc="fluted length L [mm]"),
    "pitch_mm": number(
        "pitch_mm",
        56.0,
        inf=True,
        nonzero=True,
        doc="flute pitch P [mm]; inf: untwisted strip, negative: left-hand twist",
    ),
    "diameter_mm": number("diameter_mm", 13.0, gt=0, doc="drill diameter D [mm] (strip width, lip radius D/2)"),
    "web_mm": number("web_mm", 2.0, gt=0, doc="web thickness b [mm] (strip thickness); < diameter_mm"),
    "E_GPa": number("E_GPa", 210.0, gt=0, doc="Young's modulus [GPa]"),
    "Izz_m4": number(
        "Izz_m4",
        None,
        gt=0,
        none=True,
        doc="weak principal second moment [m^4]; None: the thesis's 8.0e-12 for its 13 x 2 mm "
        "section, else the D x b strip's D b^3/12",
    ),
    "Iyy_m4": number(
        "Iyy_m4",
        None,
        gt=0,
        none=True,
        doc="strong principal second moment [m^4]; None: the thesis's 357e-12 for its 13 x 2 mm "
        "section, else the D x b strip's b D^3/12",
    ),
    "nu": number("nu", 0.3, gt=-1, lt=0.5, doc="Poisson's ratio (G = E / 2(1 + nu))"),
    "density_kg_per_m3": renamed(
        number("density_kg_per_m3", 7850.0, gt=0, doc="density [kg/m^3] (mass per length: density x section area)"),
        "density_kg_m3",
    ),
    "point_angle_deg": number("point_angle_deg", 118.0, gt=0, lt=180, doc="point angle [deg] (DIN 338 type N)"),
    "section_kind": choice(
        "section_kind",
        "strip",
        ("strip", *FLUTE_FORMS),
        doc="the section: the thesis's D x b strip, or a fluted one of drillcore.fluted (its area, "
        "inertias by finite elements)",
    ),
    "kt_Nm_per_rad": number(
        "kt_Nm_per_rad",
        None,
        gt=0,
        none=True,
        doc="torsional stiffness K_t [N m/rad]; None: measured (chapter 5) at a tested "
        "diameter, the chapter-5 fit K_t = c D^n at any other",
    ),
}
#: the drill parameters that are arguments of :meth:`drillcore.params.Drill.from_thesis_units` (K_t is not the
#: Drill's: it is the torsional stiffness a chapter gives it)
DRILL_FIELDS = tuple(n for n in DRILL_PARAMETERS if n not in ("kt_Nm_per_rad", "section_kind"))

#: the orbit's alpha, k and omega_n (section 4.5), one meaning in every chapter that takes them (4, 11): Table 4.1's
#: at the thesis drill, derived from the drill (drillcore.lumped) at any other
LUMPED_PARAMETERS = {
    "alpha": number(
        "alpha",
        None,
        gt=0,
        none=True,
        doc="stiffness ratio K_w/K_d; None: Table 4.1's 200 at the thesis drill, derived from the drill otherwise",
    ),
    "k_N_per_mm": number(
        "k_N_per_mm",
        None,
        gt=0,
        none=True,
        doc="equivalent stiffness k [N/mm]; None: Table 4.1's 129.9 at the thesis drill, derived otherwise",
    ),
    "omega_n_rad_per_s": number(
        "omega_n_rad_per_s",
        None,
        gt=0,
        none=True,
        doc="time scale omega_n [rad/s]; None: Table 4.1's 2000 at the thesis drill, derived otherwise",
    ),
}


def _drill(*names, **changed) -> tuple[Param, ...]:
    """The drill parameters ``names`` (with thesis defaults changed where a chapter's differ)."""
    out = []
    for n in names:
        p = DRILL_PARAMETERS[n]
        out.append(dataclasses.replace(p, default=changed[n]) if n in changed else p)
    return tuple(out)


_ALL_DRILL = ("length_mm", "pitch_mm", "diameter_mm", "web_mm", "E_GPa", "Izz_m4", "Iyy_m4", "section_kind")

#: every chapter notebook's parameters, with the thesis's values as defaults (tests check that each
#: notebook's parameters cell states the same defaults)
SPECS: dict[str, tuple[Param, ...]] = {
    "ch01_introduction": (
        RUN_NAME,
        DRILL_FILE,
        *_drill("length_mm", "pitch_mm", "diameter_mm", "web_mm"),
        number("phase_deg", 30.0, doc="phase angle drawn [deg]"),
        number("elev_deg", 28.0, doc="3-D view elevation [deg]"),
        number("azim_deg", -64.0, doc="3-D view azimuth [deg]"),
        integer("n_stations", 241, ge=2, doc="stations along the length for the 3-D surface"),
    ),
    "ch02_static_bending": (
        RUN_NAME,
        DRILL_FILE,
        *_drill(*_ALL_DRILL),
        number("phase_deg", 0.0, doc="phase angle Phi at the fixed end [deg]"),
        renamed(number("load_N", 1.0, gt=0, doc="tip load [N], downward"), "force_N"),
    ),
    "ch03_modal": (
        RUN_NAME,
        DRILL_FILE,
        *_drill(*_ALL_DRILL, "density_kg_per_m3", length_mm=100.0),
        number("phase_deg", 0.0, doc="phase angle Phi at the fixed end [deg]"),
        renamed(
            number(
                "mass_per_length_kg_per_m", 0.0, ge=0, doc="mass per length [kg/m]; 0: the strip at density_kg_per_m3"
            ),
            "mass_per_length_kg_m",
        ),
        renamed(number("load_N", 1.0, gt=0, doc="tip force amplitude [N]"), "force_N"),
        number("sweep_max_Hz", 3000.0, ge=0, doc="upper end of the fig 3.1 sweep [Hz]; 0: automatic"),
        integer(
            "sweep_points", 1201, ge=11, doc="forcing frequencies in the sweep (>= 11: the grid brackets the peaks)"
        ),
    ),
    "ch04_orbit": (
        RUN_NAME,
        DRILL_FILE,
        choice(
            "cases",
            "figures",
            ("figures", "single"),
            doc="figures: the thesis's 102 figure cases; single: one orbit at rpm, force_N, lam",
        ),
        flag("show_inline", True, neutral=True, doc="show every figure inline too (display only)"),
        number("xi", 0.07, ge=0, lt=1, doc="damping ratio (Table 4.1)"),
        LUMPED_PARAMETERS["alpha"],
        renamed(LUMPED_PARAMETERS["k_N_per_mm"], "k_N_mm"),
        renamed(LUMPED_PARAMETERS["omega_n_rad_per_s"], "omega_n_rad_s"),
        number("delta_mm", 0.04, gt=0, doc="radial clearance [mm]"),
        number("mu", 0.25, ge=0, doc="friction coefficient at the wall"),
        number("phi_rad", 0.0, doc="phase of the rotating force [rad]"),
        flag(
            "use_derived", False, doc="True: alpha, k, omega_n derived from chapters 2, 3, 5 even at the thesis drill"
        ),
        number(
            "rpm",
            100.0,
            gt=0,
            doc="spindle speed [rev/min] of the force, lambda and combined sweeps and the single case",
        ),
        renamed(
            number("imbalance_N", 1.0, gt=0, doc="imbalance force [N] of the speed sweep and the single case"),
            "force_N",
        ),
        number("lam", 1.0, ge=0, doc="force modulation lambda of the force and speed sweeps and the single case"),
        number("tau_end", 2400.0, gt=0, doc="simulated span in tau = omega_n t"),
        number("tol", 1e-11, ge=1e-14, lt=1, doc="local error tolerance of the contact steps"),
        flag("check_convergence", True, doc="re-run every case at tol/10 and report the change"),
        number("lip_angle_deg", 90.0, doc="lips relative to the imbalance direction [deg]"),
        flag("true_scale", False, doc="lip loci at true scale instead of magnified deviation"),
        *_drill(*_ALL_DRILL, "density_kg_per_m3", "kt_Nm_per_rad"),
    ),
    "ch05_torsion_tests": (
        RUN_NAME,
        DRILL_FILE,
        number("torque_max_Nm", 10.0, gt=0, doc="torque range drawn [N m]"),
        choice("difference_base", "cutting", ("cutting", "opposite", "mean"), doc="base of the direction difference"),
        *_drill("length_mm", "pitch_mm", "diameter_mm", "web_mm", "E_GPa", "kt_Nm_per_rad", "nu"),
        number("confidence", 0.95, gt=0, lt=1, doc="confidence level of the K_t ~ D^n exponent"),
    ),
    "ch06_torsional_vibration": (
        RUN_NAME,
        DRILL_FILE,
        number("rpm", 100.0, gt=0, doc="spindle speed N [rev/min] of figs 6.2-6.14"),
        number("revolutions", 3.0, gt=0, doc="time span of every time plot [spindle revolutions]"),
        choice("stiffness_model", "half-sine", ("half-sine", "bilinear"), doc="nonlinear stiffness model"),
        *_drill("kt_Nm_per_rad"),
        renamed(
            number(
                "kc_Nm_per_rad", 100.0, ge=0, doc="stiffness the work adds in the cutting direction [N m/rad] (eq 6.1)"
            ),
            "Kc_Nm_rad",
        ),
        number("J_kg_m2", None, gt=0, none=True, doc="tip inertia [kg m^2]; None: the drill lumped at its tip"),
        choice("inertia_section", "strip", ("strip", "cylinder"), doc="section for J"),
        number("zeta", 0.07, ge=0, lt=1, doc="torsional damping ratio"),
        number(
            "torque_Nm", None, gt=0, none=True, doc="mean cutting torque [N m]; None: specific-cutting-force estimate"
        ),
        renamed(number("feed_mm_per_rev", 0.2, gt=0, doc="feed per revolution [mm]"), "feed_mm_rev"),
        renamed(number("kc1_N_per_mm2", 1350.0, gt=0, doc="specific cutting force at h = 1 mm [N/mm^2]"), "kc1_N_mm2"),
        number("mc", 0.21, ge=0, lt=1, doc="chip-thickness exponent"),
        *_drill("point_angle_deg"),
        number("rake_deg", 0.0, gt=-90, lt=90, doc="effective rake angle [deg]"),
        number("catalogue_K", 2.22, gt=0, doc="material constant of the catalogue torque formula"),
        number("lam_A", 0.5, ge=0, le=1, doc="torque type A fluctuation: T (1 - lam_A sin wt)"),
        number("lam_B", 0.2, ge=0, le=1, doc="torque type B fluctuation"),
        *_drill("diameter_mm", "web_mm", "length_mm", "pitch_mm", "E_GPa", "Izz_m4", "Iyy_m4", "section_kind"),
        *_drill("density_kg_per_m3"),
        renamed(number("imbalance_N", 0.2, gt=0, doc="orbit imbalance force [N] of figs 6.10-6.14"), "force_N"),
        renamed(number("lam", 1.0, ge=0, doc="orbit force modulation lambda of figs 6.10-6.14"), "lam_orbit"),
        table(
            "coupled_cases",
            [[200.0, 0.3, 1.5], [200.0, 0.2, 2.0], [200.0, 0.2, 3.0]],
            rows=3,
            columns=(number("rpm", None, gt=0), number("F_N", None, gt=0), number("lambda", None, ge=0)),
            doc="[rpm, F_N, lambda] rows of figs 6.15-6.17, 6.18-6.20, 6.21",
        ),
        integer("n_out", 4001, ge=2, doc="output samples per time plot"),
    ),
    "ch07_conclusions": (
        RUN_NAME,
        DRILL_FILE,
        text("results_path", "", doc="folder of the results records (empty: the thesis run's, or your run's)"),
        text("figures_path", "", doc="folder of the figures (empty: the thesis run's, or your run's)"),
    ),
    "explore": (  # writes nothing: runs.parameters checks it, no run folder
        *_drill(*_ALL_DRILL[:-1]),  # the strip's section (the explorer's sliders change D and b)
        number("phase_deg", 0.0, doc="root phase Phi of the static view [deg]"),
        renamed(number("load_N", 1.0, gt=0, doc="tip load of the static view [N]"), "force_N"),
        number("rpm", 100.0, gt=0, doc="spindle speed of the orbit view [rev/min]"),
        renamed(number("imbalance_N", 1.0, gt=0, doc="imbalance force of the orbit view [N]"), "orbit_force_N"),
        number("lam", 1.0, ge=0, doc="force modulation lambda of the orbit view"),
        number("delta_mm", 0.04, gt=0, doc="radial clearance of the orbit view [mm]"),
    ),
    "ch08_two_plane": (
        RUN_NAME,
        DRILL_FILE,
        *_drill(*_ALL_DRILL, "density_kg_per_m3", "kt_Nm_per_rad"),
        renamed(number("load_N", 1.0, gt=0, doc="tip load for the stiffness K_d = F / delta [N]"), "force_N"),
        number("phase_deg", 0.0, doc="root phase for K_d and the single-plane omega_n [deg]"),
        integer("n_modes", 4, ge=1, le=12, doc="two-plane modes shown"),
        choice("model", "two-plane", ("two-plane", "single-plane"), doc="whose K_d, omega_n feed the chapter-4 rerun"),
        renamed(number("rpm", 100.0, gt=0, doc="spindle speed [rev/min] of the orbit rerun"), "orbit_rpm"),
        renamed(number("imbalance_N", 0.2, gt=0, doc="imbalance force [N] of the orbit rerun"), "orbit_force_N"),
        renamed(number("lam", 1.0, ge=0, doc="force modulation lambda of the orbit rerun"), "orbit_lambda"),
        renamed(number("revolutions", 6.0, gt=0, doc="revolutions simulated"), "orbit_revs"),
    ),
    "ch10_fluted_section": (
        RUN_NAME,
        DRILL_FILE,
        *_drill("diameter_mm", "web_mm", "length_mm", "pitch_mm", "E_GPa", "nu"),
        choice("flute", "both", ("both", "circular", "straight-lip"), doc="flute forms computed downstream"),
        *_drill("point_angle_deg"),
        number(
            "test_length_mm",
            None,
            gt=0,
            none=True,
            doc="twisted length of the torsion tests [mm]; None: the DIN 338 flute length of each diameter",
        ),
        *_drill("density_kg_per_m3", "kt_Nm_per_rad"),
        number("phase_deg", 0.0, doc="root phase of K_d and the single-plane omega_n [deg] (eq 4.43: 0)"),
        renamed(number("rpm", 100.0, gt=0, doc="spindle speed [rev/min] of the orbit (fig 4.6: 100)"), "orbit_rpm"),
        renamed(
            number("imbalance_N", 0.2, gt=0, doc="imbalance force [N] of the orbit (fig 4.6: 0.2)"), "orbit_force_N"
        ),
        renamed(number("lam", 1.0, ge=0, doc="force modulation lambda of the orbit (fig 4.6: 1)"), "orbit_lambda"),
        renamed(
            number("revolutions", 2.0, gt=0, doc="revolutions simulated (the hole is the last full one)"), "orbit_revs"
        ),
    ),
    "ch09_regime_maps": (
        RUN_NAME,
        DRILL_FILE,
        *_drill(*_ALL_DRILL, "nu", "density_kg_per_m3", "kt_Nm_per_rad"),
        integer("n_rpm", 20, ge=3, doc="speeds 100-25000 rpm (geometric) of the notebook's own maps"),
        integer("n_other", 4, ge=2, doc="values of each map's second axis (plus the thesis's value)"),
        integer("boundary_steps", 2, ge=1, le=10, doc="bisections per boundary: located to spacing / 2**steps"),
        flag("use_maps", True, doc="use the full-resolution maps of `make maps` (build/maps/) when complete"),
        integer(
            "workers", 1, ge=0, neutral=True, doc="process-pool workers; 1: in-process, 0: every core (same results)"
        ),
    ),
    "ch11_regenerative": (
        RUN_NAME,
        DRILL_FILE,
        *_drill(*_ALL_DRILL, "nu", "density_kg_per_m3", "kt_Nm_per_rad", "point_angle_deg"),
        number("rpm", 3000.0, gt=0, doc="spindle speed [rev/min] of the detailed time-domain case (figure B11.4)"),
        number("imbalance_N", 0.2, gt=0, doc="imbalance force F_imb [N] (eqs 4.18/4.19; fig 4.6: 0.2)"),
        number("lam", 1.0, ge=0, doc="the thesis model's force modulation lambda (the regenerative runs use 0)"),
        number("delta_mm", 0.04, gt=0, doc="radial clearance [mm] (Table 4.1)"),
        number("mu", 0.25, ge=0, doc="friction coefficient at the wall (Table 4.1)"),
        number("xi", 0.07, gt=0, lt=1, doc="damping ratio (Table 4.1)"),
        *LUMPED_PARAMETERS.values(),
        number("feed_mm_per_rev", 0.2, gt=0, doc="feed per revolution [mm] (the lips' chip, chapter 6's 0.2)"),
        number("kc1_N_per_mm2", 1350.0, gt=0, doc="Kienzle's specific cutting force at h = 1 mm [N/mm^2] (chapter 6)"),
        number("mc", 0.21, ge=0, lt=1, doc="Kienzle's chip-thickness exponent (chapter 6)"),
        number(
            "cutting_stiffness_N_per_mm",
            None,
            ge=0,
            none=True,
            doc="a lip's cutting stiffness k_c [N/mm]; None: from the feed, k_c1, m_c, the point angle and D",
        ),
        number(
            "r_n",
            0.5,
            gt=0,
            doc="edge-normal over tangential specific force of a lip (assumed): K_t/K_r = 1/(r_n cos kappa)",
        ),
        number("process_damping_N", 0.0, ge=0, doc="the flank's rubbing force per unit slope of a lip's path [N]"),
        number("mu_f", 0.0, ge=0, doc="the flank's tangential over radial rubbing force (its friction coefficient)"),
        number("min_rpm", 500.0, gt=0, doc="lowest speed of the chart and the boundary [rev/min]"),
        number("max_rpm", 25000.0, gt=0, doc="highest speed of the chart and the boundary [rev/min]"),
        integer("n_speeds", 12, ge=2, doc="speeds of the stability chart (geometric)"),
        integer("n_boundary", 24, ge=2, doc="speeds of the stability boundary (geometric)"),
        number("kc_min_N_per_mm", 1.0, gt=0, doc="lowest cutting stiffness of the chart [N/mm]"),
        number("kc_max_N_per_mm", 1000.0, gt=0, doc="highest cutting stiffness of the chart [N/mm]"),
        integer("n_kc", 8, ge=2, doc="cutting stiffnesses of the chart (geometric)"),
        number("kc_factor", 1.5, gt=1, doc="k_c of the time-domain runs over the critical one at each speed"),
        integer("sim_revs", 20, ge=4, doc="revolutions of each time-domain run"),
    ),
}


def aliases(stem: str) -> dict:
    """{old name: new name} of notebook ``stem``'s renamed parameters (:attr:`Param.aliases`)."""
    return {a: p.name for p in SPECS[stem] for a in p.aliases}


def unused_parameters(stem: str, values) -> list[str]:
    """The drill parameters (:data:`DRILL_PARAMETERS`) among ``values`` that chapter ``stem`` does not use: every
    chapter takes them (one set of flags or one drill file describes the drill everywhere) and lists them as
    unused in its record."""
    if not stem.startswith("ch"):
        return []
    spec = {p.name for p in SPECS[stem]} | set(aliases(stem))
    return sorted(n for n in values if _drill_name(n) in DRILL_PARAMETERS and n not in spec)


def _drill_name(name: str) -> str:
    """A drill parameter's name for ``name`` (itself, or the new name of an old one)."""
    return next((p.name for p in DRILL_PARAMETERS.values() if name in p.aliases), name)


def check_parameters(stem: str, values: dict, stacklevel: int = 2) -> dict:
    """Check ``values`` (name -> value, as papermill gives them) against ``SPECS[stem]``.

    Returns name -> checked value for every parameter of the notebook (missing ones at their
    defaults). Raises ValueError naming the first bad parameter (as it was typed), or listing the unknown
    names. A renamed parameter given by its old name (:func:`aliases`) is taken with a ``DeprecationWarning``
    (``stacklevel`` as for :func:`warnings.warn`); given by both names, differently, it is an error.
    """
    if stem not in SPECS:
        raise ValueError(f"no parameter specification for notebook {stem!r}; known: {', '.join(sorted(SPECS))}")
    spec = {p.name: p for p in SPECS[stem]}
    values = dict(values)
    for old, new in aliases(stem).items():
        if old not in values:
            continue
        v = dataclasses.replace(spec[new], name=old).check(values.pop(old))  # errors name what was typed
        if (
            new in values
            and not _same(spec[new].check(values[new]), spec[new].default)
            and not _same(spec[new].check(values[new]), v)
        ):
            raise ValueError(
                f"{old} is the old name of {new}: give one of them, not both "
                f"(got {old} = {as_typed(v)}, {new} = {as_typed(values[new])})"
            )
        warnings.warn(
            f"{stem}: the parameter {old} is now called {new}; the old name is accepted until the next release",
            DeprecationWarning,
            stacklevel=stacklevel,
        )
        values[new] = v
    for name in unused_parameters(stem, values):  # a drill parameter this chapter does not use: recorded, not refused
        dataclasses.replace(DRILL_PARAMETERS[_drill_name(name)], name=name).check(values.pop(name))
    unknown = sorted(set(values) - set(spec))
    if unknown:
        raise ValueError(
            f"unknown parameter{'s' if len(unknown) > 1 else ''} {', '.join(unknown)} for {stem}; "
            f"it takes: {', '.join(spec)}"
        )
    out = {name: p.check(values.get(name, p.default)) for name, p in spec.items()}  # an alias's is checked twice
    if "web_mm" in out and "diameter_mm" in out and not out["web_mm"] < out["diameter_mm"]:
        raise ValueError(
            f"web_mm must be < diameter_mm ({as_typed(values.get('diameter_mm', 13.0))}), got {as_typed(values.get('web_mm'))}"
        )
    if out.get("section_kind", "strip") != "strip" and (out.get("Izz_m4") is not None or out.get("Iyy_m4") is not None):
        raise ValueError(
            f"section_kind = {out['section_kind']!r} has its own inertias: give Izz_m4/Iyy_m4 (given inertias) or a fluted "
            "section, not both"
        )
    if "lam_A" in out and "lam_B" in out and not out["lam_A"] > out["lam_B"]:
        raise ValueError(
            f"lam_A must be > lam_B ({as_typed(values.get('lam_B', 0.2))}): type A fluctuates more than "
            f"type B, got {as_typed(values.get('lam_A'))}"
        )
    for lo, hi in (("min_rpm", "max_rpm"), ("kc_min_N_per_mm", "kc_max_N_per_mm")):  # ranges: lower end first
        if lo in out and hi in out and not out[lo] < out[hi]:
            raise ValueError(f"{lo} must be < {hi} ({as_typed(out[hi])}), got {as_typed(out[lo])}")
    if out.get("run_name"):
        if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9._-]{0,99}", out["run_name"]):
            raise ValueError(
                f"run_name must be letters, digits, '.', '_' or '-' (a folder name, at most 100 "
                f"characters, not starting with '.' or '-'), got {out['run_name']!r}"
            )
    return out
