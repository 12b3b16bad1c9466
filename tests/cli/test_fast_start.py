"""`airship --help` and `airship validate` load no solver, HDF5, Dask, plotting or compiler module:
the commands import what they run when they run it (measured in a fresh interpreter)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from airship_cli.cli.app import COMMAND_MODULES, _named_command
from airship_cli.kernels import loader
from airship_cli.resources import scenarios_dir
from airship_cli.simulation import lsoda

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
                                  "cycles/level_turn.yaml", "envelopes/level_turn_beta.yaml"])
def test_validate_imports_no_solver_hdf5_dask_plotting_or_compiler(name):
    probe = _loaded_after("validate", str(scenarios_dir() / name))
    assert probe["code"] == 0
    assert probe["loaded"] == []


def test_validate_of_cycles_from_a_flight_reads_the_flight_file_and_imports_nothing_else_heavy():
    """'from_flight' is checked at validation to be an 'airship simulate' result (file, line, key), as
    'initial.trim.result' is: h5py reads it, nothing else heavy loads."""
    probe = _loaded_after("validate", str(scenarios_dir() / "cycles" / "straight_level_from_flight.yaml"))
    assert probe["code"] == 0
    assert probe["loaded"] == ["h5py"]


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


SCIPY_PACKAGES = ("scipy.integrate", "scipy.optimize", "scipy.sparse", "scipy.special", "scipy.linalg", "scipy.fft")


def test_continue_imports_no_scipy_package_dask_or_plotting(tmp_path):
    """A branch needs LAPACK (kernels/lapack.py: one compiled module) and none of scipy's packages."""
    probe = _loaded_after("continue", str(scenarios_dir() / "level_turn.yaml"), "-o", str(tmp_path / "out.h5"), "-q",
                          also=SCIPY_PACKAGES + ("socket",))
    assert probe["code"] == 0
    assert not set(probe["loaded"]) & set(SCIPY_PACKAGES + ("dask", "distributed", "matplotlib"))
    assert "socket" not in probe["loaded"]          # the temporary file's host name comes from uname
    assert "h5py" in probe["loaded"]


@pytest.mark.skipif(not lsoda.COMPILED, reason="this scipy's LSODA is not the interface simulation/lsoda.py drives")
def test_simulate_with_lsoda_imports_no_scipy_package(tmp_path):
    """A flight's LSODA steps and event roots run on scipy's two compiled routines alone (simulation/lsoda.py):
    none of scipy.integrate's or scipy.optimize's packages (their special functions, sparse matrices, array API)."""
    probe = _loaded_after("simulate", str(scenarios_dir() / "ascend.yaml"), "-o", str(tmp_path / "out.h5"), "-q",
                          also=SCIPY_PACKAGES)
    assert probe["code"] in (0, 1)
    assert not set(probe["loaded"]) & set(SCIPY_PACKAGES + ("dask", "distributed", "matplotlib"))


@needs_aot
@pytest.mark.parametrize("command,name", [("continue", "level_turn.yaml"), ("simulate", "ascend.yaml")])
def test_a_run_with_the_ahead_of_time_kernels_imports_no_metadata_reader(command, name, tmp_path):
    """The version is a constant and pydantic's plugin scan is skipped without its loader's import (numba's
    JIT reads distribution metadata itself)."""
    probe = _loaded_after(command, str(scenarios_dir() / name), "-o", str(tmp_path / "out.h5"), "-q",
                          also=("importlib.metadata",))
    assert probe["code"] in (0, 1)
    assert "importlib.metadata" not in probe["loaded"]


def test_the_version_is_the_installed_distributions():
    from importlib.metadata import version

    import airship_cli

    assert airship_cli.__version__ == version("airship_cli")


GC_AND_PLUGINS = """
import gc, json, sys
before = gc.get_threshold()
import airship_cli.cli
from airship_cli.cli import START_GC_THRESHOLD
from airship_cli.scenario import load_scenario
load_scenario(sys.argv[1])                                 # builds pydantic's models
print(json.dumps({"before": before, "after": gc.get_threshold(), "start": START_GC_THRESHOLD,
                  "metadata": "importlib.metadata" in sys.modules}))
"""


