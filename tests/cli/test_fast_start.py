"""`airship --help` and `airship validate` load no solver, HDF5, Dask, plotting or compiler module:
the commands import what they run when they run it (measured in a fresh interpreter)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from airship_cli.kernels import loader
from airship_cli.resources import scenarios_dir

HEAVY = ("scipy.optimize", "dask", "distributed", "h5py", "matplotlib")
PROBE = """
import json, sys
from airship_cli.cli.app import run_app
code = run_app(sys.argv[1:])
print(json.dumps({"code": code, "loaded": sorted(m for m in %r if m in sys.modules)}))
"""


def _loaded_after(*argv: str, also: tuple[str, ...] = ()) -> dict:
    names = HEAVY + ("numba", "scipy") + also
    out = subprocess.run([sys.executable, "-c", PROBE % (names,), *argv], capture_output=True, text=True,
                         timeout=120, check=False)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_help_imports_no_heavy_module_and_no_compiler():
    probe = _loaded_after("--help")
    assert probe["code"] == 0
    assert probe["loaded"] == []


@pytest.mark.parametrize("command", ["continue", "simulate", "batch", "calibrate", "plot", "validate", "info"])
def test_help_of_every_command_imports_not_even_numpy(command):
    probe = _loaded_after(command, "--help", also=("numpy",))
    assert probe["code"] == 0
    assert probe["loaded"] == []


def test_help_imports_not_even_numpy():
    probe = _loaded_after("--help", also=("numpy",))
    assert probe["code"] == 0
    assert probe["loaded"] == []


@pytest.mark.parametrize("name", ["level_turn.yaml", "ascend.yaml", "descend.yaml", "level_to_turn.yaml",
                                  "cycles/level_turn.yaml", "cycles/straight_level_from_flight.yaml",
                                  "envelopes/level_turn_beta.yaml"])
def test_validate_imports_no_solver_hdf5_dask_plotting_or_compiler(name):
    probe = _loaded_after("validate", str(scenarios_dir() / name))
    assert probe["code"] == 0
    assert probe["loaded"] == []


def test_validate_of_a_generic_model_imports_no_optimizer_hdf5_dask_or_plotting():
    probe = _loaded_after("validate", str(scenarios_dir() / "examples" / "lorenz.yaml"))
    assert probe["code"] == 0
    assert not set(probe["loaded"]) & set(HEAVY)


@pytest.mark.parametrize("command,name", [("continue", "level_turn.yaml"), ("simulate", "level_to_turn.yaml")])
def test_a_run_imports_no_plotting_or_dask(command, name, tmp_path):
    probe = _loaded_after(command, str(scenarios_dir() / name), "-o", str(tmp_path / "out.h5"), "-q")
    assert probe["code"] in (0, 1)            # 1: a flight that departs from its trim is still a run
    assert not set(probe["loaded"]) & {"dask", "distributed", "matplotlib"}


def test_validate_of_a_sweep_imports_no_optimizer_hdf5_dask_or_plotting():
    probe = _loaded_after("validate", str(scenarios_dir() / "sweeps" / "beta_envelope.yaml"))
    assert probe["code"] == 0
    assert not set(probe["loaded"]) & set(HEAVY)


def test_continuation_and_api_import_no_periodic_orbit_curve_or_flight_module():
    code = ("import sys, airship_cli.api, airship_cli.maneuver.run; "
            "print(sorted(m for m in ('airship_cli.continuation.periodic', 'airship_cli.continuation.codim2', "
            "'airship_cli.maneuver.cycles', 'airship_cli.maneuver.curves', 'airship_cli.simulation.integrate', "
            "'scipy.integrate', 'scipy.interpolate', 'scipy.optimize') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True)
    assert out.stdout.strip() == "[]"


_AOT = loader.selection()
needs_aot = pytest.mark.skipif(_AOT.module is None, reason=f"no ahead-of-time kernels for these sources "
                                                           f"({_AOT.reason}): `make install` builds them")


@needs_aot
@pytest.mark.parametrize("command,name", [("continue", "level_turn.yaml"), ("simulate", "ascend.yaml")])
def test_a_run_with_the_ahead_of_time_kernels_imports_no_numba(command, name, tmp_path):
    probe = _loaded_after(command, str(scenarios_dir() / name), "-o", str(tmp_path / "out.h5"), "-q",
                          also=("llvmlite",))
    assert probe["code"] in (0, 1)
    assert not set(probe["loaded"]) & {"numba", "llvmlite"}


@needs_aot
def test_continue_gives_the_same_bits_with_the_ahead_of_time_and_the_jit_kernels(tmp_path):
    import h5py
    import numpy as np

    files = {}
    for mode in ("aot", "jit"):
        files[mode] = tmp_path / f"{mode}.h5"
        out = subprocess.run([sys.executable, "-m", "airship_cli", "continue", str(scenarios_dir() / "level_turn.yaml"),
                              "-o", str(files[mode]), "-q"], capture_output=True, text=True, timeout=300,
                             env={**os.environ, loader.MODE_VARIABLE: mode}, check=False)
        assert out.returncode == 0, out.stderr

    def datasets(path):
        with h5py.File(path, "r") as f:
            found = {}
            f.visititems(lambda name, obj: found.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
            return found

    aot, jit = datasets(files["aot"]), datasets(files["jit"])
    assert aot.keys() == jit.keys() and len(aot) > 10
    for name, value in aot.items():
        if np.asarray(value).dtype.kind in "fc":
            assert np.asarray(value).tobytes() == np.asarray(jit[name]).tobytes(), name
