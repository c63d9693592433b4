"""Linear stability of the centred drill: the delay equation of the regenerative drill without the wall and the
imbalance (r < 1: the linear, homogeneous part of the model), its monodromy by :mod:`drillcore.delay`, and the
critical mode's whirl and the lobes it cuts.

The monodromy is the semi-discretization of Insperger and Stepan (Int. J. Numer. Meth. Engng 55 (2002) 503-518;
first order: 61 (2004) 117-141), and the critical root is then refined exactly by Newton's method on the
drill's-frame quasi-polynomial (:func:`drillcore.delay.characteristic_root`).

**Two frames, one equation.** In the fixed frame (z = x + i y, the state (x, y, x', y')) the lips' force is an
isotropic term plus one that turns at 2 rho, so the coefficients are periodic with tau_d = pi / rho, the delay
(:func:`linear_system` ``frame="fixed"``). In the drill's frame, w = z e^{-i theta} = u + i v (u along lip 1,
theta = rho tau + phi + lip angle), the same equation has constant coefficients,

    w'' + 2 (xi + i rho) w' + (a - rho^2 + 2 i xi rho) w = -2 K [u(tau) + u(tau - tau_d)] - 2 G (u' - rho v),

(``frame="rotating"``, the default: one matrix exponential instead of one per step, and only u delayed, so the
discretised state is half as large). z(tau + tau_d) = -w(tau + tau_d) e^{i theta(tau)}, so the two monodromies
have the same multipliers up to sign: the same spectral radius (tests/test_regen.py compares them).

**The critical mode's whirl.** A mode of the drill's frame, (u, v) = Re((U, V) e^{(sigma + i omega_r) tau}), is
in the fixed frame z = w e^{i theta} = (U + i V)/2 e^{i (rho + omega_r) tau} + conj(U - i V)/2 e^{i (rho -
omega_r) tau} (times e^{sigma tau}): exactly two components, forward at rho + omega_r and at rho - omega_r (backward
when omega_r > rho). The dominant one is the whirl (its signed frequency :attr:`LinearStability.whirl_frequency`).
In the fixed frame the same two components are read off the mode's history (:func:`fixed_frame_components`).

**The lobes it cuts** (the kinematics, independent of the mechanism). Lip 1's radial deviation is
Re(z e^{-i theta}) = u: a whirl e^{i omega t} gives cos((omega/Omega - 1) psi) at the wall angle psi = Omega t, so
n = |omega/Omega - 1| = omega_r / rho lobes per lip: an n-lobed pattern is cut by a whirl at (n + 1) Omega forward or
(n - 1) Omega backward. Lip 2 (theta + pi) sees -u half a revolution later at the same wall angle, a pattern
shifted by pi (1 - n): for odd n the two lips cut the same n lobes (and the chip thickness u + u_d vanishes: the
regeneration is weakest there), for even n they cut opposite patterns and the hole, their envelope, shows 2n.
For a non-integer n the envelope max(cos x, cos(x + pi (1 - n))) = cos(pi d/2) cos(x') + |sin(pi d/2) sin(x')|,
d = n - m with m the nearest odd number, has the harmonic n with amplitude |cos(pi d/2)| and 2n with
(4/(3 pi)) |sin(pi d/2)|: the n harmonic dominates for |d| < 0.744, and over one revolution the two lips' patterns
of n waves, each starting where the other's ends, close into m lobes (so a hole of one revolution has an odd
number of lobes, m, whenever n lies within 0.744 of m; else 2 m' with m' the nearest even number:
:func:`hole_lobes`, checked against the envelope cut by :func:`drillcore.orbit.hole_profile` in the tests).
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass

import numpy as np

from .. import delay
from ..params import require_choice, require_int
from .params import RegenParams

__all__ = [
    "FRAMES",
    "STEPS_PER_CYCLE",
    "MIN_STEPS",
    "MAX_STEPS",
    "frequency_bound",
    "default_steps",
    "linear_system",
    "hole_lobes",
    "fixed_frame_components",
    "LinearStability",
    "stability",
    "exact_exponent",
    "convergence",
]

FRAMES = ("rotating", "fixed")
#: semi-discretization steps per period of the fastest mode the step count is chosen for (:func:`default_steps`)
STEPS_PER_CYCLE = 8
MIN_STEPS = 24
MAX_STEPS = 1500
#: the hole's dominant harmonic is n when n is within this of an odd number, else 2n (module docstring)
ODD_BAND = 2.0 / math.pi * math.atan(3.0 * math.pi / 4.0)


def frequency_bound(p: RegenParams) -> float:
    """An upper bound of the critical modes' frequency in the drill's frame [tau units]: the drill's frequency with
    the largest cutting stiffness the lips can add, sqrt(a + 4 kappa_r), plus rho (the frame's turn)."""
    return math.sqrt(p.orbit.a + 4.0 * p.kappa_r) + p.rho


def default_steps(p: RegenParams, steps_per_cycle: int = STEPS_PER_CYCLE) -> int:
    """Steps per delay that resolve :func:`frequency_bound` with ``steps_per_cycle`` steps a period (within
    [MIN_STEPS, MAX_STEPS]): the history spans tau_d, so slow spindles need many."""
    spc = require_int("steps_per_cycle", steps_per_cycle, minimum=2)
    k = math.ceil(spc * frequency_bound(p) * p.tau_d / (2.0 * math.pi))
    return int(min(max(k, MIN_STEPS), MAX_STEPS))


def _iso(c: complex) -> np.ndarray:
    """The real 2 x 2 matrix of q -> c q on (Re q, Im q)."""
    return np.array([[c.real, -c.imag], [c.imag, c.real]])


def _conj(d: complex) -> np.ndarray:
    """The real 2 x 2 matrix of q -> d conj(q) on (Re q, Im q)."""
    return np.array([[d.real, d.imag], [d.imag, -d.real]])


def linear_system(p: RegenParams, frame: str = "rotating") -> delay.DelaySystem:
    """The homogeneous linear delay equation of the centred drill (module docstring), state (x, y, x', y') in the
    fixed frame (coefficients periodic with tau_d) or (u, v, u', v') in the drill's (constant); tau units."""
    frame = require_choice("frame", frame, FRAMES)
    o, K, G, rho = p.orbit, p.cutting, p.rubbing, p.rho
    A, B = np.zeros((4, 4)), np.zeros((4, 4))
    A[0, 2] = A[1, 3] = 1.0
    if frame == "rotating":
        # u'' = -2 xi u' + 2 rho v' - (a - rho^2) u + 2 xi rho v - 2 K_r (u + u_d) - 2 G_r (u' - rho v)
        # v'' = -2 xi v' - 2 rho u' - (a - rho^2) v - 2 xi rho u - 2 K_t (u + u_d) - 2 G_t (u' - rho v)
        A[2] = [-(o.a - rho**2) - 2.0 * K.real, 2.0 * rho * (o.xi + G.real), -2.0 * (o.xi + G.real), 2.0 * rho]
        A[3] = [
            -2.0 * o.xi * rho - 2.0 * K.imag,
            -(o.a - rho**2) + 2.0 * rho * G.imag,
            -2.0 * (rho + G.imag),
            -2.0 * o.xi,
        ]
        B[2, 0], B[3, 0] = -2.0 * K.real, -2.0 * K.imag
        return delay.DelaySystem(A, B, p.tau_d)
    theta0 = p.phi + p.lip_angle

    def matrices(t):
        e2 = cmath.exp(2j * (rho * t + theta0))
        return _iso(K) + _conj(K * e2), _iso(G) + _conj(G * e2)

    def A_of(t):
        Km, Gm = matrices(t)
        out = A.copy()
        out[2:, :2] = -o.a * np.eye(2) - Km
        out[2:, 2:] = -2.0 * o.xi * np.eye(2) - Gm
        return out

    def B_of(t):
        out = np.zeros((4, 4))
        out[2:, :2] = matrices(t)[0]
        return out

    return delay.DelaySystem(A_of, B_of, p.tau_d, p.tau_d)


def hole_lobes(lip_lobes: float) -> int:
    """The hole's dominant harmonic over one revolution for n = ``lip_lobes`` waves cut by each lip (module
    docstring): the nearest odd number m when |n - m| < 0.744 (the two lips' patterns close into m lobes; m = 1 is
    an eccentric round hole), else twice the nearest even number (nearly opposite patterns: the envelope doubles
    the count)."""
    n = float(lip_lobes)
    odd = 2.0 * math.floor(n / 2.0) + 1.0
    if abs(n - odd) < ODD_BAND:
        return int(odd)
    return int(2.0 * (2.0 * round(n / 2.0)))


def fixed_frame_components(m: delay.Monodromy, rho: float) -> tuple[float, float, float]:
    """(omega_r, forward amplitude, backward amplitude) of a fixed-frame monodromy's critical mode: its delayed
    coordinates x, y over [-tau_d, 0] (:meth:`~drillcore.delay.Monodromy.mode_history`) give the physical
    z = (X + i Y)/2 + conj(X - i Y)/2 (growth removed), projected on e^{i w tau} for the frequencies the
    multiplier allows, w = +-(arg mu + 2 pi q)/tau_d; the largest is rho +- omega_r, and both components are
    returned (amplitude at rho + omega_r, at rho - omega_r)."""
    if not m.delayed:  # no lip force: an ordinary equation, the mode's state at t = 0 has both components
        X, Y = m.head[0], m.head[1]
        w, fwd, bwd = m.frequency, 0.5 * abs(X + 1j * Y), 0.5 * abs(X - 1j * Y)
        best = w if fwd >= bwd else -w
        omega_r = abs(best - rho)
        return (omega_r, fwd, bwd) if best == rho + omega_r else (omega_r, bwd, fwd)
    t, y = m.mode_history()
    T = m.period
    sigma = math.log(m.spectral_radius) / T
    Z = 0.5 * (y[:, 0] + 1j * y[:, 1]) + 0.5 * np.conj(y[:, 0] - 1j * y[:, 1])
    Z = Z * np.exp(-sigma * t)
    w = np.full(t.size, t[1] - t[0])
    w[0] = w[-1] = 0.5 * w[0]  # trapezoid over [-T, 0]
    arg = math.atan2(m.dominant.imag, m.dominant.real)
    q_max = int(math.pi / (t[1] - t[0]) * T / (2.0 * math.pi)) + 1
    cand = (arg + 2.0 * math.pi * np.arange(-q_max, q_max + 1)) / T
    cand = np.concatenate([cand, -cand])

    def amplitude(om):
        return float(abs(np.sum(w * Z * np.exp(-1j * om * t))) / T)

    best = cand[np.argmax([amplitude(om) for om in cand])]
    omega_r = abs(best - rho)
    return omega_r, amplitude(rho + omega_r), amplitude(rho - omega_r)


@dataclass(frozen=True, eq=False)
class LinearStability:
    """The centred drill's stability at one parameter set (:func:`stability`).

    ``spectral_radius`` rho_s over tau_d (stable below 1) and ``rotating_frequency`` omega_r >= 0 [rad/s] of the
    critical mode in the drill's frame: from the exact exponent when ``refined`` (Newton from the
    semi-discretization's, drill's frame only), else the semi-discretization's; ``forward`` / ``backward`` the
    amplitudes of its fixed-frame components at rho + omega_r and rho - omega_r (shares of the mode, from the
    semi-discretization's eigenvector); ``frame`` and ``steps`` of the semi-discretization; ``monodromy`` the
    :class:`~drillcore.delay.Monodromy`.
    """

    params: RegenParams
    frame: str
    steps: int
    spectral_radius: float
    rotating_frequency: float
    forward: float
    backward: float
    monodromy: delay.Monodromy
    refined: bool = False

    @property
    def stable(self) -> bool:
        return self.spectral_radius < 1.0

    @property
    def growth_per_rev(self) -> float:
        """ln of the critical mode's growth per revolution, 2 ln rho_s (two delays a revolution)."""
        return 2.0 * math.log(self.spectral_radius)

    @property
    def growth_rate(self) -> float:
        """sigma = ln rho_s / tau_d [1/tau]: the critical mode grows as e^{sigma tau}."""
        return math.log(self.spectral_radius) / self.params.tau_d

    @property
    def spindle_frequency(self) -> float:
        """Omega [rad/s]."""
        return self.params.orbit.omega

    @property
    def whirl_frequency(self) -> float:
        """The dominant fixed-frame component's signed frequency [rad/s]: Omega + omega_r (forward) when it is the
        larger, else Omega - omega_r (negative: backward)."""
        W, wr = self.spindle_frequency, self.rotating_frequency
        return W + wr if self.forward >= self.backward else W - wr

    @property
    def whirl(self) -> str:
        """'forward' or 'backward': the sense of the dominant component against the spindle's."""
        return "forward" if self.whirl_frequency > 0.0 else "backward"

    @property
    def lip_lobes(self) -> float:
        """n = |omega / Omega - 1| = omega_r / Omega: the waves each lip cuts per revolution."""
        return self.rotating_frequency / self.spindle_frequency

    @property
    def hole_lobes(self) -> int:
        """The hole's predicted dominant harmonic (:func:`hole_lobes`)."""
        return hole_lobes(self.lip_lobes)

    def to_record(self) -> dict:
        return {
            "rpm": self.params.orbit.rpm,
            "cutting_stiffness": self.params.cutting_stiffness,
            "frame": self.frame,
            "steps": self.steps,
            "spectral_radius": self.spectral_radius,
            "growth_per_rev": self.growth_per_rev,
            "rotating_frequency": self.rotating_frequency,
            "whirl_frequency": self.whirl_frequency,
            "whirl": self.whirl,
            "forward": self.forward,
            "backward": self.backward,
            "lip_lobes": self.lip_lobes,
            "hole_lobes": self.hole_lobes,
        }


def stability(
    p: RegenParams, steps: int | None = None, frame: str = "rotating", order: int = 1, refine: bool = False
) -> LinearStability:
    """The :class:`LinearStability` of the centred drill at ``p`` by semi-discretization (``steps`` per delay;
    None: :func:`default_steps`) in the drill's ``frame`` (default, constant coefficients) or the fixed one; with
    ``refine`` (drill's frame only) the critical exponent is refined to rounding by Newton's method
    (:func:`exact_exponent`), so the spectral radius and frequency no longer carry the discretisation's error
    (the semi-discretization still decides which root is critical and gives the mode's shape)."""
    frame = require_choice("frame", frame, FRAMES)
    steps = default_steps(p) if steps is None else require_int("steps", steps, minimum=2)
    if refine and frame != "rotating":
        raise ValueError(
            "refine needs frame='rotating' (the fixed frame's coefficients are periodic: no characteristic root)"
        )
    s = linear_system(p, frame)
    m = delay.monodromy(s.A, s.B, s.delay, s.period, steps, order)
    wn = p.orbit.omega_n
    if frame == "rotating":
        U, V = m.head[0], m.head[1]
        omega_r, fwd, bwd = m.frequency, 0.5 * abs(U + 1j * V), 0.5 * abs(U - 1j * V)
    else:
        omega_r, fwd, bwd = fixed_frame_components(m, p.rho)
    radius = m.spectral_radius
    if refine:
        lam = delay.characteristic_root(s.A, s.B, s.delay, m.exponent)
        radius, omega_r = math.exp(lam.real * s.delay), abs(lam.imag)
    total = fwd + bwd
    return LinearStability(p, frame, steps, radius, omega_r * wn, fwd / total, bwd / total, m, bool(refine))


def exact_exponent(p: RegenParams, guess: complex | None = None) -> complex:
    """The critical characteristic exponent [1/tau] of the drill's-frame equation, exact to rounding: Newton's
    method (:func:`drillcore.delay.characteristic_root`) from ``guess`` (default: the semi-discretization's
    exponent at :func:`default_steps`)."""
    s = linear_system(p, "rotating")
    if guess is None:
        guess = stability(p).monodromy.exponent
    return delay.characteristic_root(s.A, s.B, s.delay, complex(guess))


def convergence(p: RegenParams, steps=(20, 40, 80, 160, 320), frame: str = "rotating") -> delay.ConvergenceCheck:
    """The semi-discretization's spectral radius at ``steps`` per delay (``frame``) against the exact one,
    e^{Re lambda tau_d} with lambda the drill's-frame root of :func:`exact_exponent`; second order is expected."""
    frame = require_choice("frame", frame, FRAMES)
    ks = tuple(require_int("steps", k, minimum=2) for k in steps)
    exact = math.exp(exact_exponent(p).real * p.tau_d)
    ours = np.array([stability(p, k, frame).spectral_radius for k in ks])
    name = f"regenerative drill at {p.orbit.rpm:zg} rpm, {frame} frame, spectral radius"
    return delay.ConvergenceCheck(name, ks, ours, exact, np.abs(ours / exact - 1.0))
