"""Shared test fixtures.

Tests that read ``build/results/*.json`` or ``figures/`` need `make figures` to
have run. Under `make test` (which runs it first and sets
DRILLCORE_REQUIRE_RESULTS=1) a missing file is a failure; when pytest is run by
hand without them, those tests are skipped with a message saying so.
"""

import hashlib
import importlib.util
import json
import os
import shutil
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import matplotlib
import pytest

from drillcore.repro import report, runs

matplotlib.use("Agg")  # every test draws off screen, whatever backend the machine would pick


@pytest.fixture(autouse=True, scope="module")
def _close_figures():
    """Close the figures a test module drew (they would pile up over the session)."""
    yield
    import matplotlib.pyplot as plt

    plt.close("all")


def pytest_sessionstart(session):
    """Hash the thesis run's outputs before any test (tests/test_zz_thesis_run_untouched.py compares)."""
    session.config.thesis_outputs_at_start = thesis_outputs()
    session.config.project_runs_at_start = project_runs()


def project_runs() -> set[str]:
    """The run folders in the project's build/runs/ (tests put their runs in tmp_path, never here)."""
    folder = runs.project_root() / "build" / "runs"
    return {p.name for p in folder.iterdir()} if folder.is_dir() else set()


@pytest.fixture
def isolated(tmp_path, monkeypatch):
    """Thesis-run and your-run folders inside tmp_path; no run current before or after."""
    monkeypatch.setenv("DRILLCORE_FIGURES", str(tmp_path / "thesis" / "figures"))
    monkeypatch.setenv("DRILLCORE_RESULTS", str(tmp_path / "thesis" / "results"))
    monkeypatch.setenv("DRILLCORE_RUNS", str(tmp_path / "runs"))
    runs.forget_current()
    yield tmp_path
    runs.forget_current()


@pytest.fixture
def results():
    """results('ch02_static_bending') -> the notebook's results record (dict)."""

    def load(stem):
        try:
            return report.load(stem)
        except FileNotFoundError as e:
            if os.environ.get("DRILLCORE_REQUIRE_RESULTS"):
                raise
            pytest.skip(str(e))

    return load


ROOT = Path(__file__).resolve().parent.parent


