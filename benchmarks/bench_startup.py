"""Wall time of the commands as a user runs them (fresh processes, warm caches), with the ahead-of-time
kernels (AOT, ``make install`` builds them) and with numba's just-in-time kernels (JIT, its on-disk cache
warm; ``AIRSHIP_KERNELS=jit``), as ratios measured in the same run:

- to the floor: python + the imports no command that writes a result avoids (numpy, h5py, pydantic, typer,
  rich.table);
- JIT / AOT of the same command.

The JIT floor (the floor + numba + one cached compiled call: numba builds its target context on the
first call, cached or not) shows what the JIT path cannot beat. Targets of issue 14: `airship --help`
<= 0.25 s, `airship continue scenarios/level_turn.yaml` <= 0.6 s (with -q and printing its tables),
`airship simulate scenarios/ascend.yaml` <= 1.5 s. Medians of a few runs of the wall time and of the
child's CPU time (user + system), which on the shared machine is the better estimate of an unloaded run;
the load average is printed.
"""

from __future__ import annotations

import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
REPEATS = 5
FLOOR = "import numpy, h5py, pydantic, typer, rich.table"
JIT_FLOOR = FLOOR + "; import numba; from airship_cli.model.atmosphere import isa_density; isa_density(0.0)"


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _median(argv: list[str], env: dict, repeats: int) -> tuple[float, float]:
    """(median wall s, median CPU s) of a fresh process running ``argv``."""
    subprocess.run(argv, check=False, capture_output=True, env=env)     # warm the caches and the OS
    walls, cpus = [], []
    for _ in range(repeats):
        started, cpu0 = time.perf_counter(), _children_cpu()
        subprocess.run(argv, check=False, capture_output=True, env=env)
        walls.append(time.perf_counter() - started)
        cpus.append(_children_cpu() - cpu0)
    return statistics.median(walls), statistics.median(cpus)


def _kernels_in_use(env: dict) -> str:
    code = "from airship_cli.kernels.loader import selection; print(selection().path)"
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env).stdout.strip()


def _cases(airship: str, out: str) -> list[tuple[str, list[str], float | None, bool]]:
    """(name, argv, target s, compare AOT with JIT)."""
    scenarios = ROOT / "scenarios"
    return [
        ("python -c 'import numpy'", [sys.executable, "-c", "import numpy"], None, False),
        ("JIT floor: + numba + 1 cached call", [sys.executable, "-c", JIT_FLOOR], None, False),
        ("airship --help", [airship, "--help"], 0.25, False),
        ("airship validate level_turn", [airship, "validate", str(scenarios / "level_turn.yaml")], None, True),
        ("airship continue level_turn", [airship, "continue", str(scenarios / "level_turn.yaml"), "-o", out,
                                         "--overwrite", "-q"], 0.6, True),
        ("  ... printing its tables", [airship, "continue", str(scenarios / "level_turn.yaml"), "-o", out,
                                       "--overwrite"], 0.6, False),
        ("airship simulate ascend", [airship, "simulate", str(scenarios / "ascend.yaml"), "-o", out,
                                     "--overwrite", "-q"], 1.5, True),
    ]


def main() -> None:
    airship = str(Path(sys.executable).with_name("airship"))
    # as a user runs them: Python's bytecode cache written and read (a sandbox may set PYTHONDONTWRITEBYTECODE,
    # and every import then compiles its source again: ~0.2 s more per command)
    user = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    aot_env = {**user, "AIRSHIP_KERNELS": "auto"}
    jit_env = {**user, "AIRSHIP_KERNELS": "jit"}
    print(f"load average {os.getloadavg()[0]:.2f}; kernels by default: {_kernels_in_use(aot_env)}")
    with tempfile.TemporaryDirectory() as tmp:
        floor_wall, floor = _median([sys.executable, "-c", FLOOR], aot_env, REPEATS)
        print(f"floor: {FLOOR!r}: {floor_wall:.3f} s wall, {floor:.3f} s CPU")
        print(f"{'command':36s} {'kernels':>7s} {'wall s':>7s} {'CPU s':>7s} {'x floor':>8s} {'JIT/AOT':>8s} "
              f"{'target s':>9s}")
        for name, argv, target, compare in _cases(airship, str(Path(tmp) / "out.h5")):
            repeats = 3 if "simulate" in name else REPEATS
            wall, cpu = _median(argv, aot_env, repeats)
            mark = "" if target is None else f"{target:9.2f} {'ok' if cpu <= target else 'MISSED'} (CPU)"
            label = "AOT" if compare else "-"
            print(f"{name:36s} {label:>7s} {wall:7.3f} {cpu:7.3f} {cpu / floor:8.2f} {'':>8s} {mark}")
            if compare:
                jwall, jcpu = _median(argv, jit_env, repeats)
                print(f"{'':36s} {'JIT':>7s} {jwall:7.3f} {jcpu:7.3f} {jcpu / floor:8.2f} {jcpu / cpu:8.2f}")


if __name__ == "__main__":
    main()
