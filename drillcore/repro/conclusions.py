"""Chapter 7's conclusions beside the evidence the chapter notebooks computed, and the reproduction scorecard.

Reproduction bookkeeping (it reads results records and the catalogue, never computes physics): the
chapter-7 notebook loads the records of a run (:class:`Evidence`), prints each conclusion I-V of section
7.1 with the numbers that bear on it and a verdict (:class:`Conclusion`, from :func:`conclusion_i` ...
:func:`conclusion_v`), and ends with the per-chapter :class:`Scorecard`. A conclusion is evaluated only
on evidence computed at the thesis's parameters: a record made at other parameters has its numbers
shown, and its verdict reads "not evaluated".
"""

from __future__ import annotations

import json
import math
from dataclasses import astuple, dataclass
from pathlib import Path

import numpy as np

from ..numerics.records import fields_record
from . import catalogue, runs

__all__ = [
    "THESIS_CHAPTERS",
    "SPINDLE_RPM",
    "result_dirs",
    "run_status",
    "differs_from_thesis",
    "ChapterRecord",
    "Evidence",
    "Conclusion",
    "not_evaluated",
    "verdict",
    "conclusion_i",
    "conclusion_ii",
    "conclusion_iii",
    "conclusion_iv",
    "conclusion_v",
    "CONCLUSIONS",
    "ScoreRow",
    "Scorecard",
    "scorecard",
]

#: the thesis's chapters whose records chapter 7 reads (chapter 7 itself draws no figure)
THESIS_CHAPTERS = range(1, 7)
#: upper end of common high-speed machining spindles [rpm] (our assumption, conclusion II)
SPINDLE_RPM = 40000.0


def result_dirs(run_name: str = "", results_path: str = "", figures_path: str = "") -> tuple[Path, Path]:
    """(results folder, figures folder) a chapter-7 run reads: the given paths, else ``run_name``'s run folders,
    else the thesis run's."""
    run_dir = runs.runs_dir() / run_name if run_name else None
    res = Path(results_path) if results_path else (run_dir / "results" if run_dir else runs.thesis_results_dir())
    fig = Path(figures_path) if figures_path else (run_dir / "figures" if run_dir else runs.thesis_figures_dir())
    return res, fig


def run_status(resdir: Path, stem: str) -> list[str]:
    """One line per notebook of a named run (its ``status.json`` beside ``resdir``) other than ``stem``."""
    status_file = Path(resdir).parent / "status.json"
    status = json.loads(status_file.read_text(encoding="utf-8")) if status_file.is_file() else {}
    return [
        f"  {name:<28s} {st.get('state', '?')}" + (f" ({st['error']})" if st.get("error") else "")
        for name, st in sorted(status.items())
        if name != stem
    ]


def _show(x) -> str:
    return f"{x:zg}" if isinstance(x, (int, float)) and not isinstance(x, bool) else repr(x)


def differs_from_thesis(record: dict) -> str:
    """'diameter_mm 10 (thesis 13), ...' for a record made at other parameters than the thesis's; '' at the
    thesis's (neutral parameters and run_name do not count)."""
    spec = runs.SPECS.get(record.get("notebook"), ())
    given = record.get("parameters", {})
    out = []
    for p in spec:
        if p.name == "run_name" or p.neutral or p.name not in given:
            continue
        v = given[p.name]
        if not runs.same_value(v, p.default):
            out.append(f"{p.name} {_show(v)} (thesis {_show(p.default)})")
    return ", ".join(out)


@dataclass(frozen=True)
class ChapterRecord:
    """One chapter notebook's results record, and how its parameters differ from the thesis's ('' if not)."""

    chapter: int
    data: dict
    differs: str

    @property
    def thesis_evidence(self) -> bool:
        """Computed at the thesis's parameters: a verdict on the thesis's conclusion applies."""
        return not self.differs

    def value(self, key: str):
        """A value of the record, or None."""
        return self.data.get("values", {}).get(key)

    def note(self) -> str:
        """The line said when the record is at other parameters ('' otherwise)."""
        if not self.differs:
            return ""
        return (
            f"  [chapter {self.chapter}: this record is at other parameters than the thesis's ({self.differs}): "
            "its numbers are shown, but the thesis's conclusion is not evaluated on them]"
        )


