"""The layers of docs/architecture.md: the import-linter contracts of pyproject.toml hold, and each of them
fails on a deliberate violation (made in a copy of the package, never in the library's files)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from airship_cli.continuation import examples as engine_examples
from airship_cli.examples import models

ROOT = Path(__file__).resolve().parents[1]
LINT_IMPORTS = Path(sys.executable).with_name("lint-imports")


def _lint_imports(cwd: Path, *contracts: str) -> subprocess.CompletedProcess:
    """``lint-imports`` on the package found first from ``cwd`` (exit 0 kept, 1 broken)."""
    args = [str(LINT_IMPORTS), "--no-cache", "--no-logo", *(a for c in contracts for a in ("--contract", c))]
    env = {"PATH": str(LINT_IMPORTS.parent), "PYTHONPATH": str(cwd), "LC_ALL": "C.UTF-8"}
    return subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=120, check=False)


def test_layer_contracts_are_kept():
    run = _lint_imports(ROOT)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "6 kept, 0 broken" in run.stdout


# (contract id, module of the copy, import added to it): one import each contract forbids
VIOLATIONS = [
    ("engine", "continuation/newton.py", "import airship_cli.model.atmosphere"),
    ("engine", "continuation/periodic/floquet.py", "from airship_cli.results import hdf5"),
    ("model", "model/aero.py", "from airship_cli.continuation import newton"),
    ("model", "model/atmosphere.py", "import airship_cli.scenario.schema"),
    ("kernels", "kernels/loader.py", "import airship_cli.model.names"),               # build-time only, by name
    ("results-sink", "results/atomic.py", "import airship_cli.simulation.run"),
    ("results-sink", "results/cycles.py", "from airship_cli.batch import runner"),
    ("cli-on-top", "plotting/style.py", "from airship_cli.cli import display"),        # the old back-arrow
    ("cli-on-top", "units.py", "import airship_cli.cli.app"),
    ("acyclic", "batch/kind.py", "from airship_cli.batch import tasks"),                # the old batch cycle
    ("acyclic", "cli/common.py", "from airship_cli.cli import commands"),               # the old CLI cycle
]


@pytest.fixture(scope="module")
def package_copy(tmp_path_factory) -> Path:
    where = tmp_path_factory.mktemp("layers")
    shutil.copytree(ROOT / "airship_cli", where / "airship_cli",
                    ignore=shutil.ignore_patterns("__pycache__", "*.nbc", "*.nbi"))
    shutil.copy(ROOT / "pyproject.toml", where / "pyproject.toml")
    kept = _lint_imports(where)
    assert kept.returncode == 0 and "6 kept, 0 broken" in kept.stdout   # the copy as it is keeps every contract
    return where


@pytest.mark.parametrize("contract, module, line", VIOLATIONS)
def test_a_forbidden_import_breaks_its_contract(package_copy, contract, module, line):
    path = package_copy / "airship_cli" / module
    original = path.read_text()
    try:
        path.write_text(original + f"\n{line}  # deliberate violation\n")
        run = _lint_imports(package_copy, contract)
    finally:
        path.write_text(original)
    assert run.returncode == 1, run.stdout + run.stderr
    assert "0 kept, 1 broken" in run.stdout
    dotted = module.removesuffix(".py").replace("/", ".")
    named = f"- .{dotted.rpartition('.')[2]} -> " if contract == "acyclic" else f"airship_cli.{dotted} -> "
    assert named in run.stdout                                          # the report names the importer


def test_a_violation_inside_a_function_counts_too(package_copy):
    path = package_copy / "airship_cli" / "continuation" / "locate.py"
    original = path.read_text()
    try:
        path.write_text(original + "\n\ndef _late():\n    from airship_cli.maneuver import run  # noqa\n")
        run = _lint_imports(package_copy, "engine")
    finally:
        path.write_text(original)
    assert run.returncode == 1 and "airship_cli.continuation.locate -> airship_cli.maneuver.run" in run.stdout


def _random_points(rng, n: int, k: int) -> np.ndarray:
    return rng.uniform(0.2, 2.0, size=(n, k))


def test_example_models_give_the_engine_examples_right_hand_sides():
    """The scenario callables (examples/models.py) and the engine's reference problems
    (continuation/examples.py) are one set of equations written twice: they must not drift apart."""
    rng = np.random.default_rng(13)
    lam = rng.uniform(0.5, 3.0, size=5)
    cases = [
        (engine_examples.lorenz()[0], 3, lambda x, p: models.lorenz(
            x, {"sigma": engine_examples.LORENZ_SIGMA, "rho": p, "beta": engine_examples.LORENZ_BETA})),
        (engine_examples.fold()[0], 1, lambda x, p: models.fold(x, {"r": p})),
        (engine_examples.brusselator_cell(1.3)[0], 2, lambda x, p: models.brusselator(x, {"A": 1.3, "B": p})),
        (engine_examples.brusselator_chain(8)[0], 16, lambda x, p: models.brusselator_chain(x, {"B": p})),
    ]
    for problem, n, model in cases:
        x = _random_points(rng, n, lam.size)
        for j in range(lam.size):
            expected = np.asarray(model(x[:, j], lam[j]), dtype=float).reshape(n)
            got = np.asarray(problem.residual(x[:, j], lam[j]), dtype=float).reshape(n)
            np.testing.assert_allclose(got, expected, rtol=1e-13, atol=1e-13, err_msg=problem.parameter_name)
