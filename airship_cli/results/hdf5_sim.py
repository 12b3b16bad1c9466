"""The names of simulation files under their older home: the writer and reader are in
:mod:`airship_cli.results.simulation_file`, the reader of any result file in :mod:`airship_cli.results.registry`."""

from airship_cli.results.registry import read_any
from airship_cli.results.simulation_file import KIND_SIMULATION, read_simulation, write_simulation

__all__ = ["KIND_SIMULATION", "read_any", "read_simulation", "write_simulation"]