def load_tool(name: str):
    """tools/<name>.py as a fresh module (the tools are scripts, not a package), e.g. load_tool("nb")."""
    import sys

    spec = importlib.util.spec_from_file_location(f"{name}_tool", ROOT / "tools" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # dataclasses look their module up
    spec.loader.exec_module(mod)
    return mod


#: tools/nb.py, whose kernel-start retry the papermill runs here share
NB_TOOL = load_tool("nb")
#: Debian's headless chromium for the browser tests (gallery, docs site); .ci/run installs it
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
#: flags for a root, offline machine (no sandbox, no background network)
CHROMIUM_FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


def execute(stem, out_dir, **parameters):
    """Execute notebooks/<stem>.ipynb with papermill at ``parameters``; the executed copy goes to ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    src = ROOT / "notebooks" / f"{stem}.ipynb"
    NB_TOOL.execute(src, out_dir / f"{stem}.out.ipynb", progress=False, parameters=parameters)


def execute_in_process(stem, out_dir, **parameters):
    """:func:`execute` in a separate Python process (the parameters as YAML): each run has its own event
    loop and kernel, and the kernel-start retry of tools/nb.py is the same one. Raises on failure."""
    import subprocess
    import sys

    import yaml

    out_dir.mkdir(parents=True, exist_ok=True)
    params = out_dir / f"{stem}.parameters.yaml"
    params.write_text(yaml.safe_dump(parameters), encoding="utf-8")
    run = (
        "import sys, yaml; from pathlib import Path; sys.path.insert(0, sys.argv[1]); import nb; "
        "nb.execute(Path(sys.argv[2]), Path(sys.argv[3]), progress=False, "
        "parameters=yaml.safe_load(Path(sys.argv[4]).read_text(encoding='utf-8')))"
    )
    src, dst = ROOT / "notebooks" / f"{stem}.ipynb", out_dir / f"{stem}.out.ipynb"
    cmd = [sys.executable, "-c", run, str(ROOT / "tools"), str(src), str(dst), str(params)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode:
        raise RuntimeError(f"papermill {stem} {parameters} failed:\n{out.stderr[-4000:]}")


@pytest.fixture
def run_notebook(tmp_path, monkeypatch):
    """run_notebook('ch02_static_bending', pitch_mm=64) executes the notebook with papermill as *your run*
    (run_name 'test' unless given), with $DRILLCORE_RUNS in tmp_path, and returns its results record.
    ``run_notebook.folder`` / ``.figures_dir`` are then that run's folder and figures.

    The thesis run's own folders (figures/, build/results/) are not redirected: a notebook that wrote
    there would change them, which tests/test_own_drill.py detects."""
    monkeypatch.setenv("DRILLCORE_RUNS", str(tmp_path / "runs"))

    def run(stem, **parameters):
        parameters.setdefault("run_name", "test")
        execute(stem, tmp_path, **parameters)
        run.folder = tmp_path / "runs" / parameters["run_name"]
        run.figures_dir = run.folder / "figures"
        return json.loads((run.folder / "results" / f"{stem}.json").read_text())

    run.tmp_path = tmp_path
    return run


@pytest.fixture
def notebook_error(tmp_path, monkeypatch):
    """notebook_error('ch02_static_bending', length_mm='abc') -> 'ValueError: length_mm must be ...': the
    error the notebook stops with (the test fails if it runs through)."""
    import papermill as pm

    monkeypatch.setenv("DRILLCORE_RUNS", str(tmp_path / "runs"))

    def run(stem, **parameters):
        try:
            execute(stem, tmp_path, **parameters)
        except pm.PapermillExecutionError as e:
            return f"{e.ename}: {e.evalue}"
        raise AssertionError(f"{stem} ran through at {parameters}")

    run.tmp_path = tmp_path
    return run


@pytest.fixture
def thesis_checks():
    """thesis_checks(record, ids, known_differences, log) asserts a notebook's thesis comparisons:
    every numbers.tsv id in ``ids`` is checked, none was skipped, the ``known_differences``
    (explained in discrepancies/``log``) still differ, and every other check is within tolerance."""

    def check(rec, ids, known_differences, log):
        checks = rec["checks"]
        missing = set(ids) - {c["number_id"] for c in checks.values()}
        assert not missing, f"numbers.tsv ids not checked: {sorted(missing)}"
        for key, c in checks.items():
            assert not c["skipped"], key
            if key in known_differences:
                assert not c["ok"], f"{key} now matches the thesis: update discrepancies/{log}"
            else:
                assert c["ok"], f"{key}: ours {c['ours']} vs thesis {c['thesis']} ({c['rel_err']:+.2e})"
        return checks

    return check


def chapter_ids(*prefixes):
    """The numbers.tsv ids whose section starts with one of ``prefixes`` ('2.', '4.')."""
    from drillcore.repro import thesis

    return {k for k, row in thesis.numbers().items() if row["section"].startswith(prefixes)}


# --- your own drill through every chapter (tests/test_own_drill.py and the chapters' own tests) ---

OWN_DRILL = dict(diameter_mm=10.0, pitch_mm=45.0, length_mm=80.0, web_mm=1.5)
CHAPTERS = (
    "ch01_introduction",
    "ch02_static_bending",
    "ch03_modal",
    "ch04_orbit",
    "ch05_torsion_tests",
    "ch06_torsional_vibration",
    "ch08_two_plane",
    "ch10_fluted_section",
    "ch11_regenerative",
)
#: extra parameters that keep the runs short (chapter 4 at its single case; its figure cases run at 2 N below)
EXTRA = {"ch04_orbit": dict(cases="single")}


def tree_hash(*folders: Path) -> dict:
    """name -> sha256 of every file under ``folders`` (missing folders hash as empty)."""
    out = {}
    for folder in folders:
        for p in sorted(folder.rglob("*")) if folder.is_dir() else ():
            if p.is_file():
                out[str(p)] = hashlib.sha256(p.read_bytes()).hexdigest()
    return out


def thesis_outputs() -> dict:
    return tree_hash(runs.thesis_figures_dir(), runs.thesis_results_dir())


@pytest.fixture(scope="session")
def own_drill_runs(tmp_path_factory):
    """Run every chapter notebook at the 10 mm drill (two at a time) and ch04's figure cases at 2 N, then
    ch07 on those records. Returns (hash before, hash after, {stem: (record, status, seconds)})."""
    import time

    tmp = tmp_path_factory.mktemp("own_drill")
    before = thesis_outputs()
    jobs = [(stem, "own10mm", {**OWN_DRILL, **EXTRA.get(stem, {})}) for stem in CHAPTERS]
    jobs.append(("ch04_orbit", "force2N", dict(imbalance_N=2.0, check_convergence=False)))
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("DRILLCORE_RUNS", str(tmp / "runs"))

        def one(job):
            # each run in its own papermill process (not in-process threads, whose event loops would leak)
            stem, name, params = job
            t0 = time.perf_counter()
            execute_in_process(stem, tmp / name, run_name=name, **params)
            return job, time.perf_counter() - t0

        with ThreadPoolExecutor(max_workers=2) as pool:
            done = list(pool.map(one, sorted(jobs, key=lambda j: j[0] != "ch04_orbit")))
        t0 = time.perf_counter()
        execute_in_process("ch07_conclusions", tmp / "own10mm", run_name="own10mm")
        done.append((("ch07_conclusions", "own10mm", {}), time.perf_counter() - t0))
    after = thesis_outputs()
    out = {}
    for (stem, name, _), seconds in done:
        folder = tmp / "runs" / name
        status = json.loads((folder / "status.json").read_text())[stem]
        out[(stem, name)] = (json.loads((folder / "results" / f"{stem}.json").read_text()), status, seconds)
        print(f"{stem} ({name}): {seconds:.1f} s")
    return before, after, out


def pytest_collection_modifyitems(config, items):
    """Under pytest-xdist (``make test`` runs two workers, ``--dist loadgroup``) the tests of one file stay on one
    worker (its module fixtures are made once), and every test of your drill's session fixture joins one group, so
    the chapters run at the 10 mm drill once, not once per worker."""
    for item in items:
        group = "own_drill" if "own_drill_runs" in getattr(item, "fixturenames", ()) else item.nodeid.split("::")[0]
        item.add_marker(pytest.mark.xdist_group(group))
