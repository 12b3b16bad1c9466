"""Which compiled kernels a process uses: the ahead-of-time module when it was built from the current
sources, numba's just-in-time dispatchers (with their on-disk cache) otherwise.

The built module is ``airship_cli/kernels/_aot_<key>`` (an extension module; ``<key>`` the hash of the
sources compiled in, ``keys.source_key``), so a module built from other sources is never loaded.
``AIRSHIP_KERNELS`` chooses: ``auto`` (the default: the module when it matches), ``jit`` (numba
always), ``aot`` (the module or an error). In ahead-of-time mode numba is not imported, unless a call
has argument types no variant of ``signatures.EXPORTS`` takes: that call is compiled just in time.
"""

from __future__ import annotations

import importlib
import importlib.machinery
import os
import types
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

from airship_cli.errors import InputError
from airship_cli.kernels import marks
from airship_cli.kernels.keys import source_key
from airship_cli.kernels.signatures import EXPORTS, MODULES, symbol

MODE_VARIABLE = "AIRSHIP_KERNELS"
MODES = ("auto", "jit", "aot")
HERE = Path(__file__).resolve().parent
PREFIX = "_aot_"
AOT, JIT = "AOT", "JIT"

ENTRIES: dict[str, tuple[Callable, tuple]] = {}     # "module:function" -> (Python function, keyed_on)
_KERNELS: dict[str, Callable] = {}                 # "module:function" -> what callers were given


@dataclass(frozen=True)
class Selection:
    """The kernel path of this process (``AOT`` or ``JIT``), why, and the module (AOT only)."""

    path: str
    reason: str
    key: str
    module: types.ModuleType | None = None


def module_name(key: str) -> str:
    return f"{PREFIX}{key}"


def built_modules(directory: Path = HERE) -> list[Path]:
    """The ahead-of-time modules present in ``directory`` (complete ones: the build renames into place)."""
    suffixes = tuple(importlib.machinery.EXTENSION_SUFFIXES)
    return sorted(p for p in directory.glob(PREFIX + "*") if p.name.endswith(suffixes))


def select(requested: str, key: str, directory: Path = HERE, package: str = __package__) -> Selection:
    """The kernel path for the mode ``requested`` and the sources' ``key`` (the built modules in
    ``directory``, importable as ``package.<name>``)."""
    if requested not in MODES:
        raise InputError(f"{requested!r}: expected one of {', '.join(MODES)}", source="environment",
                         key=MODE_VARIABLE)
    if requested == "jit":
        return Selection(JIT, f"{MODE_VARIABLE}=jit", key)
    name = module_name(key)
    present = built_modules(directory)
    if not any(p.name.split(".")[0] == name for p in present):
        why = ("the compiled module was built from other sources (stale; `make install` rebuilds it)" if present
               else "no compiled module (`make install` builds it; needs a C compiler)")
        return _refuse(requested, why, key)
    try:
        module = importlib.import_module(f"{package}.{name}")
    except ImportError as exc:
        return _refuse(requested, f"the compiled module does not load ({exc})", key)
    return Selection(AOT, f"built from these sources ({name})", key, module)


def _refuse(requested: str, why: str, key: str) -> Selection:
    if requested == "aot":
        raise InputError(f"aot, but {why}", source="environment", key=MODE_VARIABLE)
    return Selection(JIT, why, key)


@cache
def selection() -> Selection:
    """This process's kernel path (decided once, on the first kernel)."""
    return select(os.environ.get(MODE_VARIABLE, "auto").strip().lower() or "auto", source_key())


def kernel(fn: Callable | None = None, *, keyed_on: tuple = ()) -> Callable:
    """What callers call for the entry point ``fn``: its ahead-of-time variants behind a check of the
    arrays' types, or numba's ``njit(cache=True)`` dispatcher keyed also on the modules ``keyed_on``
    (the other files it compiles in). ``@kernel`` or ``@kernel(keyed_on=(module, ...))``."""
    if fn is None:
        return lambda f: kernel(f, keyed_on=keyed_on)
    entry = f"{fn.__module__}:{fn.__name__}"
    ENTRIES[entry] = (fn, tuple(keyed_on))
    chosen = selection()
    if chosen.module is not None and entry in EXPORTS:
        compiled = _ahead_of_time(chosen.module, entry, fn)
    else:
        compiled = marks.jit(fn, keyed_on)
    _KERNELS[entry] = compiled
    return compiled


