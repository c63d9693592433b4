"""regimes.classify in one compiled call against the code before it (a fixture), against the Python route
(classify_reference), and from a start state (ClassifyOptions.initial)."""

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from drillcore import orbit, regimes
from drillcore.orbit import OrbitParams, OrbitState
from drillcore.regimes import core, steady, store

pytestmark = pytest.mark.skipif(not core.available(), reason="numba cannot be imported")

FIXTURE = Path(__file__).parent / "data" / "regimes_sample.json"
BASE = OrbitParams()
#: relative tolerance of each float field against the code before issue 21, and why it is not rounding: the
#: minimum zone was HiGHS's LP (its width up to ~1e-7 below the zone at its own centre), now exact
FLOAT_RTOL = {"out_of_roundness_m": 1e-7}
#: how far a perturbed run came apart, over the perturbation: two routes integrate the pair with their own step
#: sequences, so they agree on its order of magnitude (a factor 2), not its digits; what decides (the limit 1e6) is
#: six orders above the largest a settling orbit shows
AMPLIFICATION_FACTOR = 2.0
#: the hole's centre offset is zero to rounding for a 3-fold symmetric hole (down to 1e-23 m): an absolute floor,
#: 1e-11 of the micrometre-sized deviations it is fitted to (the make-maps stores moved by at most 1.4e-18 m)
OFFSET_ATOL = 1e-17


def same_regime(new: dict, old: dict, rtol: float = 1e-12):
    """Every field equal; the floats to ``rtol`` (FLOAT_RTOL where stated, the offset with OFFSET_ATOL)."""
    for k, a in old.items():
        b = new[k]
        if k == "amplification" and not math.isnan(a):
            assert a / AMPLIFICATION_FACTOR <= b <= a * AMPLIFICATION_FACTOR, (k, a, b)
            continue
        if k == "variants":  # "..., apart x2e+02": its last figure is the amplification's
            assert b.rsplit("x", 1)[0] == a.rsplit("x", 1)[0], (k, a, b)
            continue
        if isinstance(a, float) and not isinstance(a, bool):
            if math.isnan(a):
                assert math.isnan(b), k
                continue
            tol = FLOAT_RTOL.get(k, rtol) * abs(a) + (OFFSET_ATOL if k == "centre_offset_m" else 0.0)
            assert abs(b - a) <= tol, (k, a, b)
        else:
            assert b == a, (k, a, b)


def test_classify_gives_the_regimes_of_the_code_before():
    """The 126 orbits of the fixture (10 x 11 map sample, the speed-claim runs, the lambda sweep): every verdict
    equal (contact, lobes, whirl, period, chaotic, message), the floats as FLOAT_RTOL states (else 1e-12); the
    perturbed runs off, as the code before."""
    rows = json.loads(FIXTURE.read_text())["rows"]
    assert len(rows) == 126 and {r["regime"]["contact"] for r in rows} == {"free", "intermittent", "unbounded"}
    assert any(r["regime"]["chaotic"] for r in rows) and any(r["regime"]["period"] == 0 for r in rows)
    for row in rows:
        p = BASE.replace(rpm=row["rpm"], force=row["force"], lam=row["lam"])
        same_regime(regimes.classify(p, perturbations=False).to_record(), row["regime"])


@pytest.mark.parametrize(
    "rpm,force,lam",
    [(100.0, 1.0, 1.0), (300.0, 2.0, 0.2), (9000.0, 1.0, 1.0), (1163.459, 3.0, 1.0), (20000.0, 0.5, 1.0)],
)
def test_compiled_classification_is_the_python_route(rpm, force, lam):
    """The same orbit measured in numpy (classify_reference, the compiled engine's orbit): equal verdicts and
    floats to 1e-12 (the sampled free flights differ by units in the last place); intermittent, continuous,
    unbounded, sensitive and free."""
    p = BASE.replace(rpm=rpm, force=force, lam=lam)
    same_regime(regimes.classify(p).to_record(), regimes.classify_reference(p, compiled=True).to_record(), 1e-12)


