"""The maps of the chapter-9 notebook and of `make maps`: the drill-stiffness bases, the grids, the panels."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..lumped import lumped_parameters
from ..numerics.axes import axes_row_or_new
from ..orbit import OrbitParams
from ..params import THESIS_DRILL, Drill, require_int
from .bands import CONTACT_COLORS, map_row
from .steady import CONTACT_CLASSES, WHIRL_CLASSES
from .store import open_store
from .sweeps import sweep

__all__ = [
    "stiffness_base",
    "standard_maps",
    "RegimeMap",
    "ForceMapSummary",
    "load_map",
    "plot_panel",
    "MapAxis",
    "AXES",
    "PANELS",
    "CONTACT_COLORS",
    "WHIRL_COLORS",
]

#: colours of the whirl classes (WHIRL_CLASSES order; the contact classes': bands.CONTACT_COLORS)
WHIRL_COLORS = ("#4c78a8", "#e45756", "#dddddd", "#888888")
#: the four panels of a map: (variable, title); "ron" is the minimum-zone out-of-roundness
PANELS = (
    ("contact", "contact class"),
    ("lobes", "lobes of the hole"),
    ("ron", "out-of-roundness (minimum zone)"),
    ("whirl", "whirl"),
)


def stiffness_base(
    model: str, drill: Drill | None = None, phase: float = 0.0, kt: float | None = None, **fields
) -> OrbitParams:
    """Table 4.1's OrbitParams with alpha, k and omega_n of the drill's lumped model (section 4.5,
    :func:`drillcore.lumped.lumped_parameters`: K_d and f_1 in the ``model`` 'single-plane' (chapters 2 and 3) or
    'two-plane' (:mod:`drillcore.twisted`); ``kt`` [N m/rad], else measured at a tested diameter or the chapter-5
    fit; default the thesis drill). ``fields`` set other OrbitParams fields."""
    lp = lumped_parameters(THESIS_DRILL if drill is None else drill, kt, model, phase)
    return OrbitParams.from_lumped(lp, **fields)


def standard_maps(
    n_rpm: int = 100,
    n_other: int = 100,
    n_model: int | None = None,
    n_force: int | None = None,
    drill: Drill | None = None,
    kt: float | None = None,
) -> dict:
    """{name: (grid, base, caption)} of the chapter-9 maps: rpm 100-25000 (geometric) against the force
    0.1-3 N (geometric, lambda = 1), lambda 0-5 (F = 1 N), the clearance 10-100 um (geometric) and the
    friction 0-0.5 (F = 1 N, lambda = 1: the speed sweep's case), and rpm x force with the single-plane and the
    two-plane stiffness (:func:`stiffness_base`; ``n_model`` force values, default ``n_other``; ``n_force`` that
    of the rpm x force map, default ``n_other``). Each second
    axis also holds the thesis's value (F = 1 N, lambda = 1, delta = 40 um, mu = 0.25), so the chapter-4 speed
    sweep is a row of every map (n_other + 1 values). At a ``drill`` (and ``kt``) of your own, Table 4.1's alpha,
    k and omega_n, which belong to the thesis drill, are replaced in every map by the drill's single-plane lumped
    model, and the two model maps are the drill's."""
    n_rpm, n_other = require_int("n_rpm", n_rpm, minimum=2), require_int("n_other", n_other, minimum=2)
    n_model = n_other if n_model is None else require_int("n_model", n_model, minimum=2)
    n_force = n_other if n_force is None else require_int("n_force", n_force, minimum=2)
    rpm = np.geomspace(100.0, 25000.0, n_rpm)

    def axis(values, thesis):
        return np.union1d(values, [thesis])

    single = lumped_parameters(THESIS_DRILL if drill is None else drill, kt, "single-plane")
    own = {} if drill is None else single.orbit_fields()  # at the thesis drill: Table 4.1
    case = OrbitParams(force=1.0, lam=1.0, **own)  # the speed sweep's case; Table 4.1 (or the drill's) for the rest
    force = axis(np.geomspace(0.1, 3.0, n_force), case.force)
    force_m = axis(np.geomspace(0.1, 3.0, n_model), case.force)
    return {
        "rpm_force": ({"rpm": rpm, "force": force}, OrbitParams(lam=1.0, **own), "rpm x force, lambda = 1"),
        "rpm_lam": ({"rpm": rpm, "lam": axis(np.linspace(0.0, 5.0, n_other), case.lam)}, case, "rpm x lambda, F = 1 N"),
        "rpm_delta": (
            {"rpm": rpm, "delta": axis(np.geomspace(10e-6, 100e-6, n_other), case.delta)},
            case,
            "rpm x clearance, F = 1 N, lambda = 1",
        ),
        "rpm_mu": (
            {"rpm": rpm, "mu": axis(np.linspace(0.0, 0.5, n_other), case.mu)},
            case,
            "rpm x friction, F = 1 N, lambda = 1",
        ),
        "rpm_force_single": (
            {"rpm": rpm, "force": force_m},
            OrbitParams.from_lumped(single, lam=1.0),  # as stiffness_base("single-plane", drill, kt=kt)
            "rpm x force, single-plane K_d, omega_n",
        ),
        "rpm_force_two": (
            {"rpm": rpm, "force": force_m},
            stiffness_base("two-plane", drill, kt=kt, lam=1.0),
            "rpm x force, two-plane K_d, omega_n",
        ),
    }


@dataclass(frozen=True)
class MapAxis:
    """How a map's second axis is drawn: its label, scale and the factor from SI to the drawn unit."""

    label: str
    scale: str = "linear"
    factor: float = 1.0


#: the second axes of the chapter-9 maps
AXES = {
    "force": MapAxis("imbalance force F [N]", "log"),
    "lam": MapAxis("modulation λ"),
    "delta": MapAxis("radial clearance δ [µm]", "log", 1e6),
    "mu": MapAxis("friction μ"),
}


def plot_panel(ax, ds, var: str, title: str, y: str | None = None):
    """Draw one panel of the map ``ds`` (a :func:`sweep` dataset over rpm x ``y``) on ``ax``: ``var`` 'contact'
    or 'whirl' (classes, with a legend of those present; 'sensitive' cells: a verdict rounding can flip), 'lobes'
    (-2: sensitive, -1: no hole, 0: round) or 'ron' (minimum-zone out-of-roundness, um, logarithmic), and the
    bisected contact-class boundaries as black dots."""
    import matplotlib.colors as mcolors
    from matplotlib import colormaps
    from matplotlib.patches import Rectangle

    y = ds.contact.dims[1] if y is None else y
    yax = AXES[y]
    x, yy = ds.rpm.values, ds[y].values * yax.factor
    if var in ("contact", "whirl"):
        classes = CONTACT_CLASSES if var == "contact" else WHIRL_CLASSES
        cols = list(CONTACT_COLORS if var == "contact" else WHIRL_COLORS)
        code = np.vectorize(classes.index)(ds[var].values)
        ax.pcolormesh(
            x, yy, code.T, shading="nearest", cmap=mcolors.ListedColormap(cols), vmin=-0.5, vmax=len(classes) - 0.5
        )
        used = sorted(set(code.ravel()))
        ax.legend(
            handles=[Rectangle((0, 0), 1, 1, color=cols[i]) for i in used],
            labels=[classes[i] for i in used],
            fontsize=6,
            loc="upper left",
        )
    elif var == "lobes":
        cmap = mcolors.ListedColormap(["#b07cc6", "#7a1f1f", *colormaps["tab10"].colors[:9]])  # -2, -1, 0..8
        m = ax.pcolormesh(x, yy, ds.lobes.values.T, shading="nearest", cmap=cmap, vmin=-2.5, vmax=8.5)
        bar = ax.figure.colorbar(m, ax=ax, ticks=range(-2, 9))
        bar.ax.set_yticklabels(["sensitive", "no hole", "round", *map(str, range(1, 9))], fontsize=6)
    elif var == "ron":
        ron = ds.out_of_roundness_m.values.T * 1e6
        m = ax.pcolormesh(
            x,
            yy,
            np.where(ron > 0, ron, np.nan),
            shading="nearest",
            cmap="viridis",
            norm=mcolors.LogNorm(vmin=1e-3, vmax=100.0),
        )
        ax.figure.colorbar(m, ax=ax, label="µm")
    else:
        raise ValueError(f"var must be one of 'contact', 'lobes', 'ron', 'whirl', got {var!r}")
    b = ds.boundary_field.values == "contact"
    ax.plot(ds["boundary_rpm"].values[b], ds[f"boundary_{y}"].values[b] * yax.factor, ".", color="k", ms=2)
    ax.set_xscale("log")
    ax.set_yscale(yax.scale)
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("spindle speed N [rpm]")
    return ax


@dataclass(frozen=True)
class ForceMapSummary:
    """What an rpm x force map says of its drill: the unbounded cells' speed range at 1 N (None: none), the least
    force [N] touching the wall at the lowest speed (None: none), the share of each contact class."""

    unbounded_rpm_at_1N: tuple | None
    least_contact_force_at_100rpm_N: float | None
    shares: tuple  #: share of each class of CONTACT_CLASSES, in that order

    def to_record(self) -> dict:
        u = self.unbounded_rpm_at_1N
        return {
            "unbounded_rpm_at_1N": None if u is None else list(u),
            "least_contact_force_at_100rpm_N": self.least_contact_force_at_100rpm_N,
            "share": dict(zip(CONTACT_CLASSES, self.shares)),
        }

    def line(self, label: str) -> str:
        """One line: the unbounded cells' speeds at 1 N, the least force touching the wall, the class shares (cell
        values of the map's grid, printed to the grid's own digits)."""
        m, u, f = self.to_record(), self.unbounded_rpm_at_1N, self.least_contact_force_at_100rpm_N
        return (
            f"{label:<13s} unbounded cells at 1 N: {'none' if u is None else f'{u[0]:z.0f}-{u[1]:z.0f}'} rpm; least "
            f"force touching the wall at 100 rpm: {'none' if f is None else f'{f:z.3g}'} N; shares "
            + ", ".join(f"{c} {v:z.0%}" for c, v in m["share"].items() if v)
        )


@dataclass(frozen=True)
class RegimeMap:
    """One regime map: the :func:`sweep` dataset over rpm x a second OrbitParams field, where it came from
    ("make maps": a complete store; "computed here") and how long that took [s]."""

    name: str
    dataset: object  #: xarray.Dataset of :func:`sweep`
    caption: str
    source: str
    wall_s: float

    @property
    def y(self) -> str:
        """The second axis (an OrbitParams field)."""
        return self.dataset.contact.dims[1]

    @property
    def shape(self) -> tuple:
        return tuple(self.dataset.contact.shape)

    @property
    def n_boundary(self) -> int:
        return int(self.dataset.sizes["boundary"])

    @property
    def note(self) -> str:
        """The figure note's start: the map's size and source."""
        return f"{self.shape[0]} x {self.shape[1]} orbits ({self.source}); "

    def counts(self) -> dict:
        """{contact class: number of cells}."""
        return {c: int((self.dataset.contact == c).sum()) for c in CONTACT_CLASSES}

    def to_record(self) -> dict:
        return {
            "shape": list(self.shape),
            "source": self.source,
            "n_boundary": self.n_boundary,
            "classes": self.counts(),
        }

    def line(self) -> str:
        shape = " x ".join(str(n) for n in self.shape)
        return (
            f"{self.name:<17s} {shape:>8s} orbits, {self.n_boundary:4d} boundary points, {self.source:<13s} "
            f"{self.wall_s:z6.1f} s   {self.caption}"
        )

    def plot_panels(self, axs=None, panels=PANELS, marks=None):
        """Draw ``panels`` ((variable, title) pairs: :func:`plot_panel`) on ``axs``, each with the second axis's
        label and ``marks``, (on, off) lists of (rpm, y) points in the drawn units: crosses on the map's plane,
        open circles off it (e.g. :func:`drillcore.repro.ch04_cases.thesis_marks`, the thesis's cases)."""
        axs = axes_row_or_new(axs, len(panels))
        on, off = ([], []) if marks is None else marks
        for ax, (var, title) in zip(axs, panels):
            plot_panel(ax, self.dataset, var, title, self.y)
            ax.set_ylabel(AXES[self.y].label)
            if on:
                ax.plot(*np.array(on).T, "x", color="crimson", ms=6, mew=1.5)
            if off:
                ax.plot(*np.array(off).T, "o", mfc="none", color="crimson", ms=5)
        return axs

    def row(self, **at):
        """The :class:`~drillcore.regimes.bands.SpeedRegimes` of the row nearest ``at`` (e.g. force=1.0)."""
        return map_row(self.dataset, **at)

    def force_summary(self) -> ForceMapSummary:
        """:class:`ForceMapSummary` of an rpm x force map."""
        if self.y != "force":
            raise ValueError(f"force_summary needs an rpm x force map, got rpm x {self.y}")
        d = self.dataset
        r = self.row(force=1.0)
        u = r.rpm[np.asarray(r.contact) == "unbounded"]
        touch = d.contact.values != "free"
        return ForceMapSummary(
            (float(u.min()), float(u.max())) if u.size else None,
            float(d.force.values[touch[0]].min()) if touch[0].any() else None,
            tuple(float((d.contact == c).mean()) for c in CONTACT_CLASSES),
        )


def load_map(name: str, grid: dict, base: OrbitParams, caption: str = "", store=None, **options) -> RegimeMap:
    """The map ``name`` over ``grid`` at ``base``: read from the zarr ``store`` when it holds the complete sweep
    (source "make maps"), else swept here (:func:`sweep` with ``options``, no progress bar; "computed here")."""
    t0 = time.perf_counter()
    try:
        if store is None:
            raise ValueError("no store")
        ds, source = open_store(store), "make maps"
    except ValueError:
        ds, source = sweep(grid, base, progress=False, **options), "computed here"
    return RegimeMap(name, ds, caption, source, time.perf_counter() - t0)
