"""The on-disk cache key of compiled kernels that compile in code of other files.

numba keys a function's cache on the time stamp of its own file only (its documented limitation), but
the trim kernels (model/trim_equations.py) and the simulator's kernels compile in code of other files:
the equations, the atmosphere, the names table (``N_CONTROLS``), the control law. Their stamps join the
key, so that editing an equation recompiles
the kernel instead of loading a stale copy."""

from __future__ import annotations

import os


def _stamp(module) -> tuple[float, int]:
    st = os.stat(module.__file__)
    return st.st_mtime, st.st_size          # what numba stamps its own file with


def key_on_sources(dispatcher, *modules) -> None:
    """Make the on-disk cache of ``dispatcher`` (``njit(cache=True)``, not yet compiled) stale when one of
    ``modules`` changes."""
    index = dispatcher._cache._cache_file
    index._source_stamp = (index._source_stamp, *(_stamp(m) for m in modules))
