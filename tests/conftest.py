"""Shared test fixtures.

Tests that read ``build/results/*.json`` or ``figures/`` need `make figures` to
have run. Under `make test` (which runs it first and sets
DRILLCORE_REQUIRE_RESULTS=1) a missing file is a failure; when pytest is run by
hand without them, those tests are skipped with a message saying so.
"""
import json
import os
from pathlib import Path

import pytest

from drillcore import report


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


def execute(stem, out_dir, **parameters):
    """Execute notebooks/<stem>.ipynb with papermill at ``parameters``; the executed copy goes to ``out_dir``."""
    import papermill as pm

    out_dir.mkdir(parents=True, exist_ok=True)
    pm.execute_notebook(str(ROOT / "notebooks" / f"{stem}.ipynb"), str(out_dir / f"{stem}.out.ipynb"),
                        parameters=parameters, kernel_name="python3", cwd=str(ROOT / "notebooks"),
                        progress_bar=False)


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
    from drillcore import thesis
    return {k for k, row in thesis.numbers().items() if row["section"].startswith(prefixes)}
