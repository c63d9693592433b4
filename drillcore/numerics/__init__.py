"""Shared numerics under the physical models: composite Gauss-Legendre quadrature, the DOP853
Runge-Kutta coefficient table (drillcore's own, cited copy) and the fourth-order Magnus step."""

from . import dop853, magnus
from .magnus import ForcedOscillator, magnus_steps
from .quadrature import GL_ORDER, gauss_legendre

__all__ = ["GL_ORDER", "gauss_legendre", "dop853", "magnus", "ForcedOscillator", "magnus_steps"]
