"""The figure catalogue, the number statuses of REPRODUCTION.md, and the chapter-1/7 records.

Tests that look at figures/ or build/results/ need `make figures` first. Under `make test`
(DRILLCORE_REQUIRE_RESULTS=1) a missing file is a failure; run by hand without them, those
tests skip and say why. A chapter whose notebook has not landed yet fails under `make test`
unless it is listed in DRILLCORE_PENDING_CHAPTERS (e.g. "3,4"), which turns its checks into
skips that name it.
"""

import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from drillcore.repro import catalogue, report, thesis

ROOT = Path(__file__).resolve().parent.parent
REQUIRE = bool(os.environ.get("DRILLCORE_REQUIRE_RESULTS"))
PENDING = {int(c) for c in re.split(r"[,\s]+", os.environ.get("DRILLCORE_PENDING_CHAPTERS", "")) if c}
THESIS_CHAPTERS = range(1, 8)


def need(condition, message):
    """Skip (run by hand) or fail (under make test) when an output of `make figures` is absent."""
    if condition:
        return
    if REQUIRE:
        pytest.fail(message)
    pytest.skip(message + " (run `make figures` first)")


# --- the catalogue against the thesis's figure list ------------------------------------------
def test_catalogue_is_the_thesis_figure_list():
    thesis_figs = thesis.figures()
    entries = [e for e in catalogue.entries() if e.thesis_figure]
    assert len(entries) == 179 == len(thesis_figs)
    assert [e.number for e in entries] == list(thesis_figs)
    for e in entries:
        row = thesis_figs[e.number]
        assert (str(e.chapter), e.kind, e.caption) == (row["chapter"], row["kind"], row["caption"])
        assert e.kind in catalogue.THESIS_KINDS
        assert int(e.number.split(".")[0]) == e.chapter, f"figure {e.number} listed under chapter {e.chapter}"
        assert e.file == f"figure_{e.number}.png"


def test_figure_numbers_are_contiguous_per_chapter():
    """Each chapter numbers its figures 1..n without gaps or repeats; sub-figures (4.5.1-2, 4.85.1-8) count
    for their parent number and are numbered 1..k themselves."""
    nums = list(thesis.figures())
    assert len(nums) == len(set(nums))
    groups = {}
    for num in nums:
        parts = num.split(".")
        for depth in range(2, len(parts) + 1):
            groups.setdefault(tuple(parts[: depth - 1]), set()).add(int(parts[depth - 1]))
    for prefix, seq in groups.items():
        assert sorted(seq) == list(range(1, len(seq) + 1)), f"figures {'.'.join(prefix)}.*: {sorted(seq)}"
    chapters = sorted({int(n.split(".")[0]) for n in nums})
    assert chapters == list(range(1, 7))


def test_every_external_figure_has_a_reason_and_what_we_show_instead():
    ext = {row["figure"]: row for row in thesis.read_tsv("external_figures.tsv")}
    externals = [n for n, r in thesis.figures().items() if r["kind"] == "external"]
    assert sorted(ext) == sorted(externals), "external_figures.tsv must list exactly the external figures"
    known = catalogue.by_number()
    for e in catalogue.entries():
        if e.kind == "external":
            assert len(e.reason) > 30 and len(e.instead) > 10, e.number
            for n in e.shown:
                assert n in known and known[n].expected, f"{e.number}: shown instead {n!r} is not a figure we draw"
        else:
            assert not e.reason and not e.instead and not e.shown, e.number


def test_beyond_the_thesis_figures_are_registered_properly():
    rows = thesis.read_tsv("extra_figures.tsv")
    ids = [r["figure"] for r in rows]
    assert len(ids) == len(set(ids)), "an id registered twice in extra_figures.tsv"
    for r in rows:
        assert r["figure"] not in thesis.figures(), f"{r['figure']} collides with a thesis figure"
        m = re.fullmatch(r"B(\d+)\.\d+", r["figure"])
        assert m, f"beyond-the-thesis id {r['figure']!r} must look like B<chapter>.<n>"
        assert int(m.group(1)) == int(r["chapter"]), f"{r['figure']} registered under chapter {r['chapter']}"
        assert r["kind"] == "beyond" and r["caption"].strip(), r["figure"]


def test_reproducible_counts():
    rows = {c.chapter: c for c in catalogue.chapter_figures()}
    assert sum(c.thesis for c in rows.values()) == 179
    assert sum(c.reproducible for c in rows.values()) + sum(c.external for c in rows.values()) == 179
    kinds = [r["kind"] for r in thesis.figures().values()]
    assert sum(c.reproducible for c in rows.values()) == sum(k != "external" for k in kinds)


def test_notebook_stems_name_their_chapters():
    assert catalogue.chapters_of("ch02_static_bending") == {2}
    assert catalogue.chapters_of("ch05_06_torsion") == {5, 6}
    assert catalogue.chapters_of("notes") == set()
    assert catalogue.chapter_notebook(6, ["ch05_06_torsion", "ch06_coupling"]) == "ch06_coupling"
    assert catalogue.chapter_notebook(5, ["ch05_06_torsion", "ch06_coupling"]) == "ch05_06_torsion"
    assert catalogue.chapter_notebook(3, ["ch02_static_bending"]) == ""
    for stem in catalogue.notebook_stems():
        assert catalogue.chapters_of(stem), f"notebooks/src/{stem}.py: name must start chNN_ (or chNN_MM_)"


