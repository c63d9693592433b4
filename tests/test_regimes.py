"""drillcore.regimes: one orbit classified (hand-built cases), sweeps identical on every backend, resume from a
store, bad grids, a failing orbit recorded. Small grids and short spans: the whole file runs in well under a
minute on two cores (one dask LocalCluster of 2 workers for the module)."""

import math

import numpy as np
import pytest

from drillcore import orbit, regimes
from drillcore.orbit import OrbitParams
from drillcore.regimes import sweeps
from drillcore.repro import ch09_claims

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
    h = 1e-6  # the steady orbit and its velocity at tau = 0 (central difference)
    zs0, zsp, zsm = orbit.free_steady_state(p, np.array([0.0, h, -h]))
    start = abs(zs0) + abs((zsp - zsm) / (2 * h)) / math.sqrt(p.a - p.xi**2)  # the transient's size at tau = 0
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
    # boundaries: between every two neighbours of different contact class, bisected to spacing / 4; a third class
    # met inside a bracket (e.g. a sensitive band) adds the edge on its other side
    n_pairs = int(
        np.sum(ds.contact.values[1:] != ds.contact.values[:-1])
        + np.sum(ds.contact.values[:, 1:] != ds.contact.values[:, :-1])
    )
    assert ds.sizes["boundary"] >= n_pairs > 0
    for i in range(ds.sizes["boundary"]):
        ax = str(ds.boundary_axis[i].values)
        axis = GRID[ax]
        pos, lo, hi = (float(ds[f"boundary_{k}"][i]) for k in (ax, "lo", "hi"))
        k = np.searchsorted(axis, pos) - 1
        assert axis[k] <= lo < pos < hi <= axis[k + 1] and pos == pytest.approx(0.5 * (lo + hi))
        assert float(ds.boundary_width[i]) == pytest.approx((axis[k + 1] - axis[k]) / 4) == hi - lo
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
def test_bad_grid(grid, match):
    class NoWork:  # a dask client that fails as soon as the sweep uses it
        def __getattr__(self, name):
            pytest.fail("work started")

    with pytest.raises(ValueError, match=match):
        regimes.sweep(grid, BASE, client=NoWork(), progress=False)


def test_failing_orbit_recorded(monkeypatch):
    real = regimes.classify

    def flaky(params, *options, **kw):
        if params.rpm == 6000.0:
            raise RuntimeError("integrator gave up")
        return real(params, *options, **kw)

    monkeypatch.setattr(sweeps, "classify", flaky)  # the classify the chunks call
    ds = regimes.sweep(
        {"rpm": [300.0, 6000.0, 20000.0]}, BASE.replace(force=1.0), workers=1, progress=False, boundary_steps=1
    )
    assert list(ds.contact.values) == ["intermittent", "failed", "free"]
    assert ds.message.values[1] == "RuntimeError: integrator gave up" and ds.lobes.values[1] == -1
    assert ds.sizes["boundary"] == 0  # no boundary is bisected next to a failed orbit


# --- maps and the chapter-4 speed claims read off them -------------------------------------------------
def test_regime_map_record_and_summary(serial):
    m = regimes.RegimeMap("rpm_force", serial, "rpm x force", "computed here", 1.25)
    assert m.y == "force" and m.shape == (4, 2) and m.n_boundary == serial.sizes["boundary"]
    rec = m.to_record()
    assert rec["shape"] == [4, 2] and rec["source"] == "computed here"
    assert sum(rec["classes"].values()) == 8 and rec["classes"]["unbounded"] >= 1
    assert m.note == "4 x 2 orbits (computed here); "
    assert m.line().startswith("rpm_force            4 x 2 orbits,") and m.line().endswith("   rpm x force")
    s = m.force_summary()
    assert s.unbounded_rpm_at_1N == (9000.0, 9000.0) and s.least_contact_force_at_100rpm_N == 1.0
    assert sum(s.shares) == pytest.approx(1.0)
    assert s.to_record()["share"]["unbounded"] == s.shares[regimes.CONTACT_CLASSES.index("unbounded")]
    assert s.line("single-plane").startswith("single-plane  unbounded cells at 1 N: 9000-9000 rpm; least force")


