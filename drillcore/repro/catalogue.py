"""The figure catalogue and the reproduction scorecard (every figure and number accounted for).

The catalogue is built from three package-data tables, never typed twice:

* ``data/figures.tsv`` — the thesis's figure list (all 179 figures: number,
  chapter, kind computed / schematic / reconstructed / external, caption, the
  parameters it was drawn at);
* ``data/external_figures.tsv`` — for each external figure (another author's
  result, a photograph) why it cannot be reproduced and what we show instead;
* ``data/extra_figures.tsv`` — the beyond-the-thesis figures (ids ``B<chapter>.<n>``,
  kind ``beyond``) the chapter notebooks register.

Each entry also names the file it is written to (``figures/figure_<number>.png``,
the one save path of :mod:`drillcore.repro.plotting`) and the notebook that draws it:
the notebook that wrote it in the last ``tools/nb.py run`` (the run manifest
``figures/manifest.json``), else the notebook of its chapter
(``notebooks/src/chNN_<slug>.py``; a stem ``ch05_06_<slug>`` covers chapters
5 and 6). So the catalogue fills itself as chapter notebooks land.

The same module reads the results records (``build/results/*.json``) and the
discrepancy log (``discrepancies/chNN.md``) and gives every ``numbers.tsv``
entry a status — see :func:`number_rows` — for ``tools/report.py``, the
chapter-7 scorecard and the tests.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path

from . import thesis
from .report import figures_dir, project_root, results_dir

__all__ = [
    "THESIS_KINDS",
    "BEYOND",
    "MANIFEST",
    "CHAPTERS",
    "CHAPTER_TITLES",
    "Entry",
    "notebooks_src",
    "notebook_stems",
    "chapters_of",
    "chapter_notebook",
    "manifest",
    "writers",
    "entries",
    "by_number",
    "number_from_file",
    "written",
    "shown_instead",
    "ChapterFigures",
    "chapter_figures",
    "load_results",
    "missing_results",
    "Item",
    "discrepancy_files",
    "discrepancy_items",
    "mentions",
    "references",
    "explaining_items",
    "REPRODUCED",
    "DIFFERS_EXPLAINED",
    "DIFFERS_UNEXPLAINED",
    "NOT_REPRODUCIBLE",
    "NOT_COMPARED",
    "NOT_CHECKED",
    "PENDING",
    "STATUSES",
    "Check",
    "NumberRow",
    "all_checks",
    "number_rows",
    "other_checks",
    "ChapterScore",
    "scorecard",
]

THESIS_KINDS = ("computed", "schematic", "reconstructed", "external")
BEYOND = "beyond"
MANIFEST = "manifest.json"
CHAPTERS = tuple(range(1, 9))  # 1-7 the thesis, 8 the beyond-the-thesis notebook
CHAPTER_TITLES = {
    1: "Introduction",
    2: "Static bending of the twisted drill",
    3: "Natural frequencies and mode shapes",
    4: "Orbital dynamics in an oversize hole",
    5: "Torsional stiffness measurements",
    6: "Nonlinear torsional vibration, bending-torsion coupling",
    7: "Conclusions",
    8: "Beyond the thesis: the two-plane model",
    9: "Beyond the thesis: regime maps",
    10: "Beyond the thesis: a real fluted section",
    11: "Beyond the thesis: the regenerative drill (lobed holes as an output)",
}
_STEM = re.compile(r"^ch(\d{2})((?:_\d{2})*)_")


# --- figures ----------------------------------------------------------------
@dataclass(frozen=True)
class Entry:
    """One catalogued figure."""

    number: str  #: '2.18', '4.85.1', or a beyond-the-thesis id 'B8.1'
    chapter: int
    kind: str  #: computed | schematic | reconstructed | external | beyond
    caption: str
    notes: str  #: the parameters it is drawn at (figures.tsv notes)
    notebook: str  #: notebook stem that draws it ('' while its chapter has no notebook)
    reason: str = ""  #: external figures: why it cannot be reproduced
    instead: str = ""  #: external figures: what we show instead
    shown: tuple = ()  #: external figures: the numbers of our figures that show it instead

    @property
    def file(self) -> str:
        """File name in the figures folder (the one save path of drillcore.repro.plotting)."""
        return f"figure_{self.number}.png"

    @property
    def thesis_figure(self) -> bool:
        return self.kind != BEYOND

    @property
    def reproducible(self) -> bool:
        """A thesis figure we draw (computed, schematic redrawn from the model, reconstructed)."""
        return self.kind in THESIS_KINDS and self.kind != "external"

    @property
    def expected(self) -> bool:
        """A file must exist after `make figures` (reproducible thesis figures and beyond-the-thesis ones)."""
        return self.kind != "external"


def notebooks_src() -> Path:
    return project_root() / "notebooks" / "src"


def notebook_stems() -> list[str]:
    """Stems of the chapter notebooks' text twins, sorted (the order `make figures` runs them)."""
    return sorted(p.stem for p in notebooks_src().glob("ch*.py"))


