"""The figure catalogue: per-chapter counts after `make figures`, and the full table as TSV.

    python tools/catalogue.py            print figures written per chapter against the catalogue's
                                         count of reproducible figures; write figures/catalogue.tsv
    python tools/catalogue.py --strict   the same, and exit 1 if any expected figure is missing
    python tools/catalogue.py --list     print the whole catalogue (tab-separated) to stdout

The catalogue itself is `drillcore.repro.catalogue` (thesis figure list + external-figure reasons +
registered beyond-the-thesis figures; the notebook of each figure from the run manifest or the
notebook file names), so it fills itself as chapter notebooks land.
"""

from __future__ import annotations

import csv
import io
import sys

from drillcore.repro import catalogue
from drillcore.repro.report import figures_dir

COLUMNS = (
    "figure",
    "chapter",
    "kind",
    "caption",
    "notebook",
    "file",
    "written",
    "parameters",
    "reason",
    "instead",
    "shown_instead",
)


def table() -> str:
    """The full catalogue as TSV text (one row per figure, thesis order, then beyond-the-thesis)."""
    buf = io.StringIO()
    w = csv.writer(buf, delimiter="\t", lineterminator="\n")
    w.writerow(COLUMNS)
    for e in catalogue.entries():
        have = catalogue.written(e)
        w.writerow(
            [
                e.number,
                e.chapter,
                e.kind,
                e.caption,
                e.notebook,
                e.file if (e.expected or have) else "",
                "yes" if have else "no",
                e.notes,
                e.reason,
                e.instead,
                " ".join(e.shown),
            ]
        )
    return buf.getvalue()


def summary() -> tuple[str, int]:
    """Per-chapter counts as printed by `make figures`, and the number of expected figures missing."""
    rows = catalogue.chapter_figures()
    lines = [
        "figures per chapter (reproducible = computed + schematic + reconstructed; "
        "external = other authors' results and photographs)",
        f"  {'ch':>2s}  {'notebook':<26s} {'thesis':>6s} {'reproducible':>12s} {'written':>7s} "
        f"{'external':>8s} {'(ours shown)':>12s} {'beyond':>6s} {'written':>7s}  status",
    ]
    tot = dict(thesis=0, reproducible=0, written=0, external=0, external_shown=0, beyond=0, beyond_written=0)
    n_missing = 0
    for r in rows:
        if not (r.thesis or r.beyond or r.notebooks):
            continue
        for k in tot:
            tot[k] += getattr(r, k)
        n_missing += len(r.missing)
        if r.missing:
            shown = ", ".join(r.missing[:6]) + (f", ... ({len(r.missing)} in all)" if len(r.missing) > 6 else "")
            status = ("no notebook yet: " if not r.notebooks else "MISSING: ") + shown
        else:
            status = "complete"
        nb = ", ".join(r.notebooks) or "-"
        lines.append(
            f"  {r.chapter:2d}  {nb:<26s} {r.thesis:6d} {r.reproducible:12d} {r.written:7d} "
            f"{r.external:8d} {r.external_shown:12d} {r.beyond:6d} {r.beyond_written:7d}  {status}"
        )
    lines.append(
        f"  {'':2s}  {'total':<26s} {tot['thesis']:6d} {tot['reproducible']:12d} {tot['written']:7d} "
        f"{tot['external']:8d} {tot['external_shown']:12d} {tot['beyond']:6d} {tot['beyond_written']:7d}  "
        + ("all figures written" if not n_missing else f"{n_missing} expected figures missing")
    )
    conflicts = {f: w for f, w in catalogue.writers().items() if len(w) > 1}
    for f, w in sorted(conflicts.items()):
        lines.append(f"  CONFLICT: {f} is written by {', '.join(w)}")
    return "\n".join(lines), n_missing + len(conflicts)


def main(argv) -> int:
    import argparse

    ap = argparse.ArgumentParser(
        prog="tools/catalogue.py",
        description="Figures written per chapter against the "
        "catalogue (thesis run, figures/); writes figures/catalogue.tsv.",
    )
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--strict", action="store_true", help="exit 1 if any expected figure is missing")
    g.add_argument("--list", action="store_true", help="print the whole catalogue (tab-separated); write nothing")
    args = ap.parse_args(argv)
    if args.list:
        sys.stdout.write(table())
        return 0
    out = figures_dir()
    out.mkdir(parents=True, exist_ok=True)
    (out / "catalogue.tsv").write_text(table(), encoding="utf-8")
    text, bad = summary()
    print(text)
    return 1 if (bad and args.strict) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
