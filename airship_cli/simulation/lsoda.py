"""scipy's LSODA solver and Brent's root finder for the flight loop, on scipy's compiled routines alone.

``from scipy.integrate import LSODA`` runs all of ``scipy.integrate``'s ``__init__`` (quadrature, BVP,
``solve_ivp``: scipy.special, scipy.optimize, scipy.sparse and the array-API layer, 0.25-0.35 s of an
``airship simulate``), and ``from scipy.optimize import brentq`` all of scipy.optimize, while a flight
needs two compiled routines: ``scipy.integrate._odepack.lsoda`` (one LSODA step) and
``scipy.optimize._zeros._brentq``. Both are loaded from scipy's folder under their own names
(:func:`airship_cli.lazy.extension_module`, as kernels/lapack.py loads LAPACK).

:class:`LSODA` is ``scipy.integrate.LSODA`` (scipy 1.17) with what a flight uses of it and of its
``OdeSolver``, ``ode`` and ``lsoda`` integrator: the same work arrays, flags and calls in the same order,
under the same attribute names (``solver._lsoda_solver._integrator.rwork`` …, which ``stepping`` reads), so
the steps and numbers are scipy's to the bit; :func:`brentq` is ``scipy.optimize.brentq`` the same way
(tests/simulation/test_lsoda.py runs each beside scipy's). With another scipy than the one these calls
were checked against (:data:`VERIFIED_SCIPY`; the tests say when the installed one is not) or without the
routines, :data:`LSODA` and :func:`brentq` are scipy's own.
"""

from __future__ import annotations

import operator
import re
import sys
import warnings

import numpy as np

from airship_cli.lazy import extension_module, package_folder

EPS = np.finfo(float).eps
VERIFIED_SCIPY = ((1, 17),)   # the scipy whose LSODA, ode and brentq these mirror (tests/simulation/test_lsoda.py)
BRENT_RTOL = 4 * EPS  # scipy.optimize's _rtol: the smallest rtol brentq accepts
BRENT_MAXITER = 100   # scipy.optimize's _iter: brentq's default maxiter
MESSAGES = {          # scipy.integrate._ode.lsoda.messages
    2: "Integration successful.",
    -1: "Excess work done on this call (perhaps wrong Dfun type).",
    -2: "Excess accuracy requested (tolerances too small).",
    -3: "Illegal input detected (internal error).",
    -4: "Repeated error test failures (internal error).",
    -5: "Repeated convergence failures (perhaps bad Jacobian or tolerances).",
    -6: "Error weight became zero during problem.",
    -7: "Internal workspace insufficient to finish (internal error).",
}


def _scipy_version() -> tuple[int, int] | None:
    """scipy's (major, minor), read from its ``version.py`` without importing scipy (its ``__init__``:
    5-30 ms); None when that file says nothing readable."""
    module = sys.modules.get("scipy")
    if module is not None:
        text = f'version = "{module.__version__}"'
    else:
        folder = package_folder("scipy")
        path = None if folder is None else folder / "version.py"
        text = path.read_text() if path is not None and path.is_file() else ""
    found = re.search(r"^version\s*=\s*['\"](\d+)\.(\d+)", text, re.MULTILINE)
    return None if found is None else (int(found.group(1)), int(found.group(2)))


class _LsodaIntegrator:
    """``scipy.integrate._ode.lsoda`` for ``jac=None``, no bands: ``reset`` and ``run``."""

    def __init__(self, runner, rtol, atol, max_step: float, min_step: float, first_step: float) -> None:
        self.runner = runner
        self.rtol, self.atol = rtol, atol
        self.max_step, self.min_step, self.first_step = max_step, min_step, first_step
        self.max_order_ns, self.max_order_s, self.nsteps = 12, 5, 500
        self.success = 1
        self.istate = None
        self.state_doubles = np.zeros(240, dtype=np.float64)    # LSODA_STATE_DOUBLE_SIZE
        self.state_ints = np.zeros(48, dtype=np.int32)          # LSODA_STATE_INT_SIZE

    def reset(self, n: int) -> None:
        """Zeroed state, work arrays for jt = 2 (the Jacobian by differences, full)."""
        self.state_doubles.fill(0.0)
        self.state_ints.fill(0)
        lrn = 20 + (self.max_order_ns + 4) * n
        lrs = 22 + (self.max_order_s + 4) * n + n * n
        rwork = np.zeros((max(lrn, lrs),), float)
        rwork[4], rwork[5], rwork[6] = self.first_step, self.max_step, self.min_step
        iwork = np.zeros((20 + n,), dtype=np.int32)
        iwork[4], iwork[5], iwork[6], iwork[7], iwork[8] = 0, self.nsteps, 0, self.max_order_ns, self.max_order_s
        self.rwork, self.iwork = rwork, iwork
        self.call_args = [self.rtol, self.atol, 1, 1, self.rwork, self.iwork, 2]
        self.success = 1

    def run(self, f, jac, y0, t0, t1, f_params, jac_params):
        rtol, atol, itask, istate, rwork, iwork, jt = self.call_args
        y1, t, istate = self.runner(f, y0, t0, t1, rtol, atol, itask, istate, rwork, iwork, jac, jt, f_params, 1,
                                    jac_params, self.state_doubles, self.state_ints)
        self.istate = istate
        if istate < 0:
            warnings.warn(f"lsoda: {MESSAGES.get(istate, f'Unexpected istate={istate:d}')}", stacklevel=2)
            self.success = 0
        else:
            self.call_args[3] = 2
            self.istate = 2
            self.success = 1
        return y1, t


