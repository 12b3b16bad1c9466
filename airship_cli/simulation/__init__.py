"""Open-loop simulation of designed maneuvers (the 12-state model), the paper's §5 and Fig. 12.

A simulation scenario (``kind: simulation``) names an initial trim and a sequence of phases (hold,
switch to another trim, follow a control schedule) with end conditions; :func:`run_simulation` flies
them with one solver run per phase and returns a :class:`SimulationResult`.
"""

from airship_cli.lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    "airship_cli.simulation.loader": ("is_simulation_document", "is_simulation_file", "load_simulation",
                                      "simulation_from_text"),
    "airship_cli.simulation.result": ("PhaseRecord", "SimulationResult", "SimulationRun"),
    "airship_cli.simulation.run": ("run_simulation",),
})
