"""CITATION.cff (validated against the CFF 1.2.0 schema by cffconvert when it was written) and the Binder files."""

from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent


def test_citation_names_the_project_and_the_thesis():
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))
    assert cff["cff-version"] == "1.2.0" and cff["type"] == "software"
    import drillcore

    assert cff["version"] == drillcore.__version__
    (thesis,) = cff["references"]
    assert thesis["type"] == "thesis" and thesis["authors"][0]["family-names"] == "Kadam"
    assert thesis["title"] == "Static and Dynamic Analysis of Twist Drills Subjected to Cutting Loads"


def test_binder_installs_the_project_with_its_notebook_tools():
    assert (ROOT / "binder" / "requirements.txt").read_text().splitlines()[-1] == "-e .[dev]"
    assert "OPENBLAS_NUM_THREADS=1" in (ROOT / "binder" / "start").read_text()