class _Ode:
    """``scipy.integrate.ode`` as ``LSODA`` holds it: the right-hand side, its parameters, the state."""

    def __init__(self, f, integrator: _LsodaIntegrator, y0: np.ndarray, t0) -> None:
        self.f, self.jac = f, None
        self.f_params, self.jac_params = (), ()
        self._integrator = integrator
        self._y = np.asarray(y0, float).copy()    # ode.set_initial_value (the C code writes y in place)
        self.t = t0
        integrator.reset(len(self._y))

    def set_f_params(self, *args) -> _Ode:
        self.f_params = args
        return self

    def successful(self) -> bool:
        return self._integrator.success == 1


class _DenseOutput:
    """``LsodaDenseOutput`` (``ConstantDenseOutput`` over a step of length zero)."""

    def __init__(self, t_old, t, h, order, yh, constant=None) -> None:
        self.t_old, self.t = t_old, t
        self.t_min, self.t_max = min(t, t_old), max(t, t_old)
        self.h, self.yh, self.constant = h, yh, constant
        self.p = None if constant is not None else np.arange(order + 1)

    def __call__(self, t):
        t = np.asarray(t)
        if t.ndim > 1:
            raise ValueError("`t` must be a float or a 1-D array.")
        if self.constant is not None:
            if t.ndim == 0:
                return self.constant
            ret = np.empty((self.constant.shape[0], t.shape[0]))
            ret[:] = self.constant[:, None]
            return ret
        x = ((t - self.t) / self.h) ** (self.p if t.ndim == 0 else self.p[:, None])
        return np.dot(self.yh, x)


class _CompiledLSODA:
    """``scipy.integrate.LSODA(fun, t0, y0, t_bound, rtol=, atol=, max_step=)``: ``step()``, ``status``,
    ``t``, ``y``, ``t_old``, ``n``, ``nfev``, ``njev``, ``dense_output()`` and ``_lsoda_solver``."""

    def __init__(self, fun, t0, y0, t_bound, max_step=np.inf, rtol=1e-3, atol=1e-6, vectorized=False) -> None:
        if vectorized:
            raise ValueError("the flights' LSODA calls the right-hand side one state at a time")
        self.t_old, self.t = None, t0
        self.y = _checked_state(y0)
        self.t_bound = t_bound
        self.fun = self._counting(fun)
        self.direction = np.sign(t_bound - t0) if t_bound != t0 else 1
        self.n = self.y.size
        self.status = "running"
        self.nfev = self.njev = self.nlu = 0
        first_step = 0 * self.direction
        if max_step == np.inf:
            max_step = 0
        elif max_step <= 0:
            raise ValueError("`max_step` must be positive.")
        rtol, atol = _validated_tolerances(rtol, atol, self.n)
        integrator = _LsodaIntegrator(_ODEPACK.lsoda, rtol, atol, max_step, 0.0, first_step)
        self._lsoda_solver = _Ode(self.fun, integrator, self.y, t0)
        integrator.rwork[0] = self.t_bound
        integrator.call_args[4] = integrator.rwork

    def _counting(self, fun):
        def counted(t, y):
            self.nfev += 1
            return np.asarray(fun(t, y), dtype=float)

        return counted

    def step(self):
        """``OdeSolver.step``: one LSODA step (itask 5: never past ``t_bound``)."""
        if self.status != "running":
            raise RuntimeError("Attempt to step on a failed or finished solver.")
        if self.n == 0 or self.t == self.t_bound:
            self.t_old, self.t, self.status = self.t, self.t_bound, "finished"
            return None
        t = self.t
        success, message = self._step_impl()
        if not success:
            self.status = "failed"
        else:
            self.t_old = t
            if self.direction * (self.t - self.t_bound) >= 0:
                self.status = "finished"
        return message

    def _step_impl(self):
        solver = self._lsoda_solver
        integrator = solver._integrator
        itask = integrator.call_args[2]
        integrator.call_args[2] = 5
        solver._y, solver.t = integrator.run(solver.f, solver.jac or (lambda: None), solver._y, solver.t,
                                             self.t_bound, solver.f_params, solver.jac_params)
        integrator.call_args[2] = itask
        if not solver.successful():
            return False, "Unexpected istate in LSODA."
        self.t = solver.t
        self.y = solver._y.copy()                 # the C code reuses its array
        self.njev = self.nlu = integrator.iwork[12]
        return True, None

    def dense_output(self) -> _DenseOutput:
        """The interpolant of the last step (LSODA's Nordsieck array up to the order it used)."""
        if self.t_old is None:
            raise RuntimeError("Dense output is available after a successful step was made.")
        if self.n == 0 or self.t == self.t_old:
            return _DenseOutput(self.t_old, self.t, None, 0, None, constant=self.y)
        integrator = self._lsoda_solver._integrator
        iwork, rwork = integrator.iwork, integrator.rwork
        order, h = iwork[13], rwork[11]
        yh = np.reshape(rwork[20:20 + (order + 1) * self.n], (self.n, order + 1), order="F").copy()
        if iwork[14] < order:
            yh[:, -1] *= (h / rwork[10]) ** order
        return _DenseOutput(self.t_old, self.t, h, order, yh)


