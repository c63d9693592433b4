"""Figure 6.1 redrawn from the model: the drill's torsional spring K_t and the work's K_c in parallel, engaged in
the cutting direction (figure 6.22, the coupling's, is :mod:`drillcore.coupling.sketch`)."""

from __future__ import annotations

import numpy as np

__all__ = ["zigzag", "plot_spring_schematic"]


def zigzag(x0: float, x1: float, y: float, n: int = 8, amp: float = 0.12):
    """(x, y) of a spring drawn as a zigzag of ``n`` turns from x0 to x1 at height y."""
    xs = np.linspace(x0, x1, 2 * n + 1)
    ys = y + amp * np.array([0] + [(-1) ** k for k in range(2 * n - 1)] + [0])
    return xs, ys


def plot_spring_schematic(ax, kt: float, kc: float) -> None:
    """Figure 6.1: spindle - K_t (drill) - tip inertia J - K_c (work, engaged on pi < omega t <= 2 pi)."""
    import matplotlib.patches as mpatches

    ax.add_patch(mpatches.Rectangle((-0.35, -1.3), 0.35, 2.6, hatch="///", fill=False, ec="0.3"))
    ax.text(-0.18, 1.45, "spindle", ha="center")
    ax.plot(*zigzag(0.0, 2.6, 0.55), color="tab:blue")
    ax.text(1.3, 0.8, f"K_t = {kt:z.1f} Nm/rad (drill)", ha="center", color="tab:blue")
    ax.add_patch(mpatches.FancyBboxPatch((2.6, -0.6), 0.7, 1.6, boxstyle="round,pad=0.02", fc="0.85", ec="k"))
    ax.text(2.95, 0.2, "J", ha="center", va="center", fontsize=12)
    ax.text(2.95, -0.85, "drill tip", ha="center", fontsize=8)
    ax.plot(*zigzag(3.3, 5.2, -0.35), color="tab:red")
    ax.plot([5.2, 5.45], [-0.35, -0.35], color="tab:red")
    ax.add_patch(mpatches.Rectangle((5.55, -1.3), 0.35, 2.6, hatch="\\\\\\", fill=False, ec="0.3"))
    ax.plot([5.45, 5.45], [-0.6, -0.1], color="tab:red", lw=2)
    ax.text(5.72, 1.45, "work", ha="center")
    ax.text(4.25, -0.05, f"K_c = {kc:z.1f} Nm/rad", ha="center", color="tab:red")
    ax.text(
        4.2, -1.15, "engaged only in the cutting direction\n(π < ωt ≤ 2π)", ha="center", fontsize=7.5, color="tab:red"
    )
    ax.annotate("", xy=(3.5, 1.2), xytext=(2.4, 1.2), arrowprops=dict(arrowstyle="->", color="k"))
    ax.text(2.95, 1.3, "θ", ha="center")
    ax.set_xlim(-0.6, 6.2)
    ax.set_ylim(-1.7, 1.8)
    ax.set_aspect("equal")
    ax.axis("off")
