"""A real two-flute drill section and its properties by finite elements (issue 14).

The thesis computes with a D x b strip (section 2.3) while describing the body as "cylindrical with
two semicircular helical flutes ground on periphery" whose conical tip forms "two straight cutting
lips" (section 1.2). This module builds that body's cross-section normal to the axis, point-symmetric
about the axis (the disc minus two flutes), meshes it and computes, with ``sectionproperties``
(quadratic triangles; St Venant warping function by FE, Pilkey, *Analysis and Design of Elastic
Beams*, 2002, ch. 6), the area, centroid, principal second moments and their orientation relative
to the lips, and the torsion constant J.

Coordinates (both flute forms): x along the cutting lips, y across them, origin on the drill axis,
z along the axis towards the shank, a right-hand drill (right-hand helix, cutting clockwise seen
from the shank). Lip 1 lies in the section on the line y = -w (w = b/2, the web half-thickness)
for x > 0, lip 2 is its point reflection (y = +w, x < 0); flute 1 is the void on the far side
(y < -w) of lip 1. ``principal_angle`` is the angle (rad, counter-clockwise, in (-pi/2, pi/2])
from the lip direction x to the *minimum* principal axis: the thesis's ZZ axis, "parallel to
cutting lips" at the tip (section 2.6) with I_zz the small moment, so the strip's angle is 0.

Flute forms (:func:`section_polygon`)
    ``"circular"``: each flute is a circle of radius r_f whose centre lies on the y axis at
    c = w + r_f (so the circle touches the web line y = -w at (0, -w): the web thickness is b), with
    r_f fixed by "semicircular": the flute's trace in the section is exactly a half circle, i.e. the
    circle meets the rim x^2 + y^2 = R^2 at the two ends of its horizontal diameter, y = -c,
    x = +-r_f. Then c^2 + r_f^2 = R^2 and c = r_f + b/2 give

        2 r_f^2 + b r_f + b^2/4 - R^2 = 0,   r_f = (sqrt(8 R^2 - b^2) - b) / 4.

    For 13 x 2 mm: r_f = 4.069 mm, c = 5.069 mm. b -> D gives r_f -> 0 (the full disc). The section
    is bisymmetric; principal_angle = 0. ``flute_radius`` [m] overrides the rule (c = w + r_f).

    ``"straight-lip"``: the flute profile that makes the cutting lip straight: the classical construction
    of the flute contour in sections normal to the axis (Galloway 1957, Trans. ASME 79, 191-231, app. on
    drill geometry; Fujii, DeVries & Wu 1970, J. Eng. Ind. 92, 647-656). The closed form is our own
    derivation from that geometry (not checked against their printed equations), step by step:

    1. The lip is a straight line. Seen along y it makes the half point angle p = point_angle/2 with
       the axis (the definition of the point angle); seen along z it is the line y = -w, x in
       [0, x_o], x_o = sqrt(R^2 - w^2) the outer corner. So lip point x sits at radius
       r = sqrt(x^2 + w^2), polar angle phi = -asin(w / r), axial position z = -(x_o - x) cot p
       (the outer corner at z = 0; inner points lie further towards the tip).
    2. The flute (rake) face is a helicoid of lead P: a point (r, theta, z) on it is at
       (r, theta - 2 pi z / P, 0) in the section z = 0. tan psi = 2 pi R / P = pi D / P (psi the
       helix angle at the rim), so 2 pi / P = tan psi / R.
    3. The lip lies on the flute face; carrying each lip point to z = 0 gives the flute profile in
       the normal section through the outer corner (the section anywhere along the body is this one
       turned by 2 pi z / P):

           theta_L(r) = -asin(w / r) + (tan psi / (R tan p)) (sqrt(R^2 - w^2) - sqrt(r^2 - w^2)),
           w <= r <= R.

       At r = w (the lip's inner end) theta_L = -pi/2 + k x_o, k = tan psi / (R tan p), and the
       profile is tangent to the web circle r = w (d theta_L / dr is infinite there).
    4. Only the cutting side of the flute is fixed by the lip. The heel side is taken as the mirror
       image of the cutting side about the radial line through the flute bottom,
       theta_H(r) = 2 theta_L(w) - theta_L(r): a symmetric flute, which adds no parameter. Then the
       section is bisymmetric about the flute bisector, and its minimum principal axis makes
       principal_angle = k x_o = tan psi sqrt(R^2 - w^2) / (R tan p) with the lips.
    5. psi -> 0 gives theta_L = -asin(w/r), the line y = -w itself, and the section tends to the
       thesis's D x b strip (with rounded ends). The flute closes (no land left) when
       pi/2 - asin(w/R) - k x_o <= 0: ValueError.

Beyond the section: :func:`pretwist_stiffening` (the pre-twist gain of torsional rigidity for this
section), :func:`drill_from_section` (a :class:`drillcore.params.Drill` whose I_zz, I_yy come from
the section) and :func:`predict_torsion_tests` (the four measured stiffnesses of chapter 5 against
G J / L + pre-twist, with the test length a stated parameter). Downstream (the ch10 notebook):
:func:`section_drill` (a drill of the strip or a flute form, with its mass per length and the ``-p`` flags that
run any chapter notebook on it), :func:`chapter4_parameters` (section 4.5's K_d, omega_n, K_w, alpha, k in the
single-plane or two-plane model), :func:`orbit_hole` (one chapter-4 orbit and its hole metrics) and
:func:`web_sweep` (properties against web / D).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np

from .params import GPA, MM, Drill, require_finite, require_positive

__all__ = [
    "SpeedRegimes",
    "speed_regimes",
    "FLUTES",
    "DEFAULT_MESH_SIZE",
    "DEFAULT_POINT_ANGLE",
    "THESIS_HELIX_ANGLE",
    "THESIS_WEB_RATIO",
    "DIN338_FLUTE_LENGTH_MM",
    "SectionProperties",
    "section_polygon",
    "section_properties",
    "polygon_properties",
    "semicircular_flute",
    "pretwist_stiffening",
    "drill_from_section",
    "KtRow",
    "KtTable",
    "predict_torsion_tests",
    "SECTIONS",
    "MODELS",
    "SectionDrill",
    "section_drill",
    "chapter4_parameters",
    "orbit_hole",
    "web_sweep",
]

FLUTES = ("circular", "straight-lip")
#: largest element edge as a fraction of D (boundary segments a quarter of it); J within 2e-4 of h = D/50
DEFAULT_MESH_SIZE = 0.04
#: the common 118 deg point angle of general-purpose (DIN 338 type N) drills
DEFAULT_POINT_ANGLE = math.radians(118.0)
#: helix angle of the thesis drill, tan psi = pi D / P with D = 13, P = 56 mm (36.1 deg)
THESIS_HELIX_ANGLE = math.atan(math.pi * 13.0 / 56.0)
#: web / diameter of the thesis drill, 2 mm / 13 mm (section 2.3); the tested drills' webs are not given
THESIS_WEB_RATIO = 2.0 / 13.0
#: DIN 338 (jobber-length drills) flute lengths l2 [mm] of the tested diameters: bands 9.5-10.6 mm: 87,
#: 10.6-11.8: 94, 11.8-13.2: 101 (manufacturers' DIN 338 listings: 10.0 mm 133/87, 11.0 mm 142/94,
#: 12.0 mm 151/101 mm overall/flute; 10.5 and 13 mm taken from their bands)
DIN338_FLUTE_LENGTH_MM = {10.5: 87.0, 11.0: 94.0, 12.0: 101.0, 13.0: 101.0}


# --- geometry (unit diameter) ------------------------------------------------------------------


def semicircular_flute(diameter: float, web: float) -> tuple[float, float]:
    """(r_f, c): radius and centre offset of the "semicircular" circular flute (module docstring)."""
    R, b = 0.5 * diameter, web
    rf = (math.sqrt(8.0 * R**2 - b**2) - b) / 4.0
    return rf, rf + 0.5 * b


def _arc(r, a0, a1, seg):
    n = max(2, int(math.ceil(abs(a1 - a0) * r / seg)))
    a = np.linspace(a0, a1, n + 1)
    return np.column_stack([r * np.cos(a), r * np.sin(a)])


def _circular_half(w, seg, flute_radius):
    """Right land + flute 2 (top) of the circular-flute section, D = 1, counter-clockwise."""
    R = 0.5
    rf = semicircular_flute(1.0, 2 * w)[0] if flute_radius is None else flute_radius
    c = w + rf
    if c + rf <= R:
        raise ValueError(f"flute_radius must let the flute reach the rim (> {(R - w) / 2:.6g} D), got {rf:.6g} D")
    ys = (rf**2 - R**2 - c**2) / (2.0 * c)  # flute 1 meets the rim at y = ys (flute 2 at -ys)
    if abs(ys) >= R:
        raise ValueError(f"flute_radius {rf:.6g} D leaves no land: the flutes cut the section apart")
    xs = math.sqrt(R**2 - ys**2)
    a = math.atan2(ys, xs)
    land = _arc(R, a, -a, seg)
    te = math.atan2(xs, c + ys)  # flute 2 arc: (rf sin t, c - rf cos t), t: te -> -te
    n = max(4, int(math.ceil(2 * te * rf / seg)))
    t = np.linspace(te, -te, n + 1)
    flute = np.column_stack([rf * np.sin(t), c - rf * np.cos(t)])
    return np.vstack([land[:-1], flute[:-1]])


def _straight_lip_half(w, seg, point_angle, helix_angle):
    """Right land + flute 2 of the straight-lip section (module docstring, steps 1-4), D = 1."""
    R = 0.5
    k = math.tan(helix_angle) / (R * math.tan(0.5 * point_angle))
    xo = math.sqrt(R**2 - w**2)
    if math.pi / 2 - math.asin(w / R) - k * xo <= 0.0:
        raise ValueError(
            f"helix_angle {helix_angle!r} rad is too large for point_angle {point_angle!r} rad "
            "with this web: the straight-lip flute closes (no land left)"
        )
    n = max(16, int(math.ceil(2.0 * xo / seg)))
    x = xo * (np.linspace(0.0, 1.0, n + 1))
    r = np.sqrt(x**2 + w**2)
    th_l = -np.arcsin(w / r) + k * (xo - x)  # lip side, from the flute bottom (x = 0) to the rim
    th_w = th_l[0]
    th_h = 2.0 * th_w - th_l  # heel side (mirror)
    # flute 2 = flute 1 turned by pi; walk: rim land from flute 1's lip corner to flute 2's heel corner,
    # down flute 2's heel side, up its lip side
    land = _arc(R, th_l[-1], th_h[-1] + math.pi, seg)
    heel = np.column_stack([r[::-1] * np.cos(th_h[::-1] + math.pi), r[::-1] * np.sin(th_h[::-1] + math.pi)])
    lip = np.column_stack([r * np.cos(th_l + math.pi), r * np.sin(th_l + math.pi)])
    return np.vstack([land[:-1], heel[:-1], lip[:-1]])


def _check_flute(flute, geometry):
    if flute not in FLUTES:
        raise ValueError(f"flute must be one of {FLUTES}, got {flute!r}")
    allowed = {"circular": {"flute_radius"}, "straight-lip": {"point_angle", "helix_angle"}}[flute]
    bad = set(geometry) - allowed
    if bad:
        raise ValueError(f"geometry for flute={flute!r} takes {sorted(allowed)}, got {sorted(bad)}")


def _unit_polygon(flute, web_ratio, geom, mesh_size):
    """The section of unit diameter as a shapely Polygon (geom: normalised, validated parameters)."""
    import shapely

    seg = 0.25 * mesh_size
    w = 0.5 * web_ratio
    if flute == "circular":
        half = _circular_half(w, seg, geom.get("flute_radius"))
    else:
        half = _straight_lip_half(w, seg, geom["point_angle"], geom["helix_angle"])
    pts = np.vstack([half, -half])  # point symmetry about the axis
    poly = shapely.Polygon(pts)
    if not poly.is_valid or poly.area <= 0:
        raise ValueError(
            f"web {web_ratio:.6g} D with flute={flute!r} {geom}: the flutes cut the section apart or cross each other"
        )
    return (
        shapely.orient_polygons(poly) if hasattr(shapely, "orient_polygons") else shapely.geometry.polygon.orient(poly)
    )


def _normalise(diameter, web, flute, geometry):
    D = require_positive("diameter", diameter)
    b = require_positive("web", web)
    if b >= D:
        raise ValueError(f"web must be smaller than diameter, got web = {web!r} >= diameter = {diameter!r}")
    _check_flute(flute, geometry)
    g = {}
    if flute == "circular":
        if geometry.get("flute_radius") is not None:
            g["flute_radius"] = require_positive("flute_radius", geometry["flute_radius"]) / D
    else:
        p = require_positive("point_angle", geometry.get("point_angle", DEFAULT_POINT_ANGLE))
        if p >= math.pi:
            raise ValueError(f"point_angle must be below pi rad (180 deg), got {p!r}")
        psi = require_finite("helix_angle", geometry.get("helix_angle", THESIS_HELIX_ANGLE))
        if not 0.0 <= psi < math.pi / 2:
            raise ValueError(f"helix_angle must satisfy 0 <= helix_angle < pi/2 rad, got {psi!r}")
        g["point_angle"], g["helix_angle"] = p, psi
    return D, b / D, g


def section_polygon(
    diameter: float, web: float, flute: str = "circular", mesh_size: float = DEFAULT_MESH_SIZE, **geometry
):
    """The section (shapely Polygon, metres, origin on the axis, x along the lips); see the module docstring."""
    D, br, g = _normalise(diameter, web, flute, geometry)
    import shapely.affinity

    return shapely.affinity.scale(_unit_polygon(flute, br, g, mesh_size), D, D, origin=(0, 0))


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
    poly = _unit_polygon(flute, web_ratio, dict(geom_items), mesh_size)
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
    D, br, g = _normalise(diameter, web, flute, geometry)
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


# --- beyond the section: pre-twist, a Drill, the measured torsional stiffness -----------------

PRETWIST_MODELS = ("none", "small-twist", "helical-fibre")


def pretwist_stiffening(section: SectionProperties, pitch: float, E: float, model: str = "small-twist") -> float:
    """Extra torsional rigidity [N m^2] of the section pre-twisted at beta = 2 pi / ``pitch``, axially free.

    :func:`drillcore.torsion.pretwist_stiffening` evaluates E beta^2 (I_4 - I_p^2 / A) (Rosen 1983;
    Krenk 1983, J. Appl. Mech. 50) and its "helical-fibre" weighting with the moments of the D x b
    *rectangle* (it reads only ``drill.diameter`` and ``drill.web``, whatever I_zz, I_yy the Drill
    carries). The formula itself holds for any section (moments about the twist axis, here the
    centroid); this function evaluates it with this section's moments int r^k dA, integrated over its
    FE mesh with a degree-5 rule (exact on each straight triangle for the polynomial "small-twist").
    """
    if model not in PRETWIST_MODELS:
        raise ValueError(f"model must be one of {PRETWIST_MODELS}, got {model!r}")
    try:
        pitch = float(pitch)
    except (TypeError, ValueError):
        raise ValueError(f"pitch must be a non-zero real number or +/-inf, got {pitch!r}") from None
    if math.isnan(pitch) or pitch == 0.0:
        raise ValueError("pitch must be non-zero (math.inf: untwisted)")
    E = require_positive("E", E)
    beta = 0.0 if math.isinf(pitch) else 2.0 * math.pi / pitch
    if model == "none" or beta == 0.0:
        return 0.0
    m0, m2, m4 = section.moments(0.0 if model == "small-twist" else beta)
    return E * beta**2 * (m4 - m2**2 / m0)


def drill_from_section(
    diameter_mm: float,
    web_mm: float,
    length_mm: float,
    pitch_mm: float,
    E_GPa: float = 210.0,
    flute: str = "circular",
    **geometry,
) -> Drill:
    """A :class:`drillcore.params.Drill` whose I_zz = I_min, I_yy = I_max come from the fluted section.

    Thesis units in (mm, GPa). For ``flute="straight-lip"`` the helix angle defaults to the pitch's,
    tan psi = pi D / P (0 for an infinite pitch), the point angle to 118 deg; ``geometry`` is passed to
    :func:`section_properties` (radians, metres).
    """
    D = require_positive("diameter_mm", diameter_mm) * MM
    P = float(pitch_mm)
    if flute == "straight-lip" and "helix_angle" not in geometry:
        geometry["helix_angle"] = 0.0 if math.isinf(P) else math.atan(math.pi * D / abs(P * MM))
    s = section_properties(D, require_positive("web_mm", web_mm) * MM, flute, **geometry)
    return Drill(
        diameter=D,
        length=require_positive("length_mm", length_mm) * MM,
        pitch=P * MM,
        web=s.web,
        E=require_positive("E_GPa", E_GPa) * GPA,
        Izz=s.I_min,
        Iyy=s.I_max,
    )


@dataclass(frozen=True)
class KtRow:
    """One tested drill: the section's prediction of its torsional stiffness against the measurement."""

    diameter_mm: float
    flute: str
    web_mm: float
    test_length_mm: float
    pitch_mm: float
    J: float  #: St Venant torsion constant [m^4]
    kt_saint_venant: float  #: G J / L [N m/rad]
    kt_pretwist: float  #: the pre-twist gain / L [N m/rad]
    kt_predicted: float  #: (G J + gain) / L [N m/rad]
    kt_measured: float  #: section 5.2, cutting direction [N m/rad]

    @property
    def ratio(self) -> float:
        """Predicted / measured."""
        return self.kt_predicted / self.kt_measured

    @property
    def matching_length_mm(self) -> float:
        """Test length [mm] at which the prediction would equal the measurement (K_t ~ 1/L): a diagnostic."""
        return self.test_length_mm * self.ratio

    def at_length(self, test_length_mm: float) -> float:
        """Predicted K_t [N m/rad] at another test length (uniform section: K_t ~ 1 / L)."""
        return self.kt_predicted * self.test_length_mm / require_positive("test_length_mm", test_length_mm)


