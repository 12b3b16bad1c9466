"""Continuation of periodic orbits x' = f(x, λ) (knows nothing about airships).

Orthogonal collocation as in AUTO-07p (:mod:`.mesh`, :mod:`.collocation`): NTST intervals × NCOL
Gauss points, the period as an unknown, the integral phase condition, pseudo-arclength in λ with
sparse LU (:mod:`.solver`), adaptive mesh redistribution, Floquet multipliers from the condensed
collocation blocks (:mod:`.floquet`), LPC / PD / NS detection and a stop when the period blows
up (:mod:`.engine`). Starts: a Hopf point or a settled trajectory (:mod:`.start`).
"""

from airship_cli.lazy import lazy_exports

# loaded on first use: a result file's cycle records (periodic.result) or a flight started on a stored
# cycle (periodic.mesh) load no collocation engine, sparse LU or scipy.interpolate (~0.7 s)
__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    "airship_cli.continuation.periodic.branches": ("continue_cycles", "continue_from_hopf",
                                                   "continue_from_special_point", "continue_from_trajectory",
                                                   "default_offset"),
    "airship_cli.continuation.periodic.problem": ("CycleProblem",),
    "airship_cli.continuation.periodic.result": ("CycleBranch", "CycleSpecialPoint", "CycleStopReason",
                                                 "HopfNormalForm"),
    "airship_cli.continuation.periodic.settings": ("CycleSettings",),
    "airship_cli.continuation.periodic.solver": ("CyclePoint",),
    "airship_cli.continuation.periodic.start": ("start_at_hopf", "start_from_trajectory"),
})
