"""Which kernels a process uses: the ahead-of-time module only when it was built from the current
sources (its name carries their hash), numba's JIT otherwise; a stale or broken module is never loaded."""

from __future__ import annotations

import importlib
import importlib.machinery
import os
import subprocess
import sys

import pytest

from airship_cli.errors import InputError
from airship_cli.kernels import keys, loader
from airship_cli.kernels.signatures import EXPORTS, KERNEL_SOURCES, MODULES

SUFFIX = importlib.machinery.EXTENSION_SUFFIXES[0]


def test_a_module_built_from_other_sources_is_stale_and_the_kernels_stay_jit(tmp_path):
    (tmp_path / f"_aot_{'0' * 16}{SUFFIX}").write_bytes(b"not loaded")
    chosen = loader.select("auto", "1" * 16, tmp_path, package="nowhere")
    assert chosen.path == loader.JIT and chosen.module is None
    assert "other sources" in chosen.reason


def test_no_module_means_jit_with_the_reason():
    chosen = loader.select("auto", "1" * 16, loader.HERE / "does-not-exist")
    assert (chosen.path, chosen.module) == (loader.JIT, None)
    assert "no compiled module" in chosen.reason


def test_a_module_that_does_not_load_means_jit(tmp_path):
    (tmp_path / f"_aot_{'2' * 16}{SUFFIX}").write_bytes(b"not an extension module")
    chosen = loader.select("auto", "2" * 16, tmp_path, package="nowhere_at_all")
    assert chosen.path == loader.JIT and "does not load" in chosen.reason


def test_requesting_aot_without_a_matching_module_is_an_error_naming_why(tmp_path):
    with pytest.raises(InputError, match="key 'AIRSHIP_KERNELS': aot, but no compiled module"):
        loader.select("aot", "3" * 16, tmp_path)


def test_requesting_jit_never_looks_for_the_module():
    assert loader.select("jit", "4" * 16).reason == "AIRSHIP_KERNELS=jit"


def test_an_unknown_mode_is_refused():
    with pytest.raises(InputError, match="expected one of auto, jit, aot"):
        loader.select("fast", "5" * 16)


def test_the_key_changes_with_any_source_compiled_in(tmp_path):
    for relative in KERNEL_SOURCES:
        (tmp_path / relative).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / relative).write_text("x = 1\n")
    key = keys.source_key(tmp_path)
    assert len(key) == 16
    (tmp_path / "model/names.py").write_text("x = 2\n")
    assert keys.source_key(tmp_path) != key


def test_every_exported_entry_point_is_a_kernel_of_the_listed_modules():
    for module in MODULES:
        importlib.import_module(module)
    assert set(EXPORTS) <= set(loader.ENTRIES)
    assert {entry.split(":")[0] for entry in EXPORTS} == set(MODULES)
    for entry in EXPORTS:          # each source module is hashed into the key
        assert entry.split(":")[0].removeprefix("airship_cli.").replace(".", "/") + ".py" in KERNEL_SOURCES


def _info(mode: str) -> str:
    out = subprocess.run([sys.executable, "-m", "airship_cli", "info"], capture_output=True, text=True, timeout=300,
                         env={**os.environ, loader.MODE_VARIABLE: mode}, check=True)
    return next(line for line in out.stdout.splitlines() if line.startswith("kernels: "))


def test_info_says_jit_and_why_when_told_so():
    line = _info("jit")
    assert line.startswith(("kernels: JIT cached", "kernels: JIT cold", "kernels: JIT partly cached"))
    assert line.endswith(" — AIRSHIP_KERNELS=jit")


@pytest.mark.skipif(loader.selection().module is None, reason="no ahead-of-time kernels for these sources")
def test_info_says_aot_when_the_module_matches_the_sources_without_nested_parentheses():
    # regression (user trial): "kernels: AOT (built from these sources (_aot_...))"
    assert _info("auto") == f"kernels: AOT — built from these sources ({loader.module_name(keys.source_key())})"


def test_exact_gives_the_variant_itself_in_aot_mode_and_the_dispatcher_in_jit_mode():
    from airship_cli.model import equations as eq

    got = loader.exact(eq.derivative_columns)
    if loader.selection().module is None:
        assert got is eq.derivative_columns
    else:
        assert got is loader.selection().module.equations__derivative_columns__f8


def test_a_module_still_being_built_is_never_a_candidate(tmp_path):
    """The build writes into a temporary folder of the package and renames the finished module into place:
    neither that folder's files nor a partial file under another name are picked up."""
    key = "6" * 16
    (tmp_path / ".build-x").mkdir()
    (tmp_path / ".build-x" / f"_aot_{key}{SUFFIX}").write_bytes(b"half")
    (tmp_path / f"_aot_{key}{SUFFIX}.partial").write_bytes(b"half")
    assert loader.built_modules(tmp_path) == []
    assert "no compiled module" in loader.select("auto", key, tmp_path).reason


def test_a_bad_kernel_mode_is_invalid_input_exit_2_naming_the_variable():
    out = subprocess.run([sys.executable, "-m", "airship_cli", "info"], capture_output=True, text=True, timeout=300,
                         env={**os.environ, loader.MODE_VARIABLE: "fast"}, check=False)
    assert out.returncode == 2
    assert "AIRSHIP_KERNELS" in out.stderr and "expected one of auto, jit, aot" in out.stderr
    assert "Traceback" not in out.stderr and "internal error" not in out.stderr


def test_arrays_computed_from_a_compiled_kernels_output_take_the_compiled_variant_directly():
    """Regression (engineer H, issue 15): a compiled kernel's outputs carry a float64 dtype object equal to
    numpy's but not numpy's own, and so does any array computed from them; the generated check compared
    dtypes by identity, so such arrays went through the slow table lookup (~5 µs a call)."""
    import numpy as np

    from airship_cli import api
    from airship_cli.maneuver.problem import build_problem, trim_spec
    from airship_cli.maneuver.run import start_point
    from airship_cli.model import trim_equations as te
    from airship_cli.resources import scenarios_dir

    if loader.selection().module is None:
        pytest.skip("the kernels are just in time here: numba's dispatcher checks types itself")
    mp = build_problem(api.load_scenario(scenarios_dir() / "level_turn.yaml"))
    spec = trim_spec(mp.layout, None)
    u0, lam0 = start_point(mp)
    args = (spec.pv, spec.base, spec.slots, spec.rows)
    F = te.trim_point(*args, u0, float(lam0), 0.0)
    derived = F + 0.0   # an array computed from the output: its dtype object is the output's
    derived[:] = u0
    assert derived.dtype == np.dtype(float)
    scope = te.trim_point.__globals__
    slow, calls = scope["slow"], []
    scope["slow"] = lambda *a: calls.append(a) or slow(*a)
    try:
        again = te.trim_point(*args, derived, float(lam0), 0.0)
    finally:
        scope["slow"] = slow
    assert calls == []
    np.testing.assert_array_equal(again, F)
