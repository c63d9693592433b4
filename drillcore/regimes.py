"""Regime maps of the chapter-4 orbit model (beyond the thesis): every steady orbit classified, over a grid.

:func:`classify` runs one orbit of eqs 4.40/4.41 (:func:`drillcore.orbit.simulate`, from rest at the hole
centre, as every case of section 4.6) past its transient and reads off it what a process engineer asks:
does the drill touch the wall (``contact``), what hole does it cut (``lobes``, minimum-zone
``out_of_roundness_m``, ``centre_offset_m``; the lips of :func:`drillcore.orbit.hole_profile`), how does
it whirl (``whirl``, ``frequency_ratio``) and is the motion periodic (``period``, ``sensitive``).

:func:`sweep` does that for every point of a grid over :class:`~drillcore.orbit.OrbitParams` fields, in
chunks of many orbits per task, serially, on a local process pool or on a ``dask.distributed`` client
(identical results: each orbit is a deterministic function of its parameters and is placed by its grid
index), persisting finished chunks in a zarr store so an interrupted sweep resumes, and locates the
boundaries between neighbouring cells of different class by bisection.

**Symmetry used.** The force of eqs 4.18/4.19, (1 - lambda sin 3 rho tau) e^{i(rho tau + phi)}, satisfies
f(tau + T/3) = e^{2 pi i/3} f(tau) (T = 2 pi/rho, one revolution) and the hole is round, so the orbit
equation is unchanged by "advance a third of a revolution and turn back by 120 degrees". The Poincare map
used here is that reduced map, sampled every T/3 from the end t_s of the settle span:
Q_j = e^{-2 pi i j/3} (z, z')(t_s + j T/3). A repeat of Q with lag q is an orbit of period
p = q / gcd(q, 3) forcing periods (revolutions): q = 1 is the 3-fold symmetric period-1 orbit (the
three-lobed hole), q = 3 an asymmetric period-1 orbit, q = 2 period 2. Sampling every third of a
revolution lets a slow orbit (100 rpm: T = 1200 tau) be checked within the one revolution its hole needs.
"""

from __future__ import annotations

import dataclasses
import math
import os
import time
from dataclasses import dataclass

import numpy as np

from . import orbit
from .orbit import OrbitParams
from .params import require_int, require_positive

__all__ = [
    "Regime",
    "classify",
    "sweep",
    "open_store",
    "settle_span",
    "stiffness_base",
    "standard_maps",
    "THESIS_CASES",
    "CONTACT_CLASSES",
    "WHIRL_CLASSES",
    "PARAM_UNITS",
    "SETTLE_TOL",
    "PERIOD_TOL",
    "SENSITIVE_TOL",
    "ROUND_FACTOR",
    "MAP_TOL",
    "THESIS_LIP_RADIUS",
    "DEFAULT_CHUNK",
]

TABLE_4_1 = OrbitParams()  #: the thesis's Table 4.1 parameters (lambda = 1, F = 0.2 N, 100 rpm): sweep's default base
CONTACT_CLASSES = ("free", "intermittent", "continuous", "unbounded", "failed")
WHIRL_CLASSES = ("forward", "backward", "none", "")  # "" only for a failed orbit

#: units of the OrbitParams fields (SI; non-dimensional ones "1")
PARAM_UNITS = {
    "xi": "1",
    "alpha": "1",
    "k": "N/m",
    "delta": "m",
    "lam": "1",
    "mu": "1",
    "omega_n": "rad/s",
    "rpm": "rev/min",
    "force": "N",
    "phi": "rad",
}

SETTLE_TOL = 1e-5  #: settle until the linear transient e^{-xi tau} has decayed below this (relative)
PERIOD_TOL = 1e-4  #: Poincare points repeat when |dz| and |dz'|/w_c are below this [clearances]
SENSITIVE_TOL = 1e-6  #: the tol/10 orbit departs by more than this [clearances]: tolerance-sensitive (ch04)
ROUND_FACTOR = 2.0  #: a hole whose lobe amplitude is below ROUND_FACTOR * settle_tol * delta is round (lobes 0)
MAP_TOL = 1e-9  #: local error tolerance of the contact steps in maps (ch04 figures: 1e-11)
MAX_PERIOD = 4  #: longest period (revolutions) looked for
MAX_TAU = 4000.0  #: longest span simulated for one orbit [tau]
THESIS_LIP_RADIUS = 6.5e-3  #: D/2 of the thesis's 13 mm drill, whose Table 4.1 parameters OrbitParams defaults to
DEFAULT_CHUNK = 40  #: orbits per task


