"""HDF5 records of two-parameter curves, ``/curves/<name>`` (docs/results.md).

Each curve group holds ``parameters`` (M, 2) with ``names``/``units`` attributes (SI), ``states``,
``controls``, ``outputs`` (M, ·) with names and units, ``eigenvalues`` (M, n) complex, ``omega``
(M,) rad/s (NaN off Hopf curves and on neutral-saddle stretches), ``neutral_saddle`` and
``special_mask`` (M,) booleans, and ``special_points``: ``kind``, ``name``, ``index`` (its row),
``parameters`` (K, 2), ``converged`` and one float column per defining quantity the table of
kinds declares for the codimension-2 kinds (``c``, ``a``, ``b``, ``l2`` with their estimated
errors ``c_error`` …, ``omega``, ``omega1``, ``omega2``; NaN where a kind has none). Group attributes:
``kind`` (LP, H, SAT-<limit>), ``source`` (the point it was followed from), ``stop_reason``,
``message``, ``start_parameters`` (the source point's two parameters, SI). Writers take an open
group: the result file writer calls :func:`write_curves` inside
its atomic write.
"""

from __future__ import annotations

import h5py
import numpy as np

from airship_cli.continuation.kinds import LEVEL_CURVE, kinds
from airship_cli.results.h5io import (
    dataset,
    read_named,
    read_record,
    text_list,
    write_named,
    write_record,
    write_strings,
)
from airship_cli.results.records_curves import CURVE_LAYOUT, CurvePoint, ManeuverCurve


def coefficient_units() -> dict[str, str]:
    """The defining quantities the codimension-2 kinds record (``Kind.records`` of the table of
    kinds), name → unit, each name once."""
    out: dict[str, str] = {}
    for row in kinds(LEVEL_CURVE):
        for f in row.records:
            out.setdefault(f.name, f.unit)
    return out


def write_curves(group: h5py.Group, curves: dict[str, ManeuverCurve]) -> None:
    """``group``/<name> for every curve (``group`` is the file's ``/curves``)."""
    for name, curve in curves.items():
        write_curve(group.create_group(name), curve)




def write_curve(group: h5py.Group, curve: ManeuverCurve) -> None:
    write_record(group, curve, CURVE_LAYOUT)
    group.attrs["start_parameters"] = np.asarray(curve.start_parameters, dtype=float)
    _write_points(group.create_group("special_points"), curve)


def _write_points(sp: h5py.Group, curve: ManeuverCurve) -> None:
    points = curve.special_points
    write_strings(sp, "kind", (p.kind for p in points))
    write_strings(sp, "name", (p.name for p in points))
    sp.create_dataset("index", data=np.array([p.index for p in points], dtype=np.int64))
    sp.create_dataset("converged", data=np.array([p.converged for p in points], dtype=bool))
    params = np.array([p.parameters for p in points], dtype=float).reshape(len(points), 2)
    write_named(sp, "parameters", params, curve.parameter_names, curve.parameter_units)
    for key, unit in coefficient_units().items():
        values = [p.coefficients.get(key, np.nan) for p in points]
        sp.create_dataset(key, data=np.array(values, dtype=float)).attrs["units"] = unit


def read_curves(group: h5py.Group) -> dict[str, ManeuverCurve]:
    """Every curve below ``group`` (the file's ``/curves``), by name."""
    return {name: read_curve(name, group[name]) for name in group}


def read_curve(name: str, group: h5py.Group) -> ManeuverCurve:
    fields = read_record(group, CURVE_LAYOUT)
    fields["parameters"] = np.asarray(fields["parameters"], dtype=float).reshape(-1, 2)
    fields["parameter_names"], fields["parameter_units"] = tuple(fields["parameter_names"][:2]), \
        tuple(fields["parameter_units"][:2])
    return ManeuverCurve(
        name=name, **fields, special_points=_read_points(group["special_points"]),
        start_parameters=tuple(float(v) for v in group.attrs.get("start_parameters", (np.nan, np.nan))))


def _read_points(sp: h5py.Group) -> tuple[CurvePoint, ...]:
    kinds = text_list(dataset(sp, "kind")[()])
    count = len(kinds)
    names = text_list(dataset(sp, "name")[()])
    index, converged = dataset(sp, "index")[()], dataset(sp, "converged")[()]
    params = read_named(sp, "parameters")[0].reshape(count, 2)
    coeff = {key: dataset(sp, key)[()] for key in coefficient_units() if key in sp}
    return tuple(CurvePoint(kinds[i], names[i], int(index[i]), (float(params[i, 0]), float(params[i, 1])),
                            bool(converged[i]), {k: float(v[i]) for k, v in coeff.items() if np.isfinite(v[i])})
                 for i in range(count))

