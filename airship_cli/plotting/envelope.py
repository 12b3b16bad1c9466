"""The turn-performance envelope of a sweep (`airship batch` summary): best turn against the swept key."""

from __future__ import annotations

from typing import Any

import numpy as np
from matplotlib.figure import Figure

from airship_cli.errors import InputError
from airship_cli.plotting import style
from airship_cli.plotting.loci import loci_figure, turns

_PANELS = (("max_turn_rate", "rad/s", "turn_rate", "fastest turn"),
           ("min_turn_radius", "m", "turn_radius", "tightest turn"))


def _swept_name(key: str) -> str:
    """``constraints.beta_deg`` -> ``beta``."""
    leaf = key.split(".")[-1]
    stem, _, suffix = leaf.rpartition("_")
    return stem if stem and suffix in ("deg", "rad", "mps", "m", "km", "kgpm3", "degps", "radps") else leaf


def is_batch_summary(result: Any) -> bool:
    return hasattr(result, "envelope") and hasattr(result, "tasks")


def summary_figure(summary: Any, title: str) -> tuple[str, Figure]:
    """("envelope", the turn envelope) when the sweep turns, else ("special_points", their loci)."""
    keys = [str(k) for k in np.atleast_1d(summary.attrs.get("sweep_keys", []))]
    if not keys or "sweep_values" not in summary.tasks:
        raise InputError("the batch summary holds no sweep to plot")
    if turns(summary):
        return "envelope", envelope_figure(summary, title)
    return "special_points", loci_figure(summary, title, keys, _swept_name(keys[0]))


def envelope_figure(summary: Any, title: str) -> Figure:
    """Max |turn rate| and min |turn radius| among stable feasible trims (feasible only dashed)."""
    keys = [str(k) for k in np.atleast_1d(summary.attrs.get("sweep_keys", []))]
    if not keys or "sweep_values" not in summary.tasks:
        raise InputError("the batch summary holds no sweep to plot an envelope of")
    x_si = np.asarray(summary.tasks["sweep_values"], float)[:, 0]
    x_unit = str(np.atleast_1d(summary.units.get("tasks/sweep_values", ["1"]))[0])
    ok = np.asarray(summary.tasks["status"]).astype(str) != "failed"
    order = np.argsort(x_si)
    order = order[ok[order]]
    x = style.display_values(x_si[order], x_unit)
    fig = style.new_figure(style.grid_height(2, 2))
    axes = style.grid(fig, 2, 2)
    for ax, (field, unit, name, label) in zip(axes, _PANELS, strict=True):
        best = np.abs(style.display_values(np.asarray(summary.envelope[field], float)[order], unit))
        loose = np.abs(style.display_values(np.asarray(summary.envelope[f"{field}_feasible"], float)[order], unit))
        ax.plot(x, loose, "x--", color="0.55", label="_envelope feasible trims")
        ax.plot(x, best, "o-", color=style.color(0), label="_envelope stable feasible trims")
        ax.set_xlabel(style.axis_label(_swept_name(keys[0]), x_unit))
        ax.set_ylabel(f"{label}: |{style.symbol(name)}| [{style.unit_label(unit)}]")
    fig.suptitle(f"{title}: turn envelope against {keys[0]}")
    fig.legend(handles=[axes[0].lines[1], axes[0].lines[0]],
               labels=["among stable feasible trims", "among feasible trims"], loc="lower center", ncol=2)
    return fig
