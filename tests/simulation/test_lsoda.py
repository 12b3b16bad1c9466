"""The flights' LSODA and brentq on scipy's compiled routines alone (``simulation/lsoda.py``) are scipy's
``scipy.integrate.LSODA`` and ``scipy.optimize.brentq`` to the bit: every step's time, state and counts,
the interpolant between steps, the failures and their messages, run side by side."""

from __future__ import annotations

import sys
import warnings

import numpy as np
import pytest
from scipy.integrate import LSODA as ScipyLSODA
from scipy.optimize import brentq as scipy_brentq

from airship_cli.simulation import lsoda

needs_compiled = pytest.mark.skipif(not lsoda.COMPILED, reason="this scipy's LSODA is not the interface "
                                                               "simulation/lsoda.py drives: scipy's own is used")


def test_the_installed_scipy_is_the_one_the_compiled_lsoda_mirrors_else_flights_use_scipys_own():
    """On the verified scipy, flights use the compiled mirror. A new scipy is no failure (a user's install
    may pull one): flights then use scipy's own LSODA and brentq, and this test warns, so that somebody
    compares simulation/lsoda.py with its scipy.integrate (_ivp/lsoda.py, _ivp/base.py, _ode.py: class lsoda)
    and scipy.optimize.brentq, then adds it to VERIFIED_SCIPY (the side-by-side tests then run)."""
    if lsoda.VERIFIED and lsoda.COMPILED:
        assert lsoda.LSODA is lsoda._CompiledLSODA
        return
    assert lsoda.LSODA is ScipyLSODA and lsoda.brentq is not lsoda._compiled_brentq
    warnings.warn(f"scipy {lsoda.SCIPY} is not in simulation/lsoda.VERIFIED_SCIPY: flights use scipy's own "
                  "LSODA (0.25-0.35 s more per start)", stacklevel=1)


def _robertson(t, y):
    """Robertson's stiff chemistry (LSODA switches from Adams to BDF on it)."""
    return np.array([-0.04 * y[0] + 1e4 * y[1] * y[2], 0.04 * y[0] - 1e4 * y[1] * y[2] - 3e7 * y[1] ** 2,
                     3e7 * y[1] ** 2])


def _forced(t, y, gain=0.3):
    return np.array([y[1], -gain * y[1] - 4.0 * y[0] + 0.2 * np.sin(t), np.cos(y[0]) - 0.1 * y[2]])


def _both(fun, t0, y0, t_bound, **options):
    return lsoda.LSODA(fun, t0, np.asarray(y0), t_bound, **options), ScipyLSODA(fun, t0, np.asarray(y0), t_bound,
                                                                               **options)


def _same_steps(ours, theirs, times=None) -> int:
    steps = 0
    while ours.status == "running":
        assert ours.step() == theirs.step()
        steps += 1
        assert (ours.status, ours.t, ours.t_old, ours.nfev, ours.njev, ours.nlu) == \
            (theirs.status, theirs.t, theirs.t_old, theirs.nfev, theirs.njev, theirs.nlu)
        assert ours.y.tobytes() == theirs.y.tobytes()
        if ours.status != "failed" and times is not None:
            inside = ours.t_old + (ours.t - ours.t_old) * times
            ours_dense, theirs_dense = ours.dense_output(), theirs.dense_output()
            assert ours_dense(inside).tobytes() == theirs_dense(inside).tobytes()
            assert ours_dense(float(inside[1])).tobytes() == theirs_dense(float(inside[1])).tobytes()
            assert (ours_dense.t_min, ours_dense.t_max) == (theirs_dense.t_min, theirs_dense.t_max)
    assert theirs.status == ours.status
    return steps


@needs_compiled
@pytest.mark.parametrize("max_step", [np.inf, 0.05])
def test_the_compiled_lsoda_takes_scipys_steps_and_interpolates_to_the_bit_on_a_stiff_system(max_step):
    ours, theirs = _both(_robertson, 0.0, [1.0, 0.0, 0.0], 40.0, rtol=1e-6, atol=1e-10, max_step=max_step)
    assert _same_steps(ours, theirs, np.linspace(0.0, 1.0, 7)) > 20
    assert ours.t == 40.0


