"""The ahead-of-time kernels give the numbers of numba's just-in-time kernels, bit for bit: every
exported variant (float64 and complex128) on random inputs of every vehicle kind, near α = β = 0 (the
kink of sin α |sin α|), complex steps of 1e-30 and of 0.1 (the two branches of the complex sine), NaN
and the division by zero at V = 0. Both are compiled from the same Python functions by the same numba
with the same options (no fast-math: no contraction into FMA, no reassociation), and both call the same
libm, so anything but equal bits is a bug.

These tests need the module built by ``make install`` (``python -m airship_cli.kernels.build``, about a
minute): without it they are skipped, never built here.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from airship_cli.kernels import loader
from airship_cli.kernels.signatures import EXPORTS, symbol
from airship_cli.model import equations as eq
from airship_cli.model import load_vehicle
from airship_cli.model.params import AERO_DERIVATIVES
from airship_cli.simulation import controls

SELECTED = loader.selection()
pytestmark = pytest.mark.skipif(
    SELECTED.module is None,
    reason=f"no ahead-of-time module for these sources ({SELECTED.reason}): `make install` builds it")

RNG = np.random.default_rng(14)
K = 64


def _vehicles() -> dict[str, np.ndarray]:
    v = load_vehicle("stratospheric_gertler")
    names = ("CD0 kL kY CL0 CLa CLq CLde CYb CYp CYr CYdr Clb Clp Clr Clda Cldr Cm0 Cma Cmq Cmde Cnb Cnp Cnr Cndr "
             "Cnda").split()
    table = dataclasses.replace(v.params, aero_kind=AERO_DERIVATIVES,
                                **{n: float(x) for n, x in zip(names, RNG.normal(size=len(names)), strict=True)})
    return {"jones_delaurier": eq.pack(v.params),
            "per_fin": eq.pack(v.with_values({"aerodynamics.fins.model": "per_fin"}).params),
            "per_fin_stall": eq.pack(load_vehicle("stratospheric_gertler_fins").params),
            "derivatives": eq.pack(table),
            "power": eq.pack(v.with_values({"propulsion.mode": "power", "propulsion.max_power_W": 6e4}).params)}


VEHICLES = _vehicles()


def _columns(n: int = K) -> np.ndarray:
    """(14, n) inputs [states, controls, density]; a quarter of the columns at α, β within 1e-12 of 0."""
    X = np.vstack([RNG.uniform(3, 25, n), RNG.uniform(-0.4, 0.4, n), RNG.uniform(-0.5, 0.5, n),
                   RNG.uniform(-0.05, 0.05, (3, n)), RNG.uniform(-0.6, 0.6, (2, n)),
                   RNG.uniform(0, 1, n), RNG.uniform(-0.5, 0.5, (3, n)), RNG.uniform(-1.5, 1.5, n),
                   RNG.uniform(0.01, 1.3, n)])
    near = slice(0, n // 4)
    X[1, near] = RNG.choice([0.0, -0.0, 1e-300, -1e-300, 1e-12, -1e-12], n // 4)
    X[2, near] = RNG.choice([0.0, -0.0, 1e-15, -1e-15], n // 4)
    return X


def _complex(X: np.ndarray, step: float) -> np.ndarray:
    return X + 1j * step * RNG.uniform(-1.0, 1.0, X.shape)


def _same_bits(a, b) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def _fresh(args: tuple) -> tuple:
    return tuple(a.copy() if isinstance(a, np.ndarray) else a for a in args)


def _both(entry: str, variant, args: tuple):
    """(AOT result and arguments, JIT result and arguments) of one call on equal fresh copies of ``args``."""
    aot = getattr(SELECTED.module, symbol(entry, variant))
    jit = loader.jit_twin(entry)
    a_args, j_args = _fresh(args), _fresh(args)
    return (aot(*a_args), a_args), (jit(*j_args), j_args)


def _assert_same(entry: str, variant, args: tuple) -> None:
    (got, got_args), (ref, ref_args) = _both(entry, variant, args)
    if isinstance(ref, tuple):
        assert all(_same_bits(g, r) for g, r in zip(got, ref, strict=True))
    else:
        assert _same_bits(got, ref)
    for g, r in zip(got_args, ref_args, strict=True):      # the out arrays
        if isinstance(r, np.ndarray):
            assert _same_bits(g, r)


def _variant(entry: str, suffix: str):
    return next(v for v in EXPORTS[entry] if v.suffix == suffix)


EQ = "airship_cli.model.equations:"
TE = "airship_cli.model.trim_equations:"


@pytest.mark.parametrize("kind", sorted(VEHICLES))
@pytest.mark.parametrize("step", [None, 1e-30, 0.1])
def test_derivative_columns_aot_equals_jit_bit_for_bit(kind, step):
    pv, X = VEHICLES[kind], _columns()
    suffix = "f8" if step is None else "c16"
    Z = X if step is None else _complex(X, step)
    _assert_same(EQ + "derivative_columns", _variant(EQ + "derivative_columns", suffix),
                 (pv, Z, np.full((8, K), np.nan, dtype=Z.dtype)))


@pytest.mark.parametrize("kind", sorted(VEHICLES))
def test_jacobians_aot_equal_jit_bit_for_bit(kind):
    pv, X = VEHICLES[kind], _columns()
    _assert_same(EQ + "jacobian_columns", EXPORTS[EQ + "jacobian_columns"][0],
                 (pv, X, np.zeros((8, 14, K))))
    _assert_same(EQ + "first_jacobian_columns", EXPORTS[EQ + "first_jacobian_columns"][0],
                 (pv, X, 8, np.zeros((8, 8, K))))


@pytest.mark.parametrize("gusted", [False, True])
def test_derivative_12_and_body_gust_aot_equal_jit_bit_for_bit(gusted):
    for pv in VEHICLES.values():
        X = _columns(8)
        for j in range(8):
            y = np.concatenate([X[:8, j], RNG.uniform(-3, 3, 4)])
            u = X[8:, j].tolist()
            gust = RNG.uniform(-2, 2, 3).tolist() if gusted else [0.0, 0.0, 0.0]
            _assert_same(EQ + "derivative_12", EXPORTS[EQ + "derivative_12"][0],
                         (pv, y, *u, gusted, *gust, 1.0, -2.0, 0.5))
        angles = RNG.uniform(-3, 3, 6).tolist()
        _assert_same(EQ + "body_gust", EXPORTS[EQ + "body_gust"][0], tuple(angles))


@pytest.mark.parametrize("suffix", ["f8", "c16"])
def test_wind_angle_columns_aot_equals_jit_bit_for_bit(suffix):
    X = _columns() if suffix == "f8" else _complex(_columns(), 1e-30)
    rows = [np.ascontiguousarray(X[i]) for i in (1, 2, 6, 7)]
    _assert_same(EQ + "wind_angle_columns", _variant(EQ + "wind_angle_columns", suffix),
                 (*rows, np.zeros((3, K), dtype=X.dtype)))


def _trim_spec(pv_kind: str = "jones_delaurier"):
    """A packed trim of every constraint kind: unknowns the 8 states, throttle, elevator, rudder; parameter
    the target of the turn-rate row."""
    rows = np.array([[0, 1, 2, 3, 4, 5, 6], [2, 0, 0, 0, 0, 0, 0]], dtype=np.int64)
    slots = np.array([*range(8), 8, 9, 11, 14 + 3], dtype=np.int64)
    base = np.concatenate([_columns(1)[:, 0], [0.01, 0.05, 0.1, 0.02, 400.0, 30.0, 2e3]])
    return VEHICLES[pv_kind], base, slots, rows


@pytest.mark.parametrize("kind", sorted(VEHICLES))
def test_trim_kernels_aot_equal_jit_bit_for_bit(kind):
    pv, base, slots, rows = _trim_spec(kind)
    X = _columns()
    P = np.vstack([X[:8], X[8:10], X[11:12], RNG.uniform(-0.02, 0.02, (1, K))])
    for suffix, PP in (("f8", P), ("c16", _complex(P, 1e-30)), ("c16", _complex(P, 0.1))):
        _assert_same(TE + "trim_columns", _variant(TE + "trim_columns", suffix),
                     (pv, base, slots, rows, PP, np.zeros((15, K), dtype=PP.dtype)))
    for j in range(0, K, 7):
        u, lam = P[:11, j].copy(), float(P[11, j])
        _assert_same(TE + "trim_point", EXPORTS[TE + "trim_point"][0],
                     (pv, base, slots, rows, u, lam, 0.0))
        _assert_same(TE + "trim_jacobian", EXPORTS[TE + "trim_jacobian"][0],
                     (pv, base, slots, rows, u, lam, 0.0, 12))


def test_atmosphere_aot_equals_jit_bit_for_bit():
    z = np.concatenate([RNG.uniform(-1000, 86_000, 200), [0.0, 11_000.0, 20_000.0, 47_000.0, 84_852.0]])
    _assert_same("airship_cli.model.atmosphere:_isa_points", EXPORTS["airship_cli.model.atmosphere:_isa_points"][0],
                 (z, np.zeros((3, z.size))))
    for h in z[::10].tolist():
        _assert_same("airship_cli.model.atmosphere:_density_point",
                     EXPORTS["airship_cli.model.atmosphere:_density_point"][0], (h,))


def _laws() -> list[np.ndarray]:
    lo, hi = np.array([0.0, -0.5, -0.3, -0.5, -1.5]), np.array([1.0, 0.5, 0.3, 0.5, 1.5])
    rows = RNG.uniform(-1, 1, (4, 5))
    axes = {"density": np.array([0.05, 0.1, 0.2, 0.4]), "altitude": np.array([1e3, 5e3, 1e4, 2e4]),
            "time": np.array([0.0, 10.0, 50.0, 300.0])}
    laws = [controls.law_vector(controls.constant_table(rows[0]), (lo, hi))]
    for against, axis in axes.items():
        for limits in (None, (lo, hi)):
            laws.append(controls.law_vector(controls.Table(against, axis, rows, 3.0), limits))
    return laws


def test_control_law_and_phase_rates_aot_equal_jit_bit_for_bit():
    pv, wind = VEHICLES["jones_delaurier"], np.array([1.0, -2.0, 0.3])
    for law in _laws():
        for t, h, rho in [(0.0, 3e3, 0.9), (25.0, 7e3, 0.15), (400.0, 3e4, 0.02), (np.nan, np.nan, np.nan)]:
            _assert_same("airship_cli.simulation.controls:law_controls",
                         EXPORTS["airship_cli.simulation.controls:law_controls"][0], (law, t, h, rho))
        y = np.concatenate([_columns(1)[:8, 0], [0.3, 10.0, -5.0, -6e3]])
        rates = "airship_cli.simulation.flight_kernels:phase_rates"
        _assert_same(rates, EXPORTS[rates][0],
                     (12.5, y.copy(), pv, law, wind))


def test_bounds_step_aot_equals_jit_bit_for_bit():
    entry = "airship_cli.simulation.flight_kernels:bounds_step"
    for _ in range(20):
        n = 6
        y = RNG.uniform(-1, 1, 12)
        index, sign = RNG.integers(0, 12, n).astype(np.int64), RNG.choice([-1.0, 1.0], n)
        offset, direction, g = RNG.uniform(-1, 1, n), RNG.choice([-1.0, 0.0, 1.0], n), RNG.uniform(-1, 1, n)
        _assert_same(entry, EXPORTS[entry][0], (y, index, sign, offset, direction, g, np.zeros(n)))


def test_a_division_by_zero_raises_zero_division_error_in_both():
    pv, X = VEHICLES["jones_delaurier"], _columns(2)
    X[0] = 0.0                                                   # V = 0: 1/V in the aerodynamics
    entry = EQ + "derivative_columns"
    for kernel in (getattr(SELECTED.module, symbol(entry, EXPORTS[entry][0])), loader.jit_twin(entry)):
        with pytest.raises(ZeroDivisionError):
            kernel(pv, X, np.zeros((8, 2)))


def test_callers_get_the_aot_variant_of_their_arrays_dtype():
    pv, X = VEHICLES["jones_delaurier"], _columns()
    out, ref = np.zeros((8, K), complex), np.zeros((8, K), complex)
    Z = _complex(X, 1e-30)
    eq.derivative_columns(pv, Z, out)
    getattr(SELECTED.module, symbol(EQ + "derivative_columns", _variant(EQ + "derivative_columns", "c16")))(pv, Z, ref)
    assert _same_bits(out, ref)
    assert eq.derivative_columns.py_func.__name__ == "derivative_columns"


def test_a_call_no_variant_takes_is_compiled_just_in_time_with_the_same_numbers():
    pv, X = VEHICLES["jones_delaurier"], _columns()
    out32 = np.zeros((8, K), np.float32)                       # no float32 variant: the JIT twin compiles one
    eq.derivative_columns(pv, X, out32)
    ref = np.zeros((8, K))
    eq.derivative_columns(pv, X, ref)
    assert np.array_equal(out32, ref.astype(np.float32))
