"""The two-parameter diagram of a continuation result with curves (issue 15), in MATCONT's manner:
every curve in the plane (second parameter, branch parameter) in display units — Hopf curves red,
fold curves blue, saturation curves in their own colours, neutral-saddle stretches of a Hopf curve
dotted — with the codimension-2 points (CP, BT, ZH, GH, HH) labelled and the limit crossings (the
corners of the envelope) marked; the source branch's stable feasible trims are drawn on the line
of its own second-parameter value, and the region of the plane where trims are stable and feasible
(:mod:`.envelope_region`: decided from the branch's points, bounded by the curves) is shaded. For
turning trims the turn rate and radius are written at the envelope's corners and, as ranges, along
each of its edges.

Figures are :class:`matplotlib.figure.Figure` objects (no pyplot state); the caller saves them.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from airship_cli.continuation.kinds import LEVEL_CURVE
from airship_cli.continuation.kinds import kind as kind_row
from airship_cli.errors import AirshipError
from airship_cli.maneuver.analysis import is_held
from airship_cli.maneuver.curves import scenario_of
from airship_cli.plotting.box_place import LABEL_GID, place_box, place_labels
from airship_cli.plotting.curves import fitting_legend
from airship_cli.plotting.envelope_region import Region, edge_outputs, stable_feasible_region
from airship_cli.plotting.framing import SHADE_GID
from airship_cli.plotting.palette import limit_style
from airship_cli.plotting.style import LINE_WIDTH, axis_label, color, display_values, new_figure, symbol
from airship_cli.plotting.sweep_overlay import SweepLocus, sweep_locus

KIND_COLORS = {"H": "#d62728", "LP": "#1f77b4"}
STABLE_FEASIBLE_COLOR = "#2ca02c"
TURN = ("turn_rate", "turn_radius")


def _split(mask: np.ndarray):
    """(start, stop) of the runs of equal values of ``mask``, overlapping by one point."""
    edges = np.flatnonzero(np.diff(mask.astype(int))) + 1
    bounds = [0, *edges.tolist(), len(mask)]
    return [(a, min(b + 1, len(mask))) for a, b in zip(bounds[:-1], bounds[1:], strict=True)]


def curves_figure(curves: list, branches: dict, title: str, region: Region | None = None,
                  turns: dict | None = None, loci: tuple[SweepLocus, ...] = (), probes=()) -> Figure:
    """One diagram of ``curves`` (sharing their pair of parameters) over the result's ``branches``,
    with the stable feasible ``region`` shaded, the ``turns`` of :func:`envelope_turns` written, the
    special points of sweeps (``loci``) laid over and the ``probes`` (probe branches) drawn on their lines."""
    first = curves[0]
    symbols = bool(first.control_names)
    fig = new_figure(6.0)
    ax = fig.add_subplot(1, 1, 1)
    x_name, y_name = (shown_name(n) for n in first.parameter_names[::-1])
    fig.suptitle(f"{title}: curves in ({symbol(x_name, symbols)}, {symbol(y_name, symbols)})")
    others = 0
    crossings = _crossing_looks(curves)
    for curve in curves:
        tint = _curve_colour(curve)
        if tint is None:
            tint, others = color(4 + others), others + 1  # not the green of the stable feasible band
        _draw_curve(ax, curve, tint, crossings)
    for name, (mark, tint) in crossings.items():   # one legend entry per limit crossed
        ax.plot([], [], mark, mfc="none", mec=tint, ms=6, mew=1.3, label=f"crosses the limit {name}")
    _source_branch(ax, branches.get("main"), first)
    _probe_lines(ax, probes, first, symbol(x_name, symbols))
    if region is not None:
        _shade(ax, region, first, branches.get("main"))
    box = _write_turns(ax, turns, first) if turns else None
    for locus in loci:
        what = locus.kind if locus.kind != "SAT" else locus.name
        mark, tint = limit_style(locus.name) if locus.kind == "SAT" else ("x" if locus.kind == "H" else "+", "black")
        ax.plot(display_values(locus.p2, first.parameter_units[1]), display_values(locus.p1, first.parameter_units[0]),
                mark, color=tint, mfc="none" if locus.kind == "SAT" else tint, ms=9, mew=1.6, zorder=6,
                label=f"sweep: {what} of each run")
    ax.set_xlabel(axis_label(x_name, first.parameter_units[1], symbols))
    ax.set_ylabel(axis_label(y_name, first.parameter_units[0], symbols))
    handles = ax.get_legend_handles_labels()[0] + _blank_handles(region)
    fitting_legend(fig, handles)   # below the axes: never over a curve or the shading
    ax.grid(True, alpha=0.3)
    if box is not None:
        place_box(fig, ax, box)
    place_labels(fig, ax)
    return fig


def shown_name(name: str) -> str:
    """A parameter as the scenario names it: a constraint's target ``beta_target`` is ``beta``."""
    return name.removesuffix("_target")


