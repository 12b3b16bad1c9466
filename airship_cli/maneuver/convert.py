"""Engine Branch -> TrimBranch: controls, outputs and feasibility at every point."""

from __future__ import annotations

import math

import numpy as np

from airship_cli import model
from airship_cli.continuation.kinds import kind
from airship_cli.maneuver.problem import ManeuverProblem
from airship_cli.maneuver.result import SpecialPointRecord, TrimBranch
from airship_cli.units import si_label


def _airship_columns(mp: ManeuverProblem, unknowns: np.ndarray, parameter: np.ndarray):
    """States, controls and outputs (rows = points) of unknowns (rows = points)."""
    layout = mp.layout
    u = unknowns.T
    x, controls, density = layout.split(u, parameter)
    density = np.broadcast_to(np.asarray(density, dtype=float), parameter.shape)
    out = model.outputs(x, controls, density, layout.vehicle)
    return x.T.copy(), controls.T.copy(), np.asarray(out).T.copy()


def columns(mp: ManeuverProblem, unknowns: np.ndarray, parameter: np.ndarray):
    """(states, controls, outputs) arrays, each (N, ·), for rows of unknowns."""
    unknowns = np.atleast_2d(unknowns)
    parameter = np.atleast_1d(np.asarray(parameter, dtype=float))
    if mp.layout is None:
        n = unknowns.shape[0]
        return unknowns.copy(), np.zeros((n, 0)), np.zeros((n, 0))
    return _airship_columns(mp, unknowns, parameter)


def names_and_units(mp: ManeuverProblem):
    if mp.layout is None:
        names = tuple(mp.scenario.system.state_names)
        return names, ("1",) * len(names), (), (), (), ()
    return (tuple(model.STATE_NAMES), tuple(model.STATE_UNITS), tuple(model.CONTROL_NAMES),
            tuple(model.CONTROL_UNITS), tuple(model.OUTPUT_NAMES), tuple(model.OUTPUT_UNITS))


def feasibility(mp: ManeuverProblem, states, controls, outputs) -> np.ndarray:
    """True where every limit of the scenario holds."""
    snames, _, cnames, _, onames, _ = names_and_units(mp)
    ok = np.ones(states.shape[0], dtype=bool)
    for limit in mp.scenario.limits:
        name = limit.quantity.name
        for names, data in ((snames, states), (cnames, controls), (onames, outputs)):
            if name in names:
                ok &= limit.holds(data[:, names.index(name)])
                break
    return ok


def _num(value) -> float:
    return math.nan if value is None else float(value)


def special_point_data(sp) -> dict[str, float]:
    """The recorded fields of an engine special point: every field its kind records (NaN where the
    point has none, e.g. a Hopf point whose location failed), then any other it carries."""
    fields = kind(sp.kind).field_names()
    data = {name: _num(sp.data.get(name)) for name in fields}
    data.update((name, _num(value)) for name, value in sp.data.items() if name not in data)
    return data


def _special_point(sp, states, controls, outputs) -> SpecialPointRecord:
    """The record of an engine special point, with its states, controls and outputs (1-D)."""
    return SpecialPointRecord(
        kind=sp.kind, name=sp.name, index=int(sp.index), parameter=float(sp.parameter),
        states=states, controls=controls, outputs=outputs, data=special_point_data(sp),
        precision=_num(sp.precision),
        converged=bool(sp.converged), n_unstable_before=int(sp.n_unstable_before),
        n_unstable_after=int(sp.n_unstable_after),
    )


def to_trim_branch(mp: ManeuverProblem, branch, name: str) -> TrimBranch:
    """Convert the engine's Branch into the tool's TrimBranch (the columns of the points and of the
    special points in one call of the model: the outputs are computed column by column)."""
    parameter = np.asarray(branch.parameter, dtype=float)
    specials = branch.special_points
    n = parameter.size
    unknowns = np.asarray(branch.unknowns)
    if specials:
        unknowns = np.vstack([unknowns, [np.asarray(sp.unknowns, dtype=float) for sp in specials]])
    every = np.concatenate([parameter, [float(sp.parameter) for sp in specials]])
    all_states, all_controls, all_outputs = columns(mp, unknowns, every)
    states, controls, outputs = all_states[:n], all_controls[:n], all_outputs[:n]
    snames, sunits, cnames, cunits, onames, ounits = names_and_units(mp)
    p = mp.scenario.parameter
    return TrimBranch(
        name=name, parameter_name=p.name, parameter_unit=si_label(p.quantity.dimension),
        parameter=parameter, state_names=snames, state_units=sunits, states=states,
        control_names=cnames, control_units=cunits, controls=controls,
        output_names=onames, output_units=ounits, outputs=outputs,
        eigenvalues=np.asarray(branch.eigenvalues), n_unstable=np.asarray(branch.n_unstable),
        stable=np.asarray(branch.stable, dtype=bool), feasible=feasibility(mp, states, controls, outputs),
        special_points=tuple(_special_point(sp, all_states[n + k], all_controls[n + k], all_outputs[n + k])
                             for k, sp in enumerate(specials)),
        free=tuple(mp.scenario.free), stop_reason=str(getattr(branch.stop_reason, "name", branch.stop_reason)),
        message=str(branch.message), n_function_evals=int(branch.n_function_evals),
        n_newton_iterations=int(branch.n_newton_iterations),
    )