@dataclass(frozen=True)
class KtTable:
    """Predicted against measured K_t of the four tested drills, with the assumptions that produced it."""

    rows: tuple
    web_ratio: float
    helix_angle: float
    point_angle: float
    nu: float
    E: float
    pretwist: str

    def for_flute(self, flute: str) -> tuple:
        return tuple(r for r in self.rows if r.flute == flute)

    def exponent(self, flute: str, which: str = "predicted") -> float:
        """n of the log-log fit K_t ~ D^n of the predicted (or measured) stiffnesses of one flute form."""
        from .torsion import power_law_fit

        rows = self.for_flute(flute)
        k = [r.kt_predicted if which == "predicted" else r.kt_measured for r in rows]
        return power_law_fit([r.diameter_mm for r in rows], k).exponent


def predict_torsion_tests(
    flutes=FLUTES,
    web_ratio: float = THESIS_WEB_RATIO,
    test_length_mm=None,
    helix_angle: float = THESIS_HELIX_ANGLE,
    point_angle: float = DEFAULT_POINT_ANGLE,
    E_GPa: float = 210.0,
    nu: float = 0.3,
    pretwist: str = "small-twist",
    mesh_size: float = DEFAULT_MESH_SIZE,
) -> KtTable:
    """K_t = (G J + pre-twist gain) / L_test of the four drills of section 5.2, against their cutting-direction K_t.

    Assumptions, none fitted to the measurement: web b = ``web_ratio`` D (the thesis's 2 mm / 13 mm);
    the helix angle of the thesis drill for all four (P = pi D / tan psi, 56 mm at 13 mm); point angle
    118 deg; E = 210 GPa, nu = 0.3; L_test = the DIN 338 flute length of each diameter
    (:data:`DIN338_FLUTE_LENGTH_MM`) unless ``test_length_mm`` gives one length [mm] or a
    {diameter_mm: length} mapping. The fixture clamps the shank and turns the tip; the shank between
    clamp and flutes is stiffer and is left out (an upper bound on the twisted fluted length is then
    the flute length itself).
    """
    from .torsion import TORSION_TESTS, shear_modulus

    br = require_positive("web_ratio", web_ratio)
    E = require_positive("E_GPa", E_GPa) * GPA
    G = shear_modulus(E, nu)
    rows = []
    for t in (t for t in TORSION_TESTS if t.direction == "cutting"):
        if test_length_mm is None:
            L_mm = DIN338_FLUTE_LENGTH_MM[t.diameter_mm]
        elif isinstance(test_length_mm, dict):
            L_mm = test_length_mm[t.diameter_mm]
        else:
            L_mm = test_length_mm
        L = require_positive("test_length_mm", L_mm) * MM
        D = t.diameter
        P = math.pi * D / math.tan(helix_angle) if helix_angle > 0 else math.inf
        for flute in flutes:
            g = dict(point_angle=point_angle, helix_angle=helix_angle) if flute == "straight-lip" else {}
            s = section_properties(D, br * D, flute, mesh_size=mesh_size, **g)
            gain = pretwist_stiffening(s, P, E, pretwist)
            rows.append(
                KtRow(
                    t.diameter_mm,
                    flute,
                    br * D / MM,
                    L / MM,
                    P / MM,
                    s.J,
                    G * s.J / L,
                    gain / L,
                    (G * s.J + gain) / L,
                    t.stiffness,
                )
            )
    return KtTable(tuple(rows), br, float(helix_angle), float(point_angle), float(nu), E, pretwist)