# --- one orbit ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Regime:
    """The classified steady state of one orbit (lengths in m, spans in tau = omega_n t).

    Attributes
    ----------
    contact : str
        'free' (no wall contact over the measured span), 'intermittent', 'continuous' (in contact over the
        whole measured span), 'unbounded' (r exceeded ``r_limit``: :func:`drillcore.orbit.unbounded_cause` in
        ``message``) or 'failed' (the orbit raised; the error in ``message``).
    lobes : int
        Dominant harmonic n >= 2 of the hole cut over the measured span; 0: a round hole (that harmonic's
        amplitude below ``ROUND_FACTOR`` settle_tol delta, 0.8 nm at Table 4.1: what the settle criterion
        resolves); -1: no hole (unbounded or failed).
    out_of_roundness_m : float
        Minimum-zone width of that hole.
    centre_offset_m : float
        Its least-squares centre's distance from the spindle axis.
    whirl : str
        Sign of the dominant non-constant Fourier component of z = x + i y in the fixed frame against the
        spin (counter-clockwise): 'forward', 'backward', or 'none' (orbit amplitude below 1e-9 clearance).
    frequency_ratio : float
        Absolute dominant frequency over the spin frequency rho.
    period : int
        1, n (revolutions: p = q / gcd(q, 3) for the smallest lag q, in thirds of a revolution, at which the
        reduced Poincare points repeat, q up to half the measured thirds), 0 for non-periodic (no repeat, or
        unbounded), -1 failed.
    sensitive : bool
        The orbit at tol/10 departs by more than ``SENSITIVE_TOL`` over the measured span (the ch04
        tolerance-sensitivity test; only run for non-periodic orbits): a chaotic orbit.
    settle_tau, measured_tau : float
        Spans skipped and measured.
    contact_fraction : float
        Share of the measured span in contact.
    max_r : float
        Largest r over it [clearances].
    message : str
        Why an orbit is unbounded or failed ('' otherwise).
    """

    contact: str
    lobes: int
    out_of_roundness_m: float
    centre_offset_m: float
    whirl: str
    frequency_ratio: float
    period: int
    sensitive: bool
    settle_tau: float
    measured_tau: float
    contact_fraction: float
    max_r: float
    message: str = ""


FIELDS = tuple(f.name for f in dataclasses.fields(Regime))
_DTYPES = {
    "contact": str,
    "lobes": np.int32,
    "out_of_roundness_m": np.float64,
    "centre_offset_m": np.float64,
    "whirl": str,
    "frequency_ratio": np.float64,
    "period": np.int32,
    "sensitive": bool,
    "settle_tau": np.float64,
    "measured_tau": np.float64,
    "contact_fraction": np.float64,
    "max_r": np.float64,
    "message": str,
}
_UNITS = {
    "out_of_roundness_m": "m",
    "centre_offset_m": "m",
    "frequency_ratio": "1",
    "settle_tau": "1 (tau)",
    "measured_tau": "1 (tau)",
    "contact_fraction": "1",
    "max_r": "1 (clearances delta)",
    "lobes": "1",
    "period": "revolutions",
}


def _failed(message: str) -> Regime:
    return Regime(
        "failed", -1, math.nan, math.nan, "", math.nan, -1, False, math.nan, math.nan, math.nan, math.nan, message
    )


def _options(
    radius=THESIS_LIP_RADIUS,
    lip_angle=orbit.LIP_ANGLE,
    tol=MAP_TOL,
    settle_tol=SETTLE_TOL,
    period_tol=PERIOD_TOL,
    max_period=MAX_PERIOD,
    max_tau=MAX_TAU,
    n_theta=360,
    sensitivity=True,
    r_limit=50.0,
) -> dict:
    """The classification options, checked (ValueError naming the option)."""
    out = {
        "radius": require_positive("radius", radius),
        "lip_angle": float(lip_angle),
        "tol": require_positive("tol", tol),
        "settle_tol": require_positive("settle_tol", settle_tol),
        "period_tol": require_positive("period_tol", period_tol),
        "max_period": require_int("max_period", max_period),
        "max_tau": require_positive("max_tau", max_tau),
        "n_theta": require_int("n_theta", n_theta, minimum=8),
        "sensitivity": bool(sensitivity),
        "r_limit": require_positive("r_limit", r_limit),
    }
    if not out["settle_tol"] < 1:
        raise ValueError(f"settle_tol must be < 1, got {settle_tol!r}")
    if not 1e-14 <= out["tol"] <= 1e-3:
        raise ValueError(f"tol must satisfy 1e-14 <= tol <= 1e-3, got {tol!r}")
    return out


def settle_span(params: OrbitParams, settle_tol: float = SETTLE_TOL) -> float:
    """The span [tau] skipped before an orbit is measured: tau_s = ln(1/settle_tol) / xi, when every linear
    transient has decayed below ``settle_tol`` of its start (both regions of eqs 4.40/4.41 damp at the rate xi:
    eigenvalues -xi +- i sqrt(a - xi^2) free, -xi +- i sqrt(a + b - xi^2) in contact)."""
    return math.log(1.0 / settle_tol) / params.xi


def _poincare(res, t0: float, m: int, third: float, wc: float) -> np.ndarray:
    """Reduced Poincare points Q_j = e^{-2 pi i j/3} (z, z'/w_c)(t0 + j T/3), j = 0..m, as rows."""
    j = np.arange(m + 1)
    z, v = res.evaluate(t0 + j * third)
    rot = np.exp(-2j * math.pi * (j % 3) / 3.0)
    return np.column_stack([z * rot, v * rot / wc])


def _repeat_lag(Q: np.ndarray, max_lag: int, tol: float) -> int:
    """Smallest lag q <= max_lag with |Q_j - Q_{j-q}| <= tol for every j of the window, the pattern seen at
    least twice (len(Q) - 1 >= 2 q); 0 when none."""
    m = len(Q) - 1
    for q in range(1, max_lag + 1):
        if 2 * q > m:
            break
        if np.max(np.abs(Q[q:] - Q[:-q])) <= tol:
            return q
    return 0


def _window_contact(res, t0: float, t1: float) -> float:
    """Share of [t0, t1] spent in contact (from the free-flight pieces of the result)."""
    free = sum(max(0.0, min(s.t1, t1) - max(s.t0, t0)) for s in res._free)
    return max(0.0, 1.0 - free / (t1 - t0))


