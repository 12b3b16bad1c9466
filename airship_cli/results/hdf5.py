"""HDF5 result files of `airship continue` (schema documented in docs/results.md).

Layout (schema_version 1; 2 for files with the optional ``/curves`` or ``/cycles`` groups; readers
accept both):
- file attributes: ``tool_version``, ``schema_version``, ``kind`` ("continuation"), ``scenario_name``,
  ``scenario_yaml``, ``vehicle_yaml``, ``created_utc``, ``warnings``;
- ``/branches/<name>``: datasets ``parameter`` (N), ``states`` (N, n), ``controls`` (N, m),
  ``outputs`` (N, k), each with ``names`` and ``units`` attributes (SI, radians); ``eigenvalues``
  (N, n) complex; ``n_unstable`` (N); ``stable`` and ``feasible`` (N) booleans; optional (airship)
  ``eigenvalues_altitude`` (N, 9) complex, ``stable_altitude`` and ``stable_fixed_density_only`` (N)
  booleans; ``special_points`` a compound table; group attributes ``stop_reason``, ``message``,
  ``free``, counts and timing;
- ``/probes/<name>`` (optional, schema version 2): the probe branches of an envelope, each laid out as a
  branch, with group attributes ``second_name``, ``second_value`` (SI), ``second_unit`` and ``source``.
"""

from __future__ import annotations

from dataclasses import fields
from pathlib import Path

import h5py
import numpy as np

from airship_cli.continuation.kinds import BUILTIN_LABELS, Field, branch_fields, kind
from airship_cli.results.curves import read_curve, write_curve
from airship_cli.results.h5io import (  # the shared conventions (the underscored names: for older importers)
    EXTENDED_SCHEMA_VERSION,
    READABLE_SCHEMA_VERSIONS,
    SCHEMA_VERSION,
    completeness,
    open_result,
    read_file,
    read_record,
    write_file,
    write_record,
)
from airship_cli.results.h5io import Corrupt as _Corrupt
from airship_cli.results.h5io import attr_text as _attr_text
from airship_cli.results.h5io import check_rows as _check_rows
from airship_cli.results.h5io import dataset as _dataset
from airship_cli.results.h5io import read_named as _read_named
from airship_cli.results.h5io import strings as _strings
from airship_cli.results.h5io import text_list as _text_list
from airship_cli.results.h5io import write_named as _named
from airship_cli.results.records import (
    BRANCH_LAYOUT,
    ContinuationResult,
    DesignMargin,
    ProbeBranch,
    SpecialPointRecord,
    TrimBranch,
)

__all__ = ["EXTENDED_SCHEMA_VERSION", "KIND_CONTINUATION", "READABLE_SCHEMA_VERSIONS", "SCHEMA_VERSION",
           "completeness", "open_result", "read_branch", "read_continuation", "read_result", "write_branch",
           "write_result", "_attr_text"]   # _attr_text: simulation/loader.py

KIND_CONTINUATION = "continuation"
OPTIONAL_GROUPS = ("cycles", "curves", "probes")   # written only when the run has them (schema version 2)

_SP_FIXED = ("kind", "name", "index", "parameter", "precision", "converged", "n_unstable_before",
             "n_unstable_after", "states", "controls", "outputs")   # every kind's columns


def _sp_fields(points) -> tuple[Field, ...]:
    """The kinds' own columns of a special-point table (:func:`.kinds.branch_fields`), then any
    other field the points carry (unit "1")."""
    fields = list(branch_fields(p.kind for p in points))
    known = {f.name for f in fields}
    for p in points:
        for name in p.data:
            if name not in known:
                known.add(name)
                fields.append(Field(name, "1"))
    return tuple(fields)


def _write_special_points(group: h5py.Group, branch: TrimBranch) -> None:
    points = branch.special_points
    sp = group.create_group("special_points")
    sp.create_dataset("kind", data=_strings(p.kind for p in points))
    sp.create_dataset("name", data=_strings(p.name for p in points))
    for key in ("index", "n_unstable_before", "n_unstable_after"):
        sp.create_dataset(key, data=np.array([getattr(p, key) for p in points], dtype=np.int64))
    sp.create_dataset("converged", data=np.array([p.converged for p in points], dtype=bool))
    ds = sp.create_dataset("parameter", data=np.array([p.parameter for p in points], dtype=float))
    ds.attrs["units"] = branch.parameter_unit
    for f in _sp_fields(points):
        ds = sp.create_dataset(f.name, data=np.array([p.value(f.name) for p in points], dtype=float))
        ds.attrs["units"] = f.unit
    ds = sp.create_dataset("precision", data=np.array([p.precision for p in points], dtype=float))
    ds.attrs["units"] = branch.parameter_unit
    n, m, k = len(branch.state_names), len(branch.control_names), len(branch.output_names)
    for key, width, names, units in (("states", n, branch.state_names, branch.state_units),
                                     ("controls", m, branch.control_names, branch.control_units),
                                     ("outputs", k, branch.output_names, branch.output_units)):
        data = np.array([getattr(p, key) for p in points], dtype=float).reshape(len(points), width)
        _named(sp, key, data, names, units)


