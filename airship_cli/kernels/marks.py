"""Marks on the kernels' sources, without importing numba.

The equations are plain Python functions; these marks say what numba compiles of them:

- :func:`jitable`: a body inlined into the kernels (numba's ``register_jitable``). Called from Python it
  is the plain numpy function: the reference path (broadcasting, complex steps);
- :func:`overloads`: numba's ``@overload`` of a function (its compiled implementation), e.g. the
  complex-step sine of ``model/equations.py``;
- an entry point is marked by :func:`airship_cli.kernels.loader.kernel`, which returns what callers call.

The marks only record the functions. numba is imported, and every recorded function registered with it,
the first time a kernel is compiled just in time (:func:`jit`); in ahead-of-time mode that never happens.
"""

from __future__ import annotations

from collections.abc import Callable

from airship_cli.kernels.keys import key_on_sources

_JITABLE: list[Callable] = []
_OVERLOADS: list[tuple[Callable, Callable]] = []
_numba_ready = False


def jitable(fn: Callable) -> Callable:
    """Mark ``fn`` as inlined into the kernels (numba's ``register_jitable``); returns ``fn`` unchanged."""
    _JITABLE.append(fn)
    if _numba_ready:
        _register(fn)
    return fn


def overloads(target: Callable) -> Callable[[Callable], Callable]:
    """``@overloads(f)`` on ``impl``: numba's ``@overload(f)`` (``impl`` runs at compile time only)."""

    def mark(impl: Callable) -> Callable:
        _OVERLOADS.append((target, impl))
        if _numba_ready:
            _overload(target, impl)
        return impl

    return mark


def _register(fn: Callable) -> None:
    from numba.extending import register_jitable

    register_jitable(fn)


def _overload(target: Callable, impl: Callable) -> None:
    from numba.extending import overload

    overload(target)(impl)


def enable_numba() -> None:
    """Import numba and register every marked function with it (once)."""
    global _numba_ready
    if _numba_ready:
        return
    for fn in _JITABLE:
        _register(fn)
    for target, impl in _OVERLOADS:
        _overload(target, impl)
    _numba_ready = True


def numba_enabled() -> bool:
    """True once :func:`enable_numba` ran in this process."""
    return _numba_ready


def jit(fn: Callable, keyed_on: tuple = ()) -> Callable:
    """numba's ``njit(cache=True)`` dispatcher of the entry point ``fn``, its on-disk cache keyed also on
    the source files of the modules ``keyed_on`` (the code of other files it compiles in)."""
    enable_numba()
    from numba import njit

    dispatcher = njit(cache=True)(fn)
    if keyed_on:
        key_on_sources(dispatcher, *keyed_on)
    return dispatcher
