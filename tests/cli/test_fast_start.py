"""`airship --help` and `airship validate` load no solver, HDF5, Dask, plotting or compiler module:
the commands import what they run when they run it (measured in a fresh interpreter)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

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
