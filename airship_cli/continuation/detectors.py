"""Detectors: one protocol for every kind of special point the engine finds on a branch.

A detector has a kind label (a row of :mod:`.kinds`) and a name, and says

- its test function at an analysed point (:meth:`Detector.evaluate`, from what the engine already
  has there: X = [u, λ], the tangent, the Jacobian and its factors, the eigenvalues) and at a
  trial point of the location (:meth:`Detector.test`, from X, J and the tangent t);
- whether it changed between two points (:meth:`Detector.changed`; a sign change by default),
  giving the brackets to locate (:meth:`Detector.candidates`; the Hopf detector gives one per
  crossing pair);
- an optional refinement of the located point (:meth:`Detector.refine`; the branch point's
  tangent), what the located point records (:meth:`Detector.record`; ω, T and l1 of a Hopf
  point, or None when it is not one after all), whether it repeats one found in the same step
  (:meth:`Detector.repeats`) and whether the branch ends there (``stop``).

The engine's folds (LP), branch points (BP) and Hopf points (H) and the user's :class:`Event`
(e.g. the saturations SAT) are all detectors; ``ContinuationSettings.detectors`` and
``.events`` say which run. Each location is the same (:meth:`.locate.Locator.locate`).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import testfunctions as tf
from .kinds import kind as kind_row
from .normal_form import first_lyapunov

EventFunction = Callable[[np.ndarray, float], float]
TrialTest = Callable[[np.ndarray, np.ndarray, np.ndarray], float]


@dataclass
class Candidate:
    """A bracket to locate: the detector, the point's name, the test function at trial points
    ``test(X, J, t)`` and its values at the two ends (``state``: the detector's own)."""

    detector: Detector
    name: str
    test: TrialTest
    tau_a: float
    tau_b: float
    state: dict | None = None

    @property
    def kind(self) -> str:
        return self.detector.kind


class Detector:
    """Base of the detectors (see the module's text). Subclasses set ``kind`` and ``name`` and
    implement :meth:`test` (or :meth:`evaluate` and :meth:`candidates`)."""

    kind: str     # the label of its row in the table of kinds
    name: str     # the name of its points (an event's name; else the kind)
    stop: bool = False

    def test(self, X: np.ndarray, J: np.ndarray, t: np.ndarray) -> float:
        """The test function at a point X = [u, λ] with Jacobian J and unit tangent t."""
        raise NotImplementedError(f"{type(self).__name__} defines no test function")

    def evaluate(self, rec, loc) -> Any:
        """The test function at an analysed point record (:class:`.locate.PointRecord`)."""
        return self.test(rec.X, rec.J, rec.t)

    def changed(self, va, vb) -> bool:
        """Whether the test function changed between two points: a sign change (zero counts as
        positive, so a point where it vanishes exactly is reported once)."""
        return (va < 0.0) != (vb < 0.0)

    def candidates(self, a, b, va, vb, loc) -> list[Candidate]:
        """The brackets between the records ``a`` and ``b`` (test values ``va``, ``vb``)."""
        if self.changed(va, vb):
            return [Candidate(self, self.name, self.test, va, vb)]
        return []

    def refine(self, located, a, b):
        """The located point as reported (the default: as located)."""
        return located

    def record(self, located, cand: Candidate, loc) -> dict[str, float] | None:
        """The fields of its own the located point records (``kinds.Kind.records``), or None when
        the located point is not of the kind after all."""
        return {}

    def repeats(self, sp, others: Iterable, tol: float) -> bool:
        """True when the special point ``sp`` repeats one of ``others``, found in the same step."""
        return False


@dataclass(frozen=True, eq=False)
class Event(Detector):
    """A user event: ``function(u, lam) - value`` changes sign between two points.

    It is located like the bifurcations and recorded as a special point of kind ``kind`` (for
    example ``"SAT"`` for a control saturation) and name ``name``. With ``stop=True`` the branch
    ends at the located event (stop reason ``EVENT``). A kind of its own can be given a row in the
    table of kinds (:func:`.kinds.register_kind`: its display name, marker, counts).

    An event on one unknown, ``u[unknown] - value`` (a bound on a state or a freed control), gives
    ``unknown`` instead of a function (``function`` is then ``u[unknown]``): the engine tests all
    such events of a run in one array operation (:class:`EventSet`).
    """

    name: str
    function: EventFunction | None = None
    kind: str = "USER"
    value: float = 0.0
    stop: bool = False
    unknown: int | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise ValueError("Event.name must be a non-empty string")
        if self.unknown is not None:
            if isinstance(self.unknown, bool) or not isinstance(self.unknown, int | np.integer) or self.unknown < 0:
                raise ValueError(f"Event {self.name!r}: unknown must be a non-negative integer index, "
                                 f"got {self.unknown!r}")
            object.__setattr__(self, "unknown", int(self.unknown))
            if self.function is None:
                object.__setattr__(self, "function", _component(self.unknown))
        if not callable(self.function):
            raise ValueError(f"Event {self.name!r}: function must be callable as function(u, lam)")
        if not isinstance(self.kind, str) or not self.kind:
            raise ValueError(f"Event {self.name!r}: kind must be a non-empty string")
        if self.kind in ENGINE_KINDS:
            raise ValueError(f"Event {self.name!r}: kind {self.kind!r} is reserved for the engine")
        if not math.isfinite(self.value):
            raise ValueError(f"Event {self.name!r}: value must be finite")

    def test(self, X, J, t) -> float:
        if self.unknown is not None:
            return float(X[self.unknown]) - self.value
        return float(self.function(X[:-1], X[-1])) - self.value

    def evaluate(self, rec, loc) -> float:   # test(rec.X, rec.J, rec.t) without the extra call
        X = rec.X
        if self.unknown is not None:
            return float(X[self.unknown]) - self.value
        return float(self.function(X[:-1], X[-1])) - self.value


def _component(index: int) -> EventFunction:
    """The function (u, lam) -> u[index] of an event on one unknown."""

    def component(u, lam):
        return u[index]

    return component


class EventSet(Detector):
    """The run's plain :class:`Event` s as one detector: the events on one unknown are evaluated in
    one array operation (``X[unknowns] - values``), the others by their functions, and the sign
    changes of all of them are found in one comparison. Its candidates are those of the events
    themselves, in their order, with the same test values, so the branch is the one the events
    give one by one; only the Python calls per event and point are saved (issue 14)."""

    kind = "EVENTS"
    name = "events"

    def __init__(self, events: tuple[Event, ...]) -> None:
        self.events = tuple(events)
        indexed = [k for k, e in enumerate(self.events) if e.unknown is not None]
        self._positions = np.array(indexed, dtype=np.intp)
        self._unknowns = np.array([self.events[k].unknown for k in indexed], dtype=np.intp)
        self._values = np.array([self.events[k].value for k in indexed], dtype=float)
        self._called = tuple((k, e.function, e.value) for k, e in enumerate(self.events) if e.unknown is None)
        self._all_indexed = not self._called

    def evaluate(self, rec, loc) -> tuple[np.ndarray, bytes]:
        """The test values of all the events at ``rec`` and their signs as bytes (compared at once)."""
        X = rec.X
        if self._all_indexed:
            out = X[self._unknowns] - self._values
        else:
            out = np.empty(len(self.events))
            out[self._positions] = X[self._unknowns] - self._values
            u, lam = X[:-1], X[-1]
            for k, function, value in self._called:
                out[k] = float(function(u, lam)) - value
        return out, (out < 0.0).tobytes()

    def candidates(self, a, b, va, vb, loc) -> list[Candidate]:
        if va[1] == vb[1]:   # no sign changed (zero counts as positive, as in Detector.changed)
            return []
        (values_a, signs_a), (values_b, signs_b) = va, vb
        events = self.events
        return [Candidate(events[k], events[k].name, events[k].test, float(values_a[k]), float(values_b[k]))
                for k, (x, y) in enumerate(zip(signs_a, signs_b, strict=True)) if x != y]


def event_detectors(events: tuple[Event, ...], n_unknowns: int) -> tuple[Detector, ...]:
    """The detectors of a run's ``events``: one :class:`EventSet` when they are all plain
    :class:`Event` s (a subclass may define its own test, change or candidates: then each is its own
    detector, as given). An event on an unknown the problem does not have is a ValueError."""
    for e in events:
        if e.unknown is not None and e.unknown >= n_unknowns:
            raise ValueError(f"Event {e.name!r}: unknown {e.unknown} is not an index of the problem's "
                             f"{n_unknowns} unknowns")
    if len(events) > 1 and all(type(e) is Event for e in events):
        return (EventSet(events),)
    return tuple(events)


@dataclass(frozen=True, eq=False)
class Fold(Detector):
    """Folds (LP): the λ component of the oriented unit tangent changes sign."""

    kind: str = "LP"
    name: str = "LP"

    def test(self, X, J, t) -> float:
        return float(t[-1])

    def evaluate(self, rec, loc) -> float:   # (at every point: no extra call)
        return float(rec.t[-1])

    def candidates(self, a, b, va, vb, loc) -> list[Candidate]:
        if (va < 0.0) != (vb < 0.0):
            return [Candidate(self, self.name, self.test, va, vb)]
        return []


@dataclass(frozen=True, eq=False)
class BranchPoint(Detector):
    """Branch points (BP): the sign of det [F_u F_λ; tᵀ] changes; located on the determinant
    scaled by its value at the first point (bordered by that point's tangent)."""

    kind: str = "BP"
    name: str = "BP"

    def evaluate(self, rec, loc) -> int:
        if rec.det_sign is None:   # as loc.det_sign(rec), inline: it runs at every point
            f = rec.factors
            rec.det_sign = 0 if f is None else tf.lu_det_sign(f[0], f[1], loc.arange)
        return rec.det_sign

    def changed(self, va, vb) -> bool:
        return va != vb

    def candidates(self, a, b, va, vb, loc) -> list[Candidate]:
        if va == vb:
            return []
        c = a.t
        fa, fb = loc.factor(a.J, c), loc.factor(b.J, c)
        ref = tf.lu_log_abs_det(fa[0]) if fa is not None else 0.0

        def det_value(factors) -> float:
            if factors is None:
                return 0.0
            sign = tf.lu_det_sign(factors[0], factors[1], loc.arange)
            return sign * math.exp(min(tf.lu_log_abs_det(factors[0]) - ref, 700.0))

        def test(X, J, t):
            return det_value(loc.factor(J, c))

        return [Candidate(self, self.name, test, det_value(fa), det_value(fb))]

    def refine(self, located, a, b):
        """The tangent from the bracket: at the BP [J; cᵀ] is singular for every c, so a tangent
        solved from it is arbitrary in the null space of J (:func:`bracket_tangent`)."""
        return dataclasses.replace(located, t=bracket_tangent(a, b, located.s))


def bracket_tangent(prev, cur, s: float) -> np.ndarray:
    """The branch direction at a branch point located at arclength ``s`` (along prev.t) between
    ``prev`` and ``cur``: their tangents interpolated there (the normalised sum when ``s`` is
    unknown), oriented like both, as they turn by less than max_turn_angle.

    At the BP itself [J; cᵀ] is singular for every c, so a tangent solved from it is arbitrary
    in the two-dimensional null space of J; :func:`.engine.switch_branch` needs the current
    branch's."""
    theta = s / float(prev.t @ (cur.X - prev.X))
    theta = min(max(theta, 0.0), 1.0) if math.isfinite(theta) else 0.5
    t = (1.0 - theta) * prev.t + theta * cur.t
    return t / math.sqrt(float(t @ t))


def unstable(rec) -> tf.UnstableSpectrum:
    """:func:`.testfunctions.unstable_spectrum` of the record, kept in ``rec.spectrum`` (it ends
    two steps)."""
    rec.spectrum = tf.unstable_spectrum(rec.eigenvalues, rec.nu)
    return rec.spectrum


@dataclass(frozen=True, eq=False)
class Hopf(Detector):
    """Hopf points (H): a complex pair crosses the imaginary axis (the pairs of the two points
    matched one to one, :func:`.testfunctions.pair_crossings`); each crossing is located on the
    real part of the pair tracked from the second point. Records ω, T = 2π/ω and the first
    Lyapunov coefficient (``ContinuationSettings.compute_lyapunov``)."""

    kind: str = "H"
    name: str = "H"

    def evaluate(self, rec, loc) -> None:
        return None  # the test is on the spectra of the two points (candidates)

    def candidates(self, a, b, va, vb, loc) -> list[Candidate]:
        if not (a.nu > 1 or b.nu > 1):  # a crossing has an unstable pair at an end
            return []
        if tf.unstable_pairs_kept(a.spectrum or unstable(a), b.spectrum or unstable(b)):
            return []
        up_a, up_b = tf.upper_eigenvalues(a.eigenvalues), tf.upper_eigenvalues(b.eigenvalues)
        return [self._candidate(mu_a, mu_b, loc.n) for mu_a, mu_b in tf.pair_crossings(up_a, up_b)]

    def _candidate(self, mu_a: complex, mu_b: complex, n: int) -> Candidate:
        state = {"ref": mu_b}

        def test(X, J, t):
            wr, wi = tf.eigen_sorted(J[:n, :n])
            value, mu = tf.tracked_real_part(wr, wi, state["ref"])
            state["ref"] = mu
            return value

        return Candidate(self, self.name, test, mu_a.real, mu_b.real, state=state)

    def record(self, located, cand: Candidate, loc) -> dict[str, float] | None:
        """ω, T and l1 at a located Hopf candidate, or None when it is not a Hopf point."""
        n = loc.n
        wr, wi = tf.eigen_sorted(located.J[:n, :n])
        _, mu = tf.tracked_real_part(wr, wi, cand.state["ref"])
        omega = abs(mu.imag)
        size = max(1.0, float(np.max(np.abs(wr + 1j * wi))))
        if omega <= 1e-8 * size:
            return None  # the pair is real there: a neutral saddle, not a Hopf point
        out = {"frequency": omega, "period": 2.0 * math.pi / omega}
        if loc.st.compute_lyapunov:
            try:
                out["lyapunov"] = first_lyapunov(loc.ev, located.X, located.J[:n, :n], omega)
            except (np.linalg.LinAlgError, ValueError, FloatingPointError):
                out["lyapunov"] = math.nan
        return out

    def repeats(self, sp, others: Iterable, tol: float) -> bool:
        """The same λ and ω to within the location tolerance as another Hopf point (two candidates
        that converged to one crossing)."""
        if sp.frequency is None:
            return False
        lam, omega = sp.parameter, sp.frequency
        tol_lam, tol_omega = 2.0 * tol * max(1.0, abs(lam)), 2.0 * tol * max(1.0, omega)
        return any(other.kind == self.kind and other.frequency is not None
                   and abs(other.parameter - lam) <= tol_lam and abs(other.frequency - omega) <= tol_omega
                   for other in others)


FOLD = Fold()
BRANCH_POINT = BranchPoint()
HOPF = Hopf()
BUILTIN_DETECTORS = (FOLD, BRANCH_POINT, HOPF)   # the engine's order of detection
ENGINE_KINDS = frozenset(d.kind for d in BUILTIN_DETECTORS)


def detectors_for(labels: Iterable[str], problem) -> tuple[Detector, ...]:
    """The detectors of the kinds ``labels`` (a scenario's ``detect:``): the engine's own in their
    order, then those of registered kinds (``Kind.detector(problem)``) in the order given."""
    labels = tuple(dict.fromkeys(labels))
    out: list[Detector] = [d for d in BUILTIN_DETECTORS if d.kind in labels]
    for label in labels:
        if label in ENGINE_KINDS:
            continue
        row = kind_row(label)
        if not row.selectable or row.detector is None:
            raise ValueError(f"kind {label!r} has no detector to select (registered kinds with one: "
                             f"{', '.join(sorted(ENGINE_KINDS))} and those given detector=)")
        detector = row.detector(problem)
        if not isinstance(detector, Detector):
            raise ValueError(f"the detector of kind {label!r} returned {type(detector).__name__}, "
                             "expected a Detector (e.g. an Event)")
        out.append(detector)
    return tuple(out)