def _samples(params: OrbitParams, t0: float, t1: float) -> np.ndarray:
    """Uniform samples over [t0, t1): >= 8 per contact-oscillation period, >= 96 per revolution."""
    wc = math.sqrt(params.a + params.b)
    dt = min(2.0 * math.pi / wc / 8.0, params.tau_per_rev / 96.0)
    n = max(64, int(math.ceil((t1 - t0) / dt)))
    return t0 + (t1 - t0) * np.arange(n) / n


def _whirl(params: OrbitParams, z: np.ndarray, dt: float):
    """(whirl, frequency ratio) of the dominant non-constant Fourier component of z (uniform samples)."""
    Z = np.fft.fft(z) / z.size
    Z[0] = 0.0
    k = int(np.argmax(np.abs(Z)))
    if abs(Z[k]) < 1e-9:
        return "none", 0.0
    w = float(np.fft.fftfreq(z.size, dt)[k]) * 2.0 * math.pi
    return ("forward" if w > 0 else "backward"), abs(w) / params.rho


def classify(params: OrbitParams, **options) -> Regime:
    """Classify the steady state of one orbit of eqs 4.40/4.41 (see :class:`Regime` for the fields).

    **Settle criterion** (stated, then verified). The orbit starts from rest at the hole centre. The span
    skipped is :func:`settle_span`, tau_s = ln(1/settle_tol)/xi (164 tau at xi = 0.07, settle_tol = 1e-5):
    by then every linear transient of the free and of the in-contact oscillator has decayed below settle_tol
    of its start. It is then *verified* on the reduced Poincare section (module docstring): the orbit is
    measured over the next revolution and the points Q_j, every T/3, must repeat to ``period_tol`` (1e-4
    clearances in z and in z'/w_c, w_c = sqrt(a + b)) with some lag q, the pattern seen twice. If they do
    not, the orbit is continued: settle span doubled (at least one more revolution), two revolutions measured
    (lags up to 3); then doubled again with 2 ``max_period`` revolutions measured, within ``max_tau``. An
    orbit that still does not repeat is non-periodic (period 0) and its measured window is re-run from the
    same start state at tol/10: ``sensitive`` when the two depart by more than ``SENSITIVE_TOL`` (the
    chapter-4 notebook's test for chaotic cases, over the measured span).

    **Measured span**: one revolution for a period-1 orbit (more when a longer period or none was found).
    The hole is the envelope cut by both lips over the measured span (:func:`drillcore.orbit.hole_profile`,
    ``n_theta`` bins); ``whirl``/``frequency_ratio`` come from the Fourier transform of z over the last whole
    period (the whole measured span when non-periodic).

    Options: ``radius`` lip radius D/2 [m] (default the thesis drill's 6.5 mm, whose Table 4.1 parameters
    are OrbitParams' defaults - give your drill's), ``lip_angle`` [rad], ``tol`` (contact steps, default
    1e-9), ``settle_tol``, ``period_tol``, ``max_period`` [revolutions], ``max_tau``, ``n_theta``,
    ``sensitivity`` (run the tol/10 test), ``r_limit`` [clearances].
    """
    if not isinstance(params, OrbitParams):
        raise ValueError(f"params must be an OrbitParams, got {type(params).__name__}")
    o = _options(**options)
    return _classify(params, o)


