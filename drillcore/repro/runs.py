"""Notebook runs: the papermill parameters checked once, by name, in your units, and where a run writes.

Every chapter notebook starts with a ``parameters`` cell in the thesis's units and, right after it,
``run = runs.start("<notebook>", globals())``. :func:`start`

1. checks every parameter against the notebook's :data:`SPECS` entry *before any computation*: a
   string for a number is ``ValueError: length_mm must be a number, got 'abc'``, a value out of range
   ``length_mm must be > 0, got -80`` (in the units you typed), an unknown parameter name is
   reported with the names the notebook takes;
2. decides where the run writes. At the thesis's parameters (every parameter at its :data:`SPECS`
   default) and without ``run_name`` it is **the thesis run**: figures to ``figures/`` and the record to
   ``build/results/<notebook>.json`` (``$DRILLCORE_FIGURES`` / ``$DRILLCORE_RESULTS`` redirect them;
   ``make figures`` uses that to build into a staging folder it swaps in only when every notebook
   succeeded). Any other run is **your run**: ``build/runs/<run_name>/figures/``,
   ``build/runs/<run_name>/results/<notebook>.json`` and ``build/runs/<run_name>/status.json``
   (``$DRILLCORE_RUNS`` replaces ``build/runs``). Without ``run_name`` a run at other parameters is
   named ``<notebook>-<8 hex digits of a hash of its parameters>``. Your runs never touch the thesis
   run's files;
3. prints that folder first, and at other parameters one line naming what differs from the thesis
   (``thesis comparisons skipped: diameter_mm 10 (thesis 13), pitch_mm 45 (thesis 56)``): the run's
   :class:`~drillcore.repro.report.Record` then evaluates no thesis comparison and :attr:`Run.compare` is
   False, so a notebook states no claim verdict;
4. keeps ``status.json`` of your run: ``running`` at the start, ``ok`` when the record is written
   (the notebook's last step, atomically), ``failed`` with the error when a cell raises.

The parameters of one drill (``length_mm``, ``pitch_mm``, ``diameter_mm``, ``web_mm``, ``E_GPa``,
``Izz_m4``, ``Iyy_m4``, ``density_kg_m3``, ``kt_Nm_per_rad``) have one meaning in every chapter
(:data:`DRILL_PARAMETERS`), so one set of ``-p`` flags describes one drill everywhere. The
specifications themselves live in :mod:`drillcore.repro.specs` (re-exported here).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import math
import os
import sys
import types
from dataclasses import dataclass
from pathlib import Path

from ..params import Drill
from .drills import DrillFile, drill_of, read_drill_file
from .parameters import SAME_RTOL, same_value
from .specs import DRILL_PARAMETERS, SPECS, Param, aliases, as_typed, check_parameters, unused_parameters

__all__ = [
    "Param",
    "SPECS",
    "DRILL_PARAMETERS",
    "check_parameters",
    "parameters",
    "Run",
    "start",
    "same_value",
    "project_path",
    "SAME_RTOL",
    "current",
    "forget_current",
    "project_root",
    "thesis_figures_dir",
    "thesis_results_dir",
    "runs_dir",
    "write_json_atomic",
]

# --- where outputs go ---------------------------------------------------------------------------


def project_root() -> Path:
    """The checkout this package lives in (editable install), else the working directory."""
    here = Path(__file__).resolve().parents[2]  # drillcore/repro/runs.py -> the checkout
    return here if (here / "pyproject.toml").is_file() else Path.cwd()


def thesis_figures_dir() -> Path:
    """The thesis run's figures: $DRILLCORE_FIGURES, else <project>/figures."""
    return Path(os.environ.get("DRILLCORE_FIGURES") or project_root() / "figures")


def thesis_results_dir() -> Path:
    """The thesis run's records: $DRILLCORE_RESULTS, else <project>/build/results."""
    return Path(os.environ.get("DRILLCORE_RESULTS") or project_root() / "build" / "results")


def runs_dir() -> Path:
    """Where your runs go: $DRILLCORE_RUNS, else <project>/build/runs."""
    return Path(os.environ.get("DRILLCORE_RUNS") or project_root() / "build" / "runs")