def chapters_of(stem: str) -> set[int]:
    """Chapters a notebook covers, from its stem: 'ch02_static_bending' -> {2}, 'ch05_06_torsion' -> {5, 6}."""
    m = _STEM.match(stem + "_")
    if not m:
        return set()
    return {int(m.group(1))} | {int(c) for c in m.group(2).split("_") if c}


def chapter_notebook(chapter: int, stems: list[str] | None = None) -> str:
    """The notebook of ``chapter`` ('' if none yet); a single-chapter notebook is preferred over a shared one."""
    stems = notebook_stems() if stems is None else stems
    cands = [s for s in stems if chapter in chapters_of(s)]
    cands.sort(key=lambda s: (len(chapters_of(s)), s))
    return cands[0] if cands else ""


def manifest(figdir: Path | None = None) -> dict[str, list[str]]:
    """Figure files each notebook wrote in its last run by tools/nb.py ({} if never run that way)."""
    path = Path(figdir or figures_dir()) / MANIFEST
    if not path.is_file():
        return {}
    data = json.loads(path.read_text(encoding="utf-8"))
    return {str(k): sorted(v) for k, v in data.items()}


def writers(figdir: Path | None = None) -> dict[str, list[str]]:
    """File name -> the notebooks that wrote it in their last run (more than one is a conflict)."""
    out: dict[str, list[str]] = {}
    for stem, files in sorted(manifest(figdir).items()):
        for f in files:
            out.setdefault(f, []).append(stem)
    return out


def _external() -> dict[str, dict]:
    return {row["figure"]: row for row in thesis.read_tsv("external_figures.tsv")}


def _chapter(value: str, where: str) -> int:
    try:
        return int(value)
    except (TypeError, ValueError):
        raise ValueError(f"{where}: chapter must be an integer, got {value!r}") from None


def entries(figdir: Path | None = None) -> list[Entry]:
    """Every catalogued figure: the 179 thesis figures in thesis order, then the beyond-the-thesis ones."""
    stems = notebook_stems()
    wrote = writers(figdir)
    ext = _external()
    out = []

    def notebook(number, chapter):
        w = wrote.get(f"figure_{number}.png")
        return w[0] if w else chapter_notebook(chapter, stems)

    for num, row in thesis.figures().items():
        ch = _chapter(row["chapter"], f"figures.tsv {num}")
        e = ext.get(num, {})
        out.append(
            Entry(
                num,
                ch,
                row["kind"],
                row["caption"],
                row.get("notes") or "",
                notebook(num, ch),
                e.get("reason", ""),
                e.get("instead", ""),
                tuple((e.get("shown") or "").split()),
            )
        )
    for row in thesis.read_tsv("extra_figures.tsv"):
        num = row["figure"]
        ch = _chapter(row["chapter"], f"extra_figures.tsv {num}")
        out.append(Entry(num, ch, row["kind"], row["caption"], row.get("notes") or "", notebook(num, ch)))
    return out


def by_number(figdir: Path | None = None) -> dict[str, Entry]:
    return {e.number: e for e in entries(figdir)}