def _classify(p: OrbitParams, o: dict) -> Regime:
    T = p.tau_per_rev
    third = T / 3.0
    wc = math.sqrt(p.a + p.b)
    ts1 = settle_span(p, o["settle_tol"])
    attempts = [(ts1, 3)]  # one revolution after the settle span: lag 1 (symmetric period 1)
    ts2 = max(2 * ts1, ts1 + T)
    if ts2 + 2 * T <= o["max_tau"]:
        attempts.append((ts2, 6))  # settle doubled, two revolutions: lags up to 3 (asymmetric period 1)
    ts3 = max(2 * ts2, ts2 + 2 * T)
    m3 = min(6 * o["max_period"], int(math.floor((o["max_tau"] - ts3) / third)))
    if m3 >= 12:
        attempts.append((ts3, m3))  # settle doubled again, up to 2 max_period revolutions
    orb = orbit.OrbitIntegrator(p, o["tol"], o["r_limit"])
    for t0, m in attempts:
        orb.advance(t0)
        start = (orb.t, orb.z, orb.v, orb.in_contact, orb.bounded)  # the state the window starts from
        res = orb.advance(t0 + m * third)
        if not res.bounded:
            return _unbounded(p, res, t0)
        q = _repeat_lag(_poincare(res, t0, m, third, wc), m // 2, o["period_tol"])
        if q:
            break
    period = q // math.gcd(q, 3) if q else 0
    t1 = t0 + m * third
    sensitive = False
    if not q and o["sensitivity"]:
        fine = orbit.OrbitIntegrator(
            p, o["tol"] / 10.0, o["r_limit"]
        )  # the measured window again from its start, tol/10
        fine.t, fine.z, fine.v, fine.in_contact, fine.bounded = start
        fine.advance(t1)
        if not fine.bounded:
            sensitive = True
        else:
            t = np.linspace(t0, t1, int((t1 - t0) / 0.05) + 2)
            sensitive = bool(np.max(np.abs(res.evaluate(t)[0] - fine.result().evaluate(t)[0])) > SENSITIVE_TOL)
    cf = _window_contact(res, t0, t1)
    ts = _samples(p, t0, t1)
    max_r = float(np.max(np.abs(res.evaluate(ts)[0])))
    contact = "free" if cf == 0.0 else ("continuous" if cf >= 1.0 else "intermittent")
    # the Fourier window: the last whole period (3-fold symmetric orbits: one revolution)
    span = period * T if period else (t1 - t0)
    tw = _samples(p, t1 - span, t1)
    whirl, ratio = _whirl(p, res.evaluate(tw)[0], tw[1] - tw[0])
    hm = orbit.hole_metrics(
        orbit.hole_profile(res, t0, t1, n_theta=o["n_theta"], radius=o["radius"], lip_angle=o["lip_angle"])
    )
    lobes = hm["lobes"] if hm["lobe_amplitude"] > ROUND_FACTOR * o["settle_tol"] * p.delta else 0
    return Regime(
        contact,
        int(lobes),
        float(hm["ron_mz"]),
        float(hm["offset"]),
        whirl,
        float(ratio),
        int(period),
        sensitive,
        float(t0),
        float(t1 - t0),
        float(cf),
        max_r,
        "",
    )


def _unbounded(p: OrbitParams, res, settle: float) -> Regime:
    """An orbit that left the hole: its whirl from the mean angular speed over the last 10 tau before stop."""
    t1 = res.tau_stop
    t = np.linspace(max(0.0, t1 - 10.0), t1, 401)
    z, v = res.evaluate(t)
    w = float(np.mean((np.conj(z) * v).imag / np.maximum(np.abs(z) ** 2, 1e-300)))
    whirl = "none" if abs(w) < 1e-12 else ("forward" if w > 0 else "backward")
    return Regime(
        "unbounded",
        -1,
        math.nan,
        math.nan,
        whirl,
        abs(w) / p.rho,
        0,
        False,
        float(min(settle, t1)),
        0.0,
        math.nan,
        math.nan,
        orbit.unbounded_cause(res) or "unbounded",
    )


# --- chunks of orbits (what a worker runs) -----------------------------------------------------------
def _run_chunk(task):
    """Classify the orbits of one chunk: task = (base fields, names, list of value tuples, options).
    Returns {field: list}; an orbit that raises is recorded as 'failed' with its message."""
    base, names, values, o = task
    base = OrbitParams(**base)
    out = {f: [] for f in FIELDS}
    for vals in values:
        try:
            r = classify(base.replace(**dict(zip(names, vals))), **o)
        except Exception as e:  # noqa: BLE001 - recorded, the sweep goes on
            r = _failed(f"{type(e).__name__}: {e}")
        for f in FIELDS:
            out[f].append(getattr(r, f))
    return out


def _class_value(r: Regime | dict, field: str):
    return r[field] if isinstance(r, dict) else getattr(r, field)


def _run_bisect(task):
    """Bisect each pair of one task: (base, names, options, pairs); a pair is (cell values, axis index, lo,
    hi, field, class at lo, class at hi, steps). Returns [(position, width, class low, class high)]."""
    base, names, o, pairs = task
    base = OrbitParams(**base)
    out = []
    for vals, ax, lo, hi, field, c_lo, c_hi, steps in pairs:
        point = dict(zip(names, vals))
        for _ in range(steps):
            mid = 0.5 * (lo + hi)
            point[names[ax]] = mid
            try:
                c = getattr(classify(base.replace(**point), **o), field)
            except Exception:  # noqa: BLE001
                c = "failed" if field == "contact" else -1
            if c == c_lo:
                lo = mid
            else:
                hi, c_hi = mid, c
        out.append((0.5 * (lo + hi), hi - lo, str(c_lo), str(c_hi)))
    return out


# --- backends ------------------------------------------------------------------------------------------
def _mp_context():
    import multiprocessing as mp

    return mp.get_context("forkserver" if "forkserver" in mp.get_all_start_methods() else "spawn")


def _execute(fn, tasks, client, workers, on_done):
    """Run ``fn`` over ``tasks`` (a dict index -> task) serially, on a process pool or a dask client;
    ``on_done(index, result)`` in the main process as each finishes (any order)."""
    if not tasks:
        return
    if client is not None:
        from distributed import as_completed

        futs = client.map(fn, list(tasks.values()), pure=False)
        index = {f.key: i for f, i in zip(futs, tasks)}
        for fut, result in as_completed(futs, with_results=True):
            on_done(index[fut.key], result)
        return
    if workers == 1:
        for i, t in tasks.items():
            on_done(i, fn(t))
        return
    from concurrent.futures import as_completed

    ex = _pool(workers)
    futs = {ex.submit(fn, t): i for i, t in tasks.items()}
    try:
        for fut in as_completed(futs):
            on_done(futs[fut], fut.result())
    except BaseException:
        for f in futs:
            f.cancel()
        raise


_POOLS: dict = {}


def _watch_parent(pid: int):
    """In a pool worker: exit when the sweeping process ``pid`` is gone (killed), instead of idling forever."""
    import threading

    def watch():
        while True:
            time.sleep(1.0)
            try:
                os.kill(pid, 0)
            except ProcessLookupError:
                os._exit(1)
            except PermissionError:
                pass

    threading.Thread(target=watch, daemon=True).start()


def _pool(workers: int):
    """The process pool of ``workers`` processes, started once and reused by later sweeps (the workers' imports
    and numba's kernel loading are paid once); shut down at exit or when it broke."""
    import atexit
    from concurrent.futures import ProcessPoolExecutor

    ex = _POOLS.get(workers)
    if ex is None or getattr(ex, "_broken", False) or getattr(ex, "_shutdown_thread", False):
        ex = _POOLS[workers] = ProcessPoolExecutor(
            max_workers=workers, mp_context=_mp_context(), initializer=_watch_parent, initargs=(os.getpid(),)
        )
        atexit.register(ex.shutdown, wait=True, cancel_futures=True)
    return ex


# --- the grid --------------------------------------------------------------------------------------
def _check_grid(grid, base: OrbitParams) -> dict:
    """The grid as {name: float array}, or ValueError naming the axis (before any work)."""
    if not isinstance(base, OrbitParams):
        raise ValueError(f"base must be an OrbitParams, got {type(base).__name__}")
    if not hasattr(grid, "items") or not len(grid):
        raise ValueError(f"grid must map OrbitParams field names to 1-D arrays, got {grid!r}")
    fields = [f.name for f in dataclasses.fields(OrbitParams)]
    out = {}
    for name, values in grid.items():
        if name not in fields:
            raise ValueError(f"grid axis {name!r} is not an OrbitParams field; the fields are {', '.join(fields)}")
        try:
            a = np.asarray(values, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"grid axis {name!r} must be a 1-D array of numbers, got {values!r}") from None
        if a.ndim != 1:
            raise ValueError(f"grid axis {name!r} must be 1-D, got shape {a.shape}")
        if a.size == 0:
            raise ValueError(f"grid axis {name!r} is empty: give at least one value")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"grid axis {name!r} must hold finite numbers, got {values!r}")
        if a.size > 1 and not np.all(np.diff(a) > 0):
            raise ValueError(
                f"grid axis {name!r} must be strictly increasing (boundaries are bisected between "
                f"neighbours), got {a.tolist()!r}"
            )
        for v in a:
            try:
                base.replace(**{name: float(v)})
            except ValueError as e:
                raise ValueError(f"grid axis {name!r}: value {v:g} is rejected by OrbitParams: {e}") from None
        out[name] = a
    if "xi" in out or "alpha" in out:  # the one cross-field rule of OrbitParams: under-damped free drill
        for xi in out.get("xi", [base.xi]):
            for al in out.get("alpha", [base.alpha]):
                try:
                    base.replace(xi=float(xi), alpha=float(al))
                except ValueError as e:
                    ax = "xi" if "xi" in out else "alpha"
                    raise ValueError(
                        f"grid axis {ax!r}: xi = {xi:g} with alpha = {al:g} is rejected by OrbitParams: {e}"
                    ) from None
    return out