def _crossing_name(curve, point) -> str | None:
    """The limit a curve's point crosses: a SAT point's own; a Hopf point on a SAT curve is where the
    Hopf curve crosses that curve's limit."""
    if point.kind == "SAT":
        return point.name
    if point.kind == "H" and curve.kind.startswith("SAT-"):
        return curve.kind.removeprefix("SAT-")
    return None


def _crossing_looks(curves) -> dict[str, tuple[str, str]]:
    """Limit name -> its (marker, colour), in order of appearance, for every limit crossed on the curves:
    the limit's own look (:func:`.palette.limit_style`), whichever other curves the figure shows."""
    looks: dict[str, tuple[str, str]] = {}
    for curve in curves:
        for p in curve.special_points:
            name = _crossing_name(curve, p)
            if name is not None and name not in looks:
                looks[name] = limit_style(name)
    return looks


def _curve_colour(curve) -> str | None:
    """A Hopf or fold curve's kind colour, a saturation curve its limit's; None for another curve."""
    if curve.kind.startswith("SAT-"):
        return limit_style(curve.kind.removeprefix("SAT-"))[1]
    return KIND_COLORS.get(curve.kind)


def _draw_curve(ax, curve, tint: str, crossings: dict[str, tuple[str, str]]) -> None:
    x = display_values(curve.parameters[:, 1], curve.parameter_units[1])
    y = display_values(curve.parameters[:, 0], curve.parameter_units[0])
    named = False   # the legend names the curve at its first solid stretch (it may start neutral-saddle)
    for a, b in _split(curve.neutral_saddle):
        dotted = bool(curve.neutral_saddle[a])
        ax.plot(x[a:b], y[a:b], ":" if dotted else "-", color=tint, lw=LINE_WIDTH,
                label=None if dotted or named else f"{curve.name} ({curve.kind})")
        named = named or not dotted
    for p in curve.special_points:
        px = float(display_values(p.parameters[1], curve.parameter_units[1]))
        py = float(display_values(p.parameters[0], curve.parameter_units[0]))
        row = kind_row(p.kind)
        if row.level == LEVEL_CURVE:   # a codimension-2 point: its marker from the table of kinds
            ax.plot(px, py, row.marker, color=row.color, ms=10, zorder=5)
            ax.annotate(p.kind, (px, py), textcoords="offset points", xytext=(6, 6), fontsize=9, gid=LABEL_GID)
        elif _crossing_name(curve, p) is not None:  # a limit crossed (the Hopf pair on a SAT curve): a corner
            mark, look = crossings[_crossing_name(curve, p)]
            ax.plot(px, py, mark, mfc="none", mec=look, ms=6, mew=1.3, zorder=4)


def _source_branch(ax, branch, curve) -> None:
    """The branch's stable feasible trims on the line of its own second-parameter value."""
    if branch is None or not np.isfinite(curve.start_parameters[1]):
        return
    x0 = float(display_values(curve.start_parameters[1], curve.parameter_units[1]))
    y = display_values(branch.parameter, curve.parameter_units[0])
    for i, (a, b) in enumerate(stable_feasible_stretches(branch)):
        ax.plot([x0] * (b - a), y[a:b], "-", color=STABLE_FEASIBLE_COLOR, lw=4 * LINE_WIDTH, alpha=0.4,
                solid_capstyle="butt", label=None if i else "stable feasible trims of the branch")


BOUNDING_KINDS = ("H", "LP", "SAT")   # where a branch's stability or feasibility changes: located points


def stable_feasible_stretches(branch) -> list[tuple[int, int]]:
    """The runs ``[a, b)`` of the branch's stable feasible points, each with the located H/LP/SAT point
    next to it (inserted into the branch: at row ``index + 1``) where its flags put that point just outside:
    a stretch ends at the special point, never at the neighbouring sample past it."""
    ok = np.asarray(branch.stable, dtype=bool) & np.asarray(branch.feasible, dtype=bool)
    located = {p.index + 1 for p in branch.special_points if p.kind in BOUNDING_KINDS}
    bounds = [0, *(np.flatnonzero(np.diff(ok.astype(int))) + 1).tolist(), ok.size]
    return [(a - 1 if a - 1 in located else a, b + 1 if b in located else b)
            for a, b in zip(bounds[:-1], bounds[1:], strict=True) if ok[a]]