# --- the corrected thesis downstream: a section as the drill of chapters 2-4 (issue 14, items 4 and 6) ---

#: the drill sections compared downstream: the thesis's strip and the two flute forms
SECTIONS = ("strip",) + FLUTES
#: chapter 4's two models of the lateral stiffness and first frequency (chapters 2-3 single-plane, ch08 two-plane)
MODELS = ("single-plane", "two-plane")


@dataclass(frozen=True)
class SectionDrill:
    """A drill of one section: its :class:`~drillcore.params.Drill`, its properties and its mass per length.

    ``section`` is "strip" (the thesis's D x b strip: the stated 8.0e-12 / 357e-12 m^4 at 13 x 2 mm,
    :func:`drillcore.params.section_inertias` elsewhere, mass density D b), "circular" or "straight-lip"
    (:func:`section_properties`; I_zz = I_min, I_yy = I_max, mass density A). The root phase Phi of
    chapters 2-4 is then measured from the section's minimum principal axis (for the straight-lip
    section that axis makes ``principal_angle`` with the lips).
    """

    section: str
    drill: Drill
    properties: SectionProperties | None  #: None for the strip
    density: float  #: [kg/m^3]
    mass_per_length: float  #: [kg/m]

    @property
    def equivalent_density(self) -> float:
        """The density [kg/m^3] that gives this mass per length through the chapters' density x D x b."""
        return self.mass_per_length / self.drill.area

    def run_flags(self) -> str:
        """The papermill flags that run any chapter notebook on this section (``-p Izz_m4 .. -p Iyy_m4 ..
        -p density_kg_m3 ..``; the last makes the chapters' mass per length density D b equal to rho A)."""
        return (
            f"-p Izz_m4 {self.drill.Izz:.6e} -p Iyy_m4 {self.drill.Iyy:.6e} "
            f"-p density_kg_m3 {self.equivalent_density:.6g}"
        )