@dataclass(frozen=True)
class Evidence:
    """The results records of one run, the numbers.tsv rows with their statuses, and the chapters' notebooks."""

    results: dict
    rows: tuple
    stems: dict

    @classmethod
    def load(cls, resdir: Path) -> Evidence:
        results = catalogue.load_results(resdir)
        stems = {ch: catalogue.chapter_notebook(ch) for ch in THESIS_CHAPTERS}
        return cls(results, tuple(catalogue.number_rows(results)), stems)

    @property
    def by_id(self) -> dict:
        return {r.id: r for r in self.rows}

    @property
    def missing(self) -> list[int]:
        """Thesis chapters without a results record."""
        return [ch for ch, stem in self.stems.items() if stem not in self.results]

    @property
    def other_parameters(self) -> list[int]:
        """Thesis chapters whose record is at other parameters than the thesis's."""
        return [ch for ch, s in self.stems.items() if s in self.results and differs_from_thesis(self.results[s])]

    def chapter_table(self) -> str:
        lines = [f"{'chapter':<8s} {'notebook':<28s} results record"]
        for ch, stem in self.stems.items():
            state = (
                "present"
                if stem in self.results
                else ("missing (notebook not run)" if stem else "missing (no notebook yet)")
            )
            lines.append(f"{ch:<8d} {stem or '-':<28s} {state}")
        lines.append("chapters without results: " + (", ".join(map(str, self.missing)) if self.missing else "none"))
        return "\n".join(lines)

    def record(self, chapter: int) -> ChapterRecord | None:
        """Chapter ``chapter``'s record (at any parameters), or None."""
        stem = self.stems.get(chapter) or catalogue.chapter_notebook(chapter)
        if stem not in self.results:
            return None
        return ChapterRecord(chapter, self.results[stem], differs_from_thesis(self.results[stem]))

    def ours(self, number_id: str, index: int = 0):
        """Our value of numbers.tsv entry ``number_id`` (the index-th check made against it), or None."""
        r = self.by_id.get(number_id)
        made = [c for c in (r.checks if r else []) if not c.skipped]
        return made[index].ours if len(made) > index else None

    def chapter_ids(self, chapter: int) -> list[str]:
        return [r.id for r in self.rows if r.chapter == chapter]

    def status_line(self, ids) -> str:
        """How many of these numbers.tsv entries are reproduced, and the others' status."""
        by_id = self.by_id
        sts = [by_id[i].status for i in ids if i in by_id]
        counts = {s: sts.count(s) for s in catalogue.STATUSES if sts.count(s)}
        return ", ".join(f"{n} {s}" for s, n in counts.items()) or "none"


def scalars(record: ChapterRecord | None, words, limit: int = 24) -> list[tuple[str, object]]:
    """(key path, value) of the record's scalar values, nested dicts flattened ('hole.F_0.2.lobes'), whose path
    contains one of ``words``; at most ``limit``, in sorted order."""
    if record is None:
        return []
    out = []

    def walk(prefix, v):
        if isinstance(v, dict):
            for k in sorted(v, key=str):
                walk(f"{prefix}.{k}" if prefix else str(k), v[k])
        elif isinstance(v, (int, float, bool)) and any(w in prefix.lower() for w in words):
            out.append((prefix, v))

    walk("", record.data.get("values", {}))
    return out[:limit]


@dataclass(frozen=True)
class Conclusion:
    """One conclusion of section 7.1 beside our evidence: the lines printed, and the verdict ('' if none given)."""

    number: str
    chapter: int
    lines: tuple
    verdict: str = ""

    def to_record(self) -> dict:
        return fields_record(self)

    def __str__(self) -> str:
        return self.table()

    def table(self) -> str:
        return "\n".join(self.lines)


def not_evaluated(chapter: int) -> str:
    return f"verdict: not evaluated — the chapter-{chapter} evidence is not at the thesis's parameters"