def _ahead_of_time(module: types.ModuleType, entry: str, fn: Callable) -> Callable:
    """The variants of ``entry`` in ``module`` as one callable: the variant whose array dtypes and
    dimensions the call's arrays have (the compiled code trusts them), else the JIT twin.

    The check is generated code (``a.__class__ is ndarray and a.dtype == <dtype> and a.ndim == k`` per
    array argument, about 0.1 µs each: a closure looping over a table cost ~5 µs per call). The dtype is
    compared by ``==``, not ``is``: arrays a compiled kernel returns carry a float64 dtype object that is
    equal to numpy's but not numpy's own, and so does any array computed from them. Subclasses take the
    slower table lookup before the JIT twin."""
    variants = EXPORTS[entry]
    compiled = [getattr(module, symbol(entry, v)) for v in variants]
    table = {v.dispatch_key: f for v, f in zip(variants, compiled, strict=True)}
    arrays = variants[0].arrays
    fallback: list[Callable] = []

    def slow(*args):
        try:
            chosen = table[tuple([(args[i].dtype.char, args[i].ndim) for i in arrays])]
        except (KeyError, AttributeError, IndexError):
            if not fallback:
                fallback.append(jit_twin(entry))
            return fallback[0](*args)
        return chosen(*args)

    names = fn.__code__.co_varnames[:fn.__code__.co_argcount]
    scope = {"ndarray": np.ndarray, "slow": slow}
    lines = [f"def {fn.__name__}({', '.join(names)}):"]
    for k, variant in enumerate(variants):
        scope[f"f{k}"] = compiled[k]
        tests = []
        for i, (char, ndim) in zip(variant.arrays, variant.dispatch_key, strict=True):
            scope[f"d{k}_{i}"] = np.dtype(char)
            a = names[i]
            tests.append(f"{a}.__class__ is ndarray and {a}.dtype == d{k}_{i} and {a}.ndim == {ndim}")
        lines.append(f"    if {' and '.join(tests) or 'True'}:")
        lines.append(f"        return f{k}({', '.join(names)})")
    lines.append(f"    return slow({', '.join(names)})")
    exec("\n".join(lines), scope)      # noqa: S102 (generated from the table of exports, no input)
    call = scope[fn.__name__]
    call.__qualname__, call.__doc__, call.__module__ = fn.__qualname__, fn.__doc__, fn.__module__
    call.py_func, call.entry, call.variants = fn, entry, dict(zip((v.suffix for v in variants), compiled,
                                                                  strict=True))
    return call


def exact(kernel: Callable, suffix: str = "f8") -> Callable:
    """The compiled variant ``suffix`` of ``kernel`` itself, without the check of the arrays' types, for a
    caller that calls it many times with arguments it built of exactly those types (e.g. the ODE solver's
    right-hand side); in JIT mode the dispatcher (it checks types in C)."""
    variants = getattr(kernel, "variants", None)
    return kernel if variants is None else variants[suffix]


@cache
def jit_twin(entry: str) -> Callable:
    """numba's dispatcher of ``entry`` in any mode: its function with every ahead-of-time kernel among
    its globals replaced by that kernel's own twin (what numba can compile in)."""
    if entry not in ENTRIES:
        importlib.import_module(entry.split(":")[0])       # the module marks its kernels on import
    fn, keyed_on = ENTRIES[entry]
    if not isinstance(_KERNELS.get(entry), types.FunctionType):
        return _KERNELS[entry]                   # JIT mode: the dispatcher callers have
    names = fn.__code__.co_names
    replaced = {n: jit_twin(v.entry) for n, v in fn.__globals__.items() if n in names and hasattr(v, "entry")}
    if replaced:
        fn = types.FunctionType(fn.__code__, {**fn.__globals__, **replaced}, fn.__name__, fn.__defaults__,
                                fn.__closure__)
    return marks.jit(fn, keyed_on)


def describe() -> tuple[str, str]:
    """(kernel path, why) of this process: ``AOT``, ``JIT cached`` (every entry point in numba's on-disk
    cache for its current sources), ``JIT cold`` (none: the first run compiles, about a minute) or ``JIT
    partly cached``. In JIT mode this imports the kernels' modules (and numba)."""
    chosen = selection()
    if chosen.path == AOT:
        return AOT, chosen.reason
    for module in MODULES:          # the modules named by the table of exports (data, not a layer's import)
        importlib.import_module(module)
    fresh, total = cached_on_disk()
    label = "JIT cached" if fresh == total else "JIT cold" if fresh == 0 else \
        f"JIT partly cached ({fresh} of {total} entry points)"
    return label, chosen.reason


def cached_on_disk() -> tuple[int, int]:
    """(entry points with a fresh numba cache on disk, entry points) of the kernels made so far (JIT)."""
    fresh = 0
    for entry in ENTRIES:
        fresh += bool(jit_twin(entry)._cache._cache_file._load_index())
    return fresh, len(ENTRIES)