@pytest.mark.parametrize("rpm,force,rtol", [(1000.0, 1.0, 1e-9), (20000.0, 1.0, 1e-9), (9000.0, 1.0, 1e-6)])
def test_compiled_classification_is_the_python_loops(rpm, force, rtol):
    """Against the Python loop itself (the orbit by the Python DOP853 steps): equal verdicts, floats to 1e-9 (an
    unbounded orbit's whirl rate to 1e-6: it is read over the 10 tau before the stop, the end of a step)."""
    p = BASE.replace(rpm=rpm, force=force)
    same_regime(regimes.classify(p).to_record(), regimes.classify_reference(p).to_record(), rtol)


def test_classify_from_a_start_state():
    """ClassifyOptions.initial: the default start is OrbitState(); a rounding-level perturbation of a robust
    orbit gives its verdict; a start at tau0 counts the settle span from tau0; a bad start is named."""
    p = BASE.replace(rpm=1000.0, force=1.0)
    rest = regimes.classify(p)
    assert regimes.classify(p, initial=OrbitState()) == rest
    for theta in (0.0, 2.0):
        r = regimes.classify(p, initial=OrbitState(z=1e-12 * complex(math.cos(theta), math.sin(theta))))
        assert (r.contact, r.lobes, r.whirl, r.period) == (rest.contact, rest.lobes, rest.whirl, rest.period)
        assert r.out_of_roundness_m == pytest.approx(rest.out_of_roundness_m, rel=1e-6)
    it = orbit.OrbitIntegrator(p, 1e-9, 50.0)
    it.advance(50.0)
    later = regimes.classify(p, initial=it.state)
    assert later.settle_tau == pytest.approx(rest.settle_tau) and later.contact == rest.contact
    ref = regimes.classify_reference(p, initial=it.state, compiled=True)
    assert dataclasses.asdict(later).keys() == dataclasses.asdict(ref).keys()
    same_regime(later.to_record(), ref.to_record(), 1e-12)
    opts = regimes.ClassifyOptions(tol=1e-10)
    assert regimes.classify(p, dataclasses.replace(opts, initial=it.state)).contact == rest.contact
    with pytest.raises(ValueError, match="initial must be an OrbitState"):
        regimes.ClassifyOptions(initial=(0.0, 0j))


def test_a_start_state_is_part_of_a_stores_description():
    """A store without a start state is described as before ``initial`` existed (old stores still resume); one
    with a start records it."""
    grid = {"rpm": [100.0, 200.0]}
    plain = store.describe(grid, BASE, 4, regimes.ClassifyOptions())
    assert "initial" not in plain["options"] and plain["options"]["tol"] == regimes.MAP_TOL
    s = OrbitState(z=1e-12j)
    rec = store.describe(grid, BASE, 4, regimes.ClassifyOptions(initial=s))
    assert rec["options"]["initial"] == s.to_record()
    json.dumps(rec)


def test_the_whirl_speed_depends_on_the_start():
    """At 9000 rpm, 1 N the orbit from rest leaves the hole (the chapter-4 whirl); pressed 0.2 clearance into the
    wall it leaves sooner (its settle span the stop's); from 0.5 clearance at rest it stays bounded (two states
    coexist: what a rounding-level perturbation of the start can tell apart). Each by the Python route too."""
    p = BASE.replace(rpm=9000.0, force=1.0)
    assert regimes.classify(p).contact == "unbounded"
    deep = OrbitState(z=1.2)
    r = regimes.classify(p, initial=deep)
    assert (r.contact, r.whirl, r.lobes, r.message) == ("unbounded", "backward", -1, "friction-driven whirl")
    assert r.settle_tau < steady.settle_span(p)
    same_regime(r.to_record(), regimes.classify_reference(p, initial=deep, compiled=True).to_record())
    inside = OrbitState(z=0.5)
    b = regimes.classify(p, initial=inside, perturbations=False)
    assert b.contact == "intermittent" and b.lobes == 3
    ref = regimes.classify_reference(p, initial=inside, compiled=True, perturbations=False)
    same_regime(b.to_record(), ref.to_record())


