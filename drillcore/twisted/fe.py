"""The two-plane Hermite-cubic finite-element model of the clamped drill (eq 3.1 with the inertia tensor).

4 DOF per node (v, v', w, w'), the full tensor I(x) at FE_GAUSS Gauss points per element, written in
the dimensionless variables xi = x / L, I / Izz and lambda = omega^2 m L^4 / (E Izz).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.linalg import eigh
from scipy.sparse.linalg import eigsh

from ..params import Drill, require_finite, require_int
from ..section import singularity_distance
from .frames import inertia_in_load_frame, require_bool, require_drill

__all__ = [
    "MIN_ELEMENTS",
    "ELEMENTS_PER_HALF_PITCH",
    "FE_GAUSS",
    "anisotropy",
    "default_elements",
    "plane_tensor",
    "FEModel",
    "fe_model",
    "fe_matrices",
    "omega_scale",
    "lowest_modes",
]

#: fewest Hermite elements of the default mesh (see :func:`default_elements`)
MIN_ELEMENTS = 48
#: elements per half pitch (the period of I(x)), times (Iyy/Izz)^(1/4)
ELEMENTS_PER_HALF_PITCH = 16
#: Gauss points per element for the element matrices
FE_GAUSS = 6


# --- vibration: Hermite finite elements -----------------------------------------------
def anisotropy(drill: Drill) -> float:
    """max(Izz, Iyy) / min(Izz, Iyy) of the section (1 for a square or round one)."""
    return max(drill.Izz, drill.Iyy) / min(drill.Izz, drill.Iyy)


def default_elements(drill: Drill, coupling=True) -> int:
    """Hermite elements for the FE model (about 1e-5 relative on the first frequencies).

    Coupled model: the curvature must follow the turning weak axis, and the
    cubic's linear curvature misses it by O((beta h)^2); the strong axis
    charges that error at Iyy/Izz times the weak-axis rate, so the eigenvalue
    error goes as (Iyy/Izz) (beta h)^4 and the mesh keeps
    (Iyy/Izz)^(1/4) |beta| h fixed. Single-plane model: the curvature
    F(L-x)/(E I_zz(x)) peaks sharply where the weak axis faces the load, on the
    scale of the analytic-strip half-width d of 1/I_zz
    (:func:`drillcore.section.singularity_distance`), so h <= d/6.
    tests/test_twisted.py measures both rates. Never below MIN_ELEMENTS.
    """
    if coupling:
        half_pitches = abs(drill.beta) * drill.length / math.pi
        n = ELEMENTS_PER_HALF_PITCH * half_pitches * anisotropy(drill) ** 0.25
    else:
        n = 6.0 * drill.length / singularity_distance(drill)
    return max(MIN_ELEMENTS, int(math.ceil(n - 1e-9)))


def _hermite(h: float, s):
    """Hermite cubic shape functions on an element of length h at local s in [0, 1]: (N, N'')."""
    s = np.asarray(s, dtype=float)
    N = np.stack([1 - 3 * s**2 + 2 * s**3, h * (s - 2 * s**2 + s**3), 3 * s**2 - 2 * s**3, h * (-(s**2) + s**3)], -1)
    N2 = np.stack([-6 + 12 * s, h * (-4 + 6 * s), 6 - 12 * s, h * (-2 + 6 * s)], -1) / h**2
    return N, N2


def plane_tensor(drill, xi, rel_phase, coupling, planes):
    """Dimensionless section tensor (I / Izz) at xi = x / L, shape xi.shape + (p, p)."""
    I11, I22, I12 = inertia_in_load_frame(drill, np.asarray(xi) * drill.length, rel_phase, 0.0, coupling)
    I11, I22, I12 = I11 / drill.Izz, I22 / drill.Izz, I12 / drill.Izz
    if planes == 1:
        return I11[..., None, None]
    return np.stack([np.stack([I11, I12], -1), np.stack([I12, I22], -1)], -2)


def _check_planes(planes):
    p = require_int("planes", planes, minimum=1)
    if p > 2:
        raise ValueError(f"planes must be 1 or 2, got {planes!r}")
    return p


@dataclass(frozen=True)
class FEModel:
    """The assembled clamped Hermite model and what its Rayleigh quotient needs (dimensionless)."""

    K: sp.csc_matrix
    M: sp.csc_matrix
    n_elements: int
    per_node: int
    B: np.ndarray  # (g, p, 4p) curvature rows at the Gauss points
    weights: np.ndarray  # (g,) Gauss weights times h
    Ihat: np.ndarray  # (e, g, p, p) section tensor / Izz

    def element_dofs(self, q):
        """Element DOF arrays (e, 4p, ...) of global vectors q (clamped DOFs excluded)."""
        full = np.concatenate([np.zeros((self.per_node,) + q.shape[1:]), q])
        idx = np.arange(self.n_elements)[:, None] * self.per_node + np.arange(2 * self.per_node)[None, :]
        return full[idx]

    def rayleigh(self, q):
        """Rayleigh quotients of the columns of q with the strain energy summed from curvatures.

        q^T K q, formed as sum_e int kappa^T I kappa with kappa = B q_e, keeps
        relative accuracy where the assembled K (condition ~1e11 for the
        thesis drill) would lose it; the quotient's error is quadratic in the
        eigenvector's, so eigsh's rounding (~1e-7) drops out.
        """
        kap = np.einsum("gaj,ejm->egam", self.B, self.element_dofs(q))
        U = np.einsum("g,egam,egab,egbm->m", self.weights, kap, self.Ihat, kap)
        return U / np.einsum("im,im->m", q, self.M @ q)


def fe_model(drill: Drill, phase=0.0, coupling=True, n_elements=None, planes=2) -> FEModel:
    require_drill(drill)
    phase = require_finite("phase", phase)
    coupling = require_bool("coupling", coupling)
    p = _check_planes(planes)
    ne = default_elements(drill, coupling) if n_elements is None else require_int("n_elements", n_elements, minimum=1)
    h = 1.0 / ne
    t, wg = np.polynomial.legendre.leggauss(FE_GAUSS)
    s, wg = 0.5 * (t + 1.0), 0.5 * wg
    N, N2 = _hermite(h, s)  # (g, 4), ordered (node, k): k = 0 value, 1 slope
    eye = np.eye(p)
    # B[g, a, j]: component a at Gauss point g from element DOF j = (node, plane, k)
    B = np.einsum("gnk,ab->ganbk", N2.reshape(-1, 2, 2), eye).reshape(len(s), p, 4 * p)
    Nm = np.einsum("gnk,ab->ganbk", N.reshape(-1, 2, 2), eye).reshape(len(s), p, 4 * p)
    xi = (np.arange(ne)[:, None] + s[None, :]) * h  # (e, g)
    Ihat = plane_tensor(drill, xi, phase, coupling, p)  # (e, g, p, p)
    Ke = h * np.einsum("g,gai,egab,gbj->eij", wg, B, Ihat, B)
    Me = h * np.einsum("g,gai,gaj->ij", wg, Nm, Nm)
    per = 2 * p
    n = per * (ne + 1)
    idx = np.arange(ne)[:, None] * per + np.arange(2 * per)[None, :]
    rows = np.broadcast_to(idx[:, :, None], Ke.shape).ravel()
    cols = np.broadcast_to(idx[:, None, :], Ke.shape).ravel()
    K = sp.coo_matrix((Ke.ravel(), (rows, cols)), shape=(n, n)).tocsc()[per:, per:]
    M = sp.coo_matrix((np.broadcast_to(Me, Ke.shape).ravel(), (rows, cols)), shape=(n, n)).tocsc()[per:, per:]
    return FEModel(K.tocsc(), M.tocsc(), ne, per, B, h * wg, Ihat)


def fe_matrices(drill: Drill, phase=0.0, coupling=True, n_elements=None, planes=2):
    """Assembled dimensionless stiffness and mass matrices (sparse CSC) of the clamped drill.

    Hermite cubics, DOFs per node (v, v', w, w') for ``planes=2`` (slopes per
    unit xi = x/L), (v, v') for ``planes=1`` (the chapter-3 single-plane beam
    with I_zz(x); set ``coupling=False``). K = sum_e int B^T (I/Izz) B dxi with
    the tensor at FE_GAUSS Gauss points per element, B the rows (v'', w'');
    M = sum_e int N^T N dxi. K q = lambda M q with lambda = omega^2 m L^4 / (E Izz);
    the root node's DOFs are removed. Returns (K, M, n_elements).
    """
    model = fe_model(drill, phase, coupling, n_elements, planes)
    return model.K, model.M, model.n_elements


def omega_scale(drill: Drill, mass_per_length: float) -> float:
    """omega = sqrt(lambda) * sqrt(E Izz / (m L^4)) [rad/s]."""
    return math.sqrt(drill.E * drill.Izz / (mass_per_length * drill.length**4))


def lowest_modes(model: FEModel, n_modes):
    """The n_modes lowest eigenpairs of K q = lambda M q, eigenvalues polished by the Rayleigh quotient.

    eigsh in shift-invert mode about 0 (dense eigh of M q = mu K q for small
    meshes); eigenvectors M-orthonormal.
    """
    K, M = model.K, model.M
    n = K.shape[0]
    if n_modes > n:
        raise ValueError(f"n_modes must be <= {n} for this mesh, got {n_modes}")
    if n <= 60 or n_modes >= n - 1:
        mu, q = eigh(M.toarray(), K.toarray())
        q = q[:, ::-1][:, :n_modes]
    else:
        lam, q = eigsh(K, n_modes, M, sigma=0.0, which="LM", tol=0.0, v0=np.ones(n))  # deterministic start
        q = q[:, np.argsort(lam)]
    q = q / np.sqrt(np.einsum("ij,ij->j", q, M @ q))
    lam = model.rayleigh(q)
    order = np.argsort(lam)
    return lam[order], q[:, order]
