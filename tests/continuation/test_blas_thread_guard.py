"""The one-BLAS-thread guard of a run: limits every loaded BLAS inside, restores outside, and does not
rescan the process's libraries on every call (that cost 2–3 ms per continuation)."""

from __future__ import annotations

import sys
import types

import numpy as np
from threadpoolctl import threadpool_info

from airship_cli.continuation import threads


def _blas_threads() -> list[int]:
    return [p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"]


def test_one_blas_thread_limits_inside_and_restores_outside():
    before = _blas_threads()
    inside = threads.one_blas_thread(_blas_threads)()
    assert inside and all(n == 1 for n in inside)
    assert _blas_threads() == before


def test_blas_controller_is_reused_until_a_module_is_imported(monkeypatch):
    first = threads.blas_controller()
    assert threads.blas_controller() is first            # no rescan on a repeated call
    monkeypatch.setitem(sys.modules, "_airship_probe_module", types.ModuleType("_airship_probe_module"))
    assert threads.blas_controller() is not first        # a new import may bring a BLAS: scanned again


def test_guarded_call_returns_the_same_numbers():
    a = np.random.default_rng(3).standard_normal((8, 8))
    assert np.array_equal(threads.one_blas_thread(np.linalg.eigvals)(a), np.linalg.eigvals(a))


def test_a_process_pinned_by_its_environment_needs_no_guard_nor_threadpoolctl():
    import subprocess

    probe = ("import sys, airship_cli.cli, numpy; from airship_cli.continuation import threads; "
             "import numpy as np; threads.one_blas_thread(np.linalg.eigvals)(np.eye(3)); "
             "print(threads._pinned['by_environment'], 'threadpoolctl' in sys.modules)")
    clean = {k: v for k, v in __import__("os").environ.items() if not k.endswith("_NUM_THREADS")}
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, env=clean, check=True)
    assert out.stdout.split() == ["True", "False"]
    chosen = dict(clean, OPENBLAS_NUM_THREADS="2")          # a user's own setting: the guard stays on
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, env=chosen, check=True)
    assert out.stdout.split() == ["False", "True"]
