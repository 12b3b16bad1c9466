"""A package's lazy export keeps its name when a submodule of the same name is imported."""

import subprocess
import sys

import pytest

CASES = [
    ("airship_cli.model", "outputs", "airship_cli.model.outputs"),
    ("airship_cli.maneuver", "intervals", "airship_cli.maneuver.intervals"),
]


@pytest.mark.parametrize(("package", "name", "submodule"), CASES)
def test_export_is_not_shadowed_when_its_submodule_is_imported_first(package, name, submodule):
    # a fresh interpreter: the submodule is imported before anybody asks the package for the name
    code = (
        f"import {submodule}, importlib, types\n"
        f"value = getattr(importlib.import_module({package!r}), {name!r})\n"
        "assert not isinstance(value, types.ModuleType), value\n"
        "assert callable(value)\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_constraint_fallback_output_gap_calls_the_outputs_function():
    import numpy as np

    from airship_cli.maneuver.constraints import output_gap
    from airship_cli.model import load_vehicle
    from airship_cli.model.outputs import outputs

    vehicle = load_vehicle("stratospheric_gertler")
    x = np.array([15.0, 0.02, -0.1, 0.0, 0.0, 0.01, 0.05, 0.02])
    c = np.array([0.5, 0.1, 0.0, 0.05, 0.0])
    gap = output_gap(3)
    assert gap(x, c, 0.0889, vehicle, 0.25) == outputs(x, c, 0.0889, vehicle)[3] - 0.25


def test_an_extension_module_loads_by_its_file_without_its_packages_and_they_then_share_it():
    code = (
        "import sys\n"
        "from airship_cli.lazy import extension_module\n"
        "zeros = extension_module('scipy.optimize._zeros')\n"
        "assert zeros is not None and sys.modules['scipy.optimize._zeros'] is zeros\n"
        "assert 'scipy' not in sys.modules and 'scipy.optimize' not in sys.modules\n"
        "assert extension_module('scipy.optimize._zeros') is zeros\n"
        "import scipy.optimize, scipy.optimize._zeros_py as py\n"
        "assert py._zeros is zeros\n"
        "assert extension_module('scipy.optimize._no_such_module') is None\n"
        "assert extension_module('no_such_package_anywhere._x') is None\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)


def test_the_temporary_files_host_is_the_socket_host_name():
    import socket

    from airship_cli.results import atomic

    assert atomic._host_name() == socket.gethostname()
