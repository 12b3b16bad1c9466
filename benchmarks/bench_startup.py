"""Wall time of the commands as a user runs them (fresh processes, warm compiled cache), each as a ratio
to the floor measured in the same run: python + numpy + numba import + one call of a cached compiled
function (numba builds its compiler's target context on the first call, cached or not), what no command
that runs the compiled model can beat. `python -c "import numpy"` is shown for scale.

Targets of issue 14: `airship --help` <= 0.25 s, `airship continue scenarios/level_turn.yaml` <= 0.6 s,
`airship simulate scenarios/ascend.yaml` <= 1.5 s. Best of a few runs of the wall time, and the CPU
time of the child (user + system), which on the shared machine is the better estimate of an unloaded run.
"""

from __future__ import annotations

import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
REPEATS = 5
FLOOR = "import numba; from airship_cli.model.atmosphere import isa_density; isa_density(0.0)"


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _best(argv: list[str], repeats: int = REPEATS) -> tuple[float, float]:
    """(best wall s, best CPU s) of a fresh process running ``argv``."""
    subprocess.run(argv, check=False, capture_output=True)      # warm the compiled cache and the OS
    wall = cpu = float("inf")
    for _ in range(repeats):
        started, cpu0 = time.perf_counter(), _children_cpu()
        subprocess.run(argv, check=False, capture_output=True)
        wall = min(wall, time.perf_counter() - started)
        cpu = min(cpu, _children_cpu() - cpu0)
    return wall, cpu


def main() -> None:
    airship = str(Path(sys.executable).with_name("airship"))
    scenarios = ROOT / "scenarios"
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "out.h5")
        cases = [
            ("floor: numpy+numba+1 cached call", [sys.executable, "-c", FLOOR], None),
            ("python -c 'import numpy'", [sys.executable, "-c", "import numpy"], None),
            ("airship --help", [airship, "--help"], 0.25),
            ("airship validate level_turn", [airship, "validate", str(scenarios / "level_turn.yaml")], None),
            ("airship continue level_turn", [airship, "continue", str(scenarios / "level_turn.yaml"), "-o", out,
                                             "--overwrite", "-q"], 0.6),
            ("airship simulate ascend", [airship, "simulate", str(scenarios / "ascend.yaml"), "-o", out,
                                         "--overwrite", "-q"], 1.5),
        ]
        floor = None
        print(f"{'command':34s} {'wall s':>7s} {'CPU s':>7s} {'CPU x floor':>12s} {'target s':>9s}")
        for name, argv, target in cases:
            wall, cpu = _best(argv, 3 if "simulate" in name else REPEATS)
            floor = floor or cpu
            mark = "" if target is None else f"{target:9.2f} {'ok' if cpu <= target else 'MISSED'} (CPU)"
            print(f"{name:34s} {wall:7.3f} {cpu:7.3f} {cpu / floor:12.2f} {mark}")


if __name__ == "__main__":
    main()