def write_json_atomic(path: Path, data) -> None:
    """Write ``data`` as JSON to ``path`` through a temporary file and a rename: readers never see half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    os.replace(tmp, path)


@contextlib.contextmanager
def _locked(path: Path):
    """An exclusive lock on ``path`` (several notebooks of one run may update its status.json at once)."""
    import fcntl

    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def _hash(values: dict) -> str:
    canon = json.dumps({k: _canon(v) for k, v in sorted(values.items()) if k != "run_name"}, sort_keys=True)
    return hashlib.sha256(canon.encode()).hexdigest()[:8]


def _canon(v):
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, list):
        return [_canon(x) for x in v]
    return v


@dataclass(frozen=True)
class Run:
    """One execution of one notebook: its checked parameters and where it writes.

    ``values`` holds every parameter as checked (thesis units); ``differs`` the (name, value, thesis
    default) of those that differ from the thesis; ``compare`` is True only at the thesis's parameters
    (thesis comparisons and claim verdicts apply); ``is_thesis`` True for the thesis run itself.
    """

    stem: str
    values: dict
    name: str
    differs: tuple
    unused: tuple = ()  #: drill parameters (and process values of a drill file) given that this chapter does not use
    drill_file: DrillFile | None = None  #: the drill file the drill parameters came from

    @property
    def compare(self) -> bool:
        return not self.differs

    @property
    def own_drill(self) -> bool:
        """True when one of the drill's parameters (:data:`DRILL_PARAMETERS`) differs from the thesis's."""
        return any(name in DRILL_PARAMETERS for name, _, _ in self.differs)

    @property
    def is_thesis(self) -> bool:
        return not self.name

    @property
    def folder(self) -> Path | None:
        """``build/runs/<name>`` for your run; None for the thesis run."""
        return None if self.is_thesis else runs_dir() / self.name

    @property
    def figures_dir(self) -> Path:
        return thesis_figures_dir() if self.is_thesis else self.folder / "figures"

    @property
    def results_dir(self) -> Path:
        return thesis_results_dir() if self.is_thesis else self.folder / "results"

    @property
    def record_path(self) -> Path:
        return self.results_dir / f"{self.stem}.json"

    def __getitem__(self, name):
        return self.values[name]

    def differs_text(self) -> str:
        """'diameter_mm 10 (thesis 13), pitch_mm 45 (thesis 56)'; '' at the thesis's parameters."""
        return ", ".join(f"{n} {_show(v)} (thesis {_show(d)})" for n, v, d in self.differs)

    def where(self) -> str:
        """The folder line a notebook prints first (paths relative to the project)."""
        if self.is_thesis:
            return (
                f"thesis run: figures -> figures/, record -> build/results/{self.stem}.json "
                "(your runs go to build/runs/<run_name>/)"
            )
        rel = project_path(self.folder)
        return f"your run '{self.name}': figures -> {rel}/figures/, record -> {rel}/results/{self.stem}.json"

    def banner(self) -> str:
        lines = [self.where()]
        lines.append(
            "thesis comparisons apply (the thesis's parameters)"
            if self.compare
            else f"thesis comparisons skipped: {self.differs_text()}"
        )
        if self.drill_file is not None and not self.drill_file.is_thesis:
            lines.append(self.drill_file.table())  # what the drill file set, and each assumption behind it
        if self.unused:
            lines.append(f"given but not used by this chapter (listed in its record): {', '.join(self.unused)}")
        return "\n".join(lines)

    # -- the drill of this run --------------------------------------------------------------------
    def drill(self) -> Drill:
        """The :class:`~drillcore.params.Drill` of this run's drill parameters (:data:`DRILL_PARAMETERS` the
        notebook takes; inertias per ``Izz_m4``'s rule or the fluted ``section``, the material's nu and density,
        the point angle), the thesis drill's for the rest (:func:`drillcore.repro.drills.drill_of`)."""
        return drill_of(self.values)

    # -- status of your run ----------------------------------------------------------------------
    def _update_status(self, **entry) -> None:
        if self.is_thesis:
            return
        path = self.folder / "status.json"
        with _locked(self.folder / ".status.lock"):
            data = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}
            old = data.get(self.stem, {})
            data[self.stem] = {**old, **entry}
            write_json_atomic(path, data)

    def status(self) -> dict:
        """This notebook's entry of ``status.json`` ({} for the thesis run)."""
        if self.is_thesis:
            return {}
        path = self.folder / "status.json"
        return json.loads(path.read_text(encoding="utf-8")).get(self.stem, {}) if path.is_file() else {}

    def figure_written(self, path: Path) -> None:
        """Called by :func:`drillcore.repro.plotting.save` for each figure file: your run lists them in status.json."""
        if self.is_thesis:
            return
        figs = self.status().get("figures", [])
        if path.name not in figs:
            self._update_status(figures=sorted([*figs, path.name]))

    def finished(self) -> None:
        """The record was written: the run is complete."""
        self._update_status(state="ok", error=None)

    def failed(self, error: BaseException) -> None:
        self._update_status(state="failed", error=f"{type(error).__name__}: {error}")