def _start_settings(env: dict) -> dict:
    out = subprocess.run([sys.executable, "-c", GC_AND_PLUGINS, str(scenarios_dir() / "level_turn.yaml")],
                         capture_output=True, text=True, timeout=120, check=True,
                         env={k: v for k, v in env.items() if v is not None})
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_the_cli_collects_young_garbage_less_often_and_skips_pydantics_plugin_loader():
    found = _start_settings({**os.environ, "PYDANTIC_DISABLE_PLUGINS": None})
    assert found["after"] == [found["start"], *found["before"][1:]] and found["start"] > found["before"][0]
    assert found["metadata"] is False


def test_a_users_pydantic_plugin_setting_gets_pydantics_own_loader():
    found = _start_settings({**os.environ, "PYDANTIC_DISABLE_PLUGINS": "some_plugin"})
    assert found["metadata"] is True            # pydantic's loader scanned the entry points itself


@pytest.mark.parametrize("command", ["continue", "simulate", "validate"])
def test_a_command_registers_only_its_own_module(command):
    others = tuple(f"airship_cli.cli.{m}" for c, m in COMMAND_MODULES.items() if c != command)
    probe = _loaded_after(command, "--help", also=others + (f"airship_cli.cli.{COMMAND_MODULES[command]}",))
    assert probe["code"] == 0
    assert probe["loaded"] == [f"airship_cli.cli.{COMMAND_MODULES[command]}"]


@pytest.mark.parametrize("argv", [[], ["--help"], ["-V", "continue"], ["contin"], ["continue", "x.yaml"]])
def test_every_command_is_registered_unless_argv_starts_with_ones_name(argv, monkeypatch):
    monkeypatch.delenv("_AIRSHIP_COMPLETE", raising=False)
    expected = argv[0] if argv and argv[0] in COMMAND_MODULES else None
    assert _named_command(argv) == expected
    monkeypatch.setenv("_AIRSHIP_COMPLETE", "complete_bash")          # shell completion needs them all
    assert _named_command(argv) is None


def test_the_command_line_freezes_its_objects_before_the_interpreter_exits():
    """The shutdown's last scan for cycles skips what the command built (``gc.freeze`` in ``main``)."""
    code = ("import atexit, gc, sys\n"
            "atexit.register(lambda: print('frozen', gc.get_freeze_count()))\n"
            "from airship_cli.cli import main\n"
            "main(['--version'])\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=False)
    assert out.returncode == 0
    assert out.stdout.splitlines()[0].startswith("airship ")
    assert int(out.stdout.split("frozen")[1]) > 10_000


def test_a_quiet_continue_loads_no_table_module_and_a_loud_one_does(tmp_path):
    """The tables (cli/display.py, rich.table) load where they are printed: not for -q, whose one line is
    the file written."""
    tables = ("airship_cli.cli.display", "rich.table")
    argv = ("continue", str(scenarios_dir() / "level_turn.yaml"), "-o", str(tmp_path / "out.h5"), "--overwrite")
    quiet, loud = _loaded_after(*argv, "-q", also=tables), _loaded_after(*argv, also=tables)
    assert quiet["code"] == loud["code"] == 0
    assert not set(quiet["loaded"]) & set(tables)
    assert set(tables) <= set(loud["loaded"])


def test_the_stand_in_for_pydantics_plugin_loader_hands_any_other_name_to_pydantics_own():
    code = ("import sys, airship_cli.cli\n"
            "stand_in = sys.modules['pydantic.plugin._loader']\n"
            "assert list(stand_in.get_plugins()) == [] and not hasattr(stand_in, '__file__')\n"
            "group = stand_in.PYDANTIC_ENTRY_POINT_GROUP\n"           # a name only pydantic's module has
            "real = sys.modules['pydantic.plugin._loader']\n"
            "assert real is not stand_in and real.__file__.endswith('_loader.py') and group == 'pydantic'\n"
            "assert list(real.get_plugins()) == []\n")                # plugins stay off
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)
