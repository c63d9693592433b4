"""Section properties by finite elements (``sectionproperties``: quadratic triangles, St Venant warping by FE;
Pilkey, *Analysis and Design of Elastic Beams*, 2002, ch. 6): area, principal second moments and their angle to
the lips, torsion constant J (see :mod:`drillcore.fluted.geometry` for the sections)."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np

from ..numerics.records import fields_record
from ..params import MM, require_positive
from .geometry import DEFAULT_MESH_SIZE, normalise, unit_polygon

__all__ = ["SectionProperties", "section_properties", "polygon_properties"]

# --- finite elements ---------------------------------------------------------------------------

# Dunavant degree-5 rule on the reference triangle (area coordinates, weights summing to 1)
_A1, _B1 = 0.059715871789770, 0.470142064105115
_A2, _B2 = 0.797426985353087, 0.101286507323456
_QP = np.array(
    [
        [1 / 3, 1 / 3, 1 / 3],
        [_A1, _B1, _B1],
        [_B1, _A1, _B1],
        [_B1, _B1, _A1],
        [_A2, _B2, _B2],
        [_B2, _A2, _B2],
        [_B2, _B2, _A2],
    ]
)
_QW = np.array([0.225] + [0.132394152788506] * 3 + [0.125939180544827] * 3)


@dataclass(frozen=True)
class SectionProperties:
    """Properties of a drill section (SI). Second moments about the centroid; x along the lips."""

    diameter: float  #: D [m]
    web: float  #: b [m]
    flute: str  #: "circular", "straight-lip" or "polygon"
    geometry: tuple  #: the flute parameters used, ((name, value), ...) (SI)
    area: float  #: A [m^2]
    centroid: tuple  #: (x, y) [m] (0 by point symmetry)
    Ixx: float  #: int y^2 dA [m^4] (about the lip direction)
    Iyy: float  #: int x^2 dA [m^4]
    Ixy: float  #: int x y dA [m^4]
    I_min: float  #: minimum principal second moment [m^4] (the thesis's I_zz)
    I_max: float  #: maximum principal second moment [m^4] (the thesis's I_yy)
    principal_angle: float  #: lip direction -> minimum principal axis [rad], in (-pi/2, pi/2]
    J: float  #: St Venant torsion constant [m^4] (FE warping analysis)
    mesh_size: float  #: largest element edge / D used
    n_elements: int  #: 6-node triangles in the mesh
    polygon: object = field(compare=False, repr=False)  #: shapely Polygon [m]
    _qp: tuple = field(compare=False, repr=False, default=())  # (x, y, w) quadrature over the mesh [m, m^2]

    def to_record(self) -> dict:
        return fields_record(self, ("geometry", "polygon", "_qp"))

    @property
    def I_polar(self) -> float:
        """Polar second moment I_p = I_xx + I_yy [m^4] about the centroid."""
        return self.Ixx + self.Iyy

    def moments(self, beta: float = 0.0):
        """(m0, m2, m4) = int c dA, int c r^2 dA, int c r^4 dA about the centroid, c = (1 + beta^2 r^2)^-2."""
        x, y, wq = self._qp
        r2 = (x - self.centroid[0]) ** 2 + (y - self.centroid[1]) ** 2
        c = 1.0 / (1.0 + beta**2 * r2) ** 2
        return float(np.sum(wq * c)), float(np.sum(wq * c * r2)), float(np.sum(wq * c * r2**2))

    def plot(self, ax=None, color="0.75", axes_color="C3", label=True):
        """Draw the section [mm] with its principal axes (I_min solid, I_max dashed) and the lip lines."""
        import matplotlib.pyplot as plt

        ax = plt.gca() if ax is None else ax
        x, y = np.asarray(self.polygon.exterior.xy) / MM
        ax.fill(x, y, color=color, ec="k", lw=0.8)
        R = 0.5 * self.diameter / MM
        cx, cy = self.centroid[0] / MM, self.centroid[1] / MM
        for a, ls, name in ((self.principal_angle, "-", "I_min"), (self.principal_angle + math.pi / 2, "--", "I_max")):
            ax.plot(
                [cx - 1.1 * R * math.cos(a), cx + 1.1 * R * math.cos(a)],
                [cy - 1.1 * R * math.sin(a), cy + 1.1 * R * math.sin(a)],
                ls,
                color=axes_color,
                lw=1,
            )
            if label:
                ax.annotate(
                    name, (cx + 1.12 * R * math.cos(a), cy + 1.12 * R * math.sin(a)), color=axes_color, fontsize=8
                )
        if self.flute != "polygon":
            w, xo = 0.5 * self.web / MM, math.sqrt(R**2 - (0.5 * self.web / MM) ** 2)
            ax.plot([0, xo], [-w, -w], color="C0", lw=2)
            ax.plot([0, -xo], [w, w], color="C0", lw=2)
        ax.set_aspect("equal")
        ax.set_xlabel("x along the lips [mm]")
        ax.set_ylabel("y [mm]")
        return ax


def _fe(poly, mesh_size, scale):
    """Mesh ``poly`` (elements <= mesh_size * scale) and return the FE properties."""
    from sectionproperties.analysis.section import Section
    from sectionproperties.pre.geometry import Geometry

    geom = Geometry(poly)
    geom.create_mesh(mesh_sizes=[0.5 * (mesh_size * scale) ** 2])
    sec = Section(geom)
    sec.calculate_geometric_properties()
    sec.calculate_warping_properties()
    A = float(sec.get_area())
    cx, cy = (float(v) for v in sec.get_c())
    ixx, iyy, ixy = (float(v) for v in sec.get_ic())
    J = float(sec.get_j())
    M = np.array([[ixx, -ixy], [-ixy, iyy]])  # I about direction u = u^T M u
    vals, vecs = np.linalg.eigh(M)
    u = vecs[:, 0]
    ang = math.atan2(u[1], u[0])
    if ang <= -math.pi / 2:
        ang += math.pi
    elif ang > math.pi / 2:
        ang -= math.pi
    if abs(vals[1] - vals[0]) <= 1e-9 * vals[1]:
        ang = 0.0  # isotropic (disc): any axis is principal
    verts = np.asarray(sec.mesh["vertices"], dtype=float)
    tri = np.asarray(sec.mesh["triangles"], dtype=int)[:, :3]
    P = verts[tri]  # (n, 3, 2) straight-sided triangles
    area = 0.5 * np.abs(
        (P[:, 1, 0] - P[:, 0, 0]) * (P[:, 2, 1] - P[:, 0, 1]) - (P[:, 2, 0] - P[:, 0, 0]) * (P[:, 1, 1] - P[:, 0, 1])
    )
    q = np.einsum("qk,nkd->nqd", _QP, P)
    qp = (q[..., 0].ravel(), q[..., 1].ravel(), (area[:, None] * _QW[None, :]).ravel())
    return dict(
        area=A,
        centroid=(cx, cy),
        Ixx=ixx,
        Iyy=iyy,
        Ixy=ixy,
        I_min=float(vals[0]),
        I_max=float(vals[1]),
        principal_angle=float(ang),
        J=J,
        n_elements=int(tri.shape[0]),
        _qp=qp,
    )


@functools.lru_cache(maxsize=128)
def _unit_properties(flute, web_ratio, geom_items, mesh_size):
    poly = unit_polygon(flute, web_ratio, dict(geom_items), mesh_size)
    return poly, _fe(poly, mesh_size, 1.0)


def section_properties(
    diameter: float, web: float, flute: str = "circular", mesh_size: float = DEFAULT_MESH_SIZE, **geometry
) -> SectionProperties:
    """Properties of the two-flute section of diameter ``diameter`` [m], web ``web`` [m].

    ``flute="circular"`` (optional ``flute_radius`` [m]) or ``"straight-lip"`` (``point_angle``, default
    118 deg, and ``helix_angle``, default the thesis drill's 36.1 deg, both in rad); see the module
    docstring. ``mesh_size`` is the largest element edge as a fraction of D. The FE runs on the
    unit-diameter section and is scaled (A ~ D^2, I, J ~ D^4), cached on the rounded inputs.
    Bad geometry raises ValueError naming the parameter.
    """
    D, br, g = normalise(diameter, web, flute, geometry)
    mesh_size = require_positive("mesh_size", mesh_size)
    if mesh_size > 0.25:
        raise ValueError(f"mesh_size must be <= 0.25 (a fraction of D), got {mesh_size!r}")
    key = tuple(sorted((k, round(v, 12)) for k, v in g.items()))
    poly, r = _unit_properties(flute, round(br, 12), key, round(mesh_size, 12))
    import shapely.affinity

    x, y, wq = r["_qp"]
    geom_si = tuple((k, v * D if k == "flute_radius" else v) for k, v in key)
    return SectionProperties(
        D,
        br * D,
        flute,
        geom_si,
        r["area"] * D**2,
        (r["centroid"][0] * D, r["centroid"][1] * D),
        r["Ixx"] * D**4,
        r["Iyy"] * D**4,
        r["Ixy"] * D**4,
        r["I_min"] * D**4,
        r["I_max"] * D**4,
        r["principal_angle"],
        r["J"] * D**4,
        mesh_size,
        r["n_elements"],
        shapely.affinity.scale(poly, D, D, origin=(0, 0)),
        (x * D, y * D, wq * D**2),
    )


def polygon_properties(polygon, mesh_size: float = DEFAULT_MESH_SIZE) -> SectionProperties:
    """The same FE path for any shapely Polygon [m] (elements <= mesh_size x its largest extent).

    Used to validate the FE against closed forms (the D x b rectangle, the disc). ``diameter`` is the
    polygon's largest bounding-box extent, ``web`` its smallest; ``flute`` is "polygon".
    """
    mesh_size = require_positive("mesh_size", mesh_size)
    x0, y0, x1, y1 = polygon.bounds
    scale = max(x1 - x0, y1 - y0)
    if not polygon.is_valid or polygon.area <= 0:
        raise ValueError("polygon must be a valid polygon of positive area")
    r = _fe(polygon, mesh_size, scale)
    return SectionProperties(
        scale,
        min(x1 - x0, y1 - y0),
        "polygon",
        (),
        r["area"],
        r["centroid"],
        r["Ixx"],
        r["Iyy"],
        r["Ixy"],
        r["I_min"],
        r["I_max"],
        r["principal_angle"],
        r["J"],
        mesh_size,
        r["n_elements"],
        polygon,
        r["_qp"],
    )
