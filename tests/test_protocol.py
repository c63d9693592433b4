"""One protocol for results (issue 18, item 5): every public dataclass of drillcore writes itself into a
results record (``to_record()``, JSON-serialisable), draws with ``plot(ax=None, ...)`` /
``plot_<what>(ax=None, ...)`` with the axes first, and has one name for its text form (``table()``;
``__str__`` returns it; no ``summary``/``text``)."""

import dataclasses
import importlib
import inspect
import json
import pkgutil

import numpy as np
import pytest

import drillcore
from drillcore import Drill, Material, Section, lumped, modal, orbit, static
from drillcore.orbit import OrbitParams

#: public dataclasses that are neither results nor parameters a record holds, with why
NOT_RECORDED = {
    "DelaySystem": "its matrices may be callables of time (a periodic system)",
    "Segment": "one element row of the FE model, recorded through the model's results",
    "FEModel": "assembled matrices, recorded through the frequencies they give",
    "ForcedOscillator": "the integrator's coefficients, not a result",
    "MapAxis": "the label and scale of a map axis",
    "FigureOptions": "display options of the chapter 4 figures",
    "Param": "the notebook parameter specification",
    "Run": "the run's folders (status.json is its record)",
    "ChapterFigures": "catalogue row (the catalogue is its own record)",
    "ChapterScore": "catalogue row",
    "Check": "catalogue row",
    "Entry": "catalogue row",
    "Item": "catalogue row",
    "NumberRow": "catalogue row",
    "Evidence": "the records a conclusion reads, already records",
    "ChapterRecord": "a results record read back",
}


def public_classes():
    seen = {}
    for m in pkgutil.walk_packages(drillcore.__path__, "drillcore."):
        mod = importlib.import_module(m.name)
        for name in getattr(mod, "__all__", ()):
            obj = getattr(mod, name, None)
            if inspect.isclass(obj) and obj.__module__.startswith("drillcore") and dataclasses.is_dataclass(obj):
                seen[f"{obj.__module__}.{obj.__qualname__}"] = obj
    return [seen[k] for k in sorted(seen)]


CLASSES = public_classes()


def test_the_walk_sees_the_result_classes():
    names = {c.__name__ for c in CLASSES}
    assert len(CLASSES) > 100
    assert {"OrbitResult", "LumpedParameters", "Regime", "RegimeMap", "Modes", "Drill", "Material"} <= names
    assert not set(NOT_RECORDED) - names  # the exclusions name real classes


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_every_public_dataclass_follows_the_protocol(cls):
    if cls.__name__ not in NOT_RECORDED:
        assert callable(getattr(cls, "to_record", None)), f"{cls.__name__} has no to_record()"
    for name in dir(cls):
        if name == "plot" or name.startswith("plot_"):
            first = list(inspect.signature(getattr(cls, name)).parameters.values())[1:2]
            assert first and first[0].name in ("ax", "axs", "axes"), f"{cls.__name__}.{name}: axes first"
            assert first[0].default is None, f"{cls.__name__}.{name}: {first[0].name}=None draws on a new figure"
    for old in ("summary", "text", "report"):  # a text form under another name (a summary *result* is fine)
        method = getattr(cls, old, None)
        if method is not None and cls.__name__ not in NOT_RECORDED:
            assert inspect.signature(method).return_annotation not in (str, "str"), f"{cls.__name__}.{old}: table()"
    if "__str__" in cls.__dict__:
        assert hasattr(cls, "table"), f"{cls.__name__}: __str__ returns table()"


def quick_instances():
    """Instances from quick factory calls (a second each at most), one of each protocol family."""
    drill = Drill()
    params = OrbitParams(rpm=2000.0, force=0.1, lam=1.5)
    res = orbit.simulate(params, tau_end=40.0)
    curve = static.deflection_curve(drill, force=100.0, phase=0.0)
    return {
        "Drill": drill,
        "Material": Material(),
        "Section": Section.strip(13e-3, 2e-3),
        "OrbitParams": params,
        "OrbitResult": res,
        "DeflectionCurve": curve,
        "LumpedParameters": lumped.lumped_parameters(drill, kt=4.5e3, model="single-plane", phase=0.0),
        "Modes": modal.modes(drill, n_modes=2),
    }


@pytest.fixture(scope="module")
def instances():
    return quick_instances()


@pytest.mark.parametrize(
    "name",
    [
        "Drill",
        "Material",
        "Section",
        "OrbitParams",
        "OrbitResult",
        "DeflectionCurve",
        "LumpedParameters",
        "Modes",
    ],
)
def test_records_are_json(instances, name):
    obj = instances[name]
    rec = obj.to_record()
    assert isinstance(rec, dict) and rec
    text = json.dumps(rec, allow_nan=False)  # no NaN/inf sneaks in as a bare float
    assert json.loads(text) == rec


def test_orbit_result_keeps_its_wall(instances):
    res = instances["OrbitResult"]
    assert res.r_limit == 50.0
    assert res.to_record()["r_limit"] == 50.0
    with pytest.warns(orbit.UnboundedOrbitWarning, match="r exceeded 5 clearances"):  # the message says its wall
        far = orbit.simulate(OrbitParams(rpm=9000.0, force=1.0, lam=1.0), tau_end=400.0, r_limit=5.0)
    assert not far.bounded and far.r_limit == 5.0
    assert np.hypot(far.x[-1], far.y[-1]) >= 5.0 - 1e-9