def _probe_lines(ax, probes, curve, p2_symbol: str) -> None:
    """The probe branches: thin dotted lines at their own second-parameter values, named once."""
    for i, probe in enumerate(probes):
        y = display_values(probe.parameter, curve.parameter_units[0])
        x = np.full(y.shape, float(display_values(probe.second_value, curve.parameter_units[1])))
        ax.plot(x, y, ":", color="0.3", lw=0.6 * LINE_WIDTH, zorder=3,
                label=None if i else f"probe branches (one-parameter runs at other {p2_symbol})")


SHADES = (  # (region layers, legend, style): what the envelope's shading says
    (lambda r: r.stretches, "stable{at} and feasible (envelope): at least one stable feasible trim",
     {"color": STABLE_FEASIBLE_COLOR, "alpha": 0.18}),
    (lambda r: r.unresolved, "undecided: stable, but an edge breaks {broken}, which no curve follows here{hint}",
     {"facecolor": "none", "edgecolor": STABLE_FEASIBLE_COLOR, "hatch": "//", "alpha": 0.35}),
    (lambda r: r.undecided, "undecided: no branch point in this cell of the curves",
     {"facecolor": "none", "edgecolor": "0.6", "hatch": "..", "alpha": 0.35}),
)


def _broken_text(region: Region) -> tuple[str, str]:
    """(the limits the unresolved cells' edges break, the curves that would decide them) for the legend."""
    if not region.broken:
        return "a limit", ""
    names = ", ".join(region.broken)
    sources = ", ".join(f"SAT {n}" for n in region.broken)
    return names, f" (a curve from {sources} decides it)"


def _beyond_text(region: Region) -> str:
    """What stopped where the plane was not computed: "the branch's end at V_max", "the end of hopf_density"."""
    parts = []
    for what in region.beyond:
        kind, _, name = what.partition(":")
        parts.append((f"the branch's end at {name}" if name else "the branch's end") if kind == "branch"
                     else f"the end of {name}")
    return ", ".join(dict.fromkeys(parts))


def _blank_handles(region: Region | None) -> list:
    """The legend entry of the blank cells beyond the computation (MATCONT's plane: not computed is blank)."""
    if region is None or not any(np.any(np.isfinite(lo)) for lo, _ in region.not_computed):
        return []
    return [Patch(facecolor="white", edgecolor="0.75", lw=0.8,
                  label=f"not computed (blank): beyond {_beyond_text(region)}")]


# an airship's stability is the paper's, of the 8 states at fixed density: the altitude mode is not in it
FIXED_DENSITY = " (at fixed ρ: no altitude mode)"


def _shade(ax, region: Region, curve, branch=None) -> None:
    """The region's layers: stable feasible filled, unresolved and undecided cells hatched, each named
    once in the legend (the stability said at fixed ρ for an airship's branch with an altitude spectrum)."""
    at = FIXED_DENSITY if branch is not None and branch.has_altitude_mode else ""
    broken, hint = _broken_text(region)
    x = display_values(region.p2, curve.parameter_units[1])
    for layers, label, style in SHADES:
        named = False
        for lo, hi in layers(region):
            if np.any(np.isfinite(lo)):
                ax.fill_between(x, display_values(lo, curve.parameter_units[0]),
                                display_values(hi, curve.parameter_units[0]), where=np.isfinite(lo), lw=0,
                                interpolate=False, gid=SHADE_GID,
                                label=None if named else label.format(at=at, broken=broken, hint=hint), **style)
                named = True


def _turn_text(rate: float, radius: float) -> str:
    shown = float(display_values(abs(rate), "rad/s"))
    return f"{shown:.3g} deg/s, R {abs(radius):.0f} m"


def _write_turns(ax, turns: dict, curve):
    """The turn at the envelope's corners (beside them) and along its edges (a text box: returned, to be
    placed by :func:`place_box` once the figure is laid out)."""
    for (p1, p2), (rate, radius) in turns["corners"]:
        px = float(display_values(p2, curve.parameter_units[1]))
        py = float(display_values(p1, curve.parameter_units[0]))
        ax.annotate(_turn_text(rate, radius), (px, py), textcoords="offset points", xytext=(6, -12), fontsize=8,
                    color="#2f4f2f", gid=LABEL_GID)
    lines = ["envelope edge: |turn rate|, turn radius"]
    for name, (rates, radii) in turns["edges"].items():
        lo, hi = float(display_values(np.nanmin(np.abs(rates)), "rad/s")), \
            float(display_values(np.nanmax(np.abs(rates)), "rad/s"))
        held = is_held(np.abs(np.asarray(rates, float)), np.ones(np.shape(rates), bool))   # a constrained rate
        digits = ".3g" if f"{lo:.3g}" != f"{hi:.3g}" else ".6g"   # a small spread: enough digits to show it
        rate = f"held at {lo:.3g}" if held else f"{lo:{digits}} to {hi:{digits}}"
        lines.append(f"{name}: {rate} deg/s, {np.nanmin(np.abs(radii)):.0f} to {np.nanmax(np.abs(radii)):.0f} m")
    return ax.text(0.01, 0.01, "\n".join(lines), transform=ax.transAxes, fontsize=8, va="bottom", ha="left",
                   bbox={"boxstyle": "round", "facecolor": "white", "alpha": 0.8, "edgecolor": "#cccccc"})


