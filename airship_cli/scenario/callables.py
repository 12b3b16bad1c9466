"""Loading a user's model function from ``module:function`` or ``path/to/file.py:function``,
and calling it with checks, so that a failure inside user code names ``model.function``."""

from __future__ import annotations

import contextlib
import contextvars
import enum
import hashlib
import importlib
import importlib.util
import inspect
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

from airship_cli.errors import RunError


class CodePolicy(enum.Enum):
    """What loading a scenario does with the Python code its ``model.function`` names.

    IMPORT: import it and call it once at the start point (the default; a scenario that names a
    model runs it, like a script). SKIP: check the reference (and that a named .py file exists)
    without importing anything (``airship validate --no-code``). REFUSE: a scenario that names
    code is invalid input (``airship batch --no-code``)."""

    IMPORT = "import"
    SKIP = "skip"
    REFUSE = "refuse"


_POLICY: contextvars.ContextVar[CodePolicy] = contextvars.ContextVar("airship_code_policy",
                                                                     default=CodePolicy.IMPORT)


@contextlib.contextmanager
def code_policy(policy: CodePolicy) -> Iterator[None]:
    """Load scenarios under ``policy`` inside the ``with`` block."""
    token = _POLICY.set(policy)
    try:
        yield
    finally:
        _POLICY.reset(token)


def current_code_policy() -> CodePolicy:
    return _POLICY.get()


def _split_reference(reference: str) -> tuple[str, str]:
    target, sep, attr = reference.rpartition(":")
    if not sep or not target or not attr or not attr.isidentifier():
        raise ValueError("expected 'module:function' or 'file.py:function'")
    if not target.endswith(".py"):
        top = target.split(".")[0]
        if not all(part.isidentifier() for part in target.split(".")):
            raise ValueError(f"{target!r} is not a Python module name; expected 'module:function' or "
                             "'file.py:function'")
        if top in sys.stdlib_module_names or top in sys.builtin_module_names:
            raise ValueError(f"{target!r} is a module of Python itself; name a function of your own module "
                             "or .py file (model code is run: see the trust model in docs/scenarios.md)")
    return target, attr


def load_callable(reference: str, base_dir: Path) -> Callable[..., Any] | None:
    """Import the Python function named by ``reference`` (None under CodePolicy.SKIP); raise
    ValueError with a clear message.

    Only a plain Python function (``def``) defined in the named module or file is accepted: never
    a builtin, a class or an object imported there from elsewhere (``os:system``, ``builtins:eval``)."""
    target, attr = _split_reference(reference)
    policy = current_code_policy()
    if policy is CodePolicy.REFUSE:
        raise ValueError(f"'{reference}' names Python code and --no-code was given")
    path = (base_dir / target).resolve() if target.endswith(".py") else None
    if path is not None and not path.is_file():
        raise ValueError(f"model file not found: {path}")
    if policy is CodePolicy.SKIP:
        return None
    if path is not None:
        module = _module_from_file(path)
    else:
        try:
            module = importlib.import_module(target)
        except KeyboardInterrupt:
            raise
        except BaseException as exc:  # any import-time failure of user code, sys.exit() included
            raise ValueError(f"cannot import module {target!r}: {failure_text(exc)}") from None
    return _own_function(module, target, attr)


def _own_function(module: Any, target: str, attr: str) -> Callable[..., Any]:
    function = inspect.getattr_static(module, attr, None)
    if function is None:
        raise ValueError(f"{target!r} has no callable named {attr!r}")
    if not inspect.isfunction(function):
        raise ValueError(f"{target}:{attr} is a {type(function).__name__}, not a Python function "
                         "(def) of that module")
    if function.__module__ != module.__name__:
        raise ValueError(f"{target}:{attr} is imported there from {function.__module__!r}; name the "
                         "module or file that defines it")
    return function


def failure_text(exc: BaseException) -> str:
    """What a piece of user code did wrong, in words (``it called sys.exit(3)``, ``RuntimeError: boom``)."""
    if isinstance(exc, SystemExit):
        return f"it called sys.exit({exc.code!r})" if exc.code is not None else "it called sys.exit()"
    text = str(exc)
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _module_from_file(path: Path) -> Any:
    name = "airship_user_" + hashlib.sha1(str(path).encode()).hexdigest()[:12]
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise ValueError(f"cannot load {path} as a Python module")
    module = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(module)
    except KeyboardInterrupt:
        raise
    except BaseException as exc:  # any failure of user code at import time, sys.exit() included
        raise ValueError(f"cannot import {path}: {failure_text(exc)}") from None
    return module


class ModelFunctionError(RunError):
    """The user's model function raised, or returned something that is not dx/dt of the right shape."""


