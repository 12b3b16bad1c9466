"""HDF5 records of branches of limit cycles, ``/cycles/<name>`` (docs/results.md).

Each group holds, for its N cycles (SI, radians):
- ``parameter`` (N,) with ``names``/``units`` attributes; ``period`` (N,) s;
- ``profiles`` (N, NTST·NCOL+1, n): the states at the collocation nodes, ``names``/``units``
  attributes; ``node_times`` (N, NTST·NCOL+1) and ``mesh`` (N, NTST+1): normalised times in [0, 1]
  (multiply by the period);
- ``multipliers`` (N, n) complex Floquet multipliers (descending modulus) and ``trivial_error``
  (N,) = |μ_trivial − 1|; ``n_unstable`` (N,), ``stable``, ``feasible``, ``special_mask`` (N,) booleans;
- ``state_max``, ``state_min``, ``amplitude`` (N, n) and ``output_max``, ``output_min`` (N, k), with
  names and units; ``controls`` (N, m): the fixed controls each cycle is flown at (names, units);
- ``equilibria`` (group, optional): the open-loop equilibria the cycles surround (the same fixed
  controls and parameter, through the Hopf point): ``parameter`` (M,), ``states`` (M, n) with
  names/units, ``eigenvalues`` (M, n) complex (descending real part), ``stable`` (M,);
- ``predicted_amplitude`` (N, n, optional: cycles from a Hopf point): the normal form's half peak-to-peak
  amplitude of every state at each cycle's parameter (names/units), 2|z||q| with |z|² = −μ'(λ − λ₀)/(ω l₁)
  (NaN where it predicts no cycle); attributes ``hopf_parameter`` λ₀, ``frequency`` ω, ``lyapunov`` l₁,
  ``crossing_speed`` μ'(λ₀), ``eigenvector_modulus`` |q| (each with a ``*_units`` attribute);
- ``special_points``: ``kind`` (LPC, PD, NS), ``index`` (its row), ``parameter``, ``period``,
  ``converged``, ``multipliers`` (K, n).
Group attributes: ``source`` (the Hopf point, e.g. ``main:H1``), ``stop_reason``, ``message``,
``ntst``, ``ncol``, ``trivial_tol`` (multipliers count as accurate where trivial_error ≤ it).
Writers take an open group: the result file writer calls :func:`write_cycles` inside its atomic
write.
"""

from __future__ import annotations

import h5py
import numpy as np

from airship_cli.continuation.periodic import CycleBranch, CycleSpecialPoint, CycleStopReason, HopfNormalForm
from airship_cli.results.h5io import Corrupt, dataset, read_named, strings, text_list, write_named, write_strings
from airship_cli.results.records_curves import ManeuverCycles, OpenLoopEquilibria


def write_cycles(group: h5py.Group, cycles: dict[str, ManeuverCycles]) -> None:
    """``group``/<name> for every branch of cycles (``group`` is the file's ``/cycles``)."""
    for name, record in cycles.items():
        write_cycle_branch(group.create_group(name), record)