def _checked_state(y0) -> np.ndarray:
    """``check_arguments`` of scipy's solvers for a real state."""
    y0 = np.asarray(y0)
    if np.issubdtype(y0.dtype, np.complexfloating):
        raise ValueError("`y0` is complex, but the chosen solver does not support integration in a complex "
                         "domain.")
    y0 = y0.astype(float, copy=False)
    if y0.ndim != 1:
        raise ValueError("`y0` must be 1-dimensional.")
    if not np.isfinite(y0).all():
        raise ValueError("All components of the initial state `y0` must be finite.")
    return y0


def _validated_tolerances(rtol, atol, n: int):
    """``validate_tol`` of scipy's solvers."""
    if np.any(rtol < 100 * EPS):
        warnings.warn("At least one element of `rtol` is too small. "
                      f"Setting `rtol = np.maximum(rtol, {100 * EPS})`.", stacklevel=3)
        rtol = np.maximum(rtol, 100 * EPS)
    atol = np.asarray(atol)
    if atol.ndim > 0 and atol.shape != (n,):
        raise ValueError("`atol` has wrong shape.")
    if np.any(atol < 0):
        raise ValueError("`atol` must be positive.")
    return rtol, atol


def _compiled_brentq(f, a, b, xtol, rtol, maxiter=BRENT_MAXITER):
    """``scipy.optimize.brentq(f, a, b, xtol=xtol, rtol=rtol, maxiter=maxiter)``: the root alone."""
    maxiter = operator.index(maxiter)
    if xtol <= 0:
        raise ValueError(f"xtol too small ({xtol:g} <= 0)")
    if rtol < BRENT_RTOL:
        raise ValueError(f"rtol too small ({rtol:g} < {BRENT_RTOL:g})")
    return _ZEROS._brentq(_nan_raises(f), a, b, xtol, rtol, maxiter, (), False, True)


def _nan_raises(f):
    """scipy's ``_wrap_nan_raise``: a NaN of ``f`` stops the search with a ValueError."""

    def f_raise(x, *args):
        fx = f(x, *args)
        f_raise._function_calls += 1
        if np.isnan(fx):
            err = ValueError(f"The function value at x={x} is NaN; solver cannot continue.")
            err._x, err._function_calls = x, f_raise._function_calls
            raise err
        return fx

    f_raise._function_calls = 0
    return f_raise


def _scipy_lsoda():
    from scipy.integrate import LSODA as scipys

    return scipys


def _scipy_brentq(f, a, b, xtol, rtol, maxiter=BRENT_MAXITER):
    from scipy.optimize import brentq as scipys

    return scipys(f, a, b, xtol=xtol, rtol=rtol, maxiter=maxiter)


SCIPY = _scipy_version()
VERIFIED = SCIPY in VERIFIED_SCIPY
_ODEPACK = extension_module("scipy.integrate._odepack") if VERIFIED else None
_ZEROS = extension_module("scipy.optimize._zeros") if VERIFIED else None
COMPILED = _ODEPACK is not None and hasattr(_ODEPACK, "lsoda") and _ZEROS is not None and hasattr(_ZEROS, "_brentq")
LSODA = _CompiledLSODA if COMPILED else _scipy_lsoda()
brentq = _compiled_brentq if COMPILED else _scipy_brentq
