"""The public entry points: the default set of figures of results, and chosen quantities overlaid."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from matplotlib.figure import Figure

from airship_cli.errors import InputError
from airship_cli.plotting.bifurcation import continuation_figures
from airship_cli.plotting.cycles import cycle_figures
from airship_cli.plotting.envelope import is_batch_summary, summary_figure
from airship_cli.plotting.framing import apply_limits, frame_curve_figures
from airship_cli.plotting.panels import panel_figure
from airship_cli.plotting.sources import BRANCH, RUN, Source, cycle_sources, has, quantity, sources
from airship_cli.plotting.style import plot_context, symbol
from airship_cli.plotting.trajectory import simulation_figures
from airship_cli.plotting.two_parameter import curve_figures


def _as_list(results: Any) -> list[Any]:
    return list(results) if isinstance(results, (list, tuple)) else [results]


def _without_summaries(results: list[Any], labels: Sequence[str] | None) -> tuple[list[Any], list[str] | None]:
    """The results that are not batch summaries, each with its label (a sweep overlaid on a curve)."""
    keep = [i for i, r in enumerate(results) if not is_batch_summary(r)]
    return [results[i] for i in keep], (None if labels is None else [labels[i] for i in keep])


Limits = tuple[float, float] | None   # (low, high) of an axis, display units
TITLE_NAMES = 3     # more files than this are counted in a title, not listed (the legend names them)


def _title(results: Sequence[Any], labels: Sequence[str] | None) -> str:
    names = list(labels) if labels is not None else [r.scenario_name or "result" for r in results]
    if len(names) > TITLE_NAMES:
        return f"{len(names)} files ({names[0]} … {names[-1]})"
    return " + ".join(names)


def default_figures(results: Any, labels: Sequence[str] | None = None,
                    select: Sequence[str] | None = None, xlim: Limits = None,
                    ylim: Limits = None) -> dict[str, Figure]:
    """The default set of figures, by name, for one result or several overlaid.

    Continuation results give ``states``, ``controls`` (freed controls) and, for turns,
    ``performance``, per branch of limit cycles ``cycles_<name>`` and ``orbits_<name>``, and
    ``curves`` (the two-parameter diagram, ``curves_2`` … per further pair of parameters);
    simulation results give ``trajectory`` and ``time_histories``. Branches with
    different continuation parameters get separate figures (``states_<parameter>``, ...).
    ``select`` keeps only the branches/runs of these names; ``xlim``/``ylim`` (display units) set
    the limits of every 2-D panel.
    """
    figures = _default_figures(results, labels, select)
    apply_limits(figures.values(), xlim, ylim)
    return figures


def _default_figures(results: Any, labels: Sequence[str] | None,
                     select: Sequence[str] | None) -> dict[str, Figure]:
    results = _as_list(results)
    summaries = [r for r in results if is_batch_summary(r)]
    results, labels = _without_summaries(results, labels)
    with plot_context():
        figures = {}
        for i, s in enumerate(summaries):
            key, fig = summary_figure(s, "sweep")
            figures[key + ("" if len(summaries) == 1 else f"_{i}")] = fig
        if not results:
            return figures
        srcs = sources(results, labels, select)
        title = _title(results, labels)
        by_parameter: dict[str, list[Source]] = {}
        for s in srcs:
            if s.kind == BRANCH:
                by_parameter.setdefault(s.data.parameter_name, []).append(s)
        for param, group in by_parameter.items():
            suffix = f"_{param}" if len(by_parameter) > 1 else ""
            for key, fig in continuation_figures(group, title).items():
                figures[key + suffix] = fig
        runs = [s for s in srcs if s.kind == RUN]
        if runs:
            figures.update(simulation_figures(runs, title))
        for i, r in enumerate(results):   # limit cycles (issue 16): envelope and orbits per branch of cycles
            suffix = "" if len(results) == 1 else f"_{i}"
            if getattr(r, "cycles", None):
                for key, fig in cycle_figures(r, r.scenario_name or "result").items():
                    figures[key + suffix] = fig
            if getattr(r, "curves", None):   # two-parameter curves (issue 15): one diagram per parameter pair
                diagrams = curve_figures(r, r.scenario_name or "result", summaries)
                frame_curve_figures(list(diagrams.values()), r.curves.values(), summaries)
                for key, fig in diagrams.items():
                    figures[key + suffix] = fig
        return figures


def _sources_of(results: list[Any], labels: Sequence[str] | None, select: Sequence[str] | None,
                y_list: Sequence[str]) -> list[Source]:
    """The branches and runs to draw ``y_list`` from, and the branches of cycles when one of the names is a
    cycle's (``period``, ``amplitude_alpha``): those names are drawn from the cycles (and any branch that
    has them), every other name from every branch and run (InputError naming a source without it)."""
    cycles = cycle_sources(results, labels, select)
    of_cycles = {name for name in y_list if any(has(c, name) for c in cycles)}
    srcs = sources(results, labels, select) if _selects_members(results, select) else []
    for s in srcs:
        for name in y_list:
            if name not in of_cycles:
                _known(s, name, cycles)
    for c in cycles[:1] if not srcs else ():   # only cycles asked for (--branch): every name must be theirs
        for name in y_list:
            quantity(c, name, "--y")
    if select and not srcs and not cycles:
        sources(results, labels, select)   # a --branch naming nothing in the files: its own message, listing them
    srcs = [s for s in srcs if any(has(s, name) for name in y_list)] + [c for c in cycles if of_cycles]
    if not srcs:
        raise InputError("the files hold no branch or run to plot")
    return srcs


def _known(source: Source, name: str, cycles: Sequence[Source]) -> None:
    """InputError for a name ``source`` does not store, also listing what the branches of cycles store."""
    try:
        quantity(source, name, "--y")
    except InputError as error:
        if not cycles:
            raise
        names = ", ".join(dict.fromkeys(n for c in cycles for n in c.data.quantity_names()))
        raise InputError(f"{error.message}; the branches of cycles ({', '.join(c.label for c in cycles)}): "
                         f"{names}", key="--y") from None


def _selects_members(results: list[Any], select: Sequence[str] | None) -> bool:
    """Whether the branches and runs are drawn: no ``--branch``, or one naming a branch or run (not only
    branches of cycles)."""
    return not select or any(name in select for r in results
                             for name in (getattr(r, "branches", None) or getattr(r, "runs", None) or {}))


def quantity_figure(results: Any, x: str | None, y_list: Sequence[str], labels: Sequence[str] | None = None,
                    select: Sequence[str] | None = None, xlim: Limits = None, ylim: Limits = None) -> Figure:
    """One panel per name of ``y_list`` against ``x``, every branch/run of every result overlaid.

    ``x`` defaults to the continuation parameter (branches) or time (runs). Unknown names raise
    :class:`~airship_cli.errors.InputError` listing the valid ones. ``xlim``/``ylim`` (display units)
    set the limits of every panel.
    """
    fig = _quantity_figure(results, x, y_list, labels, select)
    apply_limits([fig], xlim, ylim)
    return fig


def _quantity_figure(results: Any, x: str | None, y_list: Sequence[str], labels: Sequence[str] | None,
                     select: Sequence[str] | None) -> Figure:
    results, labels = _without_summaries(_as_list(results), labels)
    if not y_list:
        raise InputError("name at least one quantity to plot", key="--y")
    with plot_context():
        srcs = _sources_of(results, labels, select, y_list)
        defaults = {s.default_x for s in srcs}
        if x is None and len(defaults) > 1:
            raise InputError(f"the files have different default x quantities ({', '.join(sorted(defaults))});"
                             " choose one with --x", key="--x")
        for s in srcs:
            quantity(s, x or s.default_x, "--x")
        xname = x or srcs[0].default_x
        airship = all(s.symbols for s in srcs)
        ys = ", ".join(symbol(quantity(srcs[0], n).name, airship) if has(srcs[0], n) else n for n in y_list)
        title = f"{_title(results, labels)}: {ys} against {symbol(quantity(srcs[0], xname).name, airship)}"
        return panel_figure(srcs, x, list(y_list), title, ncols=1 if len(y_list) <= 3 else 2)