def section_drill(
    section: str,
    diameter_mm: float = 13.0,
    web_mm: float = 2.0,
    length_mm: float = 96.0,
    pitch_mm: float = 56.0,
    E_GPa: float = 210.0,
    point_angle_deg: float = 118.0,
    density_kg_m3: float = 7850.0,
    mesh_size: float = DEFAULT_MESH_SIZE,
) -> SectionDrill:
    """The drill (thesis units in) with the ``section`` of :data:`SECTIONS` (see :class:`SectionDrill`).

    The straight-lip flute takes the helix angle of the pitch, tan psi = pi D / |P| (0 untwisted), and
    ``point_angle_deg``.
    """
    if section not in SECTIONS:
        raise ValueError(f"section must be one of {SECTIONS}, got {section!r}")
    rho = require_positive("density_kg_m3", density_kg_m3)
    if section == "strip":
        d = Drill.from_thesis_units(length_mm, pitch_mm, diameter_mm, web_mm, E_GPa)
        return SectionDrill(section, d, None, rho, rho * d.area)
    geom = {"mesh_size": mesh_size}
    if section == "straight-lip":
        geom["point_angle"] = math.radians(require_positive("point_angle_deg", point_angle_deg))
    d = drill_from_section(diameter_mm, web_mm, length_mm, pitch_mm, E_GPa, section, **geom)
    geom.pop("mesh_size")
    if section == "straight-lip":
        geom["helix_angle"] = _helix(d)
    s = section_properties(d.diameter, d.web, section, mesh_size=mesh_size, **geom)
    return SectionDrill(section, d, s, rho, rho * s.area)


