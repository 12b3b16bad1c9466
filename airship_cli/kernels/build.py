"""Build the ahead-of-time module of the kernels: ``python -m airship_cli.kernels.build``.

numba's ``pycc`` compiles every variant of :data:`~airship_cli.kernels.signatures.EXPORTS` (the entry
points' Python functions, with the marked bodies inlined, exactly what the JIT compiles) into one
extension module ``_aot_<key>`` of this package, ``<key>`` the hash of the sources compiled in. It is
built under a temporary name in a temporary folder of this package and renamed into place, so that a
half-built module is never loaded; modules of other keys are removed afterwards. Without a C compiler
the build fails with a message and the kernels stay just in time (exit status 1).

``pycc`` compiles for a generic CPU of the machine's architecture (the module can be copied between
machines of one architecture); the numbers are those of the JIT (tests/kernels/test_aot_kernels.py).
"""

from __future__ import annotations

import importlib
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

from airship_cli.kernels import loader
from airship_cli.kernels.keys import source_key
from airship_cli.kernels.signatures import EXPORTS, MODULES, symbol


def _entry_functions() -> dict:
    """The Python function of every exported entry point, its marks registered with numba (JIT mode)."""
    os.environ[loader.MODE_VARIABLE] = "jit"
    loader.selection.cache_clear()
    for module in MODULES:          # the modules named by the table of exports (data, not a layer's import)
        importlib.import_module(module)
    missing = sorted(set(EXPORTS) - set(loader.ENTRIES))
    if missing:
        raise RuntimeError(f"exported but not marked as kernels: {', '.join(missing)}")
    return {entry: loader.ENTRIES[entry][0] for entry in EXPORTS}


def build(directory: Path = loader.HERE, verbose: bool = False) -> Path:
    """Compile the module for the current sources into ``directory``; returns its path."""
    from numba.pycc import CC

    key = source_key()
    functions = _entry_functions()              # numba compiles these in-memory functions from here on
    if source_key() != key:
        raise RuntimeError("a kernel source changed while it was imported; build again")
    name = loader.module_name(key)
    work = Path(tempfile.mkdtemp(prefix=".build-", dir=directory))
    try:
        cc = CC(name)
        cc.output_dir = str(work)
        cc.verbose = verbose
        for entry, variants in EXPORTS.items():
            for variant in variants:
                cc.export(symbol(entry, variant), variant.signature)(functions[entry])
        cc.compile()
        built = work / cc.output_file
        target = directory / cc.output_file
        os.replace(built, target)                  # atomic: the module appears complete or not at all
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for old in loader.built_modules(directory):
        if old != target:
            old.unlink(missing_ok=True)
    return target


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    started = time.perf_counter()
    target = loader.HERE / loader.module_name(source_key())
    if "--force" not in argv and any(p.name.split(".")[0] == target.name for p in loader.built_modules()):
        print(f"kernels: {target.name} is up to date")
        return 0
    try:
        path = build(verbose="-v" in argv)
    except Exception as exc:                      # no compiler, a numba without pycc, ...: stay JIT
        print(f"kernels: ahead-of-time build failed ({type(exc).__name__}: {exc}); the kernels stay just in "
              "time (numba's cache)", file=sys.stderr)
        return 1
    print(f"kernels: built {path.name} in {time.perf_counter() - started:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
