"""What a periodic-orbit continuation returns: the cycles, their special points and why it ended."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np


class CycleStopReason(enum.Enum):
    """Why a branch of cycles ended."""

    MAX_POINTS = "max_points"
    PARAMETER_MIN = "parameter_min"
    PARAMETER_MAX = "parameter_max"
    MIN_STEP = "min_step"
    PERIOD = "period"  # the period blew up: a homoclinic (or heteroclinic) approach
    HOPF = "hopf"  # the cycles shrank onto an equilibrium: another Hopf point ends the branch
    INTERRUPTED = "interrupted"


@dataclass(frozen=True, eq=False)
class CycleSpecialPoint:
    """A located special point of a branch of cycles: ``kind`` "LPC" (fold of cycles), "PD" (period
    doubling) or "NS" (Neimark–Sacker, torus). ``index`` is its index in the branch arrays (it is
    inserted there); ``converged`` whether the location met ``location_tol``."""

    kind: str
    index: int
    parameter: float
    period: float
    multipliers: np.ndarray
    converged: bool


@dataclass(frozen=True, eq=False)
class HopfNormalForm:
    """The normal form at the Hopf point a branch of cycles starts from, as :mod:`.start` uses it to predict
    the first cycle: ż = (μ(λ) + iω) z + ω l₁ z|z|², x(t) ≈ x₀ + 2|z| Re(q e^{iωt}) with A q = iωq,
    ⟨q, q⟩ = 1. ``parameter`` λ₀, ``frequency`` ω (rad/s), ``lyapunov`` l₁, ``crossing_speed`` μ'(λ₀)
    (1/s per unit of λ), ``eigenvector_modulus`` |q| per state."""

    parameter: float
    frequency: float
    lyapunov: float
    crossing_speed: float
    eigenvector_modulus: np.ndarray

    def amplitude(self, parameter) -> np.ndarray:
        """The predicted half peak-to-peak amplitude of every state at ``parameter`` (N,) → (N, n):
        2|z| |q| with |z|² = −μ'(λ − λ₀)/(ω l₁); NaN on the side of λ₀ where no cycle exists."""
        lam = np.asarray(parameter, dtype=float).reshape(-1)
        radius2 = -self.crossing_speed * (lam - self.parameter) / (self.frequency * self.lyapunov)
        with np.errstate(invalid="ignore"):
            z = np.where(radius2 >= 0.0, np.sqrt(np.abs(radius2)), np.nan)
        return 2.0 * z[:, None] * np.asarray(self.eigenvector_modulus, dtype=float)[None, :]


@dataclass(eq=False)
class CycleBranch:
    """A computed branch of cycles, one row per cycle (regular and inserted special points).

    ``profiles[i]`` holds the states at the nodes of ``meshes[i]`` (normalised times
    ``node_times[i]`` in [0, 1]; multiply by ``period[i]`` for time). ``multipliers`` are sorted
    by descending modulus; ``trivial_error`` = |μ_trivial − 1|. ``state_max``/``state_min``
    are the extremes of the interpolated profile; ``output_max``/``output_min`` those of the
    problem's outputs (``output_names``), and ``feasible`` whether all of them stay in the
    given limits.
    """

    parameter: np.ndarray
    period: np.ndarray
    profiles: np.ndarray
    meshes: np.ndarray
    node_times: np.ndarray
    multipliers: np.ndarray
    trivial_error: np.ndarray
    n_unstable: np.ndarray
    stable: np.ndarray
    state_max: np.ndarray
    state_min: np.ndarray
    output_max: np.ndarray
    output_min: np.ndarray
    feasible: np.ndarray
    special_mask: np.ndarray
    special_points: list[CycleSpecialPoint]
    stop_reason: CycleStopReason
    message: str
    state_names: tuple[str, ...]
    output_names: tuple[str, ...]
    parameter_name: str
    ntst: int
    ncol: int
    n_newton_iterations: int = 0
    steps: np.ndarray = field(default_factory=lambda: np.zeros(0))
    trivial_tol: float = 1e-8
    normal_form: HopfNormalForm | None = None   # from a Hopf point: its amplitude prediction (else None)

    @property
    def predicted_amplitude(self) -> np.ndarray | None:
        """The normal form's amplitude of every state at each cycle's parameter, ``(N, n)`` (None: a branch
        not started at a Hopf point); valid near the Hopf point (the error grows like |λ − λ₀|)."""
        return None if self.normal_form is None else self.normal_form.amplitude(self.parameter)

    @property
    def multipliers_accurate(self) -> np.ndarray:
        """(N,) True where the trivial multiplier is within ``trivial_tol`` of 1 (the check of the
        monodromy's accuracy; near a homoclinic orbit or for a coarse mesh it fails)."""
        return np.asarray(self.trivial_error) <= self.trivial_tol

    def __len__(self) -> int:
        return int(self.parameter.shape[0])

    @property
    def amplitude(self) -> np.ndarray:
        """Half the peak-to-peak excursion of every state, ``(N, n)``."""
        return 0.5 * (self.state_max - self.state_min)

    def special(self, kind: str | None = None) -> list[CycleSpecialPoint]:
        return [s for s in self.special_points if kind is None or s.kind == kind]
