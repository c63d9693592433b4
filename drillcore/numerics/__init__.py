"""Shared numerics under the physical models: composite Gauss-Legendre quadrature and the DOP853
Runge-Kutta coefficient table (drillcore's own, cited copy)."""

from . import dop853
from .quadrature import GL_ORDER, gauss_legendre

__all__ = ["GL_ORDER", "gauss_legendre", "dop853"]
