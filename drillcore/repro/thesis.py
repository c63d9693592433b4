"""The thesis's figure list and stated numbers, as package data.

``drillcore/repro/data/figures.tsv`` and ``numbers.tsv`` are copies of the facts taken
from the thesis (every figure with its caption and kind; every number the text
states). They are references for checks only: no thesis number is an output.
"""

from __future__ import annotations

import csv
import re
from functools import lru_cache
from importlib import resources

__all__ = ["read_tsv", "figures", "numbers", "caption", "value"]


def read_tsv(name: str) -> list[dict]:
    text = resources.files("drillcore.repro").joinpath("data", name).read_text(encoding="utf-8")
    return list(csv.DictReader(text.splitlines(), delimiter="\t"))


@lru_cache(maxsize=None)
def figures() -> dict[str, dict]:
    """All 179 thesis figures keyed by number ('2.18', '4.85.1'): chapter, kind, caption, notes."""
    return {row["figure"]: row for row in read_tsv("figures.tsv")}


@lru_cache(maxsize=None)
def numbers() -> dict[str, dict]:
    """Every checkable number the thesis states, keyed by id ('fig2.6', '4.43', ...)."""
    return {row["id"]: row for row in read_tsv("numbers.tsv")}


def caption(number: str) -> str:
    """The thesis caption of figure ``number``; ValueError if the thesis has no such figure."""
    try:
        return figures()[number]["caption"]
    except KeyError:
        raise ValueError(f"figure number {number!r} is not in the thesis's figure list") from None


_FLOAT = re.compile(r"[-+]?\d*\.?\d+(?:[eE][-+]?\d+)?")


def value(number_id: str, index: int = 0) -> float:
    """The ``index``-th numeric value of numbers.tsv entry ``number_id``.

    Most entries hold one number ('-2.6921e-5'); some hold several ('72 / 112',
    '0.2 - 3.0', '5.6992 Nm/deg = 326.529'): ``index`` picks one, in the order written.
    """
    try:
        raw = numbers()[number_id]["value"]
    except KeyError:
        raise ValueError(f"number id {number_id!r} is not in numbers.tsv") from None
    found = _FLOAT.findall(raw.replace(" - ", " "))
    if not found:
        raise ValueError(f"numbers.tsv entry {number_id!r} has no numeric value: {raw!r}")
    try:
        return float(found[index])
    except IndexError:
        raise ValueError(
            f"numbers.tsv entry {number_id!r} has {len(found)} values, not index {index}: {raw!r}"
        ) from None
