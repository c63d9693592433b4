"""The chapter-4 speed claims read off a regime map's row, against single runs (beyond the thesis; section 4.6.6;
notebooks/ch09_regime_maps).

On the map's F = 1 N, lambda = 1 row the class at a speed N is the class of the cell whose side of the bisected
contact-class boundary N lies on ("boundary" within a boundary's final bisection bracket: the map cannot tell,
:meth:`~drillcore.regimes.SpeedRegimes.class_at`). Each claim is also checked by :func:`~drillcore.regimes.classify` at the speeds
themselves (:func:`check_speed_claims`). Each claim is a :class:`~drillcore.repro.report.Claim` record
(:meth:`SpeedClaims.records`); reproduction bookkeeping, which :mod:`drillcore.regimes` does not import.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..orbit import OrbitParams
from ..regimes import Regime, SpeedRegimes, classify, map_row
from .report import Claim

__all__ = ["SpeedClaim", "SpeedClaims", "check_speed_claims", "SINGLE_RUN_RPM"]

#: the speeds [rpm] of the single runs: the three claims' speeds
SINGLE_RUN_RPM = (100.0, 300.0, 500.0, 1000.0, 6000.0, 7000.0, 8000.0, 9000.0, 10000.0, 18000.0, 20000.0, 25000.0)


@dataclass(frozen=True)
class SpeedClaim:
    """A chapter-4 speed claim (``key``, the thesis ``section``, ``text``): whether the map's row shows it and
    whether the single runs do."""

    key: str
    section: str
    text: str
    on_map: bool
    single_runs: bool

    @property
    def agree(self) -> bool:
        return self.on_map == self.single_runs

    def line(self) -> str:
        return (
            f"{self.text:<38s} map: {self.on_map!s:<5} single runs: {self.single_runs!s:<5} -> "
            f"{'agree' if self.agree else 'DISAGREE'}"
        )

    def claim(self) -> Claim:
        """The :class:`~drillcore.repro.report.Claim`: it holds when both the map and the single runs show it."""
        evidence = f"map row {self.on_map}, single runs {self.single_runs} ({'agree' if self.agree else 'DISAGREE'})"
        return Claim(self.key, self.section, self.text, evidence, self.on_map and self.single_runs)

    def to_record(self) -> dict:
        return {"map": self.on_map, "single_runs": self.single_runs}


@dataclass(frozen=True)
class SpeedClaims:
    """The three speed claims of chapter 4 on a map's F = 1 N row and in single runs at :data:`SINGLE_RUN_RPM`."""

    row: SpeedRegimes
    single: tuple  #: ((rpm, Regime), ...)
    claims: tuple  #: SpeedClaim, ...

    @property
    def window(self) -> tuple | None:
        return self.row.unbounded_window

    def regime(self, rpm: float) -> Regime:
        return dict(self.single)[rpm]

    def table(self) -> str:
        """The row's unbounded window and the single runs beside the map's class (the claims: :meth:`records`)."""
        r = self.row
        lines = [
            f"F = 1 N, lambda = 1 row: unbounded {r.band_text('unbounded')} rpm; sensitive zone "
            f"{r.band_text('sensitive')} rpm (edges as bracket middle ± half-bracket, an edge to a sensitive band as the swept speeds enclosing it)",
            f"{'speed [rpm]':>11s} {'map':>13s} {'single run':>13s} {'lobes':>6s} {'whirl':>9s}",
        ]
        for N, g in self.single:
            lines.append(f"{N:z11.0f} {r.class_at(N):>13s} {g.contact:>13s} {g.lobes:6d} {g.whirl:>9s}")
        return "\n".join(lines)

    def records(self) -> list[Claim]:
        """Each claim as a :class:`~drillcore.repro.report.Claim` (for :meth:`Record.claims`)."""
        return [c.claim() for c in self.claims]

    def to_record(self) -> dict:
        """{"speed_claims", "unbounded_window_rpm", "single_runs"}: the three record entries."""
        w = self.window
        return {
            "speed_claims": {c.key: c.to_record() for c in self.claims},
            "unbounded_window_rpm": None if w is None else list(w),
            "single_runs": {str(N): {"contact": g.contact, "lobes": g.lobes, "whirl": g.whirl} for N, g in self.single},
        }


def check_speed_claims(ds, base: OrbitParams | None = None) -> SpeedClaims:
    """The chapter-4 speed claims (three-lobed holes at 100-1000 rpm, an unbounded window near 7000-9000 rpm, no
    contact at 18000 rpm and above) on the row F = ``base.force`` of the rpm x force map ``ds`` and by
    :func:`~drillcore.regimes.classify` of ``base`` (default F = 1 N, lambda = 1) at each of :data:`SINGLE_RUN_RPM`."""
    base = OrbitParams(force=1.0, lam=1.0) if base is None else base
    row = map_row(ds, force=base.force)
    single = tuple((float(N), classify(base.replace(rpm=float(N)))) for N in SINGLE_RUN_RPM)
    g = dict(single)
    w = row.unbounded_window
    claims = (
        SpeedClaim(
            "9-three-lobes-100-1000",
            "4.6.6.1",
            "three-lobed holes at 100-1000 rpm",
            bool(np.all(row.lobes[row.between(100.0, 1000.0)] == 3)),
            all(g[N].lobes == 3 for N in (100.0, 300.0, 500.0, 1000.0)),
        ),
        SpeedClaim(
            "9-unbounded-window-7000-9000",
            "4.6.6",
            "unbounded window near 7000-9000 rpm",
            w is not None and w[0] < 8000.0 < w[1],
            all(g[N].contact == "unbounded" for N in (7000.0, 8000.0, 9000.0)),
        ),
        SpeedClaim(
            "9-no-contact-above-18000",
            "4.6.6.3",
            "no contact at >= 18000 rpm",
            bool(np.all(np.asarray(row.contact)[row.between(18000.0)] == "free")),
            all(g[N].contact == "free" for N in (18000.0, 20000.0, 25000.0)),
        ),
    )
    return SpeedClaims(row, single, claims)