def _write_altitude_mode(group: h5py.Group, branch: TrimBranch) -> None:
    """Stability with the altitude mode (docs/results.md): optional datasets, ignored by older readers."""
    ds = group.create_dataset("eigenvalues_altitude", data=np.asarray(branch.eigenvalues_altitude, dtype=complex))
    ds.attrs["units"] = "1/s"
    ds.attrs["states"] = _strings([*branch.state_names, "altitude"])
    group.create_dataset("stable_altitude", data=np.asarray(branch.stable_altitude, dtype=bool))
    group.create_dataset("stable_fixed_density_only", data=np.asarray(branch.stable_fixed_density_only, bool))


def _write_design(group: h5py.Group, branch: TrimBranch) -> None:
    """The designed points' margin (group attributes) and the aerodynamic validity per point (optional)."""
    group.attrs["design_min_damping_ratio"] = float(branch.design_margin.min_damping_ratio)
    group.attrs["design_min_decay_rate_per_s"] = float(branch.design_margin.min_decay_rate)
    if branch.aero_valid is not None:
        group.create_dataset("aero_valid", data=np.asarray(branch.aero_valid, dtype=bool))


def _read_design(group: h5py.Group, rows: int) -> dict:
    """Margin and validity when the file has them (older files: the default margin, validity unknown)."""
    margin = DesignMargin(
        min_damping_ratio=float(group.attrs.get("design_min_damping_ratio", DesignMargin().min_damping_ratio)),
        min_decay_rate=float(group.attrs.get("design_min_decay_rate_per_s", DesignMargin().min_decay_rate)))
    valid = _dataset(group, "aero_valid")[()].astype(bool) if "aero_valid" in group else None
    if valid is not None:
        _check_rows(group, rows, {"aero_valid": valid})
    return {"design_margin": margin, "aero_valid": valid}


def _read_altitude_mode(group: h5py.Group, rows: int) -> dict:
    """The altitude-mode datasets when the file has them (files written before them: None)."""
    if "eigenvalues_altitude" not in group or "stable_altitude" not in group:
        return {"eigenvalues_altitude": None, "stable_altitude": None}
    data = {"eigenvalues_altitude": _dataset(group, "eigenvalues_altitude")[()],
            "stable_altitude": _dataset(group, "stable_altitude")[()].astype(bool)}
    _check_rows(group, rows, data)
    if np.ndim(data["eigenvalues_altitude"]) != 2:
        raise _Corrupt(f"{group.name}/eigenvalues_altitude has shape {np.shape(data['eigenvalues_altitude'])}, "
                       "expected (points, 9)")
    return data


def write_branch(group: h5py.Group, branch: TrimBranch) -> None:
    ds = group.create_dataset("parameter", data=branch.parameter)
    ds.attrs["names"] = _strings([branch.parameter_name])
    ds.attrs["units"] = _strings([branch.parameter_unit])
    write_record(group, branch, BRANCH_LAYOUT)
    if branch.has_altitude_mode:
        _write_altitude_mode(group, branch)
    _write_design(group, branch)
    _write_special_points(group, branch)
    group.attrs["parameter_name"] = branch.parameter_name


def write_result(result: ContinuationResult, path: str | Path, overwrite: bool = False) -> Path:
    """Write a continuation result atomically (temporary file, then rename)."""
    version = EXTENDED_SCHEMA_VERSION if result.cycles or result.curves or result.probes else SCHEMA_VERSION
    members = {"branches": result.branches, "cycles": result.cycles, "curves": result.curves,
               "probes": result.probes}
    return write_file(result, path, overwrite, KIND_CONTINUATION, members, WRITERS, version, OPTIONAL_GROUPS)


# ---------------------------------------------------------------------------------------------


