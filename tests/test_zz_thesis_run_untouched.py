"""Runs last (file order): no test of the session - every papermill run at other parameters, every bad
input - changed a byte of the thesis run's figures/ or build/results/, or left a run in build/runs/."""

from conftest import project_runs, thesis_outputs


def test_no_test_touched_the_thesis_run(request):
    assert thesis_outputs() == request.config.thesis_outputs_at_start


def test_no_test_left_a_run_in_the_project(request):
    assert project_runs() == request.config.project_runs_at_start
