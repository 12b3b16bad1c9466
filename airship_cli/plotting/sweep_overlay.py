"""The special points of an `airship batch` sweep as points of a two-parameter diagram (issue 15):
the sweep's k-th Hopf (fold, saturation) point of every task at (swept value, continuation parameter),
to lay over the curve of the same kind continued in the swept key. Pure data (SI): the figure code
draws it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from airship_cli.plotting.sweep_series import swept_name


@dataclass(frozen=True)
class SweepLocus:
    """Special points of one kind (and limit name) of a sweep: ``p2`` the swept value, ``p1`` the
    continuation parameter (both SI), one entry per point of every task that was not failed."""

    kind: str
    name: str
    p2: np.ndarray
    p1: np.ndarray


def _curve_kind(curve) -> tuple[str, str]:
    """(kind, name) of the special points a curve is made of: H, LP, or SAT with its limit."""
    if curve.kind.startswith("SAT-"):
        return "SAT", curve.kind.removeprefix("SAT-")
    return curve.kind, curve.kind


def matches(summary: Any, curve) -> bool:
    """Whether the sweep's first key is the curve's second parameter and its tasks continue in the
    curve's first (``density_kgpm3`` ~ ``density``, ``constraints.beta_deg`` ~ ``beta_target``)."""
    keys = [str(k) for k in np.atleast_1d(summary.attrs.get("sweep_keys", []))]
    if not keys or "sweep_values" not in summary.tasks:
        return False
    names = {str(n) for n in np.atleast_1d(summary.tasks.get("parameter_name", [])) if str(n)}
    return swept_name(keys[0]) == curve.parameter_names[1].removesuffix("_target") and \
        names == {curve.parameter_names[0]}


def sweep_locus(summary: Any, curve) -> SweepLocus | None:
    """The sweep's points of the curve's kind, or None when the sweep does not match the curve."""
    if not matches(summary, curve):
        return None
    kind, name = _curve_kind(curve)
    sp = summary.special_points
    tasks = np.asarray(sp.get("task", []), int)
    if tasks.size == 0:
        return SweepLocus(kind, name, np.zeros(0), np.zeros(0))
    kinds = np.asarray(sp["kind"]).astype(str)
    names = np.asarray(sp["name"]).astype(str)
    keep = (kinds == kind) & ((names == name) if kind == "SAT" else True)
    values = np.asarray(summary.tasks["sweep_values"], float)[:, 0]
    return SweepLocus(kind, name, values[tasks[keep]], np.asarray(sp["parameter"], float)[keep])
