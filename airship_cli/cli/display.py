"""Tables people read: values in display units (degrees for angles), every column labelled."""

from __future__ import annotations

import math
import re

import numpy as np
from rich.console import Group
from rich.table import Table

from airship_cli.continuation.kinds import branch_fields
from airship_cli.display_names import SYMBOLS, to_display
from airship_cli.maneuver.analysis import designed_points, intervals, stable_feasible
from airship_cli.maneuver.intervals import WHAT as LOCATED
from airship_cli.maneuver.intervals import broken_limits, located_intervals
from airship_cli.maneuver.result import TrimBranch

# the damping ratio is written out: ζ is the thrust tilt (the paper's symbol, a column of these tables)
DAMPING = "damping ratio"
MAX_VALUE_COLUMNS = 8   # value columns per special-points table; more states continue in the next table


def label(name: str, si_unit: str, symbols: bool = True) -> str:
    """``α [deg]``: the airship's own quantities get symbols; a generic model's names are kept as written."""
    _, unit = to_display(1.0, si_unit)
    sym = SYMBOLS.get(name, name) if symbols else name
    return f"{sym} [{unit}]" if unit not in ("-", "1", "") else sym


# a generic model's time is its own (t in the model's equations, not seconds): its time-based units read so
GENERIC_TIME_UNITS = {"s": "time units", "1/s": "1/time unit", "rad/s": "rad/time unit"}


def time_unit(si_unit: str, airship: bool) -> str:
    """``si_unit`` as the tables write it: an airship's seconds, or a generic model's ``time units``."""
    return si_unit if airship else GENERIC_TIME_UNITS.get(si_unit, si_unit)


def is_airship(branch: TrimBranch) -> bool:
    """An airship branch has controls; a generic model's has none (and no airship symbols)."""
    return bool(branch.control_names)


def fmt(value: float) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    if math.isinf(value):
        return "∞" if value > 0 else "-∞"
    if abs(value) < 1e-12:
        return "0"
    return f"{value:.6g}" if abs(value) >= 1e-3 or value == 0 else f"{value:.3e}"


def _value(branch: TrimBranch, name: str, states, controls, outputs) -> tuple[float, str] | None:
    for names, units, data in ((branch.state_names, branch.state_units, states),
                               (branch.control_names, branch.control_units, controls),
                               (branch.output_names, branch.output_units, outputs)):
        if name in names:
            i = names.index(name)
            return to_display(float(data[i]), units[i])
    return None


def _columns(branch: TrimBranch) -> list[str]:
    """The airship's V, α, β and freed controls; every state of a generic model (never cut)."""
    if not is_airship(branch):
        return list(branch.state_names)
    return [n for n in ("V", "alpha", "beta") if n in branch.state_names] + list(branch.free)


def _unit_of(branch: TrimBranch, name: str) -> str:
    for names, units in ((branch.state_names, branch.state_units), (branch.control_names, branch.control_units),
                         (branch.output_names, branch.output_units)):
        if name in names:
            return units[names.index(name)]
    return ""


def special_points_table(branch: TrimBranch) -> Group:
    """Every special point with every column: more than MAX_VALUE_COLUMNS continue in further tables."""
    cols = _columns(branch)
    pages = [cols[i:i + MAX_VALUE_COLUMNS] for i in range(0, max(len(cols), 1), MAX_VALUE_COLUMNS)]
    return Group(*(_special_points_page(branch, page, k, len(pages)) for k, page in enumerate(pages)))


def _special_points_page(branch: TrimBranch, cols: list[str], page: int, pages: int) -> Table:
    more = f" ({page + 1} of {pages}: {cols[0]} … {cols[-1]})" if pages > 1 else ""
    table = Table(title=f"special points — branch {branch.name}{more}", title_justify="left")
    symbols = is_airship(branch)
    table.add_column("kind", overflow="fold")
    table.add_column(label(branch.parameter_name, branch.parameter_unit, symbols), justify="right", overflow="fold")
    for name in cols:
        table.add_column(label(name, _unit_of(branch, name), symbols), justify="right", overflow="fold")
    fields = [f for f in branch_fields(sp.kind for sp in branch.special_points) if f.shown]
    for f in fields:
        table.add_column(f"{f.symbol or f.name} [{time_unit(f.unit, symbols)}]", justify="right", overflow="fold")
    table.add_column("note", overflow="fold")
    for sp in branch.special_points:
        param, _ = to_display(sp.parameter, branch.parameter_unit)
        row = [sp.kind if sp.kind == sp.name else f"{sp.kind} {sp.name}", fmt(param)]
        for name in cols:
            got = _value(branch, name, sp.states, sp.controls, sp.outputs)
            row.append(fmt(got[0]) if got else "–")
        note = sp.criticality or ("" if sp.converged else "not converged")
        if sp.criticality and not sp.converged:
            note = (note + ", not converged").strip(", ")
        row += [fmt(sp.value(f.name)) for f in fields]
        row.append(note)
        table.add_row(*row)
    return table


