"""The report of your drill (``build/runs/<name>/REPORT.md``): what the drill does chapter by chapter, its numbers
beside the thesis drill's (or any other run's), read from the runs' results records.

:func:`drill_report` takes run names ('thesis' is the thesis run, ``build/results/``) and returns Markdown: the
drill itself, then one row per quantity and a column per run. ``tools/report.py --runs A B`` prints it;
``tools/nb.py run --drill FILE`` writes it for the drill against the thesis drill.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from .runs import runs_dir, thesis_results_dir

__all__ = ["THESIS", "results_of", "drill_report", "ROWS"]

THESIS = "thesis"


def results_of(name: str) -> dict:
    """{notebook: its results record} of run ``name`` ('thesis': the thesis run); ValueError if it has none."""
    folder = thesis_results_dir() if name == THESIS else runs_dir() / name / "results"
    records = {p.stem: json.loads(p.read_text(encoding="utf-8")) for p in sorted(Path(folder).glob("*.json"))}
    if not records:
        known = sorted(p.name for p in runs_dir().iterdir() if (p / "results").is_dir()) if runs_dir().is_dir() else []
        raise ValueError(
            f"run {name!r} has no results records in {folder}; runs with records: {', '.join(known) or 'none'}"
        )
    return records


def _get(records: dict, stem: str, *path):
    v = records.get(stem, {}).get("values", {})
    for key in path:
        if not isinstance(v, dict) or key not in v:
            return None
        v = v[key]
    return v


def _param(records: dict, name: str):
    """A drill parameter as the chapter-4 record (else any record) has it."""
    for stem in ("ch04_orbit", *sorted(records)):
        p = records.get(stem, {}).get("parameters", {})
        if name in p:
            return p[name]
    return None


def _g(x, digits: int = 4, scale: float = 1.0) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    return f"{x * scale:z.{digits}g}"


def _pair(x, digits=4, scale=1.0) -> str:
    return "—" if not x else " / ".join(_g(v, digits, scale) for v in x)


def _range(x, scale=1.0) -> str:
    return "—" if not x else f"{_g(min(x), 4, scale)}–{_g(max(x), 4, scale)}"


def _holes(records: dict, sweep: str) -> str:
    cases = _get(records, "ch04_orbit", "cases", sweep) or []
    out = []
    for c in cases:
        if "lobes_last" in c:
            out.append(f"{c.get('rpm', 0):z.0f} rpm {c.get('force_N', 0):z.3g} N: {c['lobes_last']} lobes, "
                       f"RON {c.get('ron_mz_um', math.nan):z.3g} µm")  # fmt: skip
        else:
            out.append(f"{c.get('rpm', 0):z.0f} rpm {c.get('force_N', 0):z.3g} N: no hole (left it)")
    return "<br>".join(out) or "—"


def _speeds(records: dict) -> str:
    regimes = _get(records, "ch10_fluted_section", "speed_regimes") or {}
    out = []
    for name, g in regimes.items():
        windows = ", ".join(f"{a:z.0f}–{b:z.0f}" for a, b in g.get("unbounded_rpm", []))
        windows = f"whirl {windows} rpm" if windows else "no whirl"
        last = g.get("last_contact_rpm")
        last = "never touches" if last is None or last == "nan" else f"last contact {_g(last, 3)} rpm"
        sens = g.get("sensitive_rpm", [])
        if sens:  # edges next to these move with the arithmetic: the ch10 table prints them as swept speeds
            windows += (
                f" (edges fuzzy: rounding-sensitive {min(a for a, _ in sens):z.0f}–{max(b for _, b in sens):z.0f} rpm)"
            )
        out.append(f"{name}: {windows}; {last}")
    return "<br>".join(out) or "—"


def _kt(records: dict) -> str:
    d = _get(records, "ch04_orbit", "derived") or {}
    return d.get("kt_source") or _g(d.get("Kt_Nm_per_rad")) if d else "—"


def _lumped(records: dict, key: str, scale: float = 1.0) -> str:
    c = _get(records, "ch08_two_plane", "chapter4_parameters") or {}
    vals = [c.get(m, {}).get(key) for m in ("single-plane", "two-plane")]
    return "—" if None in vals else _pair(vals, 5, scale)


def _section(records: dict) -> str:
    s = _get(records, "ch10_fluted_section", "sections") or {}
    return (
        "<br>".join(
            f"{k}: A {_g(v.get('area_m2'), 4, 1e6)} mm², I {_g(v.get('I_min_m4'), 4)} / {_g(v.get('I_max_m4'), 4)} m⁴, "
            f"J {_g(v.get('J_m4'), 4)} m⁴"
            for k, v in s.items()
        )
        or "—"
    )


def _conclusions(records: dict) -> str:
    c = _get(records, "ch07_conclusions", "conclusions") or {}
    return "<br>".join(f"{k}: {v.removeprefix('verdict: ') or 'no verdict stated'}" for k, v in c.items()) or "—"


#: (chapter, quantity, function of a run's records -> the cell)
ROWS = (
    (
        "drill",
        "D / L / P / web [mm]",
        lambda r: " / ".join(_g(_param(r, n), 5) for n in ("diameter_mm", "length_mm", "pitch_mm", "web_mm")),
    ),
    (
        "drill",
        "section, E [GPa], density [kg/m³]",
        lambda r: (
            f"{_param(r, 'section_kind') or 'strip'}, {_g(_param(r, 'E_GPa'))}, {_g(_param(r, 'density_kg_per_m3'))}"
        ),
    ),
    (
        "2",
        "tip deflection at Φ = 0, 1 N [µm]",
        lambda r: _g(_get(r, "ch02_static_bending", "tip_deflection_m"), 5, 1e6),
    ),
    (
        "2, 8",
        "K_d over the root phase, single-plane [N/mm]",
        lambda r: _range(_get(r, "ch08_two_plane", "Kd_range_over_phase_N_per_m", "single-plane"), 1e-3),
    ),
    (
        "8",
        "K_d over the root phase, two-plane [N/mm]",
        lambda r: _range(_get(r, "ch08_two_plane", "Kd_range_over_phase_N_per_m", "two-plane"), 1e-3),
    ),
    ("3", "f1 / f2, single-plane [Hz]", lambda r: _pair(_get(r, "ch08_two_plane", "frequencies_single_plane_Hz"))),
    (
        "8",
        "f1 / f2, two-plane [Hz]",
        lambda r: _pair((_get(r, "ch08_two_plane", "frequencies_two_plane_Hz") or [])[:2]),
    ),
    ("5", "K_t [N m/rad] (where it came from)", _kt),
    ("4.5", "K_d single / two-plane [N/mm]", lambda r: _lumped(r, "Kd_N_per_m", 1e-3)),
    ("4.5", "α single / two-plane", lambda r: _lumped(r, "alpha")),
    ("4.5", "k single / two-plane [N/mm]", lambda r: _lumped(r, "k_N_per_m", 1e-3)),
    ("4.5", "ω_n single / two-plane [rad/s]", lambda r: _lumped(r, "omega_n_rad_per_s")),
    ("10", "fluted sections (finite elements)", _section),
    ("4", "holes of the force sweep (100 rpm, λ = 1)", lambda r: _holes(r, "force_sweep")),
    ("4", "holes of the speed sweep (1 N, λ = 1)", lambda r: _holes(r, "speed_sweep")),
    ("9, 10", "whirl windows and last contact at 1 N", _speeds),
    (
        "9",
        "unbounded window of the rpm × force map at 1 N [rpm]",
        lambda r: _range(_get(r, "ch09_regime_maps", "unbounded_window_rpm")),
    ),
    (
        "11",
        "boundary speeds where the regenerative drill cuts three lobes [rpm]",
        lambda r: _range(_get(r, "ch11_regenerative", "three_lobe_speeds")),
    ),
    ("7", "the thesis's conclusions", _conclusions),
)


def drill_report(names) -> str:
    """Markdown: the drills of runs ``names`` side by side, chapter by chapter (see :data:`ROWS`)."""
    names = list(names)
    if not names:
        raise ValueError("names must list at least one run ('thesis' is the thesis run)")
    runs = {n: results_of(n) for n in names}
    lines = [f"# Your drill: {' vs '.join(names)}", ""]
    for n, r in runs.items():
        df = next((rec["drill_file"] for rec in r.values() if "drill_file" in rec), None)
        if df:
            lines += [f"**{n}**: {df.get('description') or df['path']} (drill file `{df['path']}`)", ""]
            lines += [f"- assumed: {a}" for a in df.get("assumptions", [])] + [""]
        elif n == THESIS:
            lines += [f"**{n}**: the thesis drill (section 2.3), the thesis run", ""]
    lines += ["| ch. | quantity | " + " | ".join(names) + " |", "|---|---|" + "---|" * len(names)]
    for chapter, label, cell in ROWS:
        lines.append(f"| {chapter} | {label} | " + " | ".join(cell(r) for r in runs.values()) + " |")
    return "\n".join(lines) + "\n"
