"""Point analysis, detection of special points between two points, and their location.

Every kind is located the same way: the branch between points a and b is parametrised by the
arclength-like level s = t_aᵀ(X − X_a), each trial point is Newton-corrected on that hyperplane,
and the Illinois (modified regula falsi) method drives the kind's test function to zero until
successive iterates, or the ends of the bracket, agree to ``location_tol`` in λ (relative to
max(1, |λ|)) and in s. A trial the corrector cannot solve is retried nearer to solved points.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..kernels.lapack import lapack  # scipy.linalg.lapack's routines, without importing scipy.linalg
from . import testfunctions as tf
from .detectors import Candidate, event_detectors
from .newton import factor_bordered, residual_ratio, tangent_from_factors
from .problem import Evaluator
from .settings import ContinuationSettings

_dgetrs = lapack.dgetrs
_count_nonzero = np.count_nonzero


class PointRecord:
    """A corrected point with what detection needs (engine-internal).

    ``eig`` holds the eigenvalues as one complex array (``wr + i·wi``), built once; ``values`` the
    test functions of the run's detectors there (:meth:`Locator.evaluate`), in their order;
    ``det_sign`` the sign of the determinant of the bordered Jacobian the point was corrected
    with (from ``factors``, on first use); ``spectrum`` the unstable complex eigenvalues
    (:data:`.testfunctions.UnstableSpectrum`, for the Hopf check), built when first needed.
    """

    __slots__ = ("X", "t", "J", "factors", "wr", "wi", "eig", "nu", "det_sign", "values", "spectrum",
                 "step", "iterations", "curvature", "turn_rate")

    def __init__(self, X, t, J, factors, wr, wi, nu, step, iterations, eig=None, det_sign=None):
        self.X, self.t, self.J, self.factors = X, t, J, factors
        self.wr, self.wi, self.nu = wr, wi, nu
        self.eig = eig
        self.det_sign = det_sign
        self.values = ()
        self.spectrum = None
        self.step, self.iterations = step, iterations
        self.curvature = None  # d²X/ds² at the point (+ the cubic term), for the predictor
        self.turn_rate = None  # change of the unit tangent per unit step over the last step

    @property
    def eigenvalues(self) -> np.ndarray:
        if self.eig is None:
            self.eig = _complex(self.wr, self.wi)
        return self.eig


def _complex(wr: np.ndarray, wi: np.ndarray) -> np.ndarray:
    out = np.empty(wr.shape, dtype=complex)
    out.real = wr
    out.imag = wi
    return out


def _trial(s0: float, f0: float, s1: float, f1: float, failed: float, n_failed: int) -> float:
    """Next arclength of the location: the Illinois (regula falsi) point of the bracket; after
    the solve failed at ``failed`` (``n_failed`` times in a row), the bracket's middle, then
    halfway from the failed trial to the bracket end nearest to it."""
    if n_failed == 0:
        s = s1 - f1 * (s1 - s0) / (f1 - f0) if f1 != f0 else 0.5 * (s0 + s1)
        return s if min(s0, s1) <= s <= max(s0, s1) and math.isfinite(s) else 0.5 * (s0 + s1)
    if n_failed == 1:
        return 0.5 * (s0 + s1)
    return 0.5 * (failed + (s0 if abs(failed - s0) <= abs(failed - s1) else s1))


@dataclass
class Located:
    """A located point: X, its Jacobian and tangent, and how the location went."""

    X: np.ndarray
    J: np.ndarray
    t: np.ndarray
    s: float
    converged: bool
    precision: float
    iterations: int


class Locator:
    """Analysis, detection and location for one run."""

    def __init__(self, ev: Evaluator, settings: ContinuationSettings) -> None:
        self.ev, self.st = ev, settings
        self.N, self.n = ev.N, ev.n
        self.e_last = np.zeros(self.N + 1)
        self.e_last[-1] = 1.0
        self.arange = np.arange(self.N + 1, dtype=np.int32)  # dgetrf pivots are int32
        self.detectors = (*settings.detectors, *event_detectors(settings.events, ev.N))

    # -- analysis ------------------------------------------------------------------------
    def analyze(self, X, t, J, factors, step=0.0, iterations=0, finite=False) -> PointRecord:
        """The record of a corrected point (``finite``: J is known to be finite)."""
        n = self.n
        wr, wi = tf.eigen_sorted(J[:n, :n], finite)
        nu = int(_count_nonzero(wr > 0.0))
        rec = PointRecord(X, t, J, factors, wr, wi, nu, step, iterations, _complex(wr, wi))
        return self.evaluate(rec)

    def evaluate(self, rec: PointRecord) -> PointRecord:
        """``rec`` with the test functions of the run's detectors set (``rec.values``)."""
        rec.values = [d.evaluate(rec, self) for d in self.detectors]
        return rec

    def det_sign(self, rec: PointRecord) -> int:
        """Sign of the determinant of the bordered Jacobian ``rec`` was corrected with (0 when it
        has no factors: singular)."""
        if rec.det_sign is None:
            f = rec.factors
            rec.det_sign = 0 if f is None else tf.lu_det_sign(f[0], f[1], self.arange)
        return rec.det_sign

    factor = staticmethod(factor_bordered)   # LU factors of [J; cᵀ] (None: singular), for detectors

    # -- detection -----------------------------------------------------------------------
    def detect(self, a: PointRecord, b: PointRecord) -> list[Candidate]:
        """The brackets between two analysed points, detector by detector."""
        out: list[Candidate] = []
        va, vb = a.values, b.values
        for k, d in enumerate(self.detectors):
            found = d.candidates(a, b, va[k], vb[k], self)
            if found:
                out += found
        return out

    # -- location ------------------------------------------------------------------------
    def solve_on_plane(self, c: np.ndarray, level: float, guess: np.ndarray):
        """Newton for F(X) = 0, cᵀX = level; returns (X, J, t) at the solution or None.

        Near a branch point the plane cuts both branches at about the same point: there Newton
        converges only linearly, or its step blows up on the nearly singular matrix. When it
        fails, the iterate with the smallest residual is accepted if that residual is within
        the tolerance (:meth:`_best_on_plane`).
        """
        ev, st, N = self.ev, self.st, self.N
        X = guess
        g = np.empty(N + 1)
        w = ev.weights(X)
        iterates = []
        for _ in range(st.newton_max_iter + 4):
            f = ev.f(X)
            if not np.isfinite(f).all():   # the iterate left the model's domain: this trial failed
                break
            g[:N] = f
            g[N] = float(c @ X) - level
            J = ev.jacobian(X, f)
            iterates.append((X, f, J))
            factors = factor_bordered(J, c)
            ev.n_newton_iterations += 1
            if factors is None:  # exactly singular (e.g. on a branch point)
                break
            dx, _ = _dgetrs(factors[0], factors[1], g)
            X = X - dx
            nrm = float((np.abs(dx) * w).max())
            if not math.isfinite(nrm):
                break
            if nrm <= 0.1 * st.newton_tol:
                J = ev.jacobian(X)
                return X, J, self._plane_tangent(J, c)
        return self._best_on_plane(iterates, c, level)

    def _best_on_plane(self, iterates: list, c: np.ndarray, level: float):
        """(X, J, t) of the iterate (X, F(X), J) with the smallest :func:`.newton.residual_ratio`
        of [F; cᵀX − level] and [J; cᵀ], or None when even that is above the tolerance."""
        ratios = [residual_ratio(np.append(f, float(c @ X) - level), np.vstack([J, c]), X, self.ev.scale)
                  for X, f, J in iterates]
        finite = [r if math.isfinite(r) else math.inf for r in ratios]   # NaN (a non-finite J) never wins
        k = int(np.argmin(finite)) if finite else 0
        if not finite or not finite[k] <= self.st.newton_tol:
            return None
        X, _, J = iterates[k]
        return X, J, self._plane_tangent(J, c)

    def _plane_tangent(self, J: np.ndarray, c: np.ndarray) -> np.ndarray:
        """Unit null vector of J with cᵀt > 0 (c itself where [J; cᵀ] is singular)."""
        factors = factor_bordered(J, c)
        return c.copy() if factors is None else tangent_from_factors(factors, self.e_last)[0]

    def locate(self, a: PointRecord, b: PointRecord, test, tau_a: float, tau_b: float) -> Located | None:
        """Illinois iteration for test(X(s)) = 0 between a (s = 0) and b.

        A trial whose plane solve fails is retried at the middle of the bracket, and after more
        failures ever closer to the bracket end nearest to it (a solved point), so the iteration
        goes on from solved points. The precision is the smaller of the last change in λ and the
        λ width of the bracket (0 where the test function vanishes exactly); None when no trial
        was solved.
        """
        st = self.st
        c = a.t
        base = float(c @ a.X)
        lo = [0.0, tau_a, a.X]
        hi = [float(c @ b.X) - base, tau_b, b.X]
        s_scale = max(1.0, float(np.max(np.abs(b.X))))
        tol_s = st.location_tol * s_scale
        last_s, last_lam = None, None
        side, result, failed, n_failed = 0, None, 0.0, 0
        for it in range(1, st.location_max_iter + 1):
            (s0, f0, X0), (s1, f1, X1) = lo, hi
            s = _trial(s0, f0, s1, f1, failed, n_failed)
            if n_failed and min(abs(s - s0), abs(s - s1)) <= tol_s:
                break  # retried up to a bracket end
            frac = (s - s0) / (s1 - s0) if s1 != s0 else 0.0
            sol = self.solve_on_plane(c, base + s, X0 + frac * (X1 - X0))
            if sol is None:
                failed, n_failed = s, n_failed + 1
                continue
            n_failed = 0
            X, J, t = sol
            f = float(test(X, J, t))
            if (f < 0.0) == (f1 < 0.0):
                hi = [s, f, X]
                if side == 1:
                    lo[1] *= 0.5
                side = 1
            else:
                lo = [s, f, X]
                if side == -1:
                    hi[1] *= 0.5
                side = -1
            lam = float(X[-1])
            precision = abs(float(hi[2][-1] - lo[2][-1]))
            ds = abs(hi[0] - lo[0])
            if last_lam is not None:
                precision, ds = min(precision, abs(lam - last_lam)), min(ds, abs(s - last_s))
            if f == 0.0:
                precision = ds = 0.0
            done = precision <= st.location_tol * max(1.0, abs(lam)) and ds <= tol_s
            result = Located(X, J, t, s, done, precision, it)
            if done:
                return result
            last_s, last_lam = s, lam
        return result
