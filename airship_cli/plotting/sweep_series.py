"""The tasks of a sweep over several keys as series: one per combination of the values of every key
after the first, each with its legend text (``ρ = 0.075 kg/m³``), its tasks in order of the first key."""

from __future__ import annotations

from typing import Any

import numpy as np

from airship_cli.plotting import style


def swept_name(key: str) -> str:
    """``constraints.beta_deg`` -> ``beta``."""
    leaf = key.split(".")[-1]
    stem, _, suffix = leaf.rpartition("_")
    return stem if stem and suffix in ("deg", "rad", "mps", "m", "km", "kgpm3", "degps", "radps") else leaf


def _value_text(key: str, value_si: float, si_unit: str) -> str:
    shown = float(style.display_values([value_si], si_unit)[0])
    unit = style.unit_label(si_unit)
    return f"{style.symbol(swept_name(key))} = {shown:g}" + ("" if unit == "-" else f" {unit}")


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