def verdict(r: ChapterRecord, text: str) -> str:
    """The verdict line: on the thesis's conclusion at the thesis's parameters; at a run's own parameters (your
    drill) the same test on that run's evidence, said to be about that drill: does the conclusion hold for it."""
    return f"verdict: {text}" if r.thesis_evidence else f"verdict: for this run's drill ({r.differs}): {text}"


def _start(ev: Evidence, chapter: int, ids=None) -> tuple[ChapterRecord | None, list[str]]:
    r = ev.record(chapter)
    if r is None:
        out = [f"  [chapter {chapter}: no results record yet — its notebook has not run; evidence below is incomplete]"]
    else:
        out = [r.note()] if r.differs else []
    ids = ev.chapter_ids(chapter) if ids is None else ids
    out.append(f"chapter-{chapter} numbers: {ev.status_line(ids)}")
    return r, out


def _done(number: str, chapter: int, out: list[str]) -> Conclusion:
    verdict = next((ln for ln in out if ln.startswith("verdict: ")), "")
    return Conclusion(number, chapter, tuple(out), verdict)


def _v(r: ChapterRecord | None, key: str):
    return None if r is None else r.value(key)


def conclusion_i(ev: Evidence) -> Conclusion:
    """I: static bending, the stiffness depends on pitch and length (chapter 2)."""
    r2, out = _start(ev, 2)
    tip, kd = _v(r2, "tip_deflection_m"), _v(r2, "lateral_stiffness_N_per_m")
    if tip is not None:
        who = "the thesis drill" if r2.thesis_evidence else "the run's drill"
        out.append(f"tip deflection of {who} at phase 0: {tip:z.5e} m; lateral stiffness Kd = {kd / 1e3:z.4f} N/mm")
    ext = _v(r2, "phase_extreme_deflections_m")
    if isinstance(ext, dict) and ext:
        out.append(f"\n{'pitch P [mm]':>12s} {'largest |d| [um]':>17s} {'smallest |d| [um]':>18s} {'ratio':>7s}")
        big, small = [], []
        for p in sorted(ext, key=float):
            a, b = sorted(abs(v) for v in ext[p])[::-1]
            big.append(a)
            small.append(b)
            out.append(f"{float(p):z12.0f} {a * 1e6:z17.3f} {b * 1e6:z18.3f} {a / b:z7.3f}")
        out.append(
            f"over the pitches the largest deflection ranges {min(big) * 1e6:z.3f}-{max(big) * 1e6:z.3f} um and the "
            f"smallest {min(small) * 1e6:z.3f}-{max(small) * 1e6:z.3f} um: the pitch changes the stiffness by "
            f"{(max(big) / min(big) - 1) * 100:z.1f} % (compliant orientation) and "
            f"{(max(small) / min(small) - 1) * 100:z.1f} % (stiff one)"
        )
    d96, d112 = ev.ours("fig2.6"), ev.ours("fig2.12")
    if d96 is not None and d112 is not None:
        out.append(
            f"\nlength: phase 0, L = 96 mm: {d96:z.5e} m; L = 112 mm: {d112:z.5e} m; ratio {d112 / d96:z.4f} "
            f"(an untwisted beam scales as L^3: {(112 / 96) ** 3:z.4f})"
        )
    mono = _v(r2, "characteristic_monotonic")
    if isinstance(mono, dict):
        out.append(
            "end deflection at the characteristic phase strictly increasing with length: "
            + ", ".join(f"{k} reading: {'yes' if v else 'no'}" for k, v in sorted(mono.items()))
        )
        if mono.get("physical") and not mono.get("thesis"):
            out.append(
                verdict(
                    r2,
                    "SUPPORTED that stiffness depends on pitch and length; QUALIFIED on length: with the load fixed "
                    "to the lips (physical reading) a shorter drill is always stiffer — the 'critical lengths' of "
                    "section 2.6 come from the thesis's reading of the characteristic phase (discrepancies/ch02.md)",
                )
            )
    elif r2 is not None:
        out.append(verdict(r2, "SUPPORTED on pitch; the length evidence is not recorded"))
    return _done("I", 2, out)


