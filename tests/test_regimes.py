"""drillcore.regimes: one orbit classified (hand-built cases), sweeps identical on every backend, resume from a
store, bad grids, a failing orbit recorded. Small grids and short spans: the whole file runs in well under a
minute on two cores (one dask LocalCluster of 2 workers for the module)."""

import math

import numpy as np
import pytest

from drillcore import orbit, regimes
from drillcore.orbit import OrbitParams

BASE = OrbitParams()  # Table 4.1, lambda = 1
GRID = {"rpm": np.array([300.0, 6000.0, 9000.0, 20000.0]), "force": np.array([0.2, 1.0])}
KW = dict(chunk_size=3, boundary_steps=2, progress=False)


def same(a, b):
    """Every variable and coordinate equal, exactly (NaN equal to NaN)."""
    assert set(a.data_vars) == set(b.data_vars) and set(a.coords) == set(b.coords)
    for k in list(a.data_vars) + list(a.coords):
        x, y = a[k].values, b[k].values
        assert x.shape == y.shape, k
        if x.dtype.kind == "f":
            assert np.array_equal(x, y, equal_nan=True), k
        else:
            assert np.array_equal(x, y), k


@pytest.fixture(scope="module")
def serial():
    return regimes.sweep(GRID, BASE, workers=1, **KW)


@pytest.fixture(scope="module")
def client():
    distributed = pytest.importorskip("distributed")
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


# --- one orbit ------------------------------------------------------------------------------------
def test_continued_orbit_is_simulate():
    p = BASE.replace(rpm=1000.0, force=1.0)
    tau = np.linspace(0.0, 300.0, 3001)
    ours = orbit.OrbitIntegrator(p, 1e-9, 50.0).advance(300.0).evaluate(tau)[0]
    ref = orbit.simulate(p, 300.0, n_out=2, tol=1e-9).evaluate(tau)[0]
    assert np.array_equal(ours, ref)


def test_free_case_against_analytic_steady_state():
    p = BASE.replace(rpm=1000.0, force=0.2)
    r = regimes.classify(p)
    assert (r.contact, r.lobes, r.whirl, r.period) == ("free", 3, "forward", 1)
    assert r.frequency_ratio == pytest.approx(1.0)
    assert r.settle_tau == pytest.approx(math.log(1e5) / p.xi) and r.measured_tau == pytest.approx(p.tau_per_rev)
    # the settle criterion: after ln(1/settle_tol)/xi the orbit is the analytic steady state to settle_tol
    t = r.settle_tau + np.linspace(0.0, r.measured_tau, 2001)
    z = orbit.OrbitIntegrator(p, 1e-9, 50.0).advance(t[-1]).evaluate(t)[0]
    zs = orbit.free_steady_state(p, t)
    zs0, dzs0 = orbit._Model(p).particular(np.array([0.0]))
    start = abs(zs0[0]) + abs(dzs0[0]) / math.sqrt(p.a - p.xi**2)  # the transient's size at tau = 0
    assert np.max(np.abs(z - zs)) <= 1.01 * regimes.SETTLE_TOL * start
    assert r.max_r == pytest.approx(np.max(np.abs(zs)), rel=1e-4)


def test_round_hole_without_modulation():
    r = regimes.classify(BASE.replace(rpm=3000.0, force=1.0, lam=0.0))  # a pure rotating force: a circular orbit
    assert (r.contact, r.lobes, r.period, r.whirl) == ("free", 0, 1, "forward")
    assert r.out_of_roundness_m < regimes.ROUND_FACTOR * regimes.SETTLE_TOL * BASE.delta


def test_three_lobed_case():
    r = regimes.classify(BASE.replace(rpm=100.0, force=1.0))
    assert (r.contact, r.lobes, r.period, r.whirl) == ("intermittent", 3, 1, "forward")
    assert 0.0 < r.contact_fraction < 1.0 and r.out_of_roundness_m > 0.0


def test_unbounded_case():
    r = regimes.classify(BASE.replace(rpm=9000.0, force=1.0))
    assert (r.contact, r.whirl, r.period, r.lobes) == ("unbounded", "backward", 0, -1)
    assert r.message == "friction-driven whirl" and math.isnan(r.out_of_roundness_m)


def test_classify_rejects_bad_options():
    with pytest.raises(ValueError, match="settle_tol"):
        regimes.classify(BASE, settle_tol=0.0)
    with pytest.raises(ValueError, match="params must be an OrbitParams"):
        regimes.classify({"rpm": 100})