def write_cycle_branch(group: h5py.Group, record: ManeuverCycles) -> None:
    b = record.branch
    n, N = len(b.state_names), len(b)
    group.attrs["source"] = record.source
    group.attrs["stop_reason"] = b.stop_reason.value
    group.attrs["message"] = b.message
    group.attrs["ntst"], group.attrs["ncol"] = b.ntst, b.ncol
    group.attrs["trivial_tol"] = float(b.trivial_tol)
    write_named(group, "parameter", b.parameter, [b.parameter_name], [record.parameter_unit])
    group.create_dataset("period", data=np.asarray(b.period, dtype=float)).attrs["units"] = "s"
    prof = group.create_dataset("profiles", data=np.asarray(b.profiles, dtype=float).reshape(N, -1, n))
    prof.attrs["names"], prof.attrs["units"] = strings(b.state_names), strings(record.state_units)
    group.create_dataset("node_times", data=np.asarray(b.node_times, dtype=float)).attrs["units"] = "1"
    group.create_dataset("mesh", data=np.asarray(b.meshes, dtype=float)).attrs["units"] = "1"
    group.create_dataset("multipliers", data=np.asarray(b.multipliers, dtype=complex).reshape(N, n))
    group.create_dataset("trivial_error", data=np.asarray(b.trivial_error, dtype=float))
    group.create_dataset("n_unstable", data=np.asarray(b.n_unstable, dtype=np.int64))
    for key in ("stable", "feasible", "special_mask"):
        group.create_dataset(key, data=np.asarray(getattr(b, key), dtype=bool))
    for key in ("state_max", "state_min", "amplitude"):
        write_named(group, key, getattr(b, key), b.state_names, record.state_units)
    k = len(b.output_names)
    for key in ("output_max", "output_min"):
        write_named(group, key, np.asarray(getattr(b, key), dtype=float).reshape(N, k), b.output_names,
                    record.output_units)
    m = len(record.control_names)
    write_named(group, "controls", np.asarray(record.controls, dtype=float).reshape(N, m), record.control_names,
                record.control_units)
    _write_points(group.create_group("special_points"), record)
    if record.equilibria is not None:
        _write_equilibria(group.create_group("equilibria"), record)
    if b.normal_form is not None:
        _write_normal_form(group, record)


NORMAL_FORM = "predicted_amplitude"


def _write_normal_form(group: h5py.Group, record: ManeuverCycles) -> None:
    """The normal form's amplitude prediction at each cycle's parameter, with its coefficients as attributes."""
    b, nf = record.branch, record.branch.normal_form
    ds = write_named(group, NORMAL_FORM, b.predicted_amplitude, b.state_names, record.state_units)
    ds.attrs["hopf_parameter"] = nf.parameter
    ds.attrs["hopf_parameter_units"] = record.parameter_unit
    ds.attrs["frequency"], ds.attrs["frequency_units"] = nf.frequency, "rad/s"
    ds.attrs["lyapunov"], ds.attrs["lyapunov_units"] = nf.lyapunov, "1"
    ds.attrs["crossing_speed"] = nf.crossing_speed
    ds.attrs["crossing_speed_units"] = f"1/s per {record.parameter_unit}"
    ds.attrs["eigenvector_modulus"] = np.asarray(nf.eigenvector_modulus, dtype=float)


def _read_normal_form(group: h5py.Group) -> HopfNormalForm | None:
    """The stored normal form (None in a file written before it was stored, or for cycles not from a Hopf point)."""
    if NORMAL_FORM not in group:
        return None
    a = dataset(group, NORMAL_FORM).attrs
    return HopfNormalForm(float(a["hopf_parameter"]), float(a["frequency"]), float(a["lyapunov"]),
                          float(a["crossing_speed"]), np.asarray(a["eigenvector_modulus"], dtype=float))


def _write_equilibria(eq: h5py.Group, record: ManeuverCycles) -> None:
    e, names = record.equilibria, record.branch.state_names
    write_named(eq, "parameter", e.parameter, [record.branch.parameter_name], [record.parameter_unit])
    write_named(eq, "states", np.asarray(e.states, dtype=float).reshape(len(e), len(names)), names, record.state_units)
    eq.create_dataset("eigenvalues", data=np.asarray(e.eigenvalues, dtype=complex).reshape(len(e), -1))
    eq.create_dataset("stable", data=np.asarray(e.stable, dtype=bool))


def _read_equilibria(group: h5py.Group) -> OpenLoopEquilibria | None:
    if "equilibria" not in group:
        return None
    eq = group["equilibria"]
    parameter = read_named(eq, "parameter")[0]
    states = read_named(eq, "states")[0]
    return OpenLoopEquilibria(parameter=np.asarray(parameter, dtype=float),
                              states=np.asarray(states, dtype=float).reshape(parameter.shape[0], -1),
                              eigenvalues=dataset(eq, "eigenvalues")[()],
                              stable=dataset(eq, "stable")[()].astype(bool))


