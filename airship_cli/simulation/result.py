"""Results of `airship simulate` as plain data: the record types live in :mod:`airship_cli.results.records`
(results are the sink of the data flow); these names are re-exported for the simulation and the API."""

from airship_cli.results.records import PhaseRecord, SimulationResult, SimulationRun

__all__ = ["PhaseRecord", "SimulationResult", "SimulationRun"]
