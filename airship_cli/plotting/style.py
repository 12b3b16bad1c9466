"""Look of every figure: fixed sizes, fonts and colours, axis labels with units, figure creation.

Figures are plain :class:`matplotlib.figure.Figure` objects on an Agg canvas; nothing here touches
``pyplot`` or changes global state outside a :func:`plot_context` block.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Iterator

import matplotlib.style
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from airship_cli.continuation.kinds import kind
from airship_cli.display_names import SYMBOLS, to_display

DPI = 100
WIDTH_IN = 11.0          # every figure is 1100 px wide
ROW_HEIGHT_IN = 2.5      # height of one row of panels in a grid
HEADER_IN = 0.9          # room for the title and the figure legend

# colours of successive branches / runs / files (tab10, fixed order)
COLORS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf",
          "#7f7f7f", "#bcbd22")
INFEASIBLE_COLOR = "#a0a0a0"
FIXED_DENSITY_ONLY_COLOR = "#ffbf00"   # band under trims stable only at fixed density (altitude mode unstable)
FIXED_DENSITY_ONLY_WIDTH = 6.0
STABLE_STYLE = "-"
UNSTABLE_STYLE = "--"
LINE_WIDTH = 1.8
INFEASIBLE_WIDTH = 1.0


def point_style(label: str) -> tuple[str, str]:
    """(marker, colour) of the points of a kind, from the table of kinds (an unknown kind: a black
    circle)."""
    row = kind(label)
    return row.marker, row.color


_RC = {
    "font.family": "DejaVu Sans",
    "font.size": 9.0,
    "axes.titlesize": 10.0,
    "axes.labelsize": 9.0,
    "legend.fontsize": 8.0,
    "xtick.labelsize": 8.0,
    "ytick.labelsize": 8.0,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "grid.linewidth": 0.6,
    "figure.dpi": DPI,
    "savefig.dpi": DPI,
    "svg.hashsalt": "airship_cli",
    "svg.fonttype": "path",
    "pdf.fonttype": 42,
    "path.simplify": False,
    "axes.formatter.useoffset": False,
}


@contextlib.contextmanager
def plot_context() -> Iterator[None]:
    """Matplotlib's defaults plus our style, restored on exit (independent of any matplotlibrc)."""
    with matplotlib.style.context(["default", _RC]):
        yield


def new_figure(height_in: float, width_in: float = WIDTH_IN) -> Figure:
    """A figure of fixed size with its own Agg canvas and constrained layout."""
    fig = Figure(figsize=(width_in, height_in), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def grid(fig: Figure, count: int, ncols: int) -> list:
    """``count`` axes in rows of ``ncols`` (the unused cells stay empty)."""
    nrows = max(1, math.ceil(count / ncols))
    spec = fig.add_gridspec(nrows, ncols)
    return [fig.add_subplot(spec[i // ncols, i % ncols]) for i in range(count)]


def grid_height(count: int, ncols: int) -> float:
    return HEADER_IN + ROW_HEIGHT_IN * max(1, math.ceil(count / ncols))


def unit_label(si_unit: str) -> str:
    """Display unit label: degrees for angles, ``-`` for dimensionless, ``kg/m³`` for densities."""
    _, unit = to_display(1.0, si_unit)
    if unit in ("", "1", "-"):
        return "-"
    return unit.replace("^3", "³").replace("^2", "²")


_MORE_SYMBOLS = {"psi": "ψ", "time": "t", "dynamic_pressure": "q̄", "power": "P", "thrust": "T",
                 "eig_real": "Re λ", "eig_frequency": "Im λ",
                 "eig_damping": "damping ratio"}   # written out: ζ is the thrust tilt (paper Eq. 14)
# matplotlib draws a combining dot (ψ̇) beside the letter: these are written in mathtext
_FIGURE_SYMBOLS = {"turn_rate": r"$\dot{\psi}$"}


def symbol(name: str, symbols: bool = True) -> str:
    """The symbol people write for an airship quantity; a generic model's names as written."""
    if not symbols and name not in ("time",) and not name.startswith("eig_"):
        return name
    return _FIGURE_SYMBOLS.get(name) or SYMBOLS.get(name) or _MORE_SYMBOLS.get(name, name)


def axis_label(name: str, si_unit: str, symbols: bool = True, unit: str | None = None) -> str:
    """``α [deg]``: the quantity's symbol and its display unit (or the ``unit`` label asked for)."""
    return f"{symbol(name, symbols)} [{unit or unit_label(si_unit)}]"


def display_values(values, si_unit: str) -> np.ndarray:
    """Values converted to display units, as floats, with infinities turned into gaps (NaN)."""
    converted, _ = to_display(np.asarray(values, dtype=float), si_unit)
    out = np.array(converted, dtype=float, copy=True)
    out[~np.isfinite(out)] = np.nan
    return out


MARKERS = (None, "o", "s", "^", "v", "D", "P", "X")   # the second ten colours get markers, and so on


def color(i: int) -> str:
    return COLORS[i % len(COLORS)]


def marker(i: int) -> str | None:
    """Marker of the i-th source: none for the first ten, then one per round of the colour cycle."""
    return MARKERS[(i // len(COLORS)) % len(MARKERS)]