def conclusion_ii(ev: Evidence, spindle_rpm: float = SPINDLE_RPM) -> Conclusion:
    """II: the first natural frequency is reachable by high-speed spindles, the second is not (chapter 3)."""
    r3, out = _start(ev, 3, ["3.3a", "3.3b"])
    f1, f2 = _v(r3, "f1_Hz"), _v(r3, "f2_Hz")
    if f1 is not None and f2 is not None:
        L3, m3 = r3.value("length_mm"), r3.value("mass_per_length_kg_per_m")
        out.append(
            f"ours (L = {L3:z.0f} mm, m = {m3:z.4f} kg/m, {r3.value('mass_source')}): f1 = {f1:z.2f} Hz, "
            f"f2 = {f2:z.2f} Hz, f2/f1 = {f2 / f1:z.4f}"
        )
        c4 = r3.value("chapter4") or {}
        if c4:
            out.append(
                f"the chapter-4 drill (L = {c4['length_mm']:z.0f} mm): f1 = {c4['f1_Hz']:z.2f} Hz, "
                f"omega_n = {c4['omega_n_rad_per_s']:z.2f} rad/s"
            )
        n1 = 60 * c4.get("f1_Hz", f1)
        out.append(
            f"f1 as a spindle speed: {n1:z.0f} rpm for a once-per-revolution force. The lobed force of chapter 4, "
            f"(1 - lambda sin 3wt) e^(iwt) (eqs 4.18, 4.19), also has components at +4w and -2w, which meet f1 at "
            f"{n1 / 4:z.0f} rpm and {n1 / 2:z.0f} rpm"
        )
        out.append(f"f2 as a spindle speed: {60 * f2:z.0f} rpm (4x component: {60 * f2 / 4:z.0f} rpm)")
        f2_reach = "is out of reach even for the 4x component" if 60 * f2 / 4 > spindle_rpm else None
        out.append(
            verdict(
                r3,
                f"{'SUPPORTED' if n1 < spindle_rpm < 60 * f2 / 4 else 'QUALIFIED'} — f1 ({n1:z.0f} rpm) "
                f"{'is' if n1 < spindle_rpm else 'is not'} within reach of a high-speed spindle (up to "
                f"~{spindle_rpm:z.0f} rpm) and its 4x resonance ({n1 / 4:z.0f} rpm) is an ordinary drilling speed; f2 "
                f"{f2_reach or 'is reachable by the 4x component'}",
            )
        )
    return _done("II", 3, out)


def conclusion_iii(ev: Evidence) -> Conclusion:
    """III: lobed holes and wandering in the clearance hole (chapter 4): the derived parameters and hole metrics."""
    r4, out = _start(ev, 4)
    for nid in ("4.43", "4.44", "4.45", "4.46", "4.47"):
        r, v = ev.by_id[nid], ev.ours(nid)
        out.append(f"  {nid:<6s} {r.quantity:<58s} ours {'-' if v is None else f'{v:z.6g}':>12s}  {r.status}")
    for k, v in scalars(r4, ["lobe", "round", "wander", "offset", "bounded"], limit=40):
        out.append(f"  {k:<44s} {str(v) if isinstance(v, bool) else f'{v:z.6g}'}")
    return _done("III", 4, out)