def test_a_verdict_rounding_can_flip_is_reported_as_sensitive():
    """The strip drill in the two-plane model at 1 N (ch10's 'strip, two-plane' set) between 1300 and 5700 rpm:
    from rest it whirls out of the hole or stays, depending on the last bits of the arithmetic, and a 1e-12
    perturbation of the start grows to the orbit's size; a robust orbit (Table 4.1 at 1000 rpm) keeps it small, a
    free one far from the wall needs no perturbed run."""
    two_plane = OrbitParams(alpha=700.967, k=40893.1, omega_n=1410.17)  # the strip's two-plane chapter-4 set
    found = {n: regimes.classify(two_plane.replace(rpm=n)) for n in (2200.0, 2300.0, 2500.0, 4200.0, 4600.0)}
    sens = {n: r for n, r in found.items() if r.contact == "sensitive"}
    assert len(sens) >= 3, {n: (r.contact, r.variants) for n, r in found.items()}
    for n, r in sens.items():
        assert r.variants.startswith("z0 + 1e-12: ") and r.amplification > regimes.AMPLIFICATION_LIMIT
        nominal = regimes.classify(two_plane.replace(rpm=n), perturbations=False)
        assert dataclasses.replace(r, contact=nominal.contact, variants="", amplification=math.nan) == nominal
    robust = regimes.classify(BASE.replace(rpm=1000.0))
    assert robust.contact == "intermittent" and robust.variants.startswith("z0 + 1e-12: intermittent 3, apart x")
    assert robust.amplification < 1e3
    free = regimes.classify(BASE.replace(rpm=25000.0, force=0.1))
    assert free.contact == "free" and free.variants == "" and math.isnan(free.amplification)


def test_the_verdict_of_a_perturbed_run():
    """verdict: another contact class, or an amplification past the limit, makes the cell 'sensitive'; the same
    class with other lobes makes its lobes LOBES_SENSITIVE; an agreeing run leaves it as it is, noted."""
    r = regimes.classify(BASE.replace(rpm=1000.0), perturbations=False)
    other = dataclasses.replace(r, contact="unbounded", lobes=-1)
    fewer = dataclasses.replace(r, lobes=5)
    assert regimes.verdict(r, "a", other, 3.0).contact == "sensitive"
    assert regimes.verdict(r, "a", r, 2e6).contact == "sensitive"
    v = regimes.verdict(r, "a", fewer, 3.0)
    assert (v.contact, v.lobes, v.variants) == (r.contact, regimes.LOBES_SENSITIVE, "a: intermittent 5, apart x3e+00")
    same = regimes.verdict(r, "a", r, 30.0)
    assert same == dataclasses.replace(r, variants="a: intermittent 3, apart x3e+01", amplification=30.0)


@pytest.mark.parametrize(
    "rpm,force,near",
    [(764.63043791634, 0.7164328042739126, True), (3269.5533371816055, 0.5990074713484289, True), (1000.0, 0.3, False)],
)
def test_a_free_orbit_near_the_wall_is_tested_as_if_every_sample_were_read(rpm, force, near):
    """A free orbit that comes within NEAR_WALL of the wall (in its window, or only in its start-up at 3270 rpm) is
    tested by a perturbed run; the compiled measurement reads its samples only up to where the closed-form bound
    leaves the wall clear, and decides as every sample from the start to the window's end would."""
    p = BASE.replace(rpm=rpm, force=force)
    m = steady.measure_compiled(p, steady.ClassifyOptions())
    dt = steady.sample_step(p)
    z = m.z(m.t0 + np.arange(int(math.ceil((m.t1 - m.t0) / dt)) + 1) * dt)
    assert m.regime.contact == "free" and m.touched is near
    assert (float(np.max(np.abs(z))) > 1.0 - steady.NEAR_WALL) is near
