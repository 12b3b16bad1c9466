"""One BLAS thread inside the numerical core: the same bits whatever the machine or environment.

Every matrix here is small (8×8 to a few hundred): BLAS threads gain nothing on them, but a
threaded BLAS sums in a different order with a different thread count, so the last bits of an
eigenvalue or a Lyapunov coefficient would depend on ``OMP_NUM_THREADS``. The entry points of
a run (a continuation, a flight, a calibration) run under :func:`one_blas_thread`; the caller's
own thread settings are restored afterwards.

Finding the loaded BLAS libraries (``threadpoolctl.ThreadpoolController``) walks the process's shared
libraries: 2–3 ms, more than a whole short continuation's derived data. The controller is kept and made
anew only when a module was imported since (a new extension may bring its own BLAS); limiting through it
costs ~16 µs.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable
from typing import ParamSpec, TypeVar

from threadpoolctl import ThreadpoolController

P = ParamSpec("P")
R = TypeVar("R")


_cached: dict[str, object] = {}


def blas_controller() -> ThreadpoolController:
    """The process's thread-pool controller, scanned again when ``sys.modules`` has grown since."""
    loaded = len(sys.modules)
    if _cached.get("modules") != loaded:
        _cached["controller"] = ThreadpoolController()
        _cached["modules"] = loaded
    return _cached["controller"]


def one_blas_thread(function: Callable[P, R]) -> Callable[P, R]:
    """Run ``function`` with every loaded BLAS limited to one thread."""

    @functools.wraps(function)
    def pinned(*args: P.args, **kwargs: P.kwargs) -> R:
        with blas_controller().limit(limits=1, user_api="blas"):
            return function(*args, **kwargs)

    return pinned