@pytest.mark.parametrize("chapter", THESIS_CHAPTERS)
def test_chapter_has_a_notebook(chapter):
    if chapter in PENDING:
        pytest.skip(f"chapter {chapter} is listed as pending in DRILLCORE_PENDING_CHAPTERS")
    nb = catalogue.chapter_notebook(chapter)
    assert nb or not REQUIRE, f"chapter {chapter} has no notebook notebooks/src/ch{chapter:02d}_*.py yet"
    if not nb:
        pytest.skip(f"chapter {chapter} has no notebook yet")
    need((ROOT / "notebooks" / f"{nb}.ipynb").is_file(), f"notebooks/{nb}.ipynb missing: run tools/nb.py build {nb}")


# --- after make figures -------------------------------------------------------------------------
@pytest.mark.parametrize("chapter", THESIS_CHAPTERS)
def test_every_reproducible_figure_is_written(chapter):
    """After `make figures` every computed/schematic/reconstructed (and registered beyond) figure has its file."""
    figdir = report.figures_dir()
    need(figdir.is_dir(), f"{figdir} does not exist")
    if chapter in PENDING:
        pytest.skip(f"chapter {chapter} is listed as pending in DRILLCORE_PENDING_CHAPTERS")
    expected = [e for e in catalogue.entries() if e.chapter == chapter and e.expected]
    if not catalogue.chapter_notebook(chapter):
        pytest.skip(
            f"chapter {chapter} has no notebook yet, so its {len(expected)} figures are not drawn "
            "(test_chapter_has_a_notebook reports it)"
        )
    missing = [e.number for e in expected if not catalogue.written(e)]
    nb = catalogue.chapter_notebook(chapter)
    if missing and not (report.results_dir() / f"{nb}.json").is_file():
        need(False, f"chapter {chapter}: notebook {nb} has not run (no results record)")
    assert not missing, f"chapter {chapter}: figures not written: {', '.join(missing)}"
    man = catalogue.manifest()
    if man and REQUIRE:
        listed = {f for files in man.values() for f in files}
        stale = [e.number for e in expected if e.file not in listed]
        assert not stale, f"chapter {chapter}: files left from an earlier run, not written by the last: {stale}"


def test_no_figure_the_catalogue_does_not_know():
    figdir = report.figures_dir()
    need(figdir.is_dir(), f"{figdir} does not exist")
    known = catalogue.by_number()
    unknown = []
    for p in sorted(figdir.iterdir()):
        if p.suffix.lower() in {".png", ".svg", ".pdf", ".jpg", ".jpeg"}:
            num = catalogue.number_from_file(p.name)
            if num is None or num not in known:
                unknown.append(p.name)
    assert not unknown, f"files in {figdir.name}/ that are not catalogued figures: {unknown}"


def test_manifest_agrees_with_the_catalogue():
    """Each notebook writes only catalogued figures, no figure has two writers, and thesis figures are drawn
    by their own chapter's notebook (where the chapter has one)."""
    man = catalogue.manifest()
    need(bool(man), f"{report.figures_dir() / catalogue.MANIFEST} is missing (it is written by tools/nb.py run)")
    known = catalogue.by_number()
    stems = catalogue.notebook_stems()
    for stem, files in man.items():
        for f in files:
            num = catalogue.number_from_file(f)
            assert num in known, f"{stem} wrote {f}, which the catalogue does not know"
            e = known[num]
            assert len(catalogue.writers()[f]) == 1, f"{f} is written by {catalogue.writers()[f]}"
            own = catalogue.chapter_notebook(e.chapter, stems)
            if e.thesis_figure and own:
                assert stem == own, f"figure {num} (chapter {e.chapter}) is drawn by {stem}, not by {own}"
    if REQUIRE:
        assert sorted(man) == stems, "the manifest does not cover every notebook: run `make figures`"


# --- number statuses --------------------------------------------------------------------------
def _rec(stem, checks):
    return {stem: {"notebook": stem, "parameters": {}, "values": {}, "checks": checks}}


def _chk(nid, ours, ref, ok, skipped=False):
    c = {"ours": ours, "thesis": ref, "number_id": nid, "skipped": skipped}
    if not skipped:
        c.update(rel_err=(ours - ref) / abs(ref), rtol=1e-4, ok=ok)
    return c