def conclusion_iv(ev: Evidence) -> Conclusion:
    """IV: the torsional stiffness is the same in both directions (chapter 5)."""
    r5, out = _start(ev, 5)
    diffs = []
    kt = _v(r5, "stiffness_Nm_rad") or {}
    out.append(f"{'drill':>6s} {'Kt cutting':>12s} {'Kt opposite':>12s} {'(opp-cut)/cut':>14s}   [Nm/rad]")
    for n, D in ((1, "10.5"), (2, "11.0"), (3, "12.0"), (4, "13.0")):
        key = f"{float(D):zg}mm"
        a = kt.get(f"{key}_cutting", ev.ours(f"5.{n}a"))
        b = kt.get(f"{key}_opposite", ev.ours(f"5.{n}b"))
        if a is None or b is None:
            out.append(f"{D:>6s} {'-':>12s} {'-':>12s} {'-':>14s}")
            continue
        diffs.append((b - a) / a)
        out.append(f"{D:>6s} {a:z12.3f} {b:z12.3f} {100 * diffs[-1]:+z13.2f}%")
    if diffs:
        spread = 100 * np.std(diffs, ddof=1) if len(diffs) > 1 else math.nan
        out.append(
            f"differences {100 * min(diffs):+z.2f} % to {100 * max(diffs):+z.2f} %, mean {100 * np.mean(diffs):+z.2f} %, "
            f"spread (std) {spread:z.2f} %"
        )
        same_sign = all(d > 0 for d in diffs) or all(d < 0 for d in diffs)
        if r5 is not None and not r5.thesis_evidence:
            out.append(
                "(the eight stiffnesses are the measured data of the four tested drills, the same in every run: the "
                "verdict is about those drills, not about the drill of this run)"
            )
        out.append(
            f"verdict: QUALIFIED — the two directions agree within {100 * max(abs(d) for d in diffs):z.2f} %"
            f"{', always the same sign' if same_sign else ', with no consistent sign'}; 'equal' is the reading within "
            "this scatter (one test per direction, no repeatability reported), not a measured equality"
        )
    return _done("IV", 5, out)


def conclusion_v(ev: Evidence) -> Conclusion:
    """V: nonlinear stiffness and bending-torsion coupling reduce the twist (chapter 6)."""
    r6, out = _start(ev, 6)
    claims = _v(r6, "section_6_4") or {}
    if claims:
        out.append(
            f"{'torque':>6s} {'stiffness':>10s} {'max theta [mrad]':>17s} {'peak reduction':>15s} {'quasi-static':>13s}"
        )
        for k in sorted(claims):
            c = claims[k]
            typ, model = k.split("_", 1)
            out.append(
                f"{typ:>6s} {model:>10s} {c['max_mrad']:z17.3f} {100 * c['peak_suppression']:z14.2f}% "
                f"{100 * c['peak_suppression_quasi_static']:z12.2f}%"
            )
    coupling = _v(r6, "coupling") or {}
    if coupling:
        out.append(
            f"\n{'figure':>6s} {'N [rpm]':>8s} {'F [N]':>6s} {'lambda':>6s} "
            f"{'coupled < uncoupled at every instant':>37s} "
            f"{'mean shift':>11s} {'largest shift [mrad]':>21s}"
        )
        for fig in sorted(coupling, key=lambda n: [int(t) for t in n.split(".")]):
            c = coupling[fig]
            out.append(
                f"{fig:>6s} {c['rpm']:z8.0f} {c['force_N']:z6.2f} {c['lam']:z6.1f} {str(c['always_smaller']):>37s} "
                f"{100 * c['mean_shift_relative']:z10.2f}% {-c['diff_min_mrad']:z21.3f}"
            )
    if claims and coupling:
        cuts = [c["peak_suppression"] for k, c in claims.items() if not k.endswith("_linear")]
        always = all(c["always_smaller"] for c in coupling.values())
        out.append(
            verdict(
                r6,
                f"{'SUPPORTED' if always and min(cuts) > 0 else 'QUALIFIED'} — the nonlinear stiffness lowers the "
                f"peak twist by {100 * min(cuts):z.1f}-{100 * max(cuts):z.1f} % and the coupled twist is "
                f"{'below the uncoupled at every instant' if always else 'not always below the uncoupled'}; both "
                "follow from the quasi-static balance T(1 - lambda sin wt)/K_s(t) with theta_c = S/R >= 0, so they "
                "hold by construction (discrepancies/ch06.md)",
            )
        )
    return _done("V", 6, out)


#: the five conclusions of section 7.1, in order
CONCLUSIONS = (conclusion_i, conclusion_ii, conclusion_iii, conclusion_iv, conclusion_v)