def _cell_values(grid: dict, start: int, stop: int) -> list:
    shape = tuple(a.size for a in grid.values())
    idx = np.unravel_index(np.arange(start, stop), shape)
    axes = list(grid.values())
    return [tuple(float(axes[d][idx[d][k]]) for d in range(len(axes))) for k in range(stop - start)]


# --- the store -----------------------------------------------------------------------------------------
def _describe(grid, base, chunk_size, o) -> dict:
    return {
        "version": 1,
        "dims": list(grid),
        "grid": {k: [float(x) for x in v] for k, v in grid.items()},
        "base": dataclasses.asdict(base),
        "chunk_size": int(chunk_size),
        "options": o,
    }


def _open_store(store, desc, n):
    import zarr

    path = os.fspath(store)
    if os.path.exists(path):
        g = zarr.open_group(path, mode="r+")
        old = g.attrs.get("drillcore_regimes")
        if old is None:
            raise ValueError(f"store {path!r} exists but holds no drillcore regime sweep: give another path")
        if old != desc:
            diff = [k for k in desc if old.get(k) != desc[k]]
            raise ValueError(
                f"store {path!r} holds a different sweep (its {', '.join(diff)} differ): give another "
                "store path, or delete it to start again"
            )
        return g
    g = zarr.open_group(path, mode="w")
    cs = desc["chunk_size"]
    for f in FIELDS:
        dt = _DTYPES[f]
        fill = "" if dt is str else (False if dt is bool else (-1 if dt is np.int32 else math.nan))
        g.create_array(f, shape=(n,), chunks=(cs,), dtype=dt, fill_value=fill)
    g.create_array("done", shape=(math.ceil(n / cs),), chunks=(1,), dtype=bool, fill_value=False)
    g.attrs["drillcore_regimes"] = desc
    return g


def _dataset(grid, base, flat, boundaries, attrs):
    import xarray as xr

    dims = list(grid)
    shape = tuple(a.size for a in grid.values())
    coords = {k: (k, v, {"units": PARAM_UNITS[k]}) for k, v in grid.items()}
    for f in dataclasses.fields(OrbitParams):
        if f.name not in grid:
            coords[f.name] = ((), getattr(base, f.name), {"units": PARAM_UNITS[f.name]})
    data = {}
    for f in FIELDS:
        a = np.asarray(flat[f], dtype=object if _DTYPES[f] is str else _DTYPES[f]).reshape(shape)
        if _DTYPES[f] is str:
            a = np.asarray([str(x) for x in a.ravel()], dtype="U").reshape(shape) if a.size else a.astype("U")
        data[f] = (dims, a, {"units": _UNITS[f]} if f in _UNITS else {})
    if boundaries is not None:
        for k, v in boundaries.items():
            v = np.asarray(v)
            if v.dtype.kind in "OTU":  # zarr gives numpy StringDType back
                v = np.array([str(x) for x in v.tolist()], dtype="U") if v.size else np.empty(0, dtype="U1")
            data[f"boundary_{k}"] = ("boundary", v, {"units": PARAM_UNITS[k]} if k in PARAM_UNITS else {})
    return xr.Dataset(data, coords=coords, attrs=attrs)


