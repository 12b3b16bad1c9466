"""Continuation settings and user events (frozen, validated on construction)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .detectors import BUILTIN_DETECTORS, Detector, Event, EventFunction

__all__ = ["ContinuationSettings", "Event", "EventFunction"]


def _positive(name: str, value: float) -> None:
    if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
        raise ValueError(f"ContinuationSettings.{name} must be a positive finite number, got {value!r}")


@dataclass(frozen=True)
class ContinuationSettings:
    """How to continue a branch. Steps are pseudo-arclength lengths in the raw [u, λ] space.

    - ``initial_step``, ``min_step``, ``max_step``: the step starts at ``initial_step``, grows by
      ``step_growth`` after a corrector that converged in at most ``easy_iterations`` iterations,
      is multiplied by ``step_shrink`` after a failure, and the run stops (``MIN_STEP``) when a
      step of ``min_step`` fails.
    - ``max_points``: regular points including the start (located special points are extra).
    - ``parameter_min``/``parameter_max``: the branch ends exactly on the bound it crosses.
    - ``direction``: sign of dλ at the start (+1 or −1).
    - ``newton_tol``: the corrector stops when its error estimate, in the weighted max-norm
      ``max_j |ΔX_j| / (|X_j| + scale_j)``, is below it; ``newton_max_iter`` bounds its iterations.
    - ``max_turn_angle`` (radians): a step whose tangent turns further is rejected and halved.
    - ``location_tol``: special points are located to ``|Δλ| ≤ location_tol·max(1, |λ|)`` (and the
      same relative precision in arclength); ``location_max_iter`` bounds the secant iterations.
    - ``central_differences``: finite-difference Jacobians by central (default) or forward
      differences, with relative step ``fd_step`` (default ε^(1/3) or ε^(1/2)).
    - ``reuse_jacobian``: corrector iterations reuse the factorised Jacobian of the previous
      point (chord method) and refresh it only when convergence is slow.
    - ``second_order_predictor``: add the curvature term h²/2·κ to the tangent predictor, κ
      from the turn of the last tangents: (t_k − t_{k−1})/h_k, corrected by the change of that
      turn rate over the step before (the cubic term; see
      :func:`.testfunctions.extrapolated_curvature`).
    - ``max_wall_s``: wall-clock budget of one branch in seconds (default: none); a branch that
      uses it up ends at its last accepted point with stop reason ``MAX_WALL``.
    - ``detectors``: the special points detected and located (:mod:`.detectors`; by default the
      engine's folds, branch points and Hopf points), ``events`` the user's :class:`Event`s
      after them (tested together as one :class:`.detectors.EventSet`: those on one unknown,
      ``Event(unknown=i)``, in one array operation); ``compute_lyapunov``: Hopf points record
      their first Lyapunov coefficient.
    - ``block_size``: for batched models, up to this many consecutive points are predicted and
      corrected together (see :mod:`.block`): fewer, larger residual calls, which pays off when
      a model call has a high fixed cost; 1 (the default) turns blocks off.
    """

    initial_step: float = 0.01
    min_step: float = 1e-8
    max_step: float = 0.1
    max_points: int = 500
    parameter_min: float = -math.inf
    parameter_max: float = math.inf
    direction: int = 1
    newton_tol: float = 1e-10
    newton_max_iter: int = 8
    start_max_iter: int = 30
    max_turn_angle: float = 0.5
    step_growth: float = 1.3
    step_shrink: float = 0.5
    easy_iterations: int = 3
    detectors: tuple[Detector, ...] = BUILTIN_DETECTORS
    detect_closed_branch: bool = True
    compute_lyapunov: bool = True
    events: tuple[Event, ...] = ()
    location_tol: float = 1e-10
    location_max_iter: int = 40
    central_differences: bool = True
    fd_step: float | None = None
    reuse_jacobian: bool = True
    second_order_predictor: bool = True
    block_size: int = 1
    max_wall_s: float = math.inf

    def __post_init__(self) -> None:
        for name in ("initial_step", "min_step", "max_step", "newton_tol", "location_tol",
                     "max_turn_angle", "step_growth", "step_shrink"):
            _positive(name, getattr(self, name))
        if not self.min_step <= self.initial_step <= self.max_step:
            raise ValueError("ContinuationSettings needs min_step <= initial_step <= max_step, got "
                             f"{self.min_step} <= {self.initial_step} <= {self.max_step}")
        if self.step_growth < 1.0:
            raise ValueError("ContinuationSettings.step_growth must be >= 1")
        if self.step_shrink >= 1.0:
            raise ValueError("ContinuationSettings.step_shrink must be < 1")
        if self.max_turn_angle >= math.pi:
            raise ValueError("ContinuationSettings.max_turn_angle must be below pi radians")
        for name in ("max_points", "newton_max_iter", "start_max_iter", "location_max_iter",
                     "easy_iterations", "block_size"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ValueError(f"ContinuationSettings.{name} must be a positive integer, got {value!r}")
        lo, hi = self.parameter_min, self.parameter_max
        if not (isinstance(lo, int | float) and isinstance(hi, int | float)) or math.isnan(lo) \
                or math.isnan(hi) or not lo < hi:
            raise ValueError(f"ContinuationSettings needs parameter_min < parameter_max, got {lo!r}, {hi!r}")
        if self.direction not in (1, -1) or isinstance(self.direction, bool):
            raise ValueError(f"ContinuationSettings.direction must be +1 or -1, got {self.direction!r}")
        if not (isinstance(self.max_wall_s, int | float) and self.max_wall_s > 0):   # inf: no budget
            raise ValueError(f"ContinuationSettings.max_wall_s must be a positive number, got {self.max_wall_s!r}")
        if self.fd_step is not None:
            _positive("fd_step", self.fd_step)
        detectors = tuple(self.detectors)
        if not all(isinstance(d, Detector) for d in detectors):
            raise ValueError("ContinuationSettings.detectors must be a sequence of Detector")
        object.__setattr__(self, "detectors", detectors)
        events = tuple(self.events)
        if not all(isinstance(e, Event) for e in events):
            raise ValueError("ContinuationSettings.events must be a sequence of Event")
        names = [e.name for e in events]
        if len(set(names)) != len(names):
            raise ValueError("ContinuationSettings.events must have distinct names")
        object.__setattr__(self, "events", events)
