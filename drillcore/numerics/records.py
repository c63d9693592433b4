"""The results-record protocol's plumbing: a JSON-safe copy of a value, and the record of a dataclass.

Every result class of drillcore writes itself into a results record with ``to_record()``; most build
it by hand (the quantities a reader looks up, in SI with their unit in the key). :func:`fields_record`
is the default for the rest: every field, nested results by their own ``to_record``, arrays as lists.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

__all__ = ["plain", "fields_record"]


def plain(value):
    """JSON-safe copy of numpy scalars/arrays, tuples and nested dicts (a non-finite float as its repr,
    an object with ``to_record`` by its record, a dataclass by its fields)."""
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return plain(value.tolist())
    if isinstance(value, (np.bool_, bool)):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, (np.floating, float)):
        v = float(value)
        return v if math.isfinite(v) else repr(v)
    if isinstance(value, (np.complexfloating, complex)):
        return {"re": plain(value.real), "im": plain(value.imag)}
    if hasattr(value, "to_record"):
        return plain(value.to_record())
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return fields_record(value)
    return value


def fields_record(obj, skip: tuple = ()) -> dict:
    """The record of a dataclass instance: {field: plain(value)} for every field not in ``skip``."""
    return {f.name: plain(getattr(obj, f.name)) for f in dataclasses.fields(obj) if f.name not in skip}