def open_store(store):
    """The map (xarray.Dataset, as :func:`sweep` returns it) held by a complete ``store``; ValueError when the
    store is missing, incomplete or holds no boundaries yet (rerun its :func:`sweep` to finish it)."""
    import zarr

    path = os.fspath(store)
    if not os.path.exists(path):
        raise ValueError(f"no regime store at {path!r}: run its sweep first (make maps)")
    g = zarr.open_group(path, mode="r")
    desc = g.attrs.get("drillcore_regimes")
    if desc is None or not bool(np.all(g["done"][:])) or "boundaries" not in g:
        raise ValueError(f"regime store {path!r} is incomplete: rerun its sweep (make maps) to finish it")
    grid = {k: np.asarray(v) for k, v in desc["grid"].items()}
    flat = {f: g[f][:] for f in FIELDS}
    b = g["boundaries"]
    bd = {k: b[k][:] for k in b.array_keys()}
    attrs = dict(b.attrs.get("attrs", {}))
    return _dataset(grid, OrbitParams(**desc["base"]), flat, bd, attrs)


# --- the sweep -------------------------------------------------------------------------------------------
def sweep(
    grid,
    base: OrbitParams = TABLE_4_1,
    client=None,
    store=None,
    progress=True,
    *,
    workers=None,
    chunk_size=None,
    boundaries=("contact",),
    boundary_steps=4,
    **options,
):
    """Classify every orbit of ``grid`` (:func:`classify`) and locate the class boundaries; an xarray.Dataset.

    Parameters
    ----------
    grid : dict
        {OrbitParams field: strictly increasing 1-D array}, e.g. ``{"rpm": ..., "force": ...}`` (SI, as
        OrbitParams: force in N, delta in m); the dataset's dimensions, in that order. ``base`` gives every
        other field. A bad grid (unknown field, empty or non-monotonic axis, a value OrbitParams rejects)
        raises ValueError naming the axis before any work.
    base : OrbitParams
        The parameters of every field not swept (default: Table 4.1).
    client : dask.distributed.Client, optional
        The chunks run on its workers. Without it, ``workers`` processes (default: every core,
        ``os.cpu_count()``) of a ``concurrent.futures.ProcessPoolExecutor`` (forkserver or spawn context:
        safe with numba); ``workers=1`` runs in this process. The result is identical whatever the backend
        and the number of workers (each orbit is deterministic, placed by its index).
    store : str or path, optional
        A zarr store: every finished chunk is written there (with a done flag) as it arrives, so a rerun of
        the same sweep skips finished chunks and an interrupted sweep resumes; the boundaries are stored
        last. A store holding a different sweep is refused (ValueError).
    progress : bool
        A tqdm bar over the orbits (orbits/s).
    chunk_size : int, optional
        Orbits per task (default: ``DEFAULT_CHUNK``, fewer when that leaves a worker under 8 tasks; a store
        keeps the one it was made with). The results do not depend on it.
    boundaries : tuple of str
        Regime fields whose class boundaries are located ('contact', 'lobes', 'whirl', 'period'): between
        every two neighbouring cells (along each axis of more than one value) whose class differs (neither
        'failed'), the parameter of that axis is bisected ``boundary_steps`` times (the other fields fixed
        at the cells' values), locating the boundary to (cell spacing) / 2 ** ``boundary_steps``.
    options
        Passed to :func:`classify` (``radius``, ``tol``, ...), checked first.

    Returns
    -------
    xarray.Dataset
        One variable per Regime field over the grid dimensions, the grid axes as coordinates (and the
        other OrbitParams fields as scalar coordinates), units in the attributes, and the boundary points
        along dimension ``boundary``: ``boundary_<axis name>`` (the point), ``boundary_axis`` (the axis
        bisected), ``boundary_field``, ``boundary_low`` / ``boundary_high`` (the classes either side),
        ``boundary_width`` (the final bracket). ``attrs``: the criteria, ``n_orbits``, ``computed_orbits``
        (this call), ``wall_s``, ``backend``.
    """
    t_start = time.perf_counter()
    grid = _check_grid(grid, base)
    o = _options(**options)
    bfields = tuple(boundaries or ())
    for f in bfields:
        if f not in ("contact", "lobes", "whirl", "period"):
            raise ValueError(
                f"boundaries must name Regime fields among 'contact', 'lobes', 'whirl', 'period', got {f!r}"
            )
    steps = require_int("boundary_steps", boundary_steps, minimum=1)
    if client is None:
        workers = (os.cpu_count() or 1) if workers is None else require_int("workers", workers)
    n = int(np.prod([a.size for a in grid.values()]))
    g = None
    if store is not None and chunk_size is None and os.path.exists(os.fspath(store)):
        import zarr

        old = zarr.open_group(os.fspath(store), mode="r").attrs.get("drillcore_regimes") or {}
        chunk_size = old.get("chunk_size")
    if chunk_size is None:  # at most DEFAULT_CHUNK orbits, and >= 8 tasks per worker (load balance)
        n_workers = len(client.scheduler_info()["workers"]) if client is not None else workers
        chunk_size = max(1, min(DEFAULT_CHUNK, math.ceil(n / (8 * max(1, n_workers)))))
    cs = require_int("chunk_size", chunk_size)
    desc = _describe(grid, base, cs, o)
    if store is not None:
        g = _open_store(store, desc, n)
    n_chunks = math.ceil(n / cs)
    flat = {f: [None] * n for f in FIELDS}
    done = np.zeros(n_chunks, bool) if g is None else g["done"][:]
    if done.any():
        arrays = {f: g[f][:] for f in FIELDS}
        for f in FIELDS:
            for i in np.nonzero(done)[0]:
                sl = slice(i * cs, min(n, (i + 1) * cs))
                flat[f][sl] = arrays[f][sl].tolist()
    base_d = dataclasses.asdict(base)
    names = list(grid)
    tasks = {
        int(i): (base_d, names, _cell_values(grid, i * cs, min(n, (i + 1) * cs)), o)
        for i in range(n_chunks)
        if not done[i]
    }
    computed = sum(len(t[2]) for t in tasks.values())
    bar = _bar(progress, computed, "regime map")

    def chunk_done(i, result):
        sl = slice(i * cs, min(n, (i + 1) * cs))
        for f in FIELDS:
            flat[f][sl] = result[f]
            if g is not None:
                g[f][sl] = np.asarray(result[f], dtype=_DTYPES[f] if _DTYPES[f] is not str else object)
        if g is not None:
            g["done"][i] = True
        bar.update(sl.stop - sl.start)

    try:
        _execute(_run_chunk, tasks, client, workers, chunk_done)
    finally:
        bar.close()
    t_map = time.perf_counter() - t_start
    bd = None
    if g is not None and "boundaries" in g:
        b = g["boundaries"]
        bd = {k: b[k][:] for k in b.array_keys()}
    if bd is None:
        bd = _boundaries(grid, base_d, flat, bfields, steps, o, client, workers, progress)
        if g is not None:
            b = g.create_group("boundaries")
            for k, v in bd.items():
                v = np.asarray(v)
                b.create_array(
                    k,
                    shape=v.shape,
                    chunks=(max(1, v.size),),
                    dtype=str if v.dtype.kind == "U" else v.dtype,
                    fill_value="" if v.dtype.kind == "U" else None,
                )
                if v.size:
                    b[k][:] = v
    wall = time.perf_counter() - t_start
    attrs = {
        "settle_criterion": "settle span: first multiple of T/3 after ln(1/settle_tol)/xi, verified by the "
        "reduced Poincare section (drillcore.regimes.classify)",
        "settle_tol": o["settle_tol"],
        "period_tol": o["period_tol"],
        "tol": o["tol"],
        "lip_radius_m": o["radius"],
        "boundary_fields": ",".join(bfields),
        "boundary_steps": steps,
        "boundary_tolerance": f"cell spacing / 2**{steps}",
        "n_orbits": n,
        "computed_orbits": computed,
        "map_wall_s": t_map,
        "wall_s": wall,
        "backend": "dask" if client is not None else ("serial" if workers == 1 else f"process pool ({workers})"),
    }
    if g is not None:
        g["boundaries"].attrs["attrs"] = {
            k: v for k, v in attrs.items() if k not in ("computed_orbits", "wall_s", "map_wall_s", "backend")
        }
    return _dataset(grid, base, flat, bd, attrs)


