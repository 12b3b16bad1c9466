"""Record types of two-parameter curves (``/curves/<name>``) and of branches of limit cycles
(``/cycles/<name>``), parts of a continuation result file (docs/results.md). The computing code is in
:mod:`airship_cli.maneuver.curves` and :mod:`airship_cli.maneuver.cycles`, which re-export these names."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from airship_cli.results.layout import Attr, Column, Layout, Table

if TYPE_CHECKING:   # the engine's cycles (collocation + scipy.interpolate: ~0.7 s to import) only for the type
    from airship_cli.continuation.periodic import CycleBranch

# -- curves in two parameters ------------------------------------------------------------------


@dataclass(frozen=True)
class CurvePoint:
    """A located point of a curve: CP, BT, ZH, GH, HH, a limit crossing (SAT), a Hopf crossing on
    a SAT curve (H), or a bound (BOUND); ``parameters`` (SI) in the curve's order."""

    kind: str
    name: str
    index: int
    parameters: tuple[float, float]
    converged: bool
    coefficients: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class ManeuverCurve:
    """A curve in two parameters as plain data (SI), what ``/curves/<name>`` stores."""

    name: str
    kind: str                      # LP, H or SAT-<limit event>
    source: str                    # the source point, e.g. "main H 1 (elevator = 0.0623)"
    parameter_names: tuple[str, str]
    parameter_units: tuple[str, str]
    parameters: np.ndarray         # (M, 2) SI
    state_names: tuple[str, ...]
    state_units: tuple[str, ...]
    states: np.ndarray             # (M, n) SI
    control_names: tuple[str, ...]
    control_units: tuple[str, ...]
    controls: np.ndarray           # (M, m) SI
    output_names: tuple[str, ...]
    output_units: tuple[str, ...]
    outputs: np.ndarray            # (M, k) SI
    eigenvalues: np.ndarray        # (M, n) complex
    omega: np.ndarray              # (M,) rad/s on Hopf curves where κ > 0, else NaN
    neutral_saddle: np.ndarray     # (M,) bool
    special_mask: np.ndarray       # (M,) bool
    special_points: tuple[CurvePoint, ...]
    stop_reason: str
    message: str
    start_parameters: tuple[float, float] = (math.nan, math.nan)   # the source point's (SI)

    def __len__(self) -> int:
        return int(self.parameters.shape[0])

    @property
    def stable(self) -> np.ndarray:
        return np.count_nonzero(self.eigenvalues.real > 0.0, axis=1) == 0

    def special(self, kind: str | None = None) -> list[CurvePoint]:
        return [p for p in self.special_points if kind is None or p.kind == kind]


# a curve's group (besides its special points and start): its points, their stability and where it ends
CURVE_LAYOUT = Layout(
    tables=(Table("parameters", "parameter_names", "parameter_units"),
            Table("states", "state_names", "state_units"), Table("controls", "control_names", "control_units"),
            Table("outputs", "output_names", "output_units")),
    columns=(Column("eigenvalues", complex), Column("omega", float, "rad/s"), Column("neutral_saddle", bool),
             Column("special_mask", bool)),
    attrs=(Attr("kind"), Attr("source"), Attr("stop_reason"), Attr("message")))


# -- limit cycles ------------------------------------------------------------------------------


@dataclass(frozen=True)
class OpenLoopEquilibria:
    """The equilibria the cycles surround: the branch of the fixed-controls equations through the
    Hopf point in the same parameter, ordered by parameter arclength (SI; eigenvalues of the 8×8
    Jacobian, descending real part; ``stable`` where none has a positive real part)."""

    parameter: np.ndarray
    states: np.ndarray
    eigenvalues: np.ndarray
    stable: np.ndarray

    def __len__(self) -> int:
        return int(np.asarray(self.parameter).shape[0])


@dataclass(frozen=True)
class ManeuverCycles:
    """A branch of cycles with what a file needs to read it: ``/cycles/<name>`` stores this.

    ``source`` names the Hopf point (``"main:H1"``: the first Hopf point of branch main);
    ``branch`` is the engine's :class:`CycleBranch` (SI, radians; profiles at normalised times);
    ``controls`` (N, m) the fixed controls each cycle is flown at (the Hopf trim's, the swept one
    at the cycle's parameter; none for a generic model): with a profile row, a flight's start."""

    name: str
    source: str
    parameter_unit: str
    state_units: tuple[str, ...]
    output_units: tuple[str, ...]
    branch: CycleBranch
    control_names: tuple[str, ...] = ()
    control_units: tuple[str, ...] = ()
    controls: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    equilibria: OpenLoopEquilibria | None = None

    def __len__(self) -> int:
        return len(self.branch)
