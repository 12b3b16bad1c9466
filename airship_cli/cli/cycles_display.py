"""The summary line of a branch of limit cycles in `airship continue` (display units)."""

from __future__ import annotations

import numpy as np

from airship_cli.cli.display import fmt, label, time_unit, to_display


def _unit_suffix(unit: str) -> str:
    return "" if unit in ("-", "1", "") else f" {unit}"


def _specials_text(branch, parameter_unit: str) -> str:
    """Each kind's count and where: ``2 LPC at elevator = 3.21 deg (period 412 s), 5.07 deg (period 398 s)``
    (in display units; a point that was not located is marked ``~``)."""
    out = []
    kinds = [s.kind for s in branch.special_points]
    for kind in dict.fromkeys(kinds):
        where = []
        for s in branch.special_points:
            if s.kind == kind:
                value, unit = to_display(float(s.parameter), parameter_unit)
                where.append(f"{'' if s.converged else '~'}{fmt(value)}{_unit_suffix(unit)} (period {fmt(s.period)} "
                             f"{time_unit('s', bool(branch.output_names))})")
        out.append(f"{kinds.count(kind)} {kind} at {branch.parameter_name} = {', '.join(where)}")
    return ", ".join(out)


def cycles_summary_line(record) -> str:
    """``cycles <name> from <H>: N cycles, <parameter> from a to b, period …, largest amplitude …``
    (``record``: a :class:`~airship_cli.maneuver.cycles.ManeuverCycles`)."""
    b = record.branch
    lo, unit = to_display(float(np.min(b.parameter)), record.parameter_unit)
    hi, _ = to_display(float(np.max(b.parameter)), record.parameter_unit)
    amp = np.asarray(b.amplitude)
    biggest = ", ".join(
        f"{label(name, u, symbols=bool(b.output_names))} ±{fmt(float(to_display(float(amp[:, k].max()), u)[0]))}"
        for k, (name, u) in enumerate(zip(b.state_names, record.state_units, strict=True))
        if amp[:, k].max() > 1e-9 * (1.0 + float(np.abs(b.state_max[:, k]).max())))
    specials = _specials_text(b, record.parameter_unit) or "no LPC/PD/NS"
    return (f"cycles {record.name} from {record.source}: {len(b)} cycles, {b.parameter_name} from {fmt(lo)} to "
            f"{fmt(hi)}{_unit_suffix(unit)}, period {fmt(float(b.period.min()))} to {fmt(float(b.period.max()))} "
            f"{time_unit('s', bool(b.output_names))}; "
            f"{int(np.sum(b.stable))} stable, {int(np.sum(b.feasible))} feasible; {specials}; largest amplitudes: "
            f"{biggest or 'none'}; stop: {b.stop_reason.value}")