def _bar(progress, total, desc):
    from tqdm.auto import tqdm

    return tqdm(total=total, unit="orbit", desc=desc, disable=not progress or total == 0, smoothing=0.1)


def _boundaries(grid, base_d, flat, fields, steps, o, client, workers, progress) -> dict:
    """Bisect between every two neighbouring cells of different class (see :func:`sweep`)."""
    names = list(grid)
    shape = tuple(a.size for a in grid.values())
    contact = np.asarray(flat["contact"], dtype=object).reshape(shape)
    pairs = []
    for field in fields:
        cls = np.asarray(flat[field], dtype=object).reshape(shape)
        for ax, axis in enumerate(grid.values()):
            if axis.size < 2:
                continue
            for idx in np.ndindex(*shape):
                if idx[ax] + 1 >= shape[ax]:
                    continue
                j = idx[:ax] + (idx[ax] + 1,) + idx[ax + 1 :]
                if cls[idx] == cls[j] or "failed" in (contact[idx], contact[j]):
                    continue
                vals = tuple(float(grid[nm][idx[d]]) for d, nm in enumerate(names))
                pairs.append((vals, ax, float(axis[idx[ax]]), float(axis[idx[ax] + 1]), field, cls[idx], cls[j], steps))
    per = max(1, DEFAULT_CHUNK // steps)
    tasks = {i: (base_d, names, o, pairs[i * per : (i + 1) * per]) for i in range(math.ceil(len(pairs) / per))}
    found = [None] * len(pairs)
    bar = _bar(progress, len(pairs) * steps, "boundaries")

    def done(i, result):
        found[i * per : i * per + len(result)] = result
        bar.update(len(result) * steps)

    try:
        _execute(_run_bisect, tasks, client, workers, done)
    finally:
        bar.close()
    out = {nm: [] for nm in names}
    out.update(axis=[], field=[], low=[], high=[], width=[])
    for (vals, ax, _, _, field, _, _, _), (pos, width, lo, hi) in zip(pairs, found):
        for d, nm in enumerate(names):
            out[nm].append(pos if d == ax else vals[d])
        out["axis"].append(names[ax])
        out["field"].append(field)
        out["low"].append(lo)
        out["high"].append(hi)
        out["width"].append(width)
    res = {k: np.asarray(v, dtype=float) for k, v in out.items() if k in names or k == "width"}
    res.update({k: np.asarray(out[k], dtype=str) for k in ("axis", "field", "low", "high")})
    return res


# --- the maps of the chapter-9 notebook and of `make maps` -------------------------------------------
#: the thesis's 25 figure cases of section 4.6 (rpm, force [N], lambda): the force sweep (figs 4.6-4.29), the
#: lambda sweep (4.30-4.49, its lambda = 1 case is the force sweep's first), the combined sweep (4.50-4.57)
#: and the speed sweep (4.62-4.98)
THESIS_CASES = tuple(
    dict.fromkeys(
        [(100.0, F, 1.0) for F in (0.2, 0.5, 1.0, 1.5, 2.0, 3.0)]
        + [(100.0, 0.2, L) for L in (1.0, 2.0, 3.0, 4.0, 5.0)]
        + [(100.0, F, 3.0) for F in (0.4, 0.7, 1.0)]
        + [
            (N, 1.0, 1.0)
            for N in (100.0, 300.0, 500.0, 1000.0, 1200.0, 3000.0, 6000.0, 10000.0, 14000.0, 18000.0, 20000.0, 25000.0)
        ]
    )
)


def stiffness_base(model: str, drill=None, phase: float = 0.0, **fields) -> OrbitParams:
    """Table 4.1's OrbitParams with alpha, k and omega_n from the drill's K_d and first natural frequency in the
    ``model`` 'single-plane' (chapters 2 and 3) or 'two-plane' (:mod:`drillcore.twisted`), K_t measured at the
    thesis diameter or the chapter-5 fit (section 4.5: eqs 4.6, 4.26, 4.27, 4.45; as the ch08 notebook).
    ``fields`` override other OrbitParams fields."""
    from . import modal, torsion
    from . import twisted as tw
    from .params import MM, Drill

    if model not in ("single-plane", "two-plane"):
        raise ValueError(f"model must be 'single-plane' or 'two-plane', got {model!r}")
    drill = drill or Drill()
    m = drill.mass_per_length()
    two = model == "two-plane"
    f1 = (
        tw.natural_frequencies(drill, m, 1, method="ritz")[0]
        if two
        else modal.natural_frequencies(drill, m, 1, phase)[0]
    )
    kt = torsion.drill_torsional_stiffness(drill.diameter / MM).kt
    lp = tw.lumped_parameters(kt, tw.lateral_stiffness(drill, phase, two), f1, drill.diameter / 2.0, model)
    return OrbitParams(**{**dict(alpha=lp["alpha"], k=lp["k_N_per_m"], omega_n=lp["omega_n_rad_s"]), **fields})


def standard_maps(n_rpm: int = 100, n_other: int = 100, n_model: int | None = None, n_force: int | None = None) -> dict:
    """{name: (grid, base, caption)} of the chapter-9 maps: rpm 100-25000 (geometric) against the force
    0.1-3 N (geometric, lambda = 1), lambda 0-5 (F = 1 N), the clearance 10-100 um (geometric) and the
    friction 0-0.5 (F = 1 N, lambda = 1: the speed sweep's case), and rpm x force with the single-plane and the
    two-plane stiffness (:func:`stiffness_base`; ``n_model`` force values, default ``n_other``; ``n_force`` that
    of the rpm x force map, default ``n_other``). Each second
    axis also holds the thesis's value (F = 1 N, lambda = 1, delta = 40 um, mu = 0.25), so the chapter-4 speed
    sweep is a row of every map (n_other + 1 values)."""
    n_rpm, n_other = require_int("n_rpm", n_rpm, minimum=2), require_int("n_other", n_other, minimum=2)
    n_model = n_other if n_model is None else require_int("n_model", n_model, minimum=2)
    n_force = n_other if n_force is None else require_int("n_force", n_force, minimum=2)
    rpm = np.geomspace(100.0, 25000.0, n_rpm)

    def axis(values, thesis):
        return np.union1d(values, [thesis])

    force = axis(np.geomspace(0.1, 3.0, n_force), 1.0)
    force_m = axis(np.geomspace(0.1, 3.0, n_model), 1.0)
    case = OrbitParams(force=1.0, lam=1.0)
    return {
        "rpm_force": ({"rpm": rpm, "force": force}, OrbitParams(lam=1.0), "rpm x force, lambda = 1"),
        "rpm_lam": ({"rpm": rpm, "lam": axis(np.linspace(0.0, 5.0, n_other), 1.0)}, case, "rpm x lambda, F = 1 N"),
        "rpm_delta": (
            {"rpm": rpm, "delta": axis(np.geomspace(10e-6, 100e-6, n_other), 40e-6)},
            case,
            "rpm x clearance, F = 1 N, lambda = 1",
        ),
        "rpm_mu": (
            {"rpm": rpm, "mu": axis(np.linspace(0.0, 0.5, n_other), 0.25)},
            case,
            "rpm x friction, F = 1 N, lambda = 1",
        ),
        "rpm_force_single": (
            {"rpm": rpm, "force": force_m},
            stiffness_base("single-plane", lam=1.0),
            "rpm x force, single-plane K_d, omega_n",
        ),
        "rpm_force_two": (
            {"rpm": rpm, "force": force_m},
            stiffness_base("two-plane", lam=1.0),
            "rpm x force, two-plane K_d, omega_n",
        ),
    }