def test_number_statuses():
    item = catalogue.Item(
        2,
        "discrepancies/ch02.md",
        "The phase of the extremes (fig 2.18)",
        "the thesis says 72 deg; we compute 161.5 deg; `fig2.9` is named here",
    )
    res = _rec(
        "ch02_static_bending",
        {
            "fig2.6": _chk("fig2.6", -2.69212e-5, -2.6921e-5, True),
            "fig2.7": _chk("fig2.7", -2.2e-5, -2.1577e-5, False),  # differs, no item names it
            "fig2.9": _chk("fig2.9", -3.2e-5, -3.0811e-5, False),  # differs, named in backticks
            "p-max": _chk("2.5-phase", 161.46, 72.0, False),  # differs, item heading names fig 2.18
            "p-min": _chk("2.5-phase", 114.2, 112.0, True),
            "fig2.8": _chk("fig2.8", -2.6e-5, -2.5859e-5, None, skipped=True),
        },
    )
    rows = {r.id: r for r in catalogue.number_rows(res, [item])}
    assert rows["fig2.6"].status == catalogue.REPRODUCED
    assert rows["fig2.7"].status == catalogue.DIFFERS_UNEXPLAINED
    assert rows["fig2.9"].status == catalogue.DIFFERS_EXPLAINED and rows["fig2.9"].why == [item]
    assert rows["2.5-phase"].status == catalogue.DIFFERS_EXPLAINED and len(rows["2.5-phase"].checks) == 2
    assert rows["fig2.8"].status == catalogue.NOT_COMPARED
    assert rows["fig2.10"].status == catalogue.NOT_CHECKED  # chapter 2 ran, nothing checks it
    assert rows["3.3a"].status == catalogue.PENDING  # no chapter-3 record
    # a number nobody can compute, with the reason logged
    why = catalogue.Item(
        4, "discrepancies/ch04.md", "Basile's table", "T4.1-phi is Basile's value; nothing computes it"
    )
    rows = {r.id: r for r in catalogue.number_rows(_rec("ch04_orbits", {}), [why])}
    assert rows["T4.1-phi"].status == catalogue.NOT_REPRODUCIBLE
    assert rows["T4.1-mu"].status == catalogue.NOT_CHECKED


def test_mentions_is_strict_about_numeric_ids():
    assert catalogue.mentions("eq 4.42 quotes 326.529", "4.42")
    assert catalogue.mentions("see `4.42`", "4.42")
    assert not catalogue.mentions("figure 4.42 shows a trajectory", "4.42")
    assert not catalogue.mentions("eq 4.421", "4.42")
    assert catalogue.mentions("the value T4.1-xi is Basile's", "T4.1-xi")
    assert not catalogue.mentions("fig2.60", "fig2.6")


def test_report_is_deterministic_and_lists_every_number():
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        import report as report_tool
    finally:
        sys.path.pop(0)
    a, b = report_tool.build(), report_tool.build()
    assert a == b
    for nid in thesis.numbers():
        assert re.search(rf"^\| `{re.escape(nid)}` \|", a, re.M), f"{nid} missing from REPRODUCTION.md"
    assert str(ROOT) not in a, "absolute paths in REPRODUCTION.md"


def test_reproduction_md_is_current():
    need(report.results_dir().is_dir(), f"{report.results_dir()} does not exist")
    out = subprocess.run([sys.executable, str(ROOT / "tools" / "report.py"), "--check"], capture_output=True, text=True)
    if out.returncode and not REQUIRE:
        pytest.skip("REPRODUCTION.md is older than the results: run `make report`")
    assert out.returncode == 0, out.stdout + out.stderr


# --- chapter 1 and chapter 7 records ------------------------------------------------------------
def test_ch01_geometry(results):
    rec = results("ch01_introduction")
    p = rec["parameters"]
    D, P, L = p["diameter_mm"], p["pitch_mm"], p["length_mm"]
    v = rec["values"]
    assert v["helix_angle_deg"] == pytest.approx(math.degrees(math.atan(math.pi * D / P)), rel=1e-12)
    assert v["twist_over_length_deg"] == pytest.approx(360.0 * L / P, rel=1e-12)
    assert v["drawing_moment_error"] < 1e-12 and v["drawing_angle_error_rad"] < 1e-12
    b = p["web_mm"] * 1e-3
    assert v["strip_Izz_m4"] == pytest.approx(D * 1e-3 * b**3 / 12, rel=1e-12)


def test_ch07_scorecard_matches_the_catalogue(results):
    rec = results("ch07_conclusions")
    resdir = report.results_dir()
    own = (resdir / "ch07_conclusions.json").stat().st_mtime
    later = [p.stem for p in resdir.glob("ch0[1-6]*.json") if p.stat().st_mtime > own]
    if later and not REQUIRE:
        pytest.skip(
            f"ch07_conclusions ran before {', '.join(sorted(later))}: its scorecard is older than their results"
        )
    card = rec["values"]["scorecard"]
    live = {s.chapter: s for s in catalogue.scorecard()}
    for ch in range(1, 7):
        s, row = live[ch], card[str(ch)]
        assert (row["w"], row["r"], row["e"]) == (s.figures.written, s.figures.reproducible, s.figures.external), ch
        assert row["ok"] == s.numbers[catalogue.REPRODUCED], ch
    assert card["total"]["r"] == sum(c.reproducible for c in catalogue.chapter_figures() if c.chapter <= 6)
    if REQUIRE:
        assert rec["values"]["chapters_missing_results"] == [c for c in range(1, 7) if c in PENDING]