def number_from_file(name: str) -> str | None:
    """'figure_2.18.png' -> '2.18'; None for files that are not figures (index.html, manifest.json)."""
    m = re.fullmatch(r"figure_(.+)\.png", name)
    return m.group(1) if m else None


def written(entry: Entry, figdir: Path | None = None) -> bool:
    return (Path(figdir or figures_dir()) / entry.file).is_file()


def shown_instead(entry: Entry, figdir: Path | None = None) -> bool:
    """An external figure for which we show a counterpart: its own file, or all the figures it names as shown instead."""
    if written(entry, figdir):
        return True
    d = Path(figdir or figures_dir())
    return bool(entry.shown) and all((d / f"figure_{n}.png").is_file() for n in entry.shown)


@dataclass
class ChapterFigures:
    """Per-chapter figure counts for the scorecard and `make figures`'s summary."""

    chapter: int
    notebooks: list[str]
    thesis: int = 0  #: thesis figures in the chapter
    reproducible: int = 0  #: of which computed / schematic / reconstructed
    written: int = 0  #: reproducible ones whose file exists
    external: int = 0
    external_shown: int = 0  #: external ones for which we draw a counterpart (see shown_instead)
    beyond: int = 0  #: beyond-the-thesis figures registered
    beyond_written: int = 0
    missing: list[str] = field(default_factory=list)

    @property
    def complete(self) -> bool:
        return not self.missing


def chapter_figures(figdir: Path | None = None) -> list[ChapterFigures]:
    """Figure counts per chapter (1-8), with the expected files that are missing."""
    stems = notebook_stems()
    rows = {c: ChapterFigures(c, [s for s in stems if c in chapters_of(s)]) for c in CHAPTERS}
    for e in entries(figdir):
        r = rows.setdefault(e.chapter, ChapterFigures(e.chapter, [s for s in stems if e.chapter in chapters_of(s)]))
        have = written(e, figdir)
        if e.kind == BEYOND:
            r.beyond += 1
            r.beyond_written += have
        elif e.kind == "external":
            r.thesis += 1
            r.external += 1
            r.external_shown += shown_instead(e, figdir)
        else:
            r.thesis += 1
            r.reproducible += 1
            r.written += have
        if e.expected and not have:
            r.missing.append(e.number)
    return [rows[c] for c in sorted(rows)]


# --- results records ----------------------------------------------------------
def load_results(resdir: Path | None = None) -> dict[str, dict]:
    """All results records in build/results, keyed by notebook stem (sorted)."""
    d = Path(resdir or results_dir())
    return {p.stem: json.loads(p.read_text(encoding="utf-8")) for p in sorted(d.glob("*.json"))}


def missing_results(results: dict[str, dict]) -> list[str]:
    """Notebooks (by stem) whose results record is absent."""
    return [s for s in notebook_stems() if s not in results]


# --- discrepancy log ----------------------------------------------------------
@dataclass(frozen=True)
class Item:
    """One ``###`` item of a chapter's discrepancy log."""

    chapter: int
    file: str  #: 'discrepancies/ch02.md'
    heading: str
    body: str

    @property
    def text(self) -> str:
        return f"{self.heading}\n{self.body}"


def discrepancy_files() -> list[Path]:
    """discrepancies/chNN.md in chapter order."""
    files = [p for p in (project_root() / "discrepancies").glob("ch*.md") if chapters_of(p.stem)]
    return sorted(files, key=lambda p: (min(chapters_of(p.stem)), p.name))


def discrepancy_items() -> list[Item]:
    items = []
    for path in discrepancy_files():
        ch = min(chapters_of(path.stem))
        rel = f"discrepancies/{path.name}"
        heading, body = None, []
        for line in path.read_text(encoding="utf-8").splitlines() + ["### "]:
            if line.startswith("### ") or line.startswith("## ") or line.startswith("# "):
                if heading is not None:
                    items.append(Item(ch, rel, heading, "\n".join(body).strip()))
                heading = line[4:].strip() if line.startswith("### ") and line[4:].strip() else None
                body = []
            elif heading is not None:
                body.append(line)
    return items


