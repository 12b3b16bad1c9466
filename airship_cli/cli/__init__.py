"""Command-line interface: `airship COMMAND ...`.

One module per command; each is a thin wrapper that parses options, calls one library function and
prints. Library errors become clear messages and exit codes here (0 ok, 1 run failed, 2 invalid input).
"""

from __future__ import annotations

import gc
import importlib
import os
import sys
import types

# The cyclic garbage collector's young generation collected every START_GC_THRESHOLD net allocations of
# container objects instead of Python's 700. A command's start builds some 10^5 objects that live until
# it exits (modules, classes, pydantic schemas, typer's parameters) and makes few cycles: at 700 the
# collector scans each of them again and again (~110 young and ~10 middle passes and one full pass over
# all of them: 40-60 ms of a 0.6 s `airship continue`). Cycles are still collected (a few MB at most
# wait for it); no number changes: the collector only frees unreachable objects.
START_GC_THRESHOLD = 100_000
if gc.get_threshold()[0] < START_GC_THRESHOLD:
    gc.set_threshold(START_GC_THRESHOLD, *gc.get_threshold()[1:])

# One BLAS thread for the command line, set before numpy loads OpenBLAS (a user's setting wins). Its
# matrices are small (8×8 to a few hundred): the first LAPACK call of a run would start OpenBLAS's pool
# of threads, which then spin for nothing (0.2-0.5 s CPU per command, far more on a loaded machine);
# continuation and flights run under one BLAS thread anyway (continuation/threads.py), with the same bits.
_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
for _variable in _THREAD_VARIABLES:
    os.environ.setdefault(_variable, "1")
# pinned for good only if no BLAS was loaded before these were read (numpy not yet imported)
_PINNED = "numpy" not in sys.modules and all(os.environ[v] == "1" for v in _THREAD_VARIABLES)
# pydantic looks for plugins in the entry points of every installed distribution when it builds its
# first model (reading all their metadata); the CLI uses none (a user's setting wins).
os.environ.setdefault("PYDANTIC_DISABLE_PLUGINS", "__all__")


def _no_pydantic_plugins() -> types.ModuleType:
    """pydantic's plugin loader as it answers while plugins are off (``get_plugins()`` is empty).

    pydantic's own module imports importlib.metadata for the scan even when told to skip it (15-35 ms of
    a start); the one name pydantic imports from it (``pydantic.plugin._schema_validator``) is this."""
    name = "pydantic.plugin._loader"
    module = types.ModuleType(name, "The CLI's pydantic plugin loader: plugins are off.")
    module.get_plugins = lambda: ()

    def real_loaders(attribute: str):   # a name this stand-in lacks (another pydantic): pydantic's own module
        if attribute.startswith("__"):    # what the import system asks of any module (__path__, __file__ …)
            raise AttributeError(attribute)
        if sys.modules.get(name) is module:
            del sys.modules[name]
        return getattr(importlib.import_module(name), attribute)

    module.__getattr__ = real_loaders
    return module


if os.environ["PYDANTIC_DISABLE_PLUGINS"] in ("__all__", "1", "true"):   # pydantic's values for 'all off'
    sys.modules.setdefault("pydantic.plugin._loader", _no_pydantic_plugins())

from airship_cli.cli.app import app, run_app  # noqa: E402  (after the BLAS threads are set)
from airship_cli.continuation import threads  # noqa: E402

if _PINNED:
    threads.declare_pinned_by_environment()

__all__ = ["app", "main"]


def main(argv: list[str] | None = None) -> None:
    """Entry point of the ``airship`` console script.

    The command's objects are frozen before the interpreter exits (``gc.freeze``): its shutdown would
    otherwise scan all of them for cycles once more (20-60 ms), only to free them by reference counts
    as it does anyway. The command has written and closed its files by then."""
    code = run_app(argv)
    gc.freeze()
    sys.exit(code)