def test_map_row_reads_the_class_between_boundaries(serial):
    row = regimes.map_row(serial, force=1.0)
    assert row.contact == tuple(str(c) for c in serial.contact.sel(force=1.0).values)
    assert np.all(np.diff(row.bounds) > 0) and row.bounds.size == row.widths.size >= 2
    lo, hi = row.unbounded_window
    assert 6000.0 < lo < 9000.0 < hi < 20000.0
    assert row.class_at(300.0) == row.contact[0] and row.class_at(9000.0) in ("unbounded", "boundary")
    assert row.class_at(float(row.bounds[0])) == "boundary"
    assert regimes.map_row(serial, force=0.2).unbounded_window is None


def test_plot_panels_draw_every_kind(serial):
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(2, 2)
    m = regimes.RegimeMap("rpm_force", serial, "", "computed here", 0.0)
    m.plot_panels(axs.ravel())
    assert [ax.get_title() for ax in axs.ravel()] == [t for _, t in regimes.PANELS]
    assert axs[0, 0].get_xscale() == "log" and axs[0, 0].get_yscale() == "log"
    assert axs[0, 0].get_ylabel() == "imbalance force F [N]" and len(fig.axes) == 6  # two colour bars
    with pytest.raises(ValueError, match="var must be one of"):
        regimes.plot_panel(axs[0, 0], serial, "speed", "t")
    plt.close(fig)


def test_load_map_reads_a_complete_store_else_sweeps(tmp_path, serial):
    path = tmp_path / "m.zarr"
    computed = regimes.load_map("m", GRID, BASE, "c", store=path, workers=1, chunk_size=3, boundary_steps=2)
    assert computed.source == "computed here" and not path.exists()
    same(computed.dataset, serial)
    regimes.sweep(GRID, BASE, workers=1, store=path, **KW)
    read = regimes.load_map("m", GRID, BASE, "c", store=path)
    assert read.source == "make maps" and read.wall_s >= 0.0
    same(read.dataset, regimes.open_store(path))


def test_speed_claims_on_a_small_map(serial):
    c = ch09_claims.check_speed_claims(serial)
    assert [s.text for s in c.claims] == [
        "three-lobed holes at 100-1000 rpm",
        "unbounded window near 7000-9000 rpm",
        "no contact at >= 18000 rpm",
    ]
    assert all(s.single_runs for s in c.claims)  # Table 4.1 at 1 N: the chapter-4 speed sweep
    assert c.claims[1].on_map and c.claims[2].on_map  # 9000 rpm unbounded, 20000 free on the 4-speed row
    assert c.regime(9000.0).contact == "unbounded" and c.regime(100.0).lobes == 3
    rec = c.to_record()
    assert rec["speed_claims"]["9-no-contact-above-18000"] == {"map": True, "single_runs": True}
    claims = {k.key: k for k in c.records()}
    assert claims["9-no-contact-above-18000"].holds and claims["9-no-contact-above-18000"].section == "4.6.6.3"
    assert rec["single_runs"]["9000.0"] == {"contact": "unbounded", "lobes": -1, "whirl": "backward"}
    assert rec["unbounded_window_rpm"] == list(c.window)
    assert c.table().startswith("F = 1 N, lambda = 1 row: unbounded ")
    assert "sensitive zone" in c.table().splitlines()[0]
    assert ch09_claims.SpeedClaim("k", "4.6", "t", True, False).line().endswith("-> DISAGREE")
    assert not ch09_claims.SpeedClaim("k", "4.6", "t", True, False).claim().holds


def test_regime_record_is_its_fields():
    r = regimes.classify(BASE.replace(rpm=1000.0, force=0.2))
    rec = r.to_record()
    assert list(rec) == list(regimes.steady.FIELDS) and rec["contact"] == "free" and rec["lobes"] == 3


def test_classify_takes_the_options_or_their_fields():
    p = BASE.replace(rpm=20000.0, force=1.0)
    opts = regimes.ClassifyOptions(n_theta=90, sensitivity=False)
    assert regimes.classify(p, opts) == regimes.classify(p, n_theta=90, sensitivity=False)
    with pytest.raises(ValueError, match="not both"):
        regimes.classify(p, opts, n_theta=90)
    with pytest.raises(ValueError, match="n_theta"):
        regimes.ClassifyOptions(n_theta=4)
