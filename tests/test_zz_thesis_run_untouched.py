"""Runs last (file order): no test of the session - every papermill run at other parameters, every bad
input - changed a byte of the thesis run's figures/ or build/results/."""

from conftest import thesis_outputs


def test_no_test_touched_the_thesis_run(request):
    assert thesis_outputs() == request.config.thesis_outputs_at_start
