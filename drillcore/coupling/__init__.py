"""The bending-torsion coupling of chapter 6 (sections 6.5-6.7): the chapter-4 orbit turned into the twist
theta_c = S / R (eqs 6.8-6.14) and fed to the torsional model of eq 6.11, and chapter 6's parameters derived in
the open.

Parameters -> run -> result:

* :mod:`.setup` - :class:`DrillTorsion`: the TorsionParams of eq 6.6 for a drill, each number given or derived
  (stated); :func:`chapter4_orbit`: the orbit of the coupled figures (Table 4.1 at the thesis drill, else the
  drill's section-4.5 parameters, :mod:`drillcore.lumped`).
* :mod:`.model` - :func:`simulate_coupled` -> :class:`CoupledResult` (figures 6.10-6.21), the claim of sections
  6.6-6.7 (:meth:`CoupledResult.summary`, :func:`coupling_difference`, :func:`coupling_table`).
* :mod:`.sketch` - figure 6.22 (:func:`coupling_sketch`).

It sits above :mod:`drillcore.torsion` (the torsional model) and :mod:`drillcore.orbit` (the lateral orbit).
"""

from .model import (
    COUPLED_LAYOUT,
    CoupledInputs,
    CoupledResult,
    CouplingDifference,
    CouplingSummary,
    coupling_callable,
    coupling_difference,
    coupling_table,
    coupling_twist,
    round_up_2sf,
    simulate_coupled,
)
from .setup import DrillTorsion, OrbitChoice, chapter4_orbit
from .sketch import CouplingSketch, coupling_sketch

__all__ = [
    "DrillTorsion",
    "OrbitChoice",
    "chapter4_orbit",
    "coupling_twist",
    "coupling_callable",
    "CoupledInputs",
    "CoupledResult",
    "COUPLED_LAYOUT",
    "simulate_coupled",
    "CouplingDifference",
    "coupling_difference",
    "round_up_2sf",
    "CouplingSummary",
    "coupling_table",
    "CouplingSketch",
    "coupling_sketch",
]