def mentions(text: str, number_id: str) -> bool:
    """Does ``text`` name numbers.tsv entry ``number_id`` explicitly?

    In backticks (a Markdown code span: ``4.42``) or after "numbers.tsv" always; ids with a letter
    ('fig2.6', '2.3a', 'T4.1-xi') also as a plain word; purely numeric ids
    (equation numbers such as 4.42) also as "eq 4.42" / "equation 4.42".
    """
    esc = re.escape(number_id)
    end = r"(?![\w-]|\.\d)"
    pats = [rf"`{esc}`", rf"numbers\.tsv\W{{1,3}}(?:id\s+)?{esc}{end}"]
    if re.search(r"[A-Za-z]", number_id):
        pats.append(rf"(?<![\w.-]){esc}{end}")
    else:
        pats.append(rf"(?i)\b(?:eq|eqs|equation|equations)\.?\s*{esc}{end}")
    return any(re.search(p, text) for p in pats)


_EQ_REF = re.compile(r"(?i)\beq(?:uation)?s?\.?\s*(\d+\.\d+)")
_FIG_REF = re.compile(r"(?i)\bfig(?:ure)?s?\.?\s*(\d+\.\d+(?:\.\d+)?)")


def references(row: dict) -> tuple[set[str], set[str], set[str]]:
    """(equations, figures, sections) a numbers.tsv row refers to: from its id ('fig2.6', '4.42'), its text and
    its section column."""
    nid = row["id"]
    text = " ".join(row.get(k) or "" for k in ("quantity", "conditions", "remark"))
    eqs = set(_EQ_REF.findall(text))
    figs = set(_FIG_REF.findall(text))
    m = re.fullmatch(r"fig(\d+\.\d+(?:\.\d+)?)", nid)
    if m:
        figs = {m.group(1)}  # its own figure ("as fig2.6" in its conditions is not a reference)
    if re.fullmatch(r"\d+\.\d+", nid):
        eqs.add(nid)
    secs = {row["section"]} if re.fullmatch(r"\d+(?:\.\d+)+", row.get("section") or "") else set()
    return eqs, figs, secs


def _names_ref(text: str, eqs: set[str], figs: set[str], secs: set[str] = frozenset()) -> bool:
    end = r"(?![\d]|\.\d)"
    for kind, nums in ((r"eq(?:uation)?s?", eqs), (r"fig(?:ure)?s?", figs), (r"(?:section|sec|§)s?", secs)):
        for n in nums:
            if re.search(rf"(?i)(?<![\w]){kind}\.?\s*{re.escape(n)}{end}", text):
                return True
    return False


def explaining_items(row: dict, items: list[Item]) -> list[Item]:
    """The discrepancy items about numbers.tsv ``row``, best evidence first.

    Items that name the id explicitly (:func:`mentions`) if there are any; else
    items whose heading names an equation, figure or section the row refers to
    (:func:`references`); else items whose body does. Authors make the link
    certain by writing the id in backticks (a Markdown code span, e.g. ``2.5-phase``).
    """
    nid = row["id"]
    explicit = [it for it in items if mentions(it.text, nid)]
    if explicit:
        return explicit
    refs = references(row)
    if not any(refs):
        return []
    head = [it for it in items if _names_ref(it.heading, *refs)]
    return head or [it for it in items if _names_ref(it.body, *refs)]


# --- numbers ------------------------------------------------------------------
REPRODUCED = "reproduced"
DIFFERS_EXPLAINED = "differs, explained"
DIFFERS_UNEXPLAINED = "differs, not explained"
NOT_REPRODUCIBLE = "not reproducible"
NOT_COMPARED = "not compared"
NOT_CHECKED = "not checked"
PENDING = "pending"
STATUSES = (REPRODUCED, DIFFERS_EXPLAINED, NOT_REPRODUCIBLE, DIFFERS_UNEXPLAINED, NOT_COMPARED, NOT_CHECKED, PENDING)


@dataclass(frozen=True)
class Check:
    stem: str
    key: str
    ours: float
    thesis: float | None
    rel_err: float | None
    rtol: float | None
    ok: bool | None
    skipped: bool


