"""Lazy package exports (PEP 562): a package names what it exports and where it lives, and a name is
imported on first use. ``airship --help`` and ``airship validate`` then load no solver, HDF5, Dask or
plotting module they do not use. And :func:`extension_module`: one compiled module of a package whose
``__init__`` would import far more than it (scipy's LAPACK, LSODA and Brent routines)."""

from __future__ import annotations

import importlib
import importlib.machinery
import importlib.util
import sys
import types
from collections.abc import Callable
from pathlib import Path


def lazy_exports(package: str, where: dict[str, tuple[str, ...]]) -> tuple[Callable, Callable, list[str]]:
    """(``__getattr__``, ``__dir__``, ``__all__``) of ``package`` for ``{module: (name, ...)}``."""
    home = {name: module for module, names in where.items() for name in names}
    names = sorted(home)

    def __getattr__(name: str):
        module = home.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module), name)
        setattr(importlib.import_module(package), name, value)
        return value

    def __dir__() -> list[str]:
        return names

    module = sys.modules[package]
    module.__class__ = _ExportingPackage
    module._lazy_names = frozenset(home)
    return __getattr__, __dir__, names


class _ExportingPackage(types.ModuleType):
    """A package whose exported names stay its exports when a submodule of the same name is imported.

    Importing ``airship_cli.model.outputs`` sets the package's attribute ``outputs`` to that module,
    and the lazy ``__getattr__`` would never be asked again: ``model.outputs(...)`` would then find
    the module, depending on what happened to be imported first. Such a binding is refused; the
    submodule stays importable by its full name (``from airship_cli.model.outputs import ...``).
    """

    def __setattr__(self, name: str, value) -> None:
        if (isinstance(value, types.ModuleType) and value.__name__ == f"{self.__name__}.{name}"
                and name in self.__dict__.get("_lazy_names", ())):
            return
        super().__setattr__(name, value)


def extension_module(name: str) -> types.ModuleType | None:
    """The compiled extension module ``name`` (``scipy.linalg._flapack``) loaded from its file in the
    installed top-level package under its own name, without running the ``__init__`` of the packages
    between (``scipy.linalg``'s imports all of scipy.linalg). A later import of ``name`` by the package
    itself finds it in ``sys.modules``: the very same objects. None when there is no such file or it does
    not load (the package's layout changed): the caller then imports the package's public module. The
    top-level package is not imported either (scipy's ``__init__``: 4-5 ms); its own import later finds
    the module loaded."""
    if name in sys.modules:
        return sys.modules[name]
    top, *inner, leaf = name.split(".")
    folder = package_folder(top)
    if folder is None:
        return None
    folder = folder.joinpath(*inner)
    path = next((folder / f"{leaf}{suffix}" for suffix in importlib.machinery.EXTENSION_SUFFIXES
                 if (folder / f"{leaf}{suffix}").is_file()), None)
    if path is None:
        return None
    try:
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    except ImportError:
        return None
    sys.modules[name] = module
    return module


def package_folder(top: str) -> Path | None:
    """The folder of the installed top-level package ``top``, found without importing it."""
    module = sys.modules.get(top)
    if module is not None:
        return Path(module.__file__).resolve().parent
    spec = importlib.util.find_spec(top)
    if spec is None or not spec.submodule_search_locations:
        return None
    return Path(next(iter(spec.submodule_search_locations))).resolve()