@needs_compiled
@pytest.mark.parametrize("atol", [1e-9, np.array([1e-9, 1e-8, 1e-7])])
def test_the_compiled_lsoda_equals_scipys_with_vector_tolerances_and_a_kernel_called_from_c(atol):
    ours, theirs = _both(_forced, 0.0, [1.0, 0.0, 0.2], 15.0, rtol=1e-8, atol=atol, max_step=0.5)
    for solver in (ours, theirs):       # what stepping does: the C loop calls the function with its data
        solver._lsoda_solver.f = _forced
        solver._lsoda_solver.set_f_params(0.7)
    assert _same_steps(ours, theirs, np.array([0.0, 0.25, 0.5, 1.0])) > 30
    assert ours.nfev == theirs.nfev == 0                       # counted by LSODA itself (IWORK(12))
    assert ours._lsoda_solver._integrator.iwork.tobytes() == theirs._lsoda_solver._integrator.iwork.tobytes()
    assert ours._lsoda_solver._integrator.rwork.tobytes() == theirs._lsoda_solver._integrator.rwork.tobytes()


@needs_compiled
def test_a_failed_step_fails_as_scipys_with_its_warning_and_message():
    def decays(t, y):
        return np.array([-y[0], 1.0])

    outcomes = []                        # atol 0 and a component at 0: a zero error weight (istate < 0)
    for solver in _both(decays, 0.0, [1.0, 0.0], 2.0, rtol=1e-6, atol=0.0):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            while solver.status == "running":
                message = solver.step()
        outcomes.append((solver.status, message, solver.t, [str(w.message) for w in caught]))
    assert outcomes[0] == outcomes[1]
    assert outcomes[0][:2] == ("failed", "Unexpected istate in LSODA.") and outcomes[0][3][0].startswith("lsoda: ")


@needs_compiled
def test_a_span_of_length_zero_finishes_at_once_with_a_constant_interpolant():
    ours, theirs = _both(_forced, 2.0, [1.0, 0.0, 0.2], 2.0, rtol=1e-6, atol=1e-9)
    assert ours.step() is None and theirs.step() is None
    assert (ours.status, ours.t, ours.t_old) == (theirs.status, theirs.t, theirs.t_old) == ("finished", 2.0, 2.0)
    times = np.array([2.0, 2.0])
    assert ours.dense_output()(times).tobytes() == theirs.dense_output()(times).tobytes()
    assert ours.dense_output()(2.0).tobytes() == theirs.dense_output()(2.0).tobytes()


@pytest.mark.parametrize("options,error", [({"max_step": 0.0}, "`max_step` must be positive."),
                                           ({"atol": np.ones(2)}, "`atol` has wrong shape."),
                                           ({"atol": -1.0}, "`atol` must be positive.")])
def test_bad_options_are_refused_with_scipys_messages(options, error):
    for solver in (lsoda.LSODA, ScipyLSODA):
        with pytest.raises(ValueError, match=error):
            solver(_forced, 0.0, np.zeros(3), 1.0, **options)
    with pytest.raises(ValueError, match="must be finite"):
        lsoda.LSODA(_forced, 0.0, np.array([0.0, np.inf, 0.0]), 1.0)


def test_brentq_finds_scipys_root_to_the_bit():
    eps = np.finfo(float).eps
    rng = np.random.default_rng(3)
    for shift in rng.uniform(-0.9, 0.9, 50).tolist():
        def f(x, s=shift):
            return np.cos(3.0 * x) * np.exp(x) - s

        ours = lsoda.brentq(f, 0.0, 1.0, xtol=4 * eps, rtol=4 * eps)
        assert ours == scipy_brentq(f, 0.0, 1.0, xtol=4 * eps, rtol=4 * eps)


def test_brentq_refuses_what_scipys_refuses_with_its_messages():
    eps = np.finfo(float).eps
    for args, error in [((lambda x: x - 2.0, 0.0, 1.0), "different signs"),
                        ((lambda x: np.nan if x > 0.5 else x - 0.75, 0.0, 1.0), "NaN; solver cannot continue")]:
        for brent in (lsoda.brentq, scipy_brentq):
            with pytest.raises(ValueError, match=error):
                brent(*args, xtol=4 * eps, rtol=4 * eps)
    with pytest.raises(ValueError, match="rtol too small"):
        lsoda.brentq(lambda x: x, -1.0, 1.0, xtol=4 * eps, rtol=eps)


@needs_compiled
def test_the_flight_solver_module_imports_no_scipy_integrate_or_optimize():
    import subprocess

    code = ("import sys; import airship_cli.simulation.stepping; "
            "print(sorted(m for m in ('scipy.integrate', 'scipy.optimize', 'scipy.sparse', 'scipy.special') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True)
    assert out.stdout.strip() == "[]"
