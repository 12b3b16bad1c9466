"""What a two-parameter continuation returns: the curve and its codimension-2 points."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..result import StopReason

CODIM2_KINDS = frozenset({"CP", "BT", "ZH", "GH", "HH"})


@dataclass(frozen=True, eq=False)
class Codim2Point:
    """A located point on a curve.

    ``kind`` is CP (cusp), BT (Bogdanov–Takens), ZH (zero-Hopf; on a fold curve of a constrained
    problem: where a Hopf pair of the state block crosses on the fold curve), GH (generalized Hopf),
    HH (double Hopf), or an event's kind (``BOUND`` for a p1 bound, a user event's kind).
    ``index`` is its row in the curve arrays. ``coefficients`` holds its defining quantities:
    CP ``c`` (cusp normal-form coefficient), BT ``a``, ``b``, GH ``l2`` and ``omega``, ZH
    ``omega``, HH ``omega1``, ``omega2``; with ``c_error``, ``a_error``, ``b_error`` and
    ``l2_error`` their estimated absolute errors (:func:`.curve.with_error`; 0 when exact).
    """

    kind: str
    name: str
    index: int
    parameters: tuple[float, float]
    unknowns: np.ndarray
    eigenvalues: np.ndarray
    converged: bool
    precision: float
    coefficients: dict[str, float] = field(default_factory=dict)


@dataclass(eq=False)
class Curve:
    """A curve of fold (``kind`` "LP") or Hopf ("H") points in two parameters.

    ``parameters`` is (M, 2) in the order of ``parameter_names``; ``unknowns`` (M, N) the u of
    each point; ``kappa`` = ω² on Hopf curves (NaN on fold curves) and ``omega`` = √κ where κ > 0;
    ``neutral_saddle`` marks the points of a "Hopf" curve where κ < 0 (a real pair ±√−κ: not Hopf
    points). ``eigenvalues`` are those of the state block. ``special_mask`` marks the inserted
    located points, listed in ``points``.
    """

    kind: str
    parameter_names: tuple[str, str]
    unknown_names: tuple[str, ...]
    n_states: int
    parameters: np.ndarray
    unknowns: np.ndarray
    kappa: np.ndarray
    eigenvalues: np.ndarray
    special_mask: np.ndarray
    points: list[Codim2Point]
    stop_reason: StopReason
    message: str
    n_function_evals: int
    n_segments: int = 1

    def __len__(self) -> int:
        return int(self.parameters.shape[0])

    @property
    def omega(self) -> np.ndarray:
        with np.errstate(invalid="ignore"):
            return np.where(self.kappa > 0.0, np.sqrt(np.abs(self.kappa)), np.nan)

    @property
    def neutral_saddle(self) -> np.ndarray:
        return self.kappa < 0.0

    @property
    def n_unstable(self) -> np.ndarray:
        return np.count_nonzero(self.eigenvalues.real > 0.0, axis=1)

    @property
    def n_points(self) -> int:
        return int(np.count_nonzero(~self.special_mask))

    def special(self, kind: str | None = None) -> list[Codim2Point]:
        return [p for p in self.points if kind is None or p.kind == kind]

    def column(self, name: str) -> np.ndarray:
        """Values of a parameter or an unknown along the curve."""
        if name in self.parameter_names:
            return self.parameters[:, self.parameter_names.index(name)]
        try:
            return self.unknowns[:, self.unknown_names.index(name)]
        except ValueError:
            raise KeyError(f"no parameter or unknown named {name!r}") from None
