"""The tasks of a sweep over several keys as series: one per combination of the values of every key
after the first, each with its legend text (``ρ = 0.075 kg/m³``), its tasks in order of the first key."""

from __future__ import annotations

from typing import Any

import numpy as np

from airship_cli.plotting import style
from airship_cli.units import DIMENSIONS, UNITS, Unit, dimension_of


def swept_name(key: str) -> str:
    """``constraints.beta_deg`` -> ``beta``."""
    leaf = key.split(".")[-1]
    stem, _, suffix = leaf.rpartition("_")
    return stem if stem and suffix in ("deg", "rad", "mps", "m", "km", "kgpm3", "degps", "radps") else leaf


def key_unit(key: str, si_unit: str) -> Unit | None:
    """The unit the sweep file gives ``key`` in (``condition.altitude_km``: km), when it is one of
    the unit suffixes of that quantity's dimension; None: the default display unit (radians are
    shown in degrees, as everywhere people read)."""
    suffix = key.split(".")[-1].rpartition("_")[2]
    try:
        allowed = DIMENSIONS[dimension_of(si_unit)][1]
    except (KeyError, ValueError):
        return None
    if suffix not in allowed or suffix in ("rad", "radps", ""):
        return None
    return UNITS[suffix]


def key_values(key: str, values_si, si_unit: str) -> tuple[np.ndarray, str]:
    """(values, unit label) of a swept key as people read it: in the sweep file's own unit."""
    unit = key_unit(key, si_unit)
    if unit is None:
        return style.display_values(values_si, si_unit), style.unit_label(si_unit)
    return np.asarray(values_si, dtype=float) / unit.to_si, style.unit_label(si_unit if unit.to_si == 1.0 else
                                                                             unit.label)


def key_axis_label(key: str, si_unit: str) -> str:
    """``h [km]``: the swept key's symbol and the unit the sweep file gives it in."""
    return style.axis_label(swept_name(key), si_unit, unit=key_values(key, [0.0], si_unit)[1])


def _value_text(key: str, value_si: float, si_unit: str) -> str:
    values, unit = key_values(key, [value_si], si_unit)
    return f"{style.symbol(swept_name(key))} = {float(values[0]):g}" + ("" if unit == "-" else f" {unit}")


def sweep_series(summary: Any, keep: np.ndarray) -> list[tuple[str, np.ndarray]]:
    """(legend text, task rows sorted by the first key) per combination of the further keys' values,
    of the tasks where ``keep`` is true; one series with an empty text for a sweep over one key."""
    keys = [str(k) for k in np.atleast_1d(summary.attrs.get("sweep_keys", []))]
    values = np.atleast_2d(np.asarray(summary.tasks["sweep_values"], float))
    units = [str(u) for u in np.atleast_1d(summary.units.get("tasks/sweep_values", ["1"] * len(keys)))]
    rows = np.flatnonzero(keep)
    if values.shape[1] < 2:
        return [("", rows[np.argsort(values[rows, 0], kind="stable")])]
    out = []
    for combo in np.unique(values[rows, 1:], axis=0):
        group = rows[np.all(values[rows, 1:] == combo, axis=1)]
        text = ", ".join(_value_text(k, v, u) for k, v, u in zip(keys[1:], combo, units[1:], strict=False))
        out.append((text, group[np.argsort(values[group, 0], kind="stable")]))
    return out