def _helix(drill: Drill) -> float:
    return 0.0 if math.isinf(drill.pitch) else math.atan(math.pi * drill.diameter / abs(drill.pitch))


def chapter4_parameters(sd: SectionDrill, kt: float, model: str = "single-plane", phase: float = 0.0) -> dict:
    """Chapter 4's lumped parameters (section 4.5) of a :class:`SectionDrill` with torsional stiffness ``kt``.

    ``"single-plane"``: the thesis's chain, :func:`drillcore.orbit.derived_parameters` (K_d = 1 N / the
    chapter-2 tip deflection at ``phase``, eq 4.43; omega_n of chapter 3, eq 4.45) with the section's
    mass per length. ``"two-plane"``: K_d and f1 of :mod:`drillcore.twisted` (the full inertia tensor).
    Both give K_w = K_t / r^2 - K_d (eq 4.6, r = D/2), alpha (eq 4.26), k (eq 4.27):
    :func:`drillcore.twisted.lumped_parameters`'s dict (SI), plus ``Kt_Nm_per_rad``.
    """
    from . import orbit
    from . import twisted as tw

    if model not in MODELS:
        raise ValueError(f"model must be one of {MODELS}, got {model!r}")
    d, r = sd.drill, sd.drill.diameter / 2.0
    if model == "single-plane":
        der = orbit.derived_parameters(d, kt=kt, density=sd.equivalent_density, phase=phase)
        Kd, f1 = der.Kd, der.omega_n / (2.0 * math.pi)
    else:
        Kd = tw.lateral_stiffness(d, phase, True)
        f1 = float(tw.natural_frequencies(d, sd.mass_per_length, 1, phase)[0])
    out = tw.lumped_parameters(kt, Kd, f1, r, f"{sd.section}, {model}")
    out["Kt_Nm_per_rad"] = float(kt)
    return out


