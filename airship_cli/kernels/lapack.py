"""LAPACK as the engine calls it (scipy's wrappers ``dgetrf``, ``dgetrs``, ``dgeev``, ...), without the
import of the ``scipy.linalg`` package.

``from scipy.linalg import lapack`` imports all of ``scipy.linalg`` (its decompositions, matrix
functions, the array-API layer: 0.25-0.5 s), while the routines live in one extension module,
``scipy.linalg._flapack`` (8 ms to load). :data:`lapack` is that module, loaded from scipy's folder under
its own name: the very objects ``scipy.linalg.lapack`` re-exports (a later ``import scipy.linalg`` finds
it loaded and uses it), so the numbers are those of ``scipy.linalg.lapack`` by construction. Should
scipy's layout change (no such file, or it does not load), :data:`lapack` is ``scipy.linalg.lapack``.
"""

from __future__ import annotations

import sys
import types

from airship_cli.lazy import extension_module

NAME = "scipy.linalg._flapack"


def _routines() -> types.ModuleType:
    if "scipy.linalg" not in sys.modules:
        module = extension_module(NAME)
        if module is not None:
            return module
    from scipy.linalg import lapack as full  # scipy's layout changed: the package's public module

    return full


lapack = _routines()