def _write_points(sp: h5py.Group, record: ManeuverCycles) -> None:
    points, n = record.branch.special_points, len(record.branch.state_names)
    write_strings(sp, "kind", (p.kind for p in points))
    sp.create_dataset("index", data=np.array([p.index for p in points], dtype=np.int64))
    sp.create_dataset("converged", data=np.array([p.converged for p in points], dtype=bool))
    sp.create_dataset("parameter", data=np.array([p.parameter for p in points], dtype=float)).attrs["units"] = \
        record.parameter_unit
    sp.create_dataset("period", data=np.array([p.period for p in points], dtype=float)).attrs["units"] = "s"
    sp.create_dataset("multipliers", data=np.array([p.multipliers for p in points], dtype=complex).reshape(-1, n))


def read_cycles(group: h5py.Group) -> dict[str, ManeuverCycles]:
    """Every branch of cycles below ``group`` (the file's ``/cycles``), by name."""
    return {name: read_cycle_branch(name, group[name]) for name in group}


def read_cycle_branch(name: str, group: h5py.Group) -> ManeuverCycles:
    parameter, pnames, punits = read_named(group, "parameter")
    N = parameter.shape[0]
    prof = dataset(group, "profiles")
    profiles = prof[()]
    state_names, state_units = text_list(prof.attrs["names"]), text_list(prof.attrs["units"])
    if profiles.ndim != 3 or profiles.shape[0] != N or profiles.shape[2] != len(state_names):
        raise Corrupt(f"{prof.name} has shape {profiles.shape}, expected ({N}, nodes, {len(state_names)})")
    smax = read_named(group, "state_max")[0]
    omax, onames, ounits = read_named(group, "output_max")
    stop = str(group.attrs["stop_reason"])
    try:
        reason = CycleStopReason(stop)
    except ValueError:
        raise Corrupt(f"{group.name} has an unknown stop_reason {stop!r}") from None
    branch = CycleBranch(
        parameter=parameter, period=dataset(group, "period")[()], profiles=profiles,
        meshes=dataset(group, "mesh")[()], node_times=dataset(group, "node_times")[()],
        multipliers=dataset(group, "multipliers")[()], trivial_error=dataset(group, "trivial_error")[()],
        n_unstable=dataset(group, "n_unstable")[()], stable=dataset(group, "stable")[()].astype(bool),
        state_max=smax.reshape(N, -1), state_min=read_named(group, "state_min")[0].reshape(N, -1),
        output_max=np.asarray(omax, dtype=float).reshape(N, len(onames)),
        output_min=np.asarray(read_named(group, "output_min")[0], dtype=float).reshape(N, len(onames)),
        feasible=dataset(group, "feasible")[()].astype(bool),
        special_mask=dataset(group, "special_mask")[()].astype(bool),
        special_points=_read_points(group["special_points"]), stop_reason=reason,
        message=str(group.attrs["message"]), state_names=state_names, output_names=onames,
        parameter_name=pnames[0], ntst=int(group.attrs["ntst"]), ncol=int(group.attrs["ncol"]),
        trivial_tol=float(group.attrs.get("trivial_tol", 1e-8)), normal_form=_read_normal_form(group))
    controls, cnames, cunits = read_named(group, "controls") if "controls" in group else (np.zeros((N, 0)), (), ())
    return ManeuverCycles(name=name, source=str(group.attrs["source"]), parameter_unit=punits[0],
                          state_units=state_units, output_units=ounits, branch=branch, control_names=cnames,
                          control_units=cunits, controls=np.asarray(controls, dtype=float).reshape(N, len(cnames)),
                          equilibria=_read_equilibria(group))


def _read_points(sp: h5py.Group) -> list[CycleSpecialPoint]:
    kinds = text_list(dataset(sp, "kind")[()])
    index, converged = dataset(sp, "index")[()], dataset(sp, "converged")[()]
    parameter, period = dataset(sp, "parameter")[()], dataset(sp, "period")[()]
    mu = dataset(sp, "multipliers")[()]
    return [CycleSpecialPoint(kinds[i], int(index[i]), float(parameter[i]), float(period[i]), mu[i].copy(),
                              bool(converged[i])) for i in range(len(kinds))]