def envelope_turns(region: Region, curves: list) -> dict | None:
    """Turn rate and radius (SI) at the envelope's corners and along its edges, None for trims that do not
    turn: ``{"corners": [((p1, p2), (rate, radius))], "edges": {curve: (rates, radii)}}``."""
    by_name = {c.name: c for c in curves}
    edges = edge_outputs(region, by_name, TURN)
    edges = {k: (v["turn_rate"], v["turn_radius"]) for k, v in edges.items()
             if np.nanmax(np.abs(v["turn_rate"]), initial=0.0) > 1e-6}
    if not edges:
        return None
    corners = []
    for curve in curves:
        for p in curve.special_points:
            if p.kind in ("SAT", "H") and _on_edge(region, p.parameters):
                row = curve.outputs[p.index]
                corners.append((p.parameters, tuple(float(row[list(curve.output_names).index(n)]) for n in TURN)))
    return {"corners": _distinct(corners), "edges": edges}


def _on_edge(region: Region, parameters) -> bool:
    p1, p2 = parameters
    for a, b in region.interval_at(p2):
        size = max(abs(b - a), 1e-12)
        if min(abs(p1 - a), abs(p1 - b)) <= 1e-3 * size:
            return True
    return False


def _distinct(corners: list) -> list:
    out = []
    for c in corners:
        if not any(np.allclose(c[0], d[0], rtol=1e-6, atol=1e-9) for d in out):
            out.append(c)
    return out


def _limits(result) -> tuple:
    """The scenario's limits, from the scenario text the result file carries (none if it does not parse)."""
    try:
        return tuple(scenario_of(result).limits)
    except (AirshipError, ValueError, OSError):
        return ()


def plane_probes(group: list, result) -> list:
    """The probe branches of the plane of ``group`` (at values of its second parameter; none in older files)."""
    return [p for p in getattr(result, "probes", {}).values() if p.second_name == group[0].parameter_names[1]]


def _own_first(group: list, probes: list) -> list:
    """The curves started on the source branch first (a curve discovered on a probe starts on the probe's
    line): the first curve's start is the branch's own second parameter."""
    on_probes = {float(p.second_value) for p in probes}
    own = [c for c in group if float(c.start_parameters[1]) not in on_probes]
    return own + [c for c in group if c not in own]


def _figure_data(group: list, result):
    """(region, turns) of a group of curves (started on the source branch first) over the source branch and
    the plane's probe branches, or (None, None) without a branch."""
    probes = plane_probes(group, result)
    branch, first = result.branches.get("main"), group[0]
    if branch is None or not np.isfinite(first.start_parameters[1]):
        return None, None
    region = stable_feasible_region(group, branch, float(first.start_parameters[1]), _limits(result),
                                    probes=probes)
    if region.empty:
        return None, None
    return region, envelope_turns(region, group)


def _loci(group: list, sweeps) -> tuple[SweepLocus, ...]:
    """The special points of every sweep that matches a curve of the group, one locus per curve kind."""
    out, seen = [], set()
    for summary in sweeps:
        for curve in group:
            locus = sweep_locus(summary, curve)
            if locus is not None and locus.p2.size and (id(summary), locus.kind, locus.name) not in seen:
                seen.add((id(summary), locus.kind, locus.name))
                out.append(locus)
    return tuple(out)


def curve_figures(result, title: str, sweeps=()) -> dict[str, Figure]:
    """``curves`` (one diagram per pair of parameters: ``curves``, ``curves_2`` …) of a ContinuationResult,
    with the special points of the batch ``sweeps`` (summaries) over the swept key laid over."""
    pairs: dict[tuple[str, str], list] = {}
    for curve in result.curves.values():
        pairs.setdefault(curve.parameter_names, []).append(curve)
    figures = {}
    for i, group in enumerate(pairs.values()):
        group = _own_first(group, plane_probes(group, result))
        region, turns = _figure_data(group, result)
        figures["curves" if i == 0 else f"curves_{i + 1}"] = curves_figure(group, result.branches, title, region,
                                                                            turns, _loci(group, sweeps),
                                                                            plane_probes(group, result))
    return figures
