"""Keys of compiled code on the sources compiled in: numba's on-disk cache and the ahead-of-time module.

numba keys a function's cache on the time stamp of its own file only (its documented limitation), but
the trim kernels (model/trim_equations.py) and the simulator's kernels compile in code of other files:
the equations, the atmosphere, the names table (``N_CONTROLS``), the control law. Their stamps join the
key (:func:`key_on_sources`), so that editing an equation recompiles the kernel instead of loading a
stale copy. The ahead-of-time module is named after a hash of every source file compiled into it
(:func:`source_key`), so that a module built from other sources is never loaded.
"""

from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path

import numpy as np

from airship_cli.kernels.signatures import KERNEL_SOURCES

PACKAGE_ROOT = Path(__file__).resolve().parents[1]          # the airship_cli folder


def _stamp(module) -> tuple[float, int]:
    st = os.stat(module.__file__)
    return st.st_mtime, st.st_size          # what numba stamps its own file with


def key_on_sources(dispatcher, *modules) -> None:
    """Make the on-disk cache of ``dispatcher`` (``njit(cache=True)``, not yet compiled) stale when one of
    ``modules`` changes."""
    index = dispatcher._cache._cache_file
    index._source_stamp = (index._source_stamp, *(_stamp(m) for m in modules))


def source_key(root: Path = PACKAGE_ROOT) -> str:
    """16 hex digits of SHA-256 over the kernel sources (:data:`KERNEL_SOURCES`, relative to ``root``),
    the Python version and numpy's version (the extension's ABI)."""
    digest = hashlib.sha256()
    digest.update(f"{sys.version}|numpy {np.__version__}".encode())
    for relative in KERNEL_SOURCES:
        digest.update(relative.encode() + b"\0")
        digest.update((root / relative).read_bytes())
    return digest.hexdigest()[:16]