def orbit_hole(
    alpha: float,
    k: float,
    omega_n: float,
    radius: float,
    rpm: float = 100.0,
    force: float = 0.2,
    lam: float = 1.0,
    revolutions: float = 2.0,
    lip_angle: float = math.pi / 2,
):
    """One chapter-4 orbit (eqs 4.40/4.41, the rest of Table 4.1: xi, delta, mu) and the hole of its last
    full revolution, cut by lips of ``radius`` [m] at ``lip_angle`` from the force (section 4.2).

    Returns (OrbitParams, OrbitResult, metrics) with metrics: ``f0`` = F/(k delta), ``max_r`` (r/delta),
    ``contact_fraction``, ``bounded``, and :func:`drillcore.orbit.hole_metrics`'s ``lobes``,
    ``oversize_m`` (mean deviation), ``ron_mz_m``, ``ron_lsc_m``, ``lobe_amplitude_m``, ``offset_m`` (SI).
    Fewer than one full revolution (an unbounded orbit) gives no hole: those entries are None.
    """
    import warnings

    from . import orbit

    p = orbit.OrbitParams(rpm=rpm, force=force, lam=lam, alpha=alpha, k=k, omega_n=omega_n)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", orbit.UnboundedOrbitWarning)  # reported by "bounded"
        res = orbit.simulate(p, require_positive("revolutions", revolutions) * p.tau_per_rev)
    m = {
        "f0": p.f0,
        "max_r": float(res.r.max()),
        "contact_fraction": float(res.contact_fraction()),
        "bounded": bool(res.bounded),
    }
    revs = orbit.revolutions(res)
    keys = ("lobes", "oversize_m", "ron_mz_m", "ron_lsc_m", "lobe_amplitude_m", "offset_m")
    if not revs:
        m.update(dict.fromkeys(keys))
        return p, res, m
    hm = orbit.hole_metrics(orbit.hole_profile(res, *revs[-1], radius=radius, lip_angle=lip_angle))
    m.update(
        zip(keys, (hm["lobes"], hm["mean_deviation"], hm["ron_mz"], hm["ron_lsc"], hm["lobe_amplitude"], hm["offset"]))
    )
    return p, res, m


