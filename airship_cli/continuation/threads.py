"""One BLAS thread inside the numerical core: the same bits whatever the machine or environment.

Every matrix here is small (8×8 to a few hundred): BLAS threads gain nothing on them, but a
threaded BLAS sums in a different order with a different thread count, so the last bits of an
eigenvalue or a Lyapunov coefficient would depend on ``OMP_NUM_THREADS``. The entry points of
a run (a continuation, a flight, a calibration) run under :func:`one_blas_thread`; the caller's
own thread settings are restored afterwards.

Finding the loaded BLAS libraries (``threadpoolctl.ThreadpoolController``) walks the process's shared
libraries: 2–3 ms, more than a whole short continuation's derived data. The controller is kept and made
anew only when a module was imported since (a new extension may bring its own BLAS); limiting through it
costs ~16 µs. A process whose BLAS was started with one thread by its environment (the command line sets
``OPENBLAS_NUM_THREADS`` and friends to 1 before numpy loads, then :func:`declare_pinned_by_environment`)
needs no guard: threadpoolctl is then not even imported (~20 ms of a command's start).
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable
from typing import ParamSpec, TypeVar

P = ParamSpec("P")
R = TypeVar("R")


_cached: dict[str, object] = {}
_pinned = {"by_environment": False}


def declare_pinned_by_environment() -> None:
    """Say that every BLAS of this process was loaded with one thread by the environment (the caller set the
    thread variables to 1 before numpy was imported): :func:`one_blas_thread` then changes nothing."""
    _pinned["by_environment"] = True


def blas_controller():
    """The process's ``threadpoolctl.ThreadpoolController``, scanned again when ``sys.modules`` has grown."""
    from threadpoolctl import ThreadpoolController  # lazy: a process pinned by its environment never needs it

    loaded = len(sys.modules)
    if _cached.get("modules") != loaded:
        _cached["controller"] = ThreadpoolController()
        _cached["modules"] = loaded
    return _cached["controller"]


def one_blas_thread(function: Callable[P, R]) -> Callable[P, R]:
    """Run ``function`` with every loaded BLAS limited to one thread."""

    @functools.wraps(function)
    def pinned(*args: P.args, **kwargs: P.kwargs) -> R:
        if _pinned["by_environment"]:
            return function(*args, **kwargs)
        with blas_controller().limit(limits=1, user_api="blas"):
            return function(*args, **kwargs)

    return pinned