@dataclass(frozen=True)
class ScoreRow:
    """One chapter's (or the total's) line of the scorecard: figures and numbers.tsv entries by status."""

    written: int  #: reproducible thesis figures whose file exists
    reproducible: int  #: thesis figures we draw (computed, schematic, reconstructed)
    external: int  #: external figures, catalogued with the reason
    numbers: int  #: numbers.tsv entries
    reproduced: int
    explained: int  #: differs, the reason logged
    not_reproducible: int
    open: int  #: differs unexplained, not checked or not compared
    pending: int

    def __add__(self, other: ScoreRow) -> ScoreRow:
        return ScoreRow(*(a + b for a, b in zip(astuple(self), astuple(other))))

    def line(self, label: str) -> str:
        frac = f"{self.written}/{self.reproducible}"
        return (
            f"{label:>2s} {frac:>9s} {self.external:8d} {self.numbers:7d} {self.reproduced:10d} "
            f"{self.explained:9d} {self.not_reproducible:9d} {self.open:5d} {self.pending:7d}"
        )

    def to_record(self) -> dict:
        """The record's short keys: w, r, e, n, ok, ex, nr, op, pe."""
        return dict(zip(("w", "r", "e", "n", "ok", "ex", "nr", "op", "pe"), astuple(self)))


@dataclass(frozen=True)
class Scorecard:
    """Per thesis chapter (``rows[chapter]``, a :class:`ScoreRow`): figures written / reproducible, external
    figures, numbers by status; the chapters without a record and those at other parameters."""

    rows: dict
    missing: tuple = ()
    other_parameters: tuple = ()

    @property
    def total(self) -> ScoreRow:
        return sum(self.rows.values(), ScoreRow(*[0] * 9))

    def __str__(self) -> str:
        return self.table()

    def table(self) -> str:
        lines = [
            f"{'ch':>2s} {'figures':>9s} {'external':>8s} {'numbers':>7s} {'reproduced':>10s} {'explained':>9s} "
            f"{'not repr.':>9s} {'open':>5s} {'pending':>7s}"
        ]
        lines += [r.line(f"{ch:2d}") for ch, r in self.rows.items()]
        t = self.total
        lines.append(t.line("") + "  total")
        lines.append(
            f"\nfigures: {t.written} of {t.reproducible} reproducible thesis figures written "
            f"({100 * t.written / t.reproducible:z.1f} %), {t.external} external catalogued with the reason"
        )
        lines.append(
            f"numbers: {t.reproduced} of {t.numbers} reproduced within tolerance, {t.explained} differ with the reason "
            f"logged, {t.not_reproducible} not reproducible (reason logged), {t.open} open, {t.pending} pending"
        )
        if self.missing:
            lines.append("incomplete: no results yet for chapter(s) " + ", ".join(map(str, self.missing)))
        if self.other_parameters:
            lines.append(
                "at other parameters than the thesis's (their checks skipped, their numbers 'not compared', their "
                "figures your drill's): chapter(s) " + ", ".join(map(str, self.other_parameters))
            )
        return "\n".join(lines)

    def to_record(self) -> dict:
        """{'scorecard': {chapter: row, 'total': row}, 'chapters_missing_results': [...]}: ch07's record."""
        card = {str(ch): r.to_record() for ch, r in self.rows.items()}
        card["total"] = self.total.to_record()
        return {"scorecard": card, "chapters_missing_results": list(self.missing)}


def scorecard(ev: Evidence, figdir: Path) -> Scorecard:
    """The :class:`Scorecard` of the thesis chapters from :func:`drillcore.repro.catalogue.scorecard`."""
    rows = {}
    for s in catalogue.scorecard(ev.results, figdir):
        if s.chapter not in THESIS_CHAPTERS:
            continue
        f, c = s.figures, s.numbers
        rows[s.chapter] = ScoreRow(
            written=f.written,
            reproducible=f.reproducible,
            external=f.external,
            numbers=s.n_numbers,
            reproduced=c[catalogue.REPRODUCED],
            explained=c[catalogue.DIFFERS_EXPLAINED],
            not_reproducible=c[catalogue.NOT_REPRODUCIBLE],
            open=c[catalogue.DIFFERS_UNEXPLAINED] + c[catalogue.NOT_CHECKED] + c[catalogue.NOT_COMPARED],
            pending=c[catalogue.PENDING],
        )
    return Scorecard(rows, tuple(ev.missing), tuple(ev.other_parameters))
