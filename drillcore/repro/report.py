"""Results records and thesis checks for the notebooks.

Each notebook keeps one :class:`Record`. ``record.set(key, value)`` stores a
computed number; ``record.check(...)`` stores it beside a thesis reference,
prints both at fixed precision with the relative error, and says whether it is
within tolerance. ``record.write()`` saves ``build/results/<notebook stem>.json``,
which the tests read. Output folders are resolved here, once, for the whole
project (see :func:`figures_dir`, :func:`results_dir`).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

from ..numerics.printing import rel_err_text
from ..numerics.records import plain
from . import runs, thesis
from .runs import project_root  # noqa: F401  (re-exported: tools and tests use report.project_root)

__all__ = [
    "figures_dir",
    "results_dir",
    "rel_err",
    "fmt",
    "Claim",
    "Record",
    "load",
    "versions",
]


def figures_dir() -> Path:
    """Where figures are written: the current run's folder (:mod:`drillcore.repro.runs`), else the thesis run's
    (``$DRILLCORE_FIGURES``, else <project>/figures)."""
    run = runs.current()
    return run.figures_dir if run is not None else runs.thesis_figures_dir()


def results_dir() -> Path:
    """Where results records are written: the current run's, else the thesis run's
    (``$DRILLCORE_RESULTS``, else <project>/build/results). Readers (report, gallery, tests) call it
    outside any run, so they read only the thesis run."""
    run = runs.current()
    return run.results_dir if run is not None else runs.thesis_results_dir()


def rel_err(ours: float, ref: float) -> float:
    """(ours - ref) / |ref|; inf when ref is 0 and ours is not."""
    if ref == 0:
        return 0.0 if ours == 0 else math.inf
    return (ours - ref) / abs(ref)


def fmt(value: float, digits: int = 5) -> str:
    """Fixed-precision scientific format used for every printed number (nbval compares it); a negative zero
    prints as 0."""
    return f"{value:z.{digits}e}"


@dataclass(frozen=True)
class Claim:
    """One statement of the thesis's text, tested on our computation.

    ``key`` is its stable name in the results record (``"4.6.4-lobes-grow-with-force"``), ``section``
    the thesis section that makes it, ``text`` the statement as the thesis makes it, ``evidence`` what
    we computed (numbers at fixed precision), ``holds`` the verdict."""

    key: str
    section: str
    text: str
    evidence: str
    holds: bool

    def __post_init__(self):
        object.__setattr__(self, "holds", bool(self.holds))

    @property
    def verdict(self) -> str:
        return "agrees" if self.holds else "DISAGREES"

    def line(self) -> str:
        """``agrees     4.6.4 <text>: <evidence>``, the line a notebook prints."""
        return f"{self.verdict:>9s}  {self.section} {self.text}: {self.evidence}"

    def to_record(self) -> dict:
        return {"section": self.section, "text": self.text, "evidence": self.evidence, "holds": self.holds}


class Record:
    """The numbers one notebook computed, for ``build/results/<stem>.json``."""

    def __init__(self, stem: str, parameters: dict | None = None, run: "runs.Run | None" = None):
        """``run`` (from :func:`drillcore.repro.runs.start`) supplies the parameters and the folder, and switches
        every thesis comparison off when its parameters are not the thesis's."""
        self.stem = stem
        self.run = run
        if parameters is None and run is not None:
            parameters = run.values
        self.data = {"notebook": stem, "parameters": plain(parameters or {}), "values": {}, "checks": {}}
        if run is not None and not run.is_thesis:
            self.data["run_name"] = run.name
        if run is not None and run.unused:
            self.data["unused_parameters"] = list(run.unused)  # given (a flag or the drill file), not used here
        if run is not None and run.drill_file is not None:
            self.data["drill_file"] = run.drill_file.to_record()

    def set(self, key: str, value) -> None:
        """Store a computed value (number, array, dict) under ``key``.

        Returns None on purpose: a cell ending in ``rec.set(...)`` then shows nothing, so nbval
        never compares a full-precision repr that can change in its last digits between machines.
        """
        self.data["values"][key] = plain(value)

    def set_all(self, result) -> None:
        """Store every entry of ``result.to_record()`` (a typed result) or of a mapping, key by key.

        Returns None, as :meth:`set` does."""
        entries = result.to_record() if hasattr(result, "to_record") else result
        for key, value in entries.items():
            self.set(key, value)

    def check(
        self,
        key: str,
        ours: float,
        rtol: float,
        ref: float | None = None,
        *,
        number_id: str | None = None,
        label: str = "",
        unit: str = "",
        applies: bool = True,
        digits: int = 5,
        atol: float | None = None,
    ) -> bool:
        """Compare ``ours`` with a thesis reference and print one fixed-precision line.

        ``ref`` defaults to ``thesis.value(number_id or key)``. With ``applies=False``
        (the notebook runs at parameters other than the thesis's) the value is
        stored and the comparison is reported as skipped. Returns True when
        |rel err| <= rtol (or skipped). With ``atol`` the test is instead
        |ours - ref| <= atol, for quantities such as angles where a relative
        tolerance means nothing (``rtol`` is then ignored; pass 0).
        """
        nid = number_id or key
        if self.run is not None and not self.run.compare:
            applies = False
        if ref is None:
            ref = thesis.value(nid)
        ours = float(ours)
        name = label or key
        if not applies:
            self.data["checks"][key] = {"ours": ours, "thesis": ref, "number_id": nid, "skipped": True}
            print(f"{name:<44s} ours {fmt(ours, digits)} {unit:<6s} (no thesis comparison at these parameters)")
            return True
        err = rel_err(ours, ref)
        ok = abs(ours - ref) <= atol if atol is not None else abs(err) <= rtol
        self.data["checks"][key] = {
            "ours": ours,
            "thesis": ref,
            "rel_err": err,
            "rtol": rtol,
            "ok": ok,
            "number_id": nid,
            "skipped": False,
        }
        tol = f"abs tol {atol:zg} {unit}".rstrip() if atol is not None else f"tol {rtol:z.0e}"
        if atol is not None:
            self.data["checks"][key]["atol"] = atol
        print(
            f"{name:<44s} ours {fmt(ours, digits)} thesis {fmt(ref, digits)} {unit:<6s} "
            f"rel err {rel_err_text(err)} {'ok' if ok else 'DIFFERS'} ({tol})"
        )
        return ok

    def claims(self, claims) -> None:
        """Print each :class:`Claim`'s line and store them under ``claims`` in the record (by key).

        At parameters other than the thesis's (``run.compare`` false) the claims, which speak of the
        thesis's cases, are not evaluated: one line says so and nothing is stored."""
        if self.run is not None and not self.run.compare:
            print(f"claim verdicts: evaluated only at the thesis's parameters ({self.run.differs_text()})")
            return
        for c in claims:
            print(c.line())
        self.data.setdefault("claims", {}).update({c.key: c.to_record() for c in claims})

    def summary(self) -> None:
        """Print one line: how many thesis comparisons were made and which differ (or that all were skipped)."""
        made = [k for k, c in self.data["checks"].items() if not c.get("skipped")]
        if made:
            print(
                f"{len(made)} thesis comparisons; differing (explained in REPRODUCTION.md): "
                f"{', '.join(self.failed) or 'none'}"
            )
        elif self.data["checks"]:
            why = self.run.differs_text() if self.run is not None and self.run.differs else "the parameters differ"
            print(f"thesis comparisons skipped ({len(self.data['checks'])}): {why}")

    @property
    def failed(self) -> list[str]:
        return [k for k, c in self.data["checks"].items() if not c.get("skipped") and not c["ok"]]

    def write(self) -> None:
        """Write ``<results_dir>/<stem>.json`` (sorted keys, stable formatting), atomically, and mark the
        run finished: a notebook calls it as its last step, so a record exists only for a run that completed.

        Returns None so a notebook cell ending in ``rec.write()`` shows no machine-dependent path
        (:attr:`path` gives it)."""
        runs.write_json_atomic(self.path, self.data)
        if self.run is not None:
            self.run.finished()

    @property
    def path(self) -> Path:
        """Where :meth:`write` puts the record."""
        return (self.run.results_dir if self.run is not None else results_dir()) / f"{self.stem}.json"


def load(stem: str) -> dict:
    """Read ``build/results/<stem>.json``; a clear error if the notebook has not been run."""
    path = results_dir() / f"{stem}.json"
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: run `make figures` first (it executes notebooks/{stem}.ipynb)")
    return json.loads(path.read_text(encoding="utf-8"))


def versions() -> str:
    """'drillcore x, numpy y, ...': the versions a notebook ran with (its last, nbval-ignored cell prints it)."""
    import platform
    from importlib import metadata

    parts = []
    for name in ("drillcore", "numpy", "scipy", "matplotlib", "numba"):
        try:
            parts.append(f"{name} {metadata.version(name)}")
        except metadata.PackageNotFoundError:
            parts.append(f"{name} (not installed)")
    return ", ".join(parts) + f", python {platform.python_version()}"
