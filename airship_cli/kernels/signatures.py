"""What is compiled ahead of time: every kernel entry point with its variants, as data.

An entry point is named ``module:function`` (the module that marks it with ``loader.kernel``). A variant
is a suffix and numba types of its return value and arguments, written as numba's short names: ``f8``,
``c16``, ``i8``, ``b1`` scalars, ``f8[:]`` / ``c16[:, :]`` arrays of any layout (``[::1]`` contiguous,
for returned new arrays only), ``UniTuple(f8, 3)``. The variants are those the callers use (float64,
and complex128 where the complex step goes through the entry point); a call with other argument types
is compiled just in time instead (``loader``).

:data:`KERNEL_SOURCES` is every file whose code or constants are compiled into the kernels (relative to
the ``airship_cli`` folder): the key of the built module hashes them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

KERNEL_SOURCES = (
    "model/equations.py", "model/trim_equations.py", "model/atmosphere.py", "model/names.py",
    "model/params.py", "simulation/controls.py", "simulation/flight_kernels.py",
    "kernels/marks.py", "kernels/signatures.py", "kernels/build.py", "continuation/codim2/dense.py",
    "continuation/codim2/differences.py",
)

# the modules that mark the entry points (imported by the build)
MODULES = ("airship_cli.model.equations", "airship_cli.model.trim_equations", "airship_cli.model.atmosphere",
           "airship_cli.simulation.controls", "airship_cli.simulation.flight_kernels",
           "airship_cli.continuation.codim2.dense", "airship_cli.continuation.codim2.differences")

F8, C16, I8, B1 = "f8", "c16", "i8", "b1"
F8_1, F8_2, F8_3, I8_1, I8_2 = "f8[:]", "f8[:, :]", "f8[:, :, :]", "i8[:]", "i8[:, :]"
C16_2 = "c16[:, :]"
NEW_F8_1, NEW_F8_2 = "f8[::1]", "f8[:, ::1]"
_DTYPE_CHARS = {name: np.dtype(name).char for name in ("f8", "c16", "i8")}


@dataclass(frozen=True)
class Variant:
    suffix: str
    result: str
    args: tuple[str, ...]

    @property
    def signature(self) -> str:
        """numba's signature string, e.g. ``void(f8[:], f8[:, :])``."""
        return f"{self.result}({', '.join(self.args)})"

    @property
    def arrays(self) -> tuple[int, ...]:
        """Positions of the array arguments."""
        return tuple(i for i, a in enumerate(self.args) if "[" in a)

    @property
    def dispatch_key(self) -> tuple[tuple[str, int], ...]:
        """(dtype char, ndim) of each array argument: what a call's arrays must have to take this variant."""
        return tuple((_DTYPE_CHARS[self.args[i].split("[")[0]], self.args[i].count(":")) for i in self.arrays)


def _real_complex(result: str, args: tuple[str, ...], complex_at) -> tuple[Variant, ...]:
    """The float64 variant ``args`` and its complex128 twin (the arrays at ``complex_at`` complex)."""
    twin = tuple(a.replace("f8[", "c16[") if i in complex_at else a for i, a in enumerate(args))
    return Variant("f8", result, args), Variant("c16", result, twin)


def _one(result: str, *args: str) -> tuple[Variant, ...]:
    return (Variant("f8", result, args),)


_TRIM_SPEC = (F8_1, F8_1, I8_1, I8_2)      # pv, base, slots, rows
_DENSE = "airship_cli.continuation.codim2.dense"
_DIFF = "airship_cli.continuation.codim2.differences"

EXPORTS: dict[str, tuple[Variant, ...]] = {
    "airship_cli.model.equations:derivative_columns": _real_complex("void", (F8_1, F8_2, F8_2), (1, 2)),
    "airship_cli.model.equations:jacobian_columns": _one("void", F8_1, F8_2, F8_3),
    "airship_cli.model.equations:first_jacobian_columns": _one("void", F8_1, F8_2, I8, F8_3),
    "airship_cli.model.equations:derivative_12": _one(NEW_F8_1, F8_1, F8_1, *(F8,) * 6, B1, *(F8,) * 6),
    "airship_cli.model.equations:body_gust": _one("UniTuple(f8, 3)", *(F8,) * 6),
    "airship_cli.model.equations:wind_angle_columns": _real_complex("void", (F8_1,) * 4 + (F8_2,), range(5)),
    "airship_cli.model.trim_equations:trim_columns": _real_complex("void", (*_TRIM_SPEC, F8_2, F8_2), (4, 5)),
    "airship_cli.model.trim_equations:trim_point": _one(F8_1, *_TRIM_SPEC, F8_1, F8, F8),
    "airship_cli.model.trim_equations:trim_jacobian": _one(NEW_F8_2, *_TRIM_SPEC, F8_1, F8, F8, I8),
    "airship_cli.model.atmosphere:_density_point": _one(F8, F8),
    "airship_cli.model.atmosphere:_isa_points": _one("void", F8_1, F8_2),
    "airship_cli.simulation.controls:law_controls": _one(NEW_F8_1, F8_1, F8, F8, F8),
    "airship_cli.simulation.flight_kernels:phase_rates": _one(NEW_F8_1, F8, F8_1, F8_1, F8_1, F8_1),
    "airship_cli.simulation.flight_kernels:bounds_step": _one(B1, F8_1, I8_1, *(F8_1,) * 5),
    # the small dense algebra of a Hopf-curve point (issue 15)
    f"{_DENSE}:hopf_bordered": _one("void", F8_2, F8, F8_2, F8_2, F8_2),
    f"{_DENSE}:derivative_points": _one("void", F8_1, F8_2, F8_2, I8, F8_1, F8, F8_2, F8_1),
    f"{_DENSE}:hopf_rows": _one("void", F8_2, F8_3, F8_1, F8_2, I8, F8_2, F8_3),
    f"{_DENSE}:critical_pair": _one(B1, F8_2, F8_2, F8_1, F8_1, F8, C16_2, F8_2, F8_2, F8_1),
    f"{_DENSE}:first_lyapunov_plane": _one(F8, F8_2, F8, C16_2, F8_2, I8, F8_3, F8_2, F8_1),
    f"{_DIFF}:lyapunov_points_first": _one("void", F8_1, C16_2, F8_1, F8, F8, F8_2),
    f"{_DIFF}:lyapunov_points_second": _one(B1, F8_1, C16_2, F8_1, F8, F8, F8_2, F8, F8_2, C16_2, F8_2),
    f"{_DIFF}:lyapunov_from_points": _one(F8, F8_1, C16_2, F8_1, F8, F8, C16_2, F8_2),
    f"{_DENSE}:fold_bordered": _one("void", F8_2, F8_1, F8_1, F8_2),
    f"{_DIFF}:difference_columns": _one("void", F8_2, F8_1, F8, F8_2),
    f"{_DIFF}:difference_jacobians": _one("void", F8_2, F8_2, F8_1, F8, F8_3),
    f"{_DIFF}:directional_points": _one("void", F8_1, F8_2, F8_1, F8, F8_1, F8_2, F8_1),
    f"{_DIFF}:directional_from": _one("void", F8_2, F8_1, F8_1, I8, F8_2, F8_2),
}


def symbol(entry: str, variant: Variant) -> str:
    """The name of a variant in the built module: ``equations__derivative_columns__c16``."""
    module, name = entry.split(":")
    return f"{module.rsplit('.', 1)[1]}__{name}__{variant.suffix}"