def web_sweep(
    diameter: float,
    web_ratios,
    flutes=FLUTES,
    point_angle: float = DEFAULT_POINT_ANGLE,
    helix_angle: float = THESIS_HELIX_ANGLE,
    mesh_size: float = DEFAULT_MESH_SIZE,
) -> dict:
    """Section properties against web / D: {"strip" and each flute: {"area", "I_min", "I_max", "J": arrays}}.

    The strip's are the D x b rectangle's closed forms (D b^3/12, b D^3/12, the series torsion constant
    :func:`drillcore.torsion.rect_torsion_constant`); the flutes' by :func:`section_properties` (SI).
    """
    from .torsion import rect_torsion_constant

    D = require_positive("diameter", diameter)
    q = np.asarray(web_ratios, dtype=float)
    if q.ndim != 1 or q.size == 0 or not np.all((q > 0) & (q < 1)):
        raise ValueError(f"web_ratios must be a 1-D list of web / D in (0, 1), got {web_ratios!r}")
    b = q * D
    out = {
        "web_ratio": q,
        "strip": {
            "area": D * b,
            "I_min": D * b**3 / 12,
            "I_max": b * D**3 / 12,
            "J": np.array([rect_torsion_constant(D, x) for x in b]),
        },
    }
    for fl in flutes:
        g = dict(point_angle=point_angle, helix_angle=helix_angle) if fl == "straight-lip" else {}
        ss = [section_properties(D, x, fl, mesh_size=mesh_size, **g) for x in b]
        out[fl] = {n: np.array([getattr(s, n) for s in ss]) for n in ("area", "I_min", "I_max", "J")}
    return out