@dataclass
class NumberRow:
    """One numbers.tsv entry with the checks made against it and its status."""

    id: str
    chapter: int
    section: str
    quantity: str
    value: str
    unit: str
    checks: list[Check]
    status: str
    why: list[Item]  #: discrepancy items naming it


def _section_chapter(section: str) -> int:
    m = re.match(r"\D*(\d+)", section)
    return int(m.group(1)) if m else 0


def all_checks(results: dict[str, dict]) -> dict[str, list[Check]]:
    """number_id -> the checks made against it, in stem/key order."""
    by_id: dict[str, list[Check]] = {}
    for stem, rec in sorted(results.items()):
        for key, c in sorted((rec.get("checks") or {}).items()):
            by_id.setdefault(str(c.get("number_id") or key), []).append(_check(stem, key, c))
    return by_id


def _check(stem: str, key: str, c: dict) -> Check:
    def num(name):
        v = c.get(name)
        try:
            return None if v is None else float(v)
        except (TypeError, ValueError):
            return None

    ok = c.get("ok")
    return Check(
        stem,
        key,
        num("ours"),
        num("thesis"),
        num("rel_err"),
        num("rtol"),
        None if ok is None else bool(ok),
        bool(c.get("skipped")),
    )


def number_rows(results: dict[str, dict] | None = None, items: list[Item] | None = None) -> list[NumberRow]:
    """Every numbers.tsv entry, in file order, with its checks and a status.

    reproduced            every comparison made is within its tolerance
    differs, explained    some comparison is outside tolerance and the discrepancy log names the id
    differs, not explained  outside tolerance and no log item names it (a gap to close)
    not reproducible      no comparison, and the discrepancy log says why (names the id)
    not compared          only runs at parameters other than the thesis's (checks skipped)
    not checked           the chapter's notebook ran but nothing checks this number (a gap)
    pending               no results record of the chapter's notebook yet
    """
    results = load_results() if results is None else results
    items = discrepancy_items() if items is None else items
    by_id = all_checks(results)
    ran = set()
    for stem in results:
        ran |= chapters_of(stem)
    rows = []
    for nid, row in thesis.numbers().items():
        ch = _section_chapter(row["section"])
        checks = by_id.get(nid, [])
        why = explaining_items(row, items)
        made = [c for c in checks if not c.skipped]
        if made:
            if all(c.ok for c in made):
                status = REPRODUCED
            else:
                status = DIFFERS_EXPLAINED if why else DIFFERS_UNEXPLAINED
        elif checks:
            status = NOT_COMPARED
        elif ch not in ran:
            status = PENDING
        elif why:
            status = NOT_REPRODUCIBLE
        else:
            status = NOT_CHECKED
        rows.append(NumberRow(nid, ch, row["section"], row["quantity"], row["value"], row["unit"], checks, status, why))
    return rows


def other_checks(results: dict[str, dict]) -> list[Check]:
    """Checks against thesis values whose number_id is not a numbers.tsv id (read off figures, captions...)."""
    known = set(thesis.numbers())
    return [c for nid, cs in sorted(all_checks(results).items()) if nid not in known for c in cs]


# --- scorecard ----------------------------------------------------------------
@dataclass
class ChapterScore:
    chapter: int
    figures: ChapterFigures
    numbers: dict[str, int]  #: status -> count of numbers.tsv ids of this chapter
    results_present: list[str]
    results_missing: list[str]

    @property
    def n_numbers(self) -> int:
        return sum(self.numbers.values())


def scorecard(results: dict[str, dict] | None = None, figdir: Path | None = None) -> list[ChapterScore]:
    """Figures written vs reproducible and numbers by status, per chapter (1-8)."""
    results = load_results() if results is None else results
    rows = number_rows(results)
    out = []
    for f in chapter_figures(figdir):
        counts = {s: 0 for s in STATUSES}
        for r in rows:
            if r.chapter == f.chapter:
                counts[r.status] += 1
        present = [s for s in f.notebooks if s in results]
        missing = [s for s in f.notebooks if s not in results]
        out.append(ChapterScore(f.chapter, f, counts, present, missing))
    return out
