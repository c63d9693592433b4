"""The axes a result draws on: the ones given, else a new figure's (the result protocol, docs/architecture.md).

Every result of drillcore draws with ``plot(ax=None, ...)`` or ``plot_<what>(ax=None, ...)``: the axes first, and
when they are left out the result makes its own figure (matplotlib's current style) and draws there, so
``result.plot()`` works in a notebook as it is.
"""

from __future__ import annotations

__all__ = ["axes_or_new", "axes_row_or_new", "axes_grid_or_new"]


def _pyplot():
    import matplotlib.pyplot as plt  # deferred for import time: the physics imports without loading matplotlib

    return plt


def axes_or_new(ax=None, projection: str | None = None):
    """``ax``, or the axes of a new figure (``projection`` '3d' for a 3-D one) when ``ax`` is None."""
    return ax if ax is not None else _pyplot().figure().add_subplot(projection=projection)


def axes_row_or_new(axs=None, n: int = 2):
    """``axs`` (a sequence of ``n`` axes), or ``n`` axes side by side on a new figure when ``axs`` is None."""
    if axs is not None:
        return axs
    fig = _pyplot().figure(figsize=(4.0 * n, 3.6))
    return [fig.add_subplot(1, n, k + 1) for k in range(n)]


def axes_grid_or_new(axs=None, nrows: int = 2, ncols: int = 2):
    """``axs`` (a 2-D array of axes), or an ``nrows`` x ``ncols`` array of axes on a new figure when None."""
    if axs is not None:
        return axs
    _, grid = _pyplot().subplots(nrows, ncols, figsize=(4.0 * ncols, 3.2 * nrows), squeeze=False)
    return grid
