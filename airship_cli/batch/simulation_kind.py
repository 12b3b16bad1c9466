"""Simulation scenarios (``kind: simulation``) as batch tasks: the open-loop flights of `airship simulate`."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from airship_cli.batch.fingerprint import simulation_inputs
from airship_cli.batch.kind import Kind, deferred
from airship_cli.simulation import simulation_from_text

_run_simulation = deferred("airship_cli.simulation.run", "run_simulation")
_write_simulation = deferred("airship_cli.results.hdf5_sim", "write_simulation")
_read_simulation = deferred("airship_cli.results.hdf5_sim", "read_simulation")


@dataclass(frozen=True)
class PhaseDigest:
    name: str
    status: str
    end_reason: str
    t_end: float       # s


@dataclass(frozen=True)
class SimulationDigest:
    """What the batch summary keeps of a simulation: the flight's status and its phases."""

    status: str
    message: str
    n_samples: int
    duration_s: float
    phases: tuple[PhaseDigest, ...]

    def note(self) -> str:
        phases = ", ".join(f"{p.name} {p.status} ({p.end_reason})" for p in self.phases)
        return f"flight {self.status}: {phases}"


def simulation_digest(result) -> SimulationDigest:
    runs = list(result.runs.values())
    run = runs[0]
    return SimulationDigest(
        status=run.status, message=run.message, n_samples=int(sum(len(r) for r in runs)),
        duration_s=float(run.time[-1] - run.time[0]) if len(run) else 0.0,
        phases=tuple(PhaseDigest(p.name, p.status, p.end_reason, float(p.t_end)) for p in run.phases))


def simulation_kind() -> Kind:
    """The simulation kind (its engine and HDF5 writer are imported when a batch needs them)."""
    def write(result, path: Path):
        return _write_simulation(result, path, overwrite=True)

    return Kind(name="simulation", detect=lambda data: data.get("kind") == "simulation",
                validate=lambda text, source, base: simulation_from_text(text, source, base),
                run=_run_simulation, write=write, read=_read_simulation, digest=simulation_digest,
                inputs=simulation_inputs)