def intervals_table(branch: TrimBranch) -> Table:
    table = Table(title=f"stable and feasible intervals — branch {branch.name}", title_justify="left")
    table.add_column("what")
    table.add_column("from " + label(branch.parameter_name, branch.parameter_unit, is_airship(branch)),
                     justify="right")
    table.add_column("to", justify="right")
    table.add_column("points", justify="right")
    table.add_column("ends at", justify="left")
    rows = [("stable", branch.stable), ("feasible", branch.feasible),
            ("stable and feasible", stable_feasible(branch))]
    if branch.has_altitude_mode:
        rows += [("stable with the altitude mode", branch.stable_altitude),
                 ("stable only at fixed ρ (altitude mode unstable)", branch.stable_fixed_density_only)]
    for what, mask in rows:
        found = located_intervals(branch, what) if what in LOCATED else intervals(branch, mask)
        if not found:
            table.add_row(what, "–", "–", "0", "")
        for iv in found:
            a, _ = to_display(iv.parameter_from, branch.parameter_unit)
            b, _ = to_display(iv.parameter_to, branch.parameter_unit)
            ends = f"{getattr(iv, 'from_point', '') or 'sample'} … {getattr(iv, 'to_point', '') or 'sample'}"
            table.add_row(what, fmt(a), fmt(b), str(iv.last - iv.first + 1), ends)
    return table


def margin_text(branch: TrimBranch) -> str:
    m = branch.design_margin
    text = f"least-damped mode's {DAMPING} ≥ {m.min_damping_ratio:g}"
    if math.isfinite(m.min_decay_rate):
        text += f" or max Re λ ≤ −{m.min_decay_rate:g} 1/s"
    return text + (", |α|, |β| within the aerodynamics' limits" if branch.aero_valid is not None else "")


def _altitude_lead(branch: TrimBranch, index: int) -> str:
    """max Re λ with the altitude mode, marked when only the fixed-density spectrum is stable."""
    lead = float(np.max(branch.eigenvalues_altitude[index].real))
    return f"{lead:+.2e}" + (" †" if branch.stable_fixed_density_only[index] else "")


def designed_table(branch: TrimBranch) -> Table:
    table = Table(title=f"designed points among stable feasible trims with margin ({margin_text(branch)})"
                        f" — branch {branch.name}", title_justify="left")
    table.add_column("criterion", min_width=16)        # "minimum throttle" stays on one line
    table.add_column("value", justify="right")
    table.add_column(DAMPING, justify="right")
    table.add_column("−max Re λ [1/s]", justify="right")
    if branch.has_altitude_mode:
        table.add_column("with h: max Re λ", justify="right")
        table.caption = "† stable only at fixed ρ: unstable with the altitude mode (docs/results.md)"
        table.caption_justify = "left"
    table.add_column(label(branch.parameter_name, branch.parameter_unit), justify="right")
    cols = _columns(branch)
    for name in cols:
        table.add_column(label(name, _unit_of(branch, name)), justify="right")
    for dp in designed_points(branch):
        value, unit = to_display(dp.value, _unit_of(branch, dp.quantity))
        param, _ = to_display(dp.parameter, branch.parameter_unit)
        shown = f"{fmt(value)} {unit}" if unit not in ("-", "1", "") else fmt(value)
        row = [f"{dp.criterion} ({dp.label})", shown, f"{dp.damping_ratio:.3f}", f"{dp.decay_rate:.3g}"]
        if branch.has_altitude_mode:
            row.append(_altitude_lead(branch, dp.index))
        row.append(fmt(param))
        i = dp.index
        for name in cols:
            got = _value(branch, name, branch.states[i], branch.controls[i], branch.outputs[i])
            row.append(fmt(got[0]) if got else "–")
        table.add_row(*row)
    return table


def stop_text(branch: TrimBranch) -> str:
    """The stop reason with an event named (``down: V_max``, not ``down: EVENT``)."""
    events = dict(re.findall(r"(?:(down|up): )?stopped at event '([^']+)'", branch.message))
    parts = []
    for part in branch.stop_reason.split("; "):
        direction, _, reason = part.rpartition(": ")
        if reason.upper() == "EVENT":
            reason = events.get(direction, "event")
        parts.append(f"{direction}: {reason}" if direction else reason)
    return "; ".join(parts)


def branch_statistics_line(branch: TrimBranch) -> str:
    """What -v adds: the engine's work on the branch."""
    return (f"branch {branch.name}: {branch.n_function_evals} function evaluations, "
            f"{branch.n_newton_iterations} Newton iterations, {branch.elapsed_s:.2f} s; {branch.message}")


def branch_summary_line(branch: TrimBranch, limits=()) -> str:
    """One line per branch; a branch infeasible everywhere names the scenario's ``limits`` it breaks."""
    lo, unit = to_display(float(np.min(branch.parameter)), branch.parameter_unit)
    hi, _ = to_display(float(np.max(branch.parameter)), branch.parameter_unit)
    unit = "" if unit in ("-", "1", "") else f" {unit}"
    return (f"branch {branch.name}: {len(branch)} points, {branch.parameter_name} from {fmt(lo)} to "
            f"{fmt(hi)}{unit}; {int(np.sum(branch.stable))} stable{_only_fixed_density(branch)}, "
            f"{int(np.sum(branch.feasible))} feasible{_infeasible_text(branch, limits)}; stop: {stop_text(branch)}")


def _infeasible_text(branch: TrimBranch, limits) -> str:
    """`` (infeasible everywhere: rudder_min broken at all 159 trims)`` for a branch with no feasible trim."""
    if len(branch) == 0 or np.any(branch.feasible):
        return ""
    broken = broken_limits(branch, limits)
    if not broken:
        return " (infeasible everywhere)"
    total = len(branch)
    parts = [f"{name} broken at all {n} trims" if n == total else f"{name} broken at {n} of {total} trims"
             for name, n in broken]
    return f" (infeasible everywhere: {', '.join(parts)})"


def _only_fixed_density(branch: TrimBranch) -> str:
    count = int(np.sum(branch.stable_fixed_density_only))
    return f" ({count} of them only at fixed ρ: the altitude mode is unstable)" if count else ""