# --- sweeps ----------------------------------------------------------------------------------------
def test_sweep_dataset(serial):
    ds = serial
    assert ds.contact.dims == ("rpm", "force") and ds.contact.shape == (4, 2)
    assert ds.rpm.attrs["units"] == "rev/min" and ds.force.attrs["units"] == "N"
    assert float(ds.delta) == BASE.delta and ds.delta.attrs["units"] == "m"
    assert ds.out_of_roundness_m.attrs["units"] == "m"
    assert ds.contact.sel(rpm=9000.0, force=1.0) == "unbounded"
    assert ds.contact.sel(rpm=300.0, force=0.2) == "free"
    assert ds.attrs["n_orbits"] == 8 and ds.attrs["computed_orbits"] == 8
    # boundaries: between every two neighbours of different contact class, bisected to spacing / 4
    n_pairs = int(
        np.sum(ds.contact.values[1:] != ds.contact.values[:-1])
        + np.sum(ds.contact.values[:, 1:] != ds.contact.values[:, :-1])
    )
    assert ds.sizes["boundary"] == n_pairs > 0
    for i in range(n_pairs):
        ax = str(ds.boundary_axis[i].values)
        axis = GRID[ax]
        pos = float(ds[f"boundary_{ax}"][i])
        k = np.searchsorted(axis, pos) - 1
        assert axis[k] < pos < axis[k + 1]
        assert float(ds.boundary_width[i]) == pytest.approx((axis[k + 1] - axis[k]) / 4)
        assert str(ds.boundary_low[i].values) != str(ds.boundary_high[i].values)


def test_process_pool_equals_serial(serial):
    same(regimes.sweep(GRID, BASE, workers=2, **KW), serial)


def test_dask_equals_serial(serial, client):
    same(regimes.sweep(GRID, BASE, client=client, **KW), serial)


def test_resume_from_half_a_store(tmp_path, serial):
    import zarr

    path = tmp_path / "map.zarr"
    regimes.sweep(GRID, BASE, workers=1, store=path, **KW)
    g = zarr.open_group(str(path), mode="r+")
    assert g["done"][:].all() and g["done"].shape == (3,)
    g["done"][1] = False  # chunks 1 (and 2, below) "not finished": their values lost
    g["done"][2] = False
    g["out_of_roundness_m"][3:8] = -5.0
    g["out_of_roundness_m"][0] = -7.0  # a finished chunk: kept, not recomputed
    del g["boundaries"]
    ds = regimes.sweep(GRID, BASE, workers=1, store=path, progress=False, boundary_steps=2)  # chunk size from the store
    assert ds.attrs["computed_orbits"] == 5
    assert ds.out_of_roundness_m.values.ravel()[0] == -7.0
    np.testing.assert_array_equal(
        ds.out_of_roundness_m.values.ravel()[3:], serial.out_of_roundness_m.values.ravel()[3:]
    )
    ds2 = regimes.sweep(GRID, BASE, workers=1, store=path, progress=False, boundary_steps=2)
    assert ds2.attrs["computed_orbits"] == 0
    same(regimes.open_store(path), ds2)
    with pytest.raises(ValueError, match="holds a different sweep"):
        regimes.sweep({"rpm": GRID["rpm"]}, BASE, workers=1, store=path, progress=False)


@pytest.mark.parametrize(
    "grid, match",
    [
        ({"speed": [100.0]}, "grid axis 'speed' is not an OrbitParams field"),
        ({"rpm": []}, "grid axis 'rpm' is empty"),
        ({"rpm": [100.0], "force": [-1.0]}, "grid axis 'force': value -1 is rejected"),
        ({"rpm": [200.0, 100.0]}, "grid axis 'rpm' must be strictly increasing"),
        ({"rpm": [[100.0, 200.0]]}, "grid axis 'rpm' must be 1-D"),
        ({"rpm": [100.0, float("nan")]}, "grid axis 'rpm' must hold finite numbers"),
        ({"xi": [0.07, 0.9]}, "grid axis 'xi'"),
        ({}, "grid must map"),
    ],
)
def test_bad_grid(grid, match, monkeypatch):
    monkeypatch.setattr(regimes, "_execute", lambda *a: pytest.fail("work started"))
    with pytest.raises(ValueError, match=match):
        regimes.sweep(grid, BASE, workers=1, progress=False)


def test_failing_orbit_recorded(monkeypatch):
    real = regimes.classify

    def flaky(params, **kw):
        if params.rpm == 6000.0:
            raise RuntimeError("integrator gave up")
        return real(params, **kw)

    monkeypatch.setattr(regimes, "classify", flaky)
    ds = regimes.sweep(
        {"rpm": [300.0, 6000.0, 20000.0]}, BASE.replace(force=1.0), workers=1, progress=False, boundary_steps=1
    )
    assert list(ds.contact.values) == ["intermittent", "failed", "free"]
    assert ds.message.values[1] == "RuntimeError: integrator gave up" and ds.lobes.values[1] == -1
    assert ds.sizes["boundary"] == 0  # no boundary is bisected next to a failed orbit