def _show(v) -> str:
    return as_typed(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else repr(v)


def project_path(path: Path) -> str:
    """``path`` as the project prints it: relative to the checkout when inside it, else as it is."""
    try:
        return str(path.resolve().relative_to(project_root().resolve()))
    except ValueError:
        return str(path)


_CURRENT: Run | None = None


def current() -> Run | None:
    """The run started in this process by :func:`start` (None outside a notebook run)."""
    return _CURRENT


def forget_current() -> None:
    """Forget the run started in this process, as a fresh kernel would (:func:`current` is then None)."""
    global _CURRENT
    _CURRENT = None


_IPYTHON_NAMES = {"In", "Out", "get_ipython", "exit", "quit", "open"}


def _parameters_in(namespace: dict, stem: str) -> dict:
    """The notebook's parameters out of its global namespace.

    Known names are taken wherever they are. On the first call in a kernel (papermill, or a fresh
    JupyterLab kernel run top to bottom) every other plain-data global is a parameter papermill
    injected: it is reported as unknown. On later calls (cells re-run by hand) that check is skipped,
    since the notebook's own variables are in the namespace by then.
    """
    spec = {p.name for p in SPECS[stem]} | set(aliases(stem))
    values = {k: v for k, v in namespace.items() if k in spec}
    if not namespace.get("_drillcore_parameters_checked"):
        for k, v in namespace.items():
            if (
                k in spec
                or k.startswith("_")
                or k in _IPYTHON_NAMES
                or isinstance(v, (types.ModuleType, types.FunctionType, type))
            ):
                continue
            if v is None or isinstance(v, (bool, int, float, str, list, tuple, dict)):
                values[k] = v
    return values


def _rename_in(namespace: dict, stem: str, given: dict, checked: dict) -> None:
    """Mark ``namespace`` checked, and set each renamed parameter given by its old name under its new name (the
    name the notebook's code reads), removing the old one."""
    namespace["_drillcore_parameters_checked"] = True
    for old, new in aliases(stem).items():
        if old in given:
            namespace[new] = checked[new]
            namespace.pop(old, None)


def _drill_file_path(text: str) -> Path:
    """A drill file as typed: absolute, else relative to the working directory, else to the project."""
    path = Path(text)
    if path.is_absolute() or path.is_file():
        return path
    return project_root() / path


def _apply_drill_file(stem: str, given: dict) -> tuple[dict, DrillFile | None, list]:
    """``given`` with the values of its ``drill_file`` (if any) for the parameters it does not set itself, the
    drill file, and the names of the file's values this chapter does not take. A value set both ways,
    differently, is an error; the thesis drill's file sets nothing (running it is the thesis run)."""
    if not given.get("drill_file"):
        return given, None, []
    if not isinstance(given["drill_file"], str):
        raise ValueError(f"drill_file must be a text (a path), got {given['drill_file']!r}")
    df = read_drill_file(_drill_file_path(given["drill_file"]))
    if df.is_thesis:
        return given, df, []
    spec = {p.name: p for p in SPECS[stem]}
    out, extra = dict(given), []
    values = dict(df.parameters)
    if "flute" in spec and df.section in ("circular", "straight-lip"):
        values["flute"] = df.section  # chapter 10 studies the drill's own flute form
    for k, v in values.items():
        if k not in spec and k not in DRILL_PARAMETERS:
            extra.append(k)  # a process value this chapter does not take
            continue
        p = spec.get(k) or DRILL_PARAMETERS[k]
        if k in given:
            typed = p.check(given[k])
            if not same_value(typed, p.default) and not same_value(typed, p.check(v)):
                raise ValueError(
                    f"{k} is set by the drill file {df.path} ({_show(v)}) and as a parameter ({_show(given[k])}): "
                    "set it in one place"
                )
        out[k] = v
    return out, df, extra


def parameters(stem: str, namespace: dict) -> dict:
    """Check the papermill parameters of notebook ``stem`` in its ``globals()`` (as :func:`start` does) and
    return them, without starting a run: for notebooks that write no outputs (the explorer)."""
    given = _parameters_in(namespace, stem)
    checked = check_parameters(stem, given, stacklevel=3)
    _rename_in(namespace, stem, given, checked)
    return checked


def start(stem: str, namespace: dict | None = None, **values) -> Run:
    """Check the parameters of notebook ``stem`` and start its run (see the module docstring).

    ``namespace`` is the notebook's ``globals()``; keyword ``values`` are used instead (from Python or
    tests). Prints the run's folder, and what differs from the thesis, first.
    """
    global _CURRENT
    typed = _parameters_in(namespace, stem) if namespace is not None else dict(values)
    given, df, extra = _apply_drill_file(stem, typed)
    unused = tuple(sorted({*unused_parameters(stem, given), *extra}))
    checked = check_parameters(stem, given, stacklevel=3)
    if namespace is not None:
        _rename_in(namespace, stem, given, checked)
        for k in given:
            if k in checked and (k not in typed or typed[k] is not given[k]):
                namespace[k] = checked[k]  # what the drill file set, under the name the notebook's code reads
    spec = SPECS[stem]
    differs = tuple(
        (p.name, checked[p.name], p.default)
        for p in spec
        if p.name != "run_name" and not p.neutral and not same_value(checked[p.name], p.default)
    )
    name = checked.get("run_name", "")
    if not name and differs:
        name = df.name if df is not None else f"{stem}-{_hash(checked)}"
    run = Run(stem, checked, name, differs, unused, df)
    if not run.is_thesis:
        _clear_previous(run)
        run._update_status(
            state="running", error=None, figures=[], parameters={k: _canon_json(v) for k, v in checked.items()}
        )
    _CURRENT = run
    _hook_failures(run)
    print(run.banner())
    return run


def _canon_json(v):
    return repr(v) if isinstance(v, float) and not math.isfinite(v) else v


def _clear_previous(run: Run) -> None:
    """Remove what an earlier run of this notebook under the same name left (its figures and record)."""
    old = run.status()
    for f in old.get("figures", []):
        (run.figures_dir / f).unlink(missing_ok=True)
    run.record_path.unlink(missing_ok=True)


def _hook_failures(run: Run) -> None:
    """In IPython, mark the run failed (status.json) when a later cell raises."""
    try:
        ip = get_ipython()  # noqa: F821  (defined inside IPython only)
    except NameError:
        return
    for cb in list(ip.events.callbacks.get("post_run_cell", [])):
        if getattr(cb, "_drillcore", False):
            ip.events.unregister("post_run_cell", cb)

    def on_cell(result):
        err = result.error_in_exec or result.error_before_exec
        if err is not None and _CURRENT is run and run.status().get("state") == "running":
            run.failed(err)

    on_cell._drillcore = True
    ip.events.register("post_run_cell", on_cell)


def main(argv=None) -> int:  # pragma: no cover - a small command-line view of the specifications
    """``python -m drillcore.repro.runs [NOTEBOOK]``: list a notebook's parameters, defaults and allowed values."""
    import argparse

    ap = argparse.ArgumentParser(prog="python -m drillcore.repro.runs", description=main.__doc__)
    ap.add_argument("notebook", nargs="?", choices=sorted(SPECS))
    a = ap.parse_args(argv)
    for stem in [a.notebook] if a.notebook else sorted(SPECS):
        print(stem)
        for p in SPECS[stem]:
            print(f"  {p.name:<22s} {_show(p.default):>12s}  {p.allowed()}; {p.doc}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
