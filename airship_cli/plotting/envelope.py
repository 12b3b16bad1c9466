"""The turn-performance envelope of a sweep (`airship batch` summary): best turn against the swept key."""

from __future__ import annotations

from typing import Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from airship_cli.errors import InputError
from airship_cli.plotting import style
from airship_cli.plotting.loci import loci_figure, turns
from airship_cli.plotting.sweep_series import key_axis_label, key_values, sweep_series, swept_name

_PANELS = (("max_turn_rate", "rad/s", "turn_rate", "fastest turn"),
           ("min_turn_radius", "m", "turn_radius", "tightest turn"))


def is_batch_summary(result: Any) -> bool:
    return hasattr(result, "envelope") and hasattr(result, "tasks")


def summary_figure(summary: Any, title: str) -> tuple[str, Figure]:
    """("envelope", the turn envelope) when the sweep turns, else ("special_points", their loci)."""
    keys = [str(k) for k in np.atleast_1d(summary.attrs.get("sweep_keys", []))]
    if not keys or "sweep_values" not in summary.tasks:
        raise InputError("the batch summary holds no sweep to plot")
    if turns(summary):
        return "envelope", envelope_figure(summary, title)
    return "special_points", loci_figure(summary, title, keys, swept_name(keys[0]))


def envelope_figure(summary: Any, title: str) -> Figure:
    """Max |turn rate| and min |turn radius| among stable feasible trims (feasible only dashed) against
    the first swept key; one series per value of the further keys (a sweep over β × ρ: one per ρ)."""
    keys = [str(k) for k in np.atleast_1d(summary.attrs.get("sweep_keys", []))]
    if not keys or "sweep_values" not in summary.tasks:
        raise InputError("the batch summary holds no sweep to plot an envelope of")
    x_si = np.asarray(summary.tasks["sweep_values"], float)[:, 0]
    x_unit = str(np.atleast_1d(summary.units.get("tasks/sweep_values", ["1"]))[0])
    ok = np.asarray(summary.tasks["status"]).astype(str) != "failed"
    series = sweep_series(summary, ok)
    fig = style.new_figure(style.grid_height(2, 2))
    axes = style.grid(fig, 2, 2)
    for ax, (field, unit, name, label) in zip(axes, _PANELS, strict=True):
        for i, (text, order) in enumerate(series):
            x, _ = key_values(keys[0], x_si[order], x_unit)
            best, loose = (np.abs(style.display_values(_extremes(summary, f)[order], unit))
                           for f in (field, f"{field}_feasible"))
            ax.plot(x, loose, "x--", color="0.55" if len(series) == 1 else style.color(i), alpha=1.0 if
                    len(series) == 1 else 0.45, label=f"_envelope feasible trims {text}")
            ax.plot(x, best, "o-", color=style.color(i), label=f"_envelope stable feasible trims {text}")
        _held_note(ax, summary, (field, name, unit, label), ok, key_values(keys[0], x_si[ok], x_unit)[0])
        ax.set_xlabel(key_axis_label(keys[0], x_unit))
        ax.set_ylabel(f"{label}: |{style.symbol(name)}| [{style.unit_label(unit)}]")
    fig.suptitle(f"{title}: turn envelope against {style.symbol(swept_name(keys[0]))}")   # β, not constraints.beta_deg
    if len(series) == 1:
        handles = [axes[0].lines[1], axes[0].lines[0]]
    else:   # the line styles in black here, the colours name the further keys' values in the panels
        handles = [Line2D([], [], color="black", marker="o"), Line2D([], [], color="0.55", marker="x", ls="--")]
        for ax in axes:
            ax.legend(handles=[ax.lines[2 * i + 1] for i in range(len(series))],
                      labels=[text for text, _ in series], loc="best")
    fig.legend(handles=handles, labels=["among stable feasible trims", "among feasible trims"],
               loc="outside lower center", ncol=2, frameon=False)   # below the x labels, never on them
    return fig


def _extremes(summary: Any, field: str) -> np.ndarray:
    """An envelope column (SI) with NaN where the quantity is held along the task's branch: a held value
    is no extreme (``airship continue`` takes no designed point over it either)."""
    values = np.asarray(summary.envelope[field], float)
    held = np.asarray(summary.envelope.get(f"{field}_held", np.zeros(values.shape)), bool)
    return np.where(held, np.nan, values)


def _held_note(ax, summary: Any, panel: tuple[str, str, str, str], ok: np.ndarray, x: np.ndarray) -> None:
    """Say in the panel where its quantity is held (the turn rate of a scenario that constrains it); a
    panel held everywhere keeps the swept key's extent and shows no value axis."""
    field, name, unit, label = panel
    held = np.asarray(summary.envelope.get(f"{field}_held", np.zeros(len(ok))), bool) & ok
    if not held.any():
        return
    shown = np.unique(np.round(np.abs(style.display_values(np.asarray(summary.envelope[field], float)[held],
                                                              unit)), 6))
    value = f" at {shown[0]:g} {style.unit_label(unit)}" if shown.size == 1 else ""
    if held.sum() == ok.sum():
        where = "every task"
        ax.set_xlim(*(np.nanmin(x), np.nanmax(x)) if np.nanmax(x) > np.nanmin(x) else (x[0] - 1, x[0] + 1))
        ax.set_yticks([])
    else:
        where = f"{int(held.sum())} of {int(ok.sum())} tasks"
    ax.text(0.5, 0.5, f"|{style.symbol(name)}| held{value} in {where}:\nno {label} point (no extreme)",
            transform=ax.transAxes, ha="center", va="center", fontsize=9, color="0.3")