def where_text(x: Any, params: dict[str, Any], limit: int = 6) -> str:
    """``x = [2, 0, 0], rho = 2`` for a message (batched arrays are told by their shape)."""
    arr = np.asarray(x)
    if arr.ndim == 1 and arr.size <= limit and np.issubdtype(arr.dtype, np.number):
        xs = "[" + ", ".join(f"{v:.6g}" for v in np.real(arr)) + "]"
    else:
        xs = f"an array of shape {arr.shape}"
    parts = [f"x = {xs}"]
    for key, value in list(params.items())[:limit]:
        v = np.asarray(value)
        parts.append(f"{key} = {float(np.real(v)):.6g}" if v.ndim == 0 and np.issubdtype(v.dtype, np.number)
                     else f"{key} = an array of shape {v.shape}")
    return ", ".join(parts)


_NUMERIC_KINDS = frozenset("iufcm")   # the dtype kinds np.issubdtype(kind, np.number) accepts (bool is not one)
_FLOAT64 = np.dtype(float)

BATCHED_HINT = ("; it was called batched (model.batched: true): is `batched` right? A batched function takes "
                "x of shape (n, k) and parameters of shape (k,) and returns shape (n, k)")


class CheckedFunction:
    """``f(x, params)`` of a generic model, called through checks.

    An exception raised inside the function (``sys.exit()`` included), or a result that is not a
    numeric array of the shape of ``x``, becomes a :class:`ModelFunctionError` naming
    ``model.function`` and where it was evaluated. KeyboardInterrupt passes through.
    """

    def __init__(self, function: Callable[..., Any], reference: str) -> None:
        self.function = function
        self.reference = reference
        self.__doc__ = getattr(function, "__doc__", None)

    def __repr__(self) -> str:
        return f"CheckedFunction({self.reference!r})"

    def __call__(self, x: Any, params: dict[str, Any]) -> np.ndarray:
        try:
            out = self.function(x, params)
        except KeyboardInterrupt:
            raise
        except BaseException as exc:  # user code: report it as the model's failure, not as ours
            raise self._raised(exc, x, params) from exc
        arr, problem = self.checked(out, x)
        if problem:
            raise self._fail(problem, x, params)
        return arr

    def residual(self, params: dict[str, Any], name: str) -> Callable[[np.ndarray, Any], np.ndarray]:
        """``F(u, λ) = f(u, params with params[name] = λ)`` as float64, with this function's checks.

        What the engine calls a few hundred times a branch (issue 14): the checks of :meth:`__call__`
        inlined, no conversion of a float64 result. The function gets a new dict at every call (it may
        keep or change the one it got without changing later calls)."""
        function, checked = self.function, self.checked

        def residual(u: np.ndarray, lam: Any) -> np.ndarray:
            local = {**params, name: lam}
            try:
                out = function(u, local)
            except KeyboardInterrupt:
                raise
            except BaseException as exc:  # user code: report it as the model's failure, not as ours
                raise self._raised(exc, u, local) from exc
            if type(out) is np.ndarray and out.dtype is _FLOAT64 and out.shape == getattr(u, "shape", None):
                return out      # the usual case: no checks beyond these, nothing converted
            arr, problem = checked(out, u)
            if problem:
                raise self._fail(problem, u, local)
            return np.asarray(arr, dtype=float)

        return residual

    def _raised(self, exc: BaseException, x: Any, params: dict[str, Any]) -> ModelFunctionError:
        what = failure_text(exc).removeprefix("it ") if isinstance(exc, SystemExit) else f"raised {failure_text(exc)}"
        return self._fail(what, x, params)

    def _fail(self, what: str, x: Any, params: dict[str, Any]) -> ModelFunctionError:
        return ModelFunctionError(f"model.function '{self.reference}' {what} (at {where_text(x, params)})"
                                  + (BATCHED_HINT if np.ndim(x) == 2 else ""))

    @staticmethod
    def checked(out: Any, x: Any) -> tuple[np.ndarray, str]:
        """The result as an array, and what is wrong with it ("" when it is a numeric array shaped like x)."""
        if type(out) is np.ndarray and out.dtype.kind in _NUMERIC_KINDS and out.shape == np.shape(x):
            return out, ""   # the usual case, without np.issubdtype's ~10 us per call (issue 14)
        expected = np.shape(x)
        try:
            arr = np.asarray(out)
        except Exception:  # noqa: BLE001 - a result numpy cannot even look at (ragged lists ...)
            arr = np.asarray(None, dtype=object)
        if not np.issubdtype(arr.dtype, np.number):
            got = "None" if out is None else f"a {type(out).__name__} of {arr.dtype}"
            return arr, f"returned {got}, expected an array of numbers of shape {expected}"
        if arr.shape != expected:
            return arr, f"returned shape {arr.shape}, expected {expected} (one derivative per state)"
        return arr, ""