@dataclass(frozen=True)
class SpeedRegimes:
    """Where along the speed axis one chapter-4 parameter set leaves the hole or stays off the wall.

    ``rpm`` and ``contact`` are the swept speeds and their :func:`drillcore.regimes.classify` contact class;
    ``unbounded`` the (low, high) rpm windows of unbounded orbits and ``last_contact_rpm`` the highest speed
    at which the drill still touches the wall (or leaves the hole), both located by bisection to
    ``resolution_rpm``; no window is an empty tuple, no contact at any speed a nan ``last_contact_rpm``.
    """

    rpm: np.ndarray
    contact: tuple
    unbounded: tuple
    last_contact_rpm: float
    resolution_rpm: float


def speed_regimes(params, rpm, boundary_steps: int = 4, radius: float | None = None) -> SpeedRegimes:
    """Classify ``params`` (an :class:`~drillcore.orbit.OrbitParams`) at every speed of ``rpm`` (increasing)
    and bisect each change of contact class ``boundary_steps`` times (:func:`drillcore.regimes.sweep`,
    serial). ``radius`` is the lip radius [m] (default: the thesis drill's)."""
    from . import regimes

    rpm = np.asarray(rpm, dtype=float)
    opts = {} if radius is None else {"radius": radius}
    ds = regimes.sweep({"rpm": rpm}, base=params, progress=False, workers=1, boundary_steps=boundary_steps, **opts)
    contact = tuple(str(c) for c in ds["contact"].values)
    lo, hi = ds["boundary_low"].values, ds["boundary_high"].values
    at = ds["boundary_rpm"].values if "boundary_rpm" in ds else np.empty(0)
    edges = sorted((float(r), str(a), str(b)) for r, a, b in zip(at, lo, hi))
    windows, start = [], None
    for r, a, b in edges:
        if b == "unbounded" and a != "unbounded":
            start = r
        elif a == "unbounded" and b != "unbounded":
            windows.append((rpm[0] if start is None else start, r))
            start = None
    if start is not None:  # still unbounded at the top speed
        windows.append((start, float(rpm[-1])))
    elif not edges and contact[0] == "unbounded":  # unbounded at every speed
        windows.append((float(rpm[0]), float(rpm[-1])))
    touching = [r for r, a, b in edges if a in ("intermittent", "continuous", "unbounded") and b == "free"]
    if touching:
        last = max(touching)
    elif all(c == "free" for c in contact):
        last = math.nan  # never touches the wall over the sweep
    else:
        last = float(rpm[-1])  # still touching at the top speed
    res = float(np.max(np.diff(rpm))) / 2**boundary_steps if rpm.size > 1 else 0.0
    return SpeedRegimes(rpm, contact, tuple(windows), float(last), res)
