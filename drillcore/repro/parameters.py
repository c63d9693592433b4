"""The kinds of papermill parameter: :class:`Param` (a name with its unit, the thesis default, what is allowed)
and its constructors.

:mod:`drillcore.repro.specs` builds every notebook's parameters from these (and re-exports them).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "Param",
    "number",
    "integer",
    "flag",
    "choice",
    "text",
    "table",
    "as_typed",
    "renamed",
    "SAME_RTOL",
    "same_value",
]

_KINDS = ("number", "integer", "flag", "choice", "text", "table")


@dataclass(frozen=True)
class Param:
    """One papermill parameter: its name (with its unit), thesis default and what values are allowed.

    ``kind`` is one of number, integer, flag, choice, text, table (a list of rows of numbers).
    A number is bounded by ``gt``/``ge``/``lt``/``le``; ``inf`` admits +-inf, ``none`` admits None
    (with ``none_means`` saying what None stands for), ``nonzero`` excludes 0. ``neutral`` marks a
    parameter that changes no output file or number (display only): it does not make a run "yours".
    ``aliases`` are its old names: still accepted for one release, with a ``DeprecationWarning``.
    """

    name: str
    default: object
    kind: str = "number"
    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    inf: bool = False
    none: bool = False
    nonzero: bool = False
    choices: tuple = ()
    neutral: bool = False
    doc: str = ""
    columns: tuple = ()  #: a table's columns: one Param per entry of a row (names like "rpm")
    rows: int | None = None  #: a table's number of rows, when fixed
    aliases: tuple = ()  #: old names, accepted with a DeprecationWarning (one release)

    def __post_init__(self):
        if self.kind not in _KINDS:
            raise ValueError(f"kind must be one of {_KINDS}, got {self.kind!r}")

    # -- checking one value -------------------------------------------------------------------
    def allowed(self) -> str:
        """What this parameter accepts, in words (used in the error messages)."""
        if self.kind == "flag":
            return "True or False"
        if self.kind == "choice":
            return "one of " + ", ".join(repr(c) for c in self.choices)
        if self.kind == "text":
            return "a text"
        if self.kind == "table":
            return "a list of rows of numbers"
        parts = [
            f"> {as_typed(self.gt)}" if self.gt is not None else None,
            f">= {as_typed(self.ge)}" if self.ge is not None else None,
            f"< {as_typed(self.lt)}" if self.lt is not None else None,
            f"<= {as_typed(self.le)}" if self.le is not None else None,
            "not 0" if self.nonzero else None,
        ]
        what = "an integer" if self.kind == "integer" else "a number"
        bounds = " and ".join(p for p in parts if p)
        extra = [e for e in ("inf" if self.inf else None, "None" if self.none else None) if e]
        return what + (f" {bounds}" if bounds else "") + (f" (or {' or '.join(extra)})" if extra else "")

    def check(self, value):
        """``value`` as the checked Python value, or ValueError naming the parameter and what is allowed."""
        n = self.name
        if value is None:
            if self.none:
                return None
            raise ValueError(f"{n} must be {self.allowed()}, got None")
        if self.kind == "flag":
            if isinstance(value, (bool, np.bool_)):
                return bool(value)
            raise ValueError(f"{n} must be True or False, got {value!r}")
        if self.kind == "choice":
            if isinstance(value, str) and value in self.choices:
                return value
            raise ValueError(f"{n} must be {self.allowed()}, got {value!r}")
        if self.kind == "text":
            if isinstance(value, str):
                return value
            raise ValueError(f"{n} must be a text, got {value!r}")
        if self.kind == "table":
            return self._check_table(value)
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
            raise ValueError(f"{n} must be {'an integer' if self.kind == 'integer' else 'a number'}, got {value!r}")
        v = float(value)
        if math.isnan(v):
            raise ValueError(f"{n} must be {self.allowed()}, got {value!r}")
        if math.isinf(v) and not self.inf:
            raise ValueError(f"{n} must be finite, got {value!r}")
        if self.kind == "integer":
            if not v.is_integer():
                raise ValueError(f"{n} must be an integer, got {value!r}")
        for bound, ok, op in (
            (self.gt, lambda b: v > b, ">"),
            (self.ge, lambda b: v >= b, ">="),
            (self.lt, lambda b: v < b, "<"),
            (self.le, lambda b: v <= b, "<="),
        ):
            if bound is not None and not ok(bound):
                raise ValueError(f"{n} must be {op} {as_typed(bound)}, got {as_typed(value)}")
        if self.nonzero and v == 0.0:
            raise ValueError(f"{n} must be non-zero, got {as_typed(value)}")
        return int(v) if self.kind == "integer" else v

    def _check_table(self, value):
        shape = f"{self.rows} " if self.rows else ""
        cols = ", ".join(c.name for c in self.columns) if self.columns else "numbers"
        what = f"a list of {shape}[{cols}] rows"
        if not isinstance(value, (list, tuple)) or not value or (self.rows and len(value) != self.rows):
            raise ValueError(f"{self.name} must be {what}, got {value!r}")
        rows = []
        for row in value:
            if not isinstance(row, (list, tuple)) or (self.columns and len(row) != len(self.columns)):
                raise ValueError(f"{self.name} must be {what}, got the row {row!r}")
            if not self.columns and not all(
                isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in row
            ):
                raise ValueError(f"{self.name} must be a list of rows of finite numbers, got the row {row!r}")
            out = []
            for col, x in zip(self.columns, row) if self.columns else ():
                try:
                    out.append(col.check(x))
                except ValueError as e:
                    raise ValueError(f"{self.name} {e} in the row {row!r}") from None
            rows.append(out if self.columns else [float(x) for x in row])
        return rows


def as_typed(x) -> str:
    """A number as the user typed it: 80 not 80.0, 0.04 not 4e-02."""
    if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
        return str(int(x))
    try:
        v = float(x)
    except (TypeError, ValueError):
        return repr(x)
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return f"{v:zg}" if v.is_integer() or abs(v) >= 1e-3 else f"{v:z.6g}"


def number(name, default, **kw) -> Param:
    """A real parameter (``gt``, ``ge``, ``lt``, ``le``, ``inf``, ``none``, ``nonzero``)."""
    return Param(name, default, "number", **kw)


def integer(name, default, **kw) -> Param:
    """An integer parameter (a float with an integer value is accepted)."""
    return Param(name, default, "integer", **kw)


def flag(name, default, **kw) -> Param:
    return Param(name, default, "flag", **kw)


def choice(name, default, choices, **kw) -> Param:
    return Param(name, default, "choice", choices=tuple(choices), **kw)


def text(name, default, **kw) -> Param:
    return Param(name, default, "text", **kw)


def table(name, default, **kw) -> Param:
    return Param(name, default, "table", **kw)


def renamed(p: Param, *old: str) -> Param:
    """``p`` still accepting its old names ``old`` (with a DeprecationWarning, for one release)."""
    return dataclasses.replace(p, aliases=p.aliases + old)


#: two parameter values within this relative distance are the same value: 0.2 typed and 0.2 computed as
#: 1 - 0.8, or a value read back from a record, are one parameter, whatever the last bits of the arithmetic
SAME_RTOL = 1e-12


def same_value(a, b) -> bool:
    """Whether parameter value ``a`` is ``b`` (the thesis's): numbers within :data:`SAME_RTOL` of each other
    (relative), lists and tuples element by element, anything else by ``==`` (a bool is not a number here)."""
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(same_value(x, y) for x, y in zip(a, b))
    numbers = [isinstance(x, (int, float)) and not isinstance(x, bool) for x in (a, b)]
    if all(numbers):
        a, b = float(a), float(b)
        return a == b or abs(a - b) <= SAME_RTOL * max(abs(a), abs(b))
    if any(numbers) and any(isinstance(x, bool) for x in (a, b)):
        return False
    return a == b