def _read_special_points(group: h5py.Group) -> tuple[SpecialPointRecord, ...]:
    """The special-point table: the fixed columns, and as each point's ``data`` the columns of
    the fields its kind records (NaN kept) or, for a kind this process does not know, its finite
    values in the other columns."""
    sp = group["special_points"]
    if not isinstance(sp, h5py.Group):
        raise _Corrupt(f"{sp.name} is a dataset, expected a group")
    kinds = _dataset(sp, "kind")
    count = kinds.shape[0] if kinds.shape else 0
    columns = {key: _dataset(sp, key)[()] for key in _SP_FIXED[:8]}
    extra = {key: _dataset(sp, key)[()] for key in sp if key not in _SP_FIXED}
    states, controls, outputs = (_read_named(sp, key)[0] for key in ("states", "controls", "outputs"))
    _check_rows(sp, count, {**columns, **extra, "states": states, "controls": controls, "outputs": outputs})
    labels = _text_list(columns["kind"]) if count else ()
    points = []
    for i in range(count):
        own = kind(labels[i]).field_names()
        data = {key: float(col[i]) for key, col in extra.items()
                if key in own or (labels[i] not in BUILTIN_LABELS and np.isfinite(col[i]))}
        points.append(SpecialPointRecord(
            kind=labels[i], name=_text_list([columns["name"][i]])[0], index=int(columns["index"][i]),
            parameter=float(columns["parameter"][i]), states=states[i], controls=controls[i],
            outputs=outputs[i], data=data, precision=float(columns["precision"][i]),
            converged=bool(columns["converged"][i]), n_unstable_before=int(columns["n_unstable_before"][i]),
            n_unstable_after=int(columns["n_unstable_after"][i])))
    return tuple(points)


def read_branch(name: str, group: h5py.Group) -> TrimBranch:
    if not isinstance(group, h5py.Group):
        raise _Corrupt(f"{group.name} is a dataset, expected a group (one branch)")
    parameter, pnames, punits = _read_named(group, "parameter")
    if np.ndim(parameter) != 1:
        raise _Corrupt(f"{group.name}/parameter has shape {np.shape(parameter)}, expected one value per point")
    fields = read_record(group, BRANCH_LAYOUT, rows=len(parameter))
    eigenvalues, n = fields["eigenvalues"], len(fields["state_names"])
    if np.ndim(eigenvalues) != 2 or np.shape(eigenvalues)[1] != n:
        raise _Corrupt(f"{group.name}/eigenvalues has shape {np.shape(eigenvalues)}, expected "
                       f"({len(parameter)}, {n})")
    return TrimBranch(
        name=name, parameter_name=pnames[0], parameter_unit=punits[0], parameter=parameter, **fields,
        special_points=_read_special_points(group), **_read_altitude_mode(group, len(parameter)),
        **_read_design(group, len(parameter)),
    )


def read_continuation(path: str | Path) -> ContinuationResult:
    """Read a continuation result file back into the objects `run_continuation` returns (its branches,
    and its cycles and curves when it has them)."""
    header, groups = read_file(path, KIND_CONTINUATION, READERS, OPTIONAL_GROUPS)
    return ContinuationResult(**header, **groups)


read_result = read_continuation        # the name of older callers (results.read_result dispatches by kind)

PROBE_ATTRS = ("second_name", "second_unit", "source")   # text attributes of a probe beside its branch's


def write_probe(group: h5py.Group, probe: ProbeBranch) -> None:
    """``/probes/<name>``: the branch's layout, with its second parameter (``second_value``, SI, and its
    ``second_name``, ``second_unit``) and the curve point it started from (``source``)."""
    write_branch(group, probe)
    group.attrs["second_value"] = float(probe.second_value)
    for key in PROBE_ATTRS:
        group.attrs[key] = str(getattr(probe, key))


def read_probe(name: str, group: h5py.Group) -> ProbeBranch:
    branch = read_branch(name, group)
    extra = {key: _attr_text(group, key) for key in PROBE_ATTRS}
    return ProbeBranch(**{f.name: getattr(branch, f.name) for f in fields(TrimBranch)},
                       second_value=float(group.attrs.get("second_value", np.nan)), **extra)


def _write_cycles(group: h5py.Group, record) -> None:
    """``/cycles/<name>`` (:mod:`airship_cli.results.cycles`)."""
    from airship_cli.results.cycles import write_cycle_branch  # the engine's cycles: ~0.7 s to import (note)

    write_cycle_branch(group, record)


def _read_cycles(name: str, group: h5py.Group):
    """``/cycles/<name>`` read back (:mod:`airship_cli.results.cycles`)."""
    from airship_cli.results.cycles import read_cycle_branch  # the engine's cycles: ~0.7 s to import (note)

    return read_cycle_branch(name, group)


# the groups of a continuation file with the writer and the reader of one member of each. Note: the cycles'
# module imports the engine's periodic orbits (collocation, scipy.interpolate: ~0.7 s), which a file without
# /cycles never needs: it is imported when a file has them (tests/results/test_registry.py checks it)
WRITERS = {"branches": write_branch, "cycles": _write_cycles, "curves": write_curve, "probes": write_probe}
READERS = {"branches": read_branch, "cycles": _read_cycles, "curves": read_curve, "probes": read_probe}
