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

import importlib.machinery
import importlib.util
import sys
import types
from pathlib import Path

import scipy

NAME = "scipy.linalg._flapack"


def _extension() -> types.ModuleType | None:
    """scipy's ``_flapack`` extension module loaded by its file, or None."""
    if NAME in sys.modules:
        return sys.modules[NAME]
    folder = Path(scipy.__file__).resolve().parent / "linalg"
    path = next((folder / f"_flapack{s}" for s in importlib.machinery.EXTENSION_SUFFIXES
                 if (folder / f"_flapack{s}").is_file()), None)
    if path is None:
        return None
    try:
        spec = importlib.util.spec_from_file_location(NAME, path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    except ImportError:
        return None
    sys.modules[NAME] = module
    return module


def _routines() -> types.ModuleType:
    if "scipy.linalg" not in sys.modules:
        module = _extension()
        if module is not None:
            return module
    from scipy.linalg import lapack as full  # scipy's layout changed: the package's public module

    return full


lapack = _routines()
