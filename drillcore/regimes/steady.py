"""One orbit of the chapter-4 model classified (beyond the thesis): :class:`Regime` and :func:`classify`.

The settle criterion, the reduced Poincare section (the symmetry of eqs 4.18/4.19: see the package
docstring, :mod:`drillcore.regimes`) and the read-off of contact, hole, whirl and period.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
import scipy.fft

from .. import orbit
from ..numerics.records import fields_record
from ..orbit import OrbitParams, OrbitState, RegionModel, engine, sampling
from ..params import require_int, require_positive
from . import core

__all__ = [
    "Regime",
    "Measured",
    "measure",
    "measure_compiled",
    "sample_step",
    "settle_span",
    "ClassifyOptions",
    "failed_regime",
    "FIELDS",
    "CONTACT_CLASSES",
    "WHIRL_CLASSES",
    "PARAM_UNITS",
    "SETTLE_TOL",
    "PERIOD_TOL",
    "SENSITIVE_TOL",
    "PERTURBATION",
    "NEAR_WALL",
    "AMPLIFICATION_LIMIT",
    "LOBES_NONE",
    "LOBES_SENSITIVE",
    "ROUND_FACTOR",
    "MAP_TOL",
    "MAX_PERIOD",
    "MAX_TAU",
    "THESIS_LIP_RADIUS",
    "TABLE_4_1",
]

#: the thesis's Table 4.1 parameters (OrbitParams' defaults: F = 1 N, lambda = 1, 100 rpm, as chapter 4's notebook): sweep's default base
TABLE_4_1 = OrbitParams()
CONTACT_CLASSES = ("free", "intermittent", "continuous", "unbounded", "sensitive", "failed")
LOBES_NONE = -1  #: Regime.lobes of an orbit that cut no hole (unbounded or failed)
LOBES_SENSITIVE = -2  #: Regime.lobes when the perturbed runs cut holes with different lobe counts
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
SENSITIVE_TOL = 1e-6  #: the tol/10 orbit departs by more than this [clearances]: a chaotic orbit (ch04)
#: the start of the perturbed run: z0 moved by this [clearances] (rounding level, with a margin of 1e4 over the
#: 1e-16 relative error of one operation) at 45 degrees
PERTURBATION = 1e-12
#: an orbit that never came closer to the wall than this [clearances] is the exact linear solution throughout:
#: a rounding-level perturbation cannot make it touch, so its verdict needs no perturbed run
NEAR_WALL = 1e-2
#: the perturbed run comes apart from the nominal by more than this times the perturbation: the orbit amplifies
#: differences so much that rounding (1e-16, amplified as much) reaches the contact switch's decisions; its
#: verdict is 'sensitive'. A settling orbit keeps them within a few hundred, a chaotic transient or a graze
#: grows them to the orbit's size (1e12): the limit sits in the wide gap between
AMPLIFICATION_LIMIT = 1e6
ROUND_FACTOR = 2.0  #: a hole whose lobe amplitude is below ROUND_FACTOR * settle_tol * delta is round (lobes 0)
MAP_TOL = 1e-9  #: local error tolerance of the contact steps in maps (ch04 figures: 1e-11)
MAX_PERIOD = 4  #: longest period (revolutions) looked for
MAX_TAU = 4000.0  #: longest span simulated for one orbit [tau]
THESIS_LIP_RADIUS = (
    orbit.THESIS_LIP_RADIUS
)  #: D/2 of the thesis's 13 mm drill, whose Table 4.1 parameters OrbitParams defaults to


# --- one orbit ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Regime:
    """The classified steady state of one orbit (lengths in m, spans in tau = omega_n t).

    Attributes
    ----------
    contact : str
        'free' (no wall contact over the measured span), 'intermittent', 'continuous' (in contact over the
        whole measured span), 'unbounded' (r exceeded ``r_limit``: :func:`drillcore.orbit.unbounded_cause` in
        ``message``), 'sensitive' (the orbit touched the wall and a run from a start perturbed at rounding level
        came apart from it by more than ``AMPLIFICATION_LIMIT`` times the perturbation, or ended in another of
        these classes: the verdict depends on the last bits of the arithmetic, so no class is stated; what the
        run gave is in ``variants``) or 'failed' (the orbit raised; the error in ``message``). The other fields
        are those of the run from rest at the centre.
    lobes : int
        Dominant harmonic n >= 2 of the hole cut over the measured span; 0: a round hole (that harmonic's
        amplitude below ``ROUND_FACTOR`` settle_tol delta, 0.8 nm at Table 4.1: what the settle criterion
        resolves); -1 (``LOBES_NONE``): no hole (unbounded or failed); -2 (``LOBES_SENSITIVE``): the perturbed
        runs agree on the contact class but cut holes of different lobe counts.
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
    chaotic : bool
        The orbit at tol/10 departs by more than ``SENSITIVE_TOL`` over the measured span (the ch04
        tolerance-sensitivity test; only run for non-periodic orbits): the trajectory is not reproducible,
        its class may still be.
    settle_tau, measured_tau : float
        Spans skipped and measured.
    contact_fraction : float
        Share of the measured span in contact.
    max_r : float
        Largest r over it [clearances].
    message : str
        Why an orbit is unbounded or failed ('' otherwise).
    variants : str
        What the run from the perturbed start gave, ``"z0 + 1e-12: intermittent 3, apart x3e+02"`` ('' when none
        was run: the orbit stayed ``NEAR_WALL`` from the wall, or ``perturbations`` is off).
    amplification : float
        How far the two runs came apart (largest |dz| while within two clearances) over the perturbation,
        nan when none was run: above ``AMPLIFICATION_LIMIT`` the cell is 'sensitive'.
    """

    contact: str
    lobes: int
    out_of_roundness_m: float
    centre_offset_m: float
    whirl: str
    frequency_ratio: float
    period: int
    chaotic: bool
    settle_tau: float
    measured_tau: float
    contact_fraction: float
    max_r: float
    message: str = ""
    variants: str = ""
    amplification: float = math.nan

    def to_record(self) -> dict:
        """The fields as plain data (for a results record)."""
        return dataclasses.asdict(self)


FIELDS = tuple(f.name for f in dataclasses.fields(Regime))


def failed_regime(message: str) -> Regime:
    return Regime(
        "failed",
        LOBES_NONE,
        math.nan,
        math.nan,
        "",
        math.nan,
        -1,
        False,
        math.nan,
        math.nan,
        math.nan,
        math.nan,
        message,
    )


@dataclass(frozen=True)
class ClassifyOptions:
    """How :func:`classify` measures an orbit, checked on construction (ValueError naming the option):
    ``radius`` lip radius D/2 [m], ``lip_angle`` [rad], ``tol`` (local error of the contact steps),
    ``settle_tol``, ``period_tol``, ``max_period`` [revolutions], ``max_tau``, ``n_theta`` (hole profile
    points), ``sensitivity`` (run the tol/10 test of a non-periodic orbit: ``Regime.chaotic``), ``r_limit``
    [clearances], ``initial`` (the :class:`~drillcore.orbit.OrbitState` the orbit starts from; None: at rest at
    the hole centre at tau = 0), ``perturbations`` (classify an orbit that came near the wall again from a
    start perturbed by ``PERTURBATION``, and report a verdict it changes as 'sensitive').

    A start state at tau0 shifts the classification by tau0: the settle span, the attempts and ``max_tau``
    count from it (``Regime.settle_tau`` is the span skipped after tau0). Classifying one parameter set from
    perturbed starts or at another ``tol`` is ``dataclasses.replace(options, initial=..., tol=...)`` and one
    :func:`classify` each (one compiled call per orbit)."""

    radius: float = THESIS_LIP_RADIUS
    lip_angle: float = orbit.LIP_ANGLE
    tol: float = MAP_TOL
    settle_tol: float = SETTLE_TOL
    period_tol: float = PERIOD_TOL
    max_period: int = MAX_PERIOD
    max_tau: float = MAX_TAU
    n_theta: int = 360
    sensitivity: bool = True
    r_limit: float = 50.0
    initial: OrbitState | None = None
    perturbations: bool = True

    def to_record(self) -> dict:
        return fields_record(self)

    def __post_init__(self):
        checked = {
            "radius": require_positive("radius", self.radius),
            "lip_angle": float(self.lip_angle),
            "tol": require_positive("tol", self.tol),
            "settle_tol": require_positive("settle_tol", self.settle_tol),
            "period_tol": require_positive("period_tol", self.period_tol),
            "max_period": require_int("max_period", self.max_period),
            "max_tau": require_positive("max_tau", self.max_tau),
            "n_theta": require_int("n_theta", self.n_theta, minimum=8),
            "sensitivity": bool(self.sensitivity),
            "r_limit": require_positive("r_limit", self.r_limit),
            "perturbations": bool(self.perturbations),
        }
        if not checked["settle_tol"] < 1:
            raise ValueError(f"settle_tol must be < 1, got {self.settle_tol!r}")
        if not 1e-14 <= checked["tol"] <= 1e-3:
            raise ValueError(f"tol must satisfy 1e-14 <= tol <= 1e-3, got {self.tol!r}")
        if self.initial is not None and not isinstance(self.initial, OrbitState):
            raise ValueError(f"initial must be an OrbitState or None, got {type(self.initial).__name__}")
        for name, value in checked.items():
            object.__setattr__(self, name, value)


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


def _window_contact(res, t0: float, t1: float, in_contact: bool) -> float:
    """Share of [t0, t1] spent in contact, from the switches between free flight and contact in the window
    (``res.events``) and whether the orbit is ``in_contact`` at t0: the free pieces, summed in order."""
    free, start = 0.0, None if in_contact else t0
    for te in res.events[(res.events > t0) & (res.events <= t1)].tolist():
        if start is None:  # leaves the wall at te
            start = te
        else:  # reaches the wall at te
            free += te - start
            start = None
    if start is not None:
        free += t1 - start
    return max(0.0, 1.0 - free / (t1 - t0))


def sample_step(params: OrbitParams) -> float:
    """The sample spacing [tau]: 8 per contact-oscillation period, 96 per revolution, whichever is finer."""
    return min(2.0 * math.pi / math.sqrt(params.a + params.b) / 8.0, params.tau_per_rev / 96.0)


def _samples(params: OrbitParams, t0: float, t1: float) -> np.ndarray:
    """Uniform samples over [t0, t1): >= 8 per contact-oscillation period, >= 96 per revolution."""
    n = max(64, int(math.ceil((t1 - t0) / sample_step(params))))
    return t0 + (t1 - t0) * np.arange(n) / n


def _whirl(params: OrbitParams, z: np.ndarray, dt: float):
    """(whirl, frequency ratio) of the dominant non-constant Fourier component of z (uniform samples)."""
    Z = scipy.fft.fft(z) / z.size  # numpy's pocketfft, with scipy's plan cache
    Z[0] = 0.0
    k = int(np.argmax(np.abs(Z)))
    if abs(Z[k]) < 1e-9:
        return "none", 0.0
    w = float(np.fft.fftfreq(z.size, dt)[k]) * 2.0 * math.pi
    return ("forward" if w > 0 else "backward"), abs(w) / params.rho


@dataclass(frozen=True, eq=False)
class Measured:
    """One orbit measured (:func:`measure`): its Regime, whether it touched (or came within ``NEAR_WALL`` of) the
    wall, the span [t0, t1] it was integrated over and its position ``z(tau)`` there (a callable), what the
    perturbation test of :func:`drillcore.regimes.classify` compares."""

    regime: Regime
    touched: bool
    t0: float
    t1: float
    z: object  #: callable: tau array -> z array

    def to_record(self) -> dict:
        return fields_record(self, ("z",))


def _attempts(p: OrbitParams, o: ClassifyOptions, tau0: float):
    """[(settle end t0, window in thirds of a revolution m)] from a start at tau0 (the settle criterion)."""
    T = p.tau_per_rev
    third = T / 3.0
    ts1 = settle_span(p, o.settle_tol)
    attempts = [(ts1, 3)]  # one revolution after the settle span: lag 1 (symmetric period 1)
    ts2 = max(2 * ts1, ts1 + T)
    if ts2 + 2 * T <= o.max_tau:
        attempts.append((ts2, 6))  # settle doubled, two revolutions: lags up to 3 (asymmetric period 1)
    ts3 = max(2 * ts2, ts2 + 2 * T)
    m3 = min(6 * o.max_period, int(math.floor((o.max_tau - ts3) / third)))
    if m3 >= 12:
        attempts.append((ts3, m3))  # settle doubled again, up to 2 max_period revolutions
    return [(tau0 + t, m) for t, m in attempts] if tau0 else attempts


def _lobes(p: OrbitParams, o: ClassifyOptions, hm) -> int:
    return int(hm.lobes if hm.lobe_amplitude > ROUND_FACTOR * o.settle_tol * p.delta else 0)


def measure(p: OrbitParams, o: ClassifyOptions, compiled: bool = True) -> Measured:
    """The orbit of ``p`` from ``o.initial`` measured by the Python route (:class:`drillcore.orbit.OrbitIntegrator`
    attempt by attempt, ``compiled`` its engine or the Python loop, and the public OrbitResult measurements):
    the reference of :func:`measure_compiled`."""
    T = p.tau_per_rev
    third = T / 3.0
    wc = math.sqrt(p.a + p.b)
    tau0 = 0.0 if o.initial is None else o.initial.tau
    orb = orbit.OrbitIntegrator(p, o.tol, o.r_limit, compiled, initial=o.initial)
    for t0, m in _attempts(p, o, tau0):
        orb.advance(t0)
        start = orb.state  # the state the window starts from
        res = orb.advance(t0 + m * third)
        if not res.bounded:
            reg = _unbounded(p, res, t0 - tau0, *res.evaluate(_unbounded_samples(res.tau_stop, tau0)))
            return Measured(reg, True, tau0, res.tau_stop, lambda t, res=res: res.evaluate(t)[0])
        q = _repeat_lag(_poincare(res, t0, m, third, wc), m // 2, o.period_tol)
        if q:
            break
    period = q // math.gcd(q, 3) if q else 0
    t1 = t0 + m * third
    chaotic = False
    if not q and o.sensitivity:
        fine = orbit.OrbitIntegrator(p, o.tol / 10.0, o.r_limit, compiled, initial=start)  # tol/10, same start
        fine.advance(t1)
        if not fine.bounded:
            chaotic = True
        else:
            t = np.linspace(t0, t1, int((t1 - t0) / 0.05) + 2)
            chaotic = bool(np.max(np.abs(res.evaluate(t)[0] - fine.result().evaluate(t)[0])) > SENSITIVE_TOL)
    touched = bool(res.events.size) or _near_wall(res.evaluate(_samples(p, tau0, t1))[0])
    cf = _window_contact(res, t0, t1, start.in_contact)
    ts = _samples(p, t0, t1)
    max_r = float(np.max(np.abs(res.evaluate(ts)[0])))
    # the Fourier window: the last whole period (3-fold symmetric orbits: one revolution)
    span = period * T if period else (t1 - t0)
    tw = _samples(p, t1 - span, t1)
    whirl, ratio = _whirl(p, res.evaluate(tw)[0], tw[1] - tw[0])
    hm = orbit.hole_metrics(orbit.hole_profile(res, t0, t1, n_theta=o.n_theta, radius=o.radius, lip_angle=o.lip_angle))
    reg = _measured(p, o, t0 - tau0, t1 - t0, cf, max_r, whirl, ratio, hm, period, chaotic)
    return Measured(reg, touched, tau0, t1, lambda t: res.evaluate(t)[0])


def _near_wall(z: np.ndarray) -> bool:
    """Whether samples of a free orbit come within ``NEAR_WALL`` of the wall (r = 1)."""
    return bool(z.size) and float(np.max(np.abs(z))) > 1.0 - NEAR_WALL


def _measured(p, o, settle, span, cf, max_r, whirl, ratio, hm, period, chaotic) -> Regime:
    contact = "free" if cf == 0.0 else ("continuous" if cf >= 1.0 else "intermittent")
    return Regime(
        contact,
        _lobes(p, o, hm),
        float(hm.ron_mz),
        float(hm.offset),
        whirl,
        float(ratio),
        int(period),
        chaotic,
        float(settle),
        float(span),
        float(cf),
        float(max_r),
        "",
    )


def measure_compiled(p: OrbitParams, o: ClassifyOptions) -> Measured:
    """The orbit of ``p`` measured by :func:`drillcore.regimes.core.classify_orbit` (one compiled call), then numpy;
    with whether it touched the wall or came within ``NEAR_WALL`` of it (its verdict is then tested)."""
    start = OrbitState() if o.initial is None else o.initial
    tau0 = start.tau
    attempts = _attempts(p, o, tau0)
    T = p.tau_per_rev
    wc = math.sqrt(p.a + p.b)
    dt = min(2.0 * math.pi / wc / 8.0, T / 96.0)  # _samples' spacing
    opts = np.array(
        [o.tol, o.r_limit, o.period_tol, float(o.sensitivity), SENSITIVE_TOL, dt, T, wc]
        + [o.n_theta, o.radius, o.lip_angle, p.delta, p.rho, p.phi, 6.0]
    )
    m = engine.model_array(RegionModel(p))
    S = engine.state_array(start.tau, start.z, start.v, start.in_contact)
    dev = np.empty(o.n_theta)
    out, zw, rec, ev = core.classify_orbit(
        m,
        S,
        np.array([a for a, _ in attempts]),
        np.array([b for _, b in attempts], dtype=np.int64),
        opts,
        engine.root_functions(),
        dev,
    )
    status = int(out[core.OUT["status"]])
    if status >= 10:
        kind, text = engine.ERRORS[status - 10]
        raise kind(text.format(t=out[core.OUT["error_tau"]], label=p.label()))
    t0 = float(out[core.OUT["t0"]])
    if status == 1:
        t_stop, ne = float(S[0]), int(S[8])
        t = _unbounded_samples(t_stop, tau0)
        z, v = np.empty(t.size, complex), np.empty(t.size, complex)
        sampling.evaluate_sorted(m, rec, int(S[7]), t, z, v)
        entered = float(ev[ne - 1]) if ne else tau0
        reg = _unbounded_regime(p, min(t0, t_stop) - tau0, z, v, _cause(p, t_stop, entered))
        return Measured(reg, True, tau0, t_stop, _sampler(m, rec, int(S[7])))
    t1 = float(out[core.OUT["t1"]])
    q = int(out[core.OUT["lag"]])
    theta = (np.arange(o.n_theta) + 0.5) * 2 * math.pi / o.n_theta
    prof = orbit.HoleProfile(theta, orbit.fill_empty_bins(theta, dev, t0, t1), t0, t1, o.radius)
    whirl, ratio = _whirl(p, zw, float(out[core.OUT["whirl_dt"]]))
    chaotic = bool(out[core.OUT["sensitive"]])
    period = q // math.gcd(q, 3) if q else 0
    cf, max_r = float(out[core.OUT["contact_fraction"]]), float(out[core.OUT["max_r"]])
    z_of = _sampler(m, rec, int(S[7]))
    touched = int(S[8]) > 0
    if not touched:  # a free orbit: how close to the wall did it come, start-up included?
        # samples past the closed form's horizon of 1 - NEAR_WALL (its first piece's c1, c2) cannot decide it
        clear = engine.free_horizon(m, tau0, rec[4][0], rec[5][0], 1.0 - NEAR_WALL)
        t = tau0 + np.arange(int(math.ceil((t1 - tau0) / dt)) + 1) * dt
        touched = _near_wall(z_of(t[t <= clear]))
    reg = _measured(p, o, t0 - tau0, t1 - t0, cf, max_r, whirl, ratio, orbit.hole_metrics(prof), period, chaotic)
    return Measured(reg, touched, tau0, t1, z_of)


def _sampler(m, rec, n):
    """z(tau) of a compiled orbit record at increasing times (:func:`drillcore.orbit.sampling.evaluate_sorted`)."""

    def z_at(t):
        t = np.asarray(t, dtype=float)
        z, v = np.empty(t.size, complex), np.empty(t.size, complex)
        sampling.evaluate_sorted(m, rec, n, t, z, v)
        return z

    return z_at


def _unbounded_samples(t_stop: float, tau0: float) -> np.ndarray:
    """The last 10 tau before an unbounded orbit stopped (401 samples), where its whirl is read."""
    return np.linspace(max(tau0, t_stop - 10.0), t_stop, 401)


def _cause(p: OrbitParams, t_stop: float, entered: float) -> str:
    """:func:`drillcore.orbit.unbounded_cause` from the stop and the last switch (or the start)."""
    t_contact = 2.0 * math.pi / math.sqrt(p.a + p.b)
    return "friction-driven whirl" if t_stop - entered >= orbit.WHIRL_CONTACT_PERIODS * t_contact else "unbounded"


def _unbounded(p: OrbitParams, res, settle: float, z, v) -> Regime:
    return _unbounded_regime(p, min(settle, res.tau_stop - res.tau_start), z, v, orbit.unbounded_cause(res))


def _unbounded_regime(p: OrbitParams, settle: float, z, v, cause: str) -> Regime:
    """An orbit that left the hole: its whirl from the mean angular speed over the last 10 tau before stop."""
    w = float(np.mean((np.conj(z) * v).imag / np.maximum(np.abs(z) ** 2, 1e-300)))
    whirl = "none" if abs(w) < 1e-12 else ("forward" if w > 0 else "backward")
    return Regime(
        "unbounded",
        LOBES_NONE,
        math.nan,
        math.nan,
        whirl,
        abs(w) / p.rho,
        0,
        False,
        float(settle),
        0.0,
        math.nan,
        math.nan,
        cause or "unbounded",
    )
