"""The monodromy of x'(t) = A(t) x(t) + B(t) x(t - tau) by semi-discretization, its multipliers and the
frequency of its critical mode.

Insperger and Stepan, "Semi-discretization method for delayed systems", Int. J. Numer. Meth. Engng 55 (2002)
503-518 (zeroth order), "Updated semi-discretization method for periodic delay-differential equations with
discrete delay", Int. J. Numer. Meth. Engng 61 (2004) 117-141 (first order), and their book Semi-Discretization
for Time-Delay Systems (Springer, 2011).

The period T (the delay tau for a constant system) is split into k = ``steps`` steps of length h = T / k,
t_i = i h. On [t_i, t_{i+1}) the coefficients are replaced by their averages over the step, A_i and B_i (as
the 2002 paper; here by two-point Gauss-Legendre, exact for coefficients cubic within a step; not the midpoint
value), the undelayed part is integrated
exactly and the delayed term x(t - tau) is replaced by the grid values of the delayed coordinates y = x[c]
(the non-zero columns c of B), with the delay resolution r = int(tau / h + 1/2), the integer nearest tau / h, and delta = r - tau / h in (-1/2, 1/2] (zero when tau is a multiple of h):

- order 0 (2002): x(t - tau) ~ y_{i-r}, held constant over the step (the grid value nearest t_i - tau);
- order 1 (2004): x(t - tau) ~ the straight line through (t_{i-r}, y_{i-r}) and (t_{i-r+1}, y_{i-r+1})
  evaluated at t - tau (exact interpolation when tau = r h, within h/2 of its ends otherwise).

Either way the step is an exact map x_{i+1} = P_i x_i + R_{i,r} y_{i-r} + R_{i,r-1} y_{i-r+1} of the
discretised state z_i = (x_i, y_{i-1}, ..., y_{i-r}) of size N = n + r d (d delayed coordinates), and the
monodromy Phi is the product of the k step maps. The tests measure second-order convergence
of the multipliers for order 1 and first order for order 0, so order 1 is the default.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from ..numerics.axes import axes_or_new
from ..params import require_choice, require_int
from .system import DelaySystem

__all__ = ["ORDERS", "DEFAULT_STEPS", "Monodromy", "monodromy", "spectral_radius", "monodromy_matrix"]

ORDERS = (0, 1)  #: the orders of the delayed term's approximation: 0 (2002) and 1 (2004)
DEFAULT_STEPS = 40  #: steps per period

#: two-point Gauss-Legendre nodes on [0, 1] for the step averages of A(t) and B(t)
_GAUSS = 0.5 + np.array([-0.5, 0.5]) / math.sqrt(3.0)


@dataclass(frozen=True, eq=False)
class _Grid:
    """One system discretised: step h, delay resolution r, offset delta, the delayed coordinates and the step
    maps (P, R_r, R_{r-1}), stacks (k or, for a constant system, 1, n, .)."""

    period: float
    steps: int
    h: float
    r: int
    delta: float
    delayed: np.ndarray
    P: np.ndarray
    R_r: np.ndarray
    R_r1: np.ndarray


def _discretise(system: DelaySystem, steps, order) -> _Grid:
    """The grid and the step maps: one exp of the augmented matrix [[A h, B_c h, 0], [0, 0, I], [0, 0, 0]] per
    step gives e^{A h} and the integrals of e^{A (h - s)} B_c against 1 and s / h (Van Loan, IEEE Trans. Autom.
    Control 23 (1978) 395-404), all steps in one vectorised ``expm`` call."""
    k = require_int("steps", steps, minimum=2)
    order = require_choice("order", order, ORDERS)
    T, n = system.monodromy_period, system.n
    h = T / k
    r = int(math.floor(system.delay / h + 0.5))
    if r < 1:
        raise ValueError(
            f"steps must be an integer >= {math.ceil(T / (2.0 * system.delay))} (a step at most twice the delay "
            f"{system.delay:.6g} s over the period {T:.6g} s), got {steps!r}"
        )
    delta = r - system.delay / h
    delta = 0.0 if abs(delta) < 1e-9 else delta
    if system.constant:
        A, B = system.coefficient("A", [0.0]), system.coefficient("B", [0.0])
    else:
        t = ((np.arange(k)[:, None] + _GAUSS) * h).ravel()
        A = system.coefficient("A", t).reshape(k, 2, n, n).mean(axis=1)
        B = system.coefficient("B", t).reshape(k, 2, n, n).mean(axis=1)
    delayed = np.flatnonzero(np.any(B != 0.0, axis=(0, 1)))
    d = delayed.size
    M = np.zeros((A.shape[0], n + 2 * d, n + 2 * d))
    M[:, :n, :n] = A * h
    M[:, :n, n : n + d] = B[:, :, delayed] * h
    M[:, n : n + d, n + d :] = np.eye(d)
    E = scipy.linalg.expm(M)
    P, G0, G1 = E[:, :n, :n], E[:, :n, n : n + d], E[:, :n, n + d :]
    if order == 0:
        R_r, R_r1 = G0, np.zeros_like(G0)
    else:
        R_r, R_r1 = (1.0 - delta) * G0 - G1, delta * G0 + G1
    return _Grid(T, k, h, r, delta, delayed, P, R_r, R_r1)


def _monodromy(system: DelaySystem, g: _Grid) -> np.ndarray:
    """Phi: the k step maps applied in turn to the identity.

    A step shifts the history and computes a new head x_{i+1}, so only the heads' rows over z_0 are
    propagated, H_{i+1} = P_i H_i + R_{i,r} Y_{i-r} + R_{i,r-1} Y_{i-r+1}, where Y_j is the delayed coordinates'
    rows of H_j (j >= 0) or of the identity (j < 0: the initial history). Phi stacks H_k over Y_{k-1} ... Y_{k-r}.
    O(k n N (n + 2 d)) operations and no N x N product.
    """
    n, d, r, c = system.n, g.delayed.size, g.r, g.delayed
    eye = np.eye(n + r * d)
    heads = [eye[:n]]

    def y(j: int) -> np.ndarray:
        return heads[j][c] if j >= 0 else eye[n + (-j - 1) * d : n - j * d]

    for i in range(g.steps):
        j = i if g.P.shape[0] > 1 else 0
        heads.append(g.P[j] @ heads[i] + g.R_r[j] @ y(i - r) + g.R_r1[j] @ y(i - r + 1))
    return np.vstack([heads[-1]] + [y(g.steps - j) for j in range(1, r + 1)])


def monodromy_matrix(A, B, delay, period=None, steps=DEFAULT_STEPS, order=1) -> np.ndarray:
    """The semi-discretization's monodromy matrix Phi (N x N, N = n + r d), z_k = Phi z_0 over one period.

    The state is z = (x_0, y_{-1}, ..., y_{-r}), y_{-j} the delayed coordinates at t = -j h (see the module
    docstring); the arguments are those of :func:`monodromy`.
    """
    system = DelaySystem(A, B, delay, period)
    return _monodromy(system, _discretise(system, steps, order))


def _frequency(mu: complex, v: np.ndarray, n: int, g: _Grid) -> float:
    """The angular frequency omega [rad/s] of the mode of multiplier mu = exp((sigma + i omega) T), eigenvector v.

    mu fixes omega modulo 2 pi / T; the eigenvector's history y(-j h), j = 0..r, samples the mode over
    [-tau, 0], where its phase advances at omega. Complex mode: the slope of the unwrapped phase of the
    delayed coordinate with the largest history (least squares); real mode (real mu): pi times its sign changes
    over tau. The value of (arg mu + 2 pi q) / T nearest that estimate is returned. With no coordinate delayed
    (B = 0, an ordinary differential equation) the principal value abs(arg mu) / T.
    """
    d, T, arg = g.delayed.size, g.period, math.atan2(mu.imag, mu.real)
    if d == 0:
        return abs(arg) / T
    hist = np.vstack([v[g.delayed][None, :], v[n:].reshape(g.r, d)])[::-1]  # times -r h .. 0
    s = hist[:, np.argmax(np.linalg.norm(hist, axis=0))]
    if mu.imag == 0.0:
        re = s.real[s.real != 0.0]
        estimate = math.pi * np.count_nonzero(np.diff(np.sign(re))) / (g.r * g.h)
    else:
        estimate = np.polyfit(g.h * np.arange(-g.r, 1), np.unwrap(np.angle(s)), 1)[0]
    q = round((estimate * T - arg) / (2.0 * math.pi))
    return (arg + 2.0 * math.pi * q) / T


@dataclass(frozen=True, eq=False)
class Monodromy:
    """The Floquet multipliers of the semi-discretised delay equation and its critical mode.

    ``multipliers``: eigenvalues of Phi sorted by modulus, descending (of a conjugate pair the one with
    Im >= 0 first); ``spectral_radius`` rho, their largest modulus; ``stable``: rho < 1 (asymptotic stability);
    ``dominant``: the critical multiplier mu = exp(lambda T), of the pair the one whose mode turns at
    ``frequency`` omega >= 0 [rad/s] (resolved from the eigenvector, :func:`monodromy`); ``period`` T [s] of the
    monodromy (the delay for a constant system), ``delay`` tau [s], ``steps`` k per period, ``order`` 0 or 1,
    ``size`` N of Phi.

    The critical mode itself: ``mode``, the eigenvector of Phi for ``dominant`` (conjugated with it, so the mode
    turns at +``frequency``; ordered as the discretised state (x_0, y_{-1}, ..., y_{-r})), and
    :meth:`mode_history`, its delayed coordinates sampled over [-tau, 0] (None for a monodromy built without
    them).
    """

    multipliers: np.ndarray
    spectral_radius: float
    stable: bool
    dominant: complex
    frequency: float
    period: float
    delay: float
    steps: int
    order: int
    size: int
    mode: np.ndarray | None = field(default=None, repr=False)
    dimension: int = 0  #: n, the dimension of the state x (0 when built without the mode)
    delayed: tuple[int, ...] = ()  #: the delayed coordinates (the non-zero columns of B)
    step: float = 0.0  #: the step h = T / steps

    @property
    def head(self) -> np.ndarray:
        """The critical mode's state x at t = 0 (the first n entries of ``mode``): complex amplitudes such that
        the real solution Re(head e^{lambda t}) turns at +``frequency``."""
        if self.mode is None:
            raise ValueError("head needs a monodromy built with its mode (from monodromy())")
        return self.mode[: self.dimension]

    def mode_history(self) -> tuple[np.ndarray, np.ndarray]:
        """(t, y): the critical mode's delayed coordinates at t = -r h, ..., -h, 0 (ascending; y shape (r + 1, d),
        complex, column j the coordinate ``delayed[j]``): the samples ``frequency`` is resolved from."""
        if self.mode is None or not self.delayed:
            raise ValueError("mode_history needs a monodromy with its mode and delayed coordinates (from monodromy())")
        d, n = len(self.delayed), self.dimension
        r = (self.size - n) // d
        hist = np.vstack([self.mode[list(self.delayed)][None, :], self.mode[n:].reshape(r, d)])[::-1]
        return self.step * np.arange(-r, 1), hist

    @property
    def exponent(self) -> complex:
        """The critical characteristic exponent lambda = ln(rho) / T + i omega [1/s]."""
        return complex(math.log(self.spectral_radius) / self.period, self.frequency)

    def to_record(self) -> dict:
        """Plain data for ``Record.set``: complex numbers as [re, im]."""
        return {
            "multipliers": [[float(m.real), float(m.imag)] for m in self.multipliers],
            "spectral_radius": self.spectral_radius,
            "stable": self.stable,
            "dominant": [self.dominant.real, self.dominant.imag],
            "frequency": self.frequency,
            "period": self.period,
            "delay": self.delay,
            "steps": self.steps,
            "order": self.order,
            "size": self.size,
        }

    def plot(self, ax=None, color="C0", **kwargs):
        """Draw the multipliers in the complex plane with the unit circle (the stability limit) on ``ax`` (a new
        figure when None), the dominant one ringed; ``kwargs`` go to the scatter. Returns ``ax``."""
        ax = axes_or_new(ax)
        th = np.linspace(0.0, 2.0 * math.pi, 361)
        ax.plot(np.cos(th), np.sin(th), color="0.5", lw=0.8, ls="--")
        ax.scatter(self.multipliers.real, self.multipliers.imag, s=kwargs.pop("s", 12), color=color, **kwargs)
        ax.scatter([self.dominant.real], [self.dominant.imag], s=80, facecolors="none", edgecolors="C3")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("Re mu")
        ax.set_ylabel("Im mu")
        ax.set_title(f"rho = {self.spectral_radius:.4f}, omega = {self.frequency:.4g} rad/s", fontsize="small")
        return ax


def monodromy(A, B, delay, period=None, steps=DEFAULT_STEPS, order=1) -> Monodromy:
    """The :class:`Monodromy` of x'(t) = A(t) x(t) + B(t) x(t - tau) by semi-discretization.

    Parameters
    ----------
    A, B : array_like (n, n) or callable
        The coefficients, constant or callables of t periodic with ``period`` (:class:`DelaySystem`).
    delay : float
        tau > 0 [s].
    period : float or None
        T > 0 [s] of A(t), B(t); None for a constant system, whose monodromy is then taken over T = tau.
    steps : int
        Steps k >= 2 per period; the delay spans r = int(tau / h + 1/2) of them (module docstring).
    order : {0, 1}
        The delayed term held at a grid value (0, Insperger and Stepan 2002) or interpolated linearly between
        two (1, 2004; the default, second-order convergent).

    Returns
    -------
    Monodromy
        The multipliers (``scipy.linalg.eig`` of the dense Phi, O(N^3)), the spectral radius, stability and the
        critical mode's frequency, resolved from its eigenvector (the history part of the state samples the
        mode over [-tau, 0]: the slope of its phase, snapped to the values arg(mu) / T allows).
    """
    system = DelaySystem(A, B, delay, period)
    g = _discretise(system, steps, order)
    phi = _monodromy(system, g)
    mu, V = scipy.linalg.eig(phi, check_finite=False)
    by_modulus = np.lexsort((-mu.imag, -np.abs(mu)))  # descending; of a conjugate pair Im >= 0 first
    i = by_modulus[0]
    omega = _frequency(complex(mu[i]), V[:, i], system.n, g)
    dominant = complex(mu[i]) if omega >= 0.0 else complex(mu[i]).conjugate()
    vec = V[:, i] if omega >= 0.0 else V[:, i].conj()
    rho = float(abs(mu[i]))
    return Monodromy(
        multipliers=mu[by_modulus],
        spectral_radius=rho,
        stable=rho < 1.0,
        dominant=dominant,
        frequency=abs(omega),
        period=g.period,
        delay=system.delay,
        steps=g.steps,
        order=int(order),
        size=phi.shape[0],
        mode=vec / np.linalg.norm(vec),
        dimension=system.n,
        delayed=tuple(int(c) for c in g.delayed),
        step=g.h,
    )


def spectral_radius(A, B, delay, period=None, steps=DEFAULT_STEPS, order=1) -> float:
    """The spectral radius rho of the semi-discretised monodromy (arguments of :func:`monodromy`); rho < 1 is
    asymptotic stability. Eigenvalues only (``scipy.linalg.eigvals``), no eigenvectors."""
    system = DelaySystem(A, B, delay, period)
    phi = _monodromy(system, _discretise(system, steps, order))
    return float(np.abs(scipy.linalg.eigvals(phi, check_finite=False)).max())
