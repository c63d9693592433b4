"""The reproduction bookkeeping: the thesis's facts, each notebook's parameters and run, its results
record, the one figure style and save path, and the catalogue that joins them into REPRODUCTION.md.

    thesis     the thesis's figure list and stated numbers (package data in repro/data/)
    specs      every notebook's papermill parameters, with the thesis's values as defaults
    parameters the kinds of papermill parameter (Param and its constructors) the specs are made of
    runs       a notebook run: parameters checked once; the thesis run vs your run (build/runs/)
    report     results records (build/results/*.json), thesis checks and claims
    plotting   the one style and the one figure-saving path
    catalogue  figures, numbers, records and discrepancy logs joined: the catalogue and the scorecard
    ch04_cases, ch04_claims, ch04_figures
               chapter 4's cases and run cache, its claims tested, its figures (notebooks/ch04_orbit)
    ch09_claims  chapter 4's speed claims read off a regime map and in single runs (notebooks/ch09_regime_maps)
    ch10_claims  which thesis claims survive on the real section; the flags that run a chapter on a section
               (notebooks/ch10_fluted_section)
    conclusions chapter 7: each conclusion beside the evidence of the records, the scorecard

The physics (drillcore.static, modal, orbit, ...) never imports this subpackage; the notebooks and
tools use both.
"""

from importlib import import_module

_SUBMODULES = (
    "thesis",
    "specs",
    "parameters",
    "runs",
    "report",
    "plotting",
    "catalogue",
    "ch04_cases",
    "ch04_claims",
    "ch04_figures",
    "ch09_claims",
    "ch10_claims",
    "conclusions",
)
__all__ = list(_SUBMODULES)


def __getattr__(name):
    if name in _SUBMODULES:
        return import_module(f".{name}", __name__)
    raise AttributeError(f"module 'drillcore.repro' has no attribute {name!r}")
