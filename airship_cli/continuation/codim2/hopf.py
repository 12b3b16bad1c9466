"""The minimally augmented Hopf system (MATCONT's ``hopf`` curve): [F; g_a; g_b] = 0 in
U = [u, p1, κ] and p2, with κ = ω² and g_a, g_b two entries of the 2×2 G of the bordered
A² + κI (:mod:`.bordered`), A = ∂F[:n]/∂u[:n] the state block.

A point costs one call of F with its Jacobian (``f_and_jacobian``) per corrector iterate; where it
is accepted, one batched call of the Jacobians along v_j and A v_j for the system's Jacobian, and
for the first Lyapunov coefficient (GH) one call of Jacobian-vector products: l1 takes B(q, ·) from
those derivatives and q, p from the bordered planes (:mod:`.plane`), no eigen-solve or stencils.
The small dense algebra of each step is one compiled call (:mod:`.dense`); the numpy functions of
:mod:`.plane` stay the reference and the path of the general case (entries of two columns of G, at
the start). Without exact Jacobians l1 comes from differences of F, by the same kernels' stencils.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..normal_form import first_lyapunov
from ..settings import Event
from . import spectrum
from .augmented import SECOND_STEP, AugmentedSystem
from .bordered import HopfSolution, _dense, hopf_borders, hopf_solve
from .coefficients import hopf_terms
from .forms import MultilinearForms, StateForms
from .plane import first_lyapunov_in_plane, plane_eigenvectors
from .problem import TwoParameterEvaluator

ENTRIES = ((0, 0), (0, 1), (1, 0), (1, 1))
# the pairs of ENTRIES in one column j of G: both equations differentiate A along v_j and A v_j only
SHARED_COLUMN_PAIRS = ((0, 2), (1, 3))


@dataclass(frozen=True, eq=False)
class RestSpectrumEvent(Event):
    """An event on the eigenvalues of the state block other than the critical pair: ``function``
    at the location's trial points, ``of_rest`` of :meth:`HopfSystem.recorded_rest` (the engine's
    eigenvalues) at its analysed points: the same value without a second eigen-solve."""

    system: HopfSystem | None = None
    of_rest: Callable[[np.ndarray], float] | None = None

    def evaluate(self, rec, loc) -> float:
        return float(self.of_rest(self.system.recorded_rest(rec))) - self.value

OFF_CURVE_TOL = 1e-6
THIRD_STEP = np.finfo(float).eps ** 0.2  # third differences of F (as normal_form's)


@dataclass
class PlaneDerivatives:
    """At a point: the derivatives (n, N + 2) of the state rows of J along v_j (``D_v``) and A v_j
    (``D_av``) for the columns ``cols`` of V (arrays (len(cols), n, N + 2)); ``E`` = [v_j, A v_j] of
    the first, spanning the critical plane; ``AV`` = A V."""

    cols: tuple[int, ...]
    E: np.ndarray
    D_v: np.ndarray
    D_av: np.ndarray
    AV: np.ndarray


@dataclass
class HopfPoint:
    """What the system knows at one (X, κ), computed when first needed: F, J and the bordered
    solution; the critical eigenvectors, the derivatives along the plane, l1 and the other
    eigenvalues."""

    X: np.ndarray
    kappa: float
    F: np.ndarray
    J: np.ndarray
    sol: HopfSolution
    A: np.ndarray
    vectors: tuple[np.ndarray, np.ndarray] | None = None
    jet: PlaneDerivatives | None = None
    l1: float | None = None
    rest: np.ndarray | None = None
    ATW: np.ndarray | None = None  # Aᵀ W
    DE: np.ndarray | None = None   # (2, n, n): the state block's derivatives along v_j, A v_j


class HopfSystem(AugmentedSystem):
    """Hopf points of the state block continued in (p1, p2), carrying κ = ω².

    The two entries of G used as equations are one column of G, g_0j and g_1j: of the two
    columns, the one that makes the extended Jacobian best conditioned at the start (as MATCONT
    chooses its indices once). Both rows of the Jacobian then differentiate A along the same v_j
    and A v_j: two directions, four Jacobians per point (any two entries would need up to four
    directions). The borders are
    replaced by orthonormal bases of W and V at every accepted point (:meth:`adapt`).
    """

    extra_names = ("omega_squared",)

    def __init__(self, ev: TwoParameterEvaluator, X0: np.ndarray, omega: float) -> None:
        super().__init__(ev)
        X0 = np.asarray(X0, dtype=float)
        self.extra_scales = (max(omega * omega, 1e-12),)
        A = ev.jacobian(X0)[:self.n, :self.n]
        self.B, self.C = hopf_borders(A, omega * omega)
        self.entries = ENTRIES[0], ENTRIES[2]
        self.last_l1 = 0.0
        self._columns: dict = {}
        # l1 from the Jacobian's derivatives needs Jacobians exact to rounding (second differences)
        self._l1_in_plane = ev.exact_jacobian and ev.problem.derivative is None
        self.entries = self._best_entries(np.append(X0[:-1], omega * omega), float(X0[-1]))

    def X2(self, U: np.ndarray, p2: float) -> np.ndarray:
        """[u, p1, p2] from U = [u, p1, κ]."""
        X = np.empty(self.N + 2)
        X[:-1] = U[:self.N + 1]
        X[-1] = p2
        return X

    def at(self, U: np.ndarray, p2: float) -> HopfPoint:
        """The :class:`HopfPoint` of (U, p2), cached."""
        key = (U.tobytes(), float(p2))
        pt = self._cache.get(key)
        if pt is None:
            X, kappa = self.X2(U, p2), float(U[-1])
            F, J = self.ev.f_and_jacobian(X)
            A = J[:self.n, :self.n]
            pt = self.store(key, HopfPoint(X, kappa, F, J, hopf_solve(A, kappa, self.B, self.C), A))
        return pt

    def point(self, X: np.ndarray, kappa: float) -> tuple[np.ndarray, HopfSolution]:
        pt = self.at(np.append(X[:-1], kappa), float(X[-1]))
        return pt.J, pt.sol

    def residual(self, U: np.ndarray, p2: float) -> np.ndarray:
        pt = self.at(U, p2)
        out = np.empty(self.N + 2)
        out[:self.N] = pt.F
        (i, j), (k, m) = self.entries
        out[self.N], out[self.N + 1] = pt.sol.G[i, j], pt.sol.G[k, m]
        return out

    def jacobian(self, U: np.ndarray, p2: float) -> np.ndarray:
        (_, j), (_, k) = self.entries
        if j != k:
            return self._full_jacobian(U, p2, self.entries)
        return self._column_jacobian(self.at(U, p2), j)

    def _column_jacobian(self, pt: HopfPoint, j: int) -> np.ndarray:
        """The Jacobian with the equations g_0j, g_1j (one column j of G) by two compiled calls
        around the one batched call of the model's Jacobians along v_j and A v_j; the state
        block's derivatives kept for l1 (``pt.DE``)."""
        N, n = self.N, self.n
        dense = _dense()
        cols, eps = np.empty((N + 2, 4)), np.empty(2)
        dense.derivative_points(pt.X, pt.A, pt.sol.VW, j, self.ev.scale, self._delta, cols, eps)
        Js = self.ev.jacobians(cols)
        out, pt.DE = np.empty((N + 2, N + 3)), np.empty((2, n, n))
        dense.hopf_rows(pt.J, Js, eps, pt.sol.VW, j, out, pt.DE)
        return out

    # -- the critical plane ----------------------------------------------------------------
    def _vectors(self, pt: HopfPoint):
        """(q, p) of the critical pair from the planes of V and W, or None (κ ≤ 0, degenerate)."""
        if pt.vectors is None and pt.kappa > 0.0:
            jet = self._derivatives(pt, self.entries)
            try:
                pt.vectors = plane_eigenvectors(pt.A, pt.sol.V, pt.sol.W, jet.AV, self._atw(pt))
            except np.linalg.LinAlgError:
                pt.vectors = None
        return pt.vectors

    def _derivatives(self, pt: HopfPoint, entries) -> PlaneDerivatives:
        """A's derivatives along v_j and A v_j for the columns j of ``entries``: one batched call."""
        cols = self._columns.get(entries)
        if cols is None:
            cols = self._columns[entries] = tuple(sorted({j for _, j in entries}))
        if pt.jet is not None and pt.jet.cols == cols:
            return pt.jet
        n, m = self.n, len(cols)
        V = pt.sol.V
        AV = pt.A @ V
        padded = np.zeros((2 * m, self.N))
        padded[:m, :n] = V[:, cols].T
        padded[m:, :n] = AV[:, cols].T
        Ds = self.jacobian_derivatives(pt.X, padded)[:, :n]
        pt.jet = PlaneDerivatives(cols, np.column_stack([V[:, cols[0]], AV[:, cols[0]]]), Ds[:m], Ds[m:], AV)
        return pt.jet

    @staticmethod
    def _atw(pt: HopfPoint) -> np.ndarray:
        if pt.ATW is None:
            pt.ATW = pt.A.T @ pt.sol.W
        return pt.ATW

    def _g_rows(self, pt: HopfPoint, entries) -> np.ndarray:
        """∂g_ij/∂[u, p1, p2, κ] = −[w_iᵀ A_z (A v_j) + (Aᵀw_i)ᵀ A_z v_j, w_iᵀ v_j] for each entry,
        (len(entries), N + 3)."""
        N, sol = self.N, pt.sol
        jet = self._derivatives(pt, entries)
        W, ATW = sol.W, self._atw(pt)
        rows = np.empty((len(entries), N + 3))
        if len(jet.cols) == 1:  # one column j of G (the curve's equations): both rows at once
            i = [e[0] for e in entries]
            rows[:, :N + 2] = -(W[:, i].T @ jet.D_av[0] + ATW[:, i].T @ jet.D_v[0])
            rows[:, N + 2] = -(W[:, i].T @ sol.V[:, jet.cols[0]])
            return rows
        for r, (i, j) in enumerate(entries):
            k = jet.cols.index(j)
            rows[r, :N + 2] = -(W[:, i] @ jet.D_av[k] + ATW[:, i] @ jet.D_v[k])
            rows[r, N + 2] = -float(W[:, i] @ sol.V[:, j])
        return rows

    def _full_jacobian(self, U: np.ndarray, p2: float, entries) -> np.ndarray:
        N = self.N
        pt = self.at(U, p2)
        J = pt.J
        rows = self._g_rows(pt, entries)
        out = np.zeros((N + len(entries), N + 3))
        out[:N, :N + 1], out[:N, N + 2] = J[:, :N + 1], J[:, N + 1]
        out[N:, :N + 1], out[N:, N + 1], out[N:, N + 2] = rows[:, :N + 1], rows[:, N + 2], rows[:, N + 1]
        return out

    def _best_entries(self, U: np.ndarray, p2: float):
        full = self._full_jacobian(U, p2, ENTRIES)
        N = self.N
        best, score = None, -1.0
        for a, b in SHARED_COLUMN_PAIRS:
            rows = np.vstack([full[:N], full[N + a], full[N + b]])
            s = np.linalg.svd(rows, compute_uv=False)[-1] / max(1e-300, np.abs(rows).max())
            if s > score:
                best, score = (ENTRIES[a], ENTRIES[b]), s
        return best

    def adapt(self, U: np.ndarray, p2: float) -> None:
        self.B, self.C = self.at(U, p2).sol.orthonormal_borders()
        self.clear()

    # -- codimension-2 test functions ----------------------------------------------------
    def off_curve_test(self, U: np.ndarray, p2: float) -> float:
        """The two entries of G not used as equations, relative to |A²|, minus a tolerance: positive
        where the continuation has left the Hopf set (rank n − 2) for a spurious branch on which only
        the chosen two entries vanish (they can meet at a BT point)."""
        sol = self.at(U, p2).sol
        G = sol.G.tolist()
        unused = [abs(G[i][j]) for i, j in ENTRIES if (i, j) not in self.entries]
        return max(unused) / max(1.0, sol.a2_max) - OFF_CURVE_TOL

    def state_matrix(self, U: np.ndarray, p2: float) -> np.ndarray:
        return self.at(U, p2).A

    def rest_spectrum(self, U: np.ndarray, p2: float) -> np.ndarray:
        """The eigenvalues of A other than the critical pair (cached per point)."""
        pt = self.at(U, p2)
        if pt.rest is None:
            pt.rest = spectrum.rest(pt.A, pt.kappa)
        return pt.rest

    def recorded_rest(self, rec) -> np.ndarray:
        """:meth:`rest_spectrum` at an analysed engine point from the eigenvalues the engine
        computed there (those of the same state block): no eigen-solve of its own."""
        X = rec.X
        pt = self.at(X[:-1], float(X[-1]))
        if pt.rest is None:
            pt.rest = spectrum.rest_of(rec.eigenvalues, pt.kappa)
        return pt.rest

    def zero_hopf_test(self, U: np.ndarray, p2: float) -> float:
        """Product of the eigenvalues other than the critical pair: zero where one of them is 0."""
        return spectrum.rest_product(self.rest_spectrum(U, p2))

    def double_hopf_test(self, U: np.ndarray, p2: float) -> float:
        """Bialternate product of the other eigenvalues, ∏(μi + μj): zero where another pair is
        ±iω2 (or, spuriously, where two other real eigenvalues sum to 0, filtered later)."""
        return spectrum.pair_sum_product(self.rest_spectrum(U, p2))

    def spectrum_events(self) -> list[Event]:
        """The ZH and HH events, evaluated at the engine's points from its eigenvalues."""
        return [RestSpectrumEvent("ZH", self.zero_hopf_test, kind="ZH", system=self,
                                  of_rest=spectrum.rest_product),
                RestSpectrumEvent("HH", self.double_hopf_test, kind="HH", system=self,
                                  of_rest=spectrum.pair_sum_product)]

    def lyapunov_test(self, U: np.ndarray, p2: float) -> float:
        """First Lyapunov coefficient l1 (zero at a generalized Hopf point). Where κ ≤ 0 (past a
        BT, where the segment ends), where A is singular and where l1 is undefined (NaN) it repeats the
        last value, so no GH is looked for there; a sign change through the pole of l1 at a ZH is dropped later.
        Exact with the problem's derivatives; else from the derivatives along the plane where the Jacobians are
        exact, from differences of F where they are differences themselves."""
        kappa = float(U[-1])
        if kappa <= 0.0:
            return self.last_l1
        pt = self.at(U, p2)
        if pt.l1 is None:
            try:
                pt.l1 = self._first_lyapunov(pt)
            except np.linalg.LinAlgError:  # A singular: a zero-Hopf point, where l1 has a pole
                return self.last_l1
        if not np.isfinite(pt.l1):  # undefined (the rounded pair is real next to a BT): no GH looked for
            return self.last_l1
        self.last_l1 = pt.l1
        return pt.l1

    def _column_lyapunov(self, pt: HopfPoint, j: int, omega: float) -> float | None:
        """l1 in the plane by two compiled calls around the one call of the eight Jacobian-vector
        products (:meth:`second_derivative_product`), or None where the planes hold no complex pair."""
        N, n = self.N, self.n
        dense = _dense()
        qp, points, dirs, eps = np.empty((2, n), dtype=complex), np.empty((N + 2, 8)), np.empty((N, 8)), np.empty(2)
        if not dense.critical_pair(pt.A, pt.sol.VW, pt.X, self.ev.scale, SECOND_STEP, qp, points, dirs, eps):
            return None
        if pt.DE is None:
            self._column_jacobian(pt, j)
        P = self.ev.directional(points, dirs)
        return float(dense.first_lyapunov_plane(pt.A, omega, qp, pt.sol.VW, j, pt.DE, P[:n], eps))

    def _difference_lyapunov(self, pt: HopfPoint, omega: float) -> float | None:
        """l1 by differences of F (Jacobians that are differences themselves): the stencils of
        :func:`~airship_cli.continuation.normal_form.first_lyapunov` with q, p from the planes, by
        three compiled calls around its two batched calls of F; None where the planes hold no complex
        pair, NaN where A or 2iωI − A is singular."""
        N, n, scale = self.N, self.n, self.ev.scale
        dense = _dense()
        qp = np.empty((2, n), dtype=complex)
        if not dense.critical_pair(pt.A, pt.sol.VW, pt.X, scale, SECOND_STEP, qp, np.empty((N + 2, 8)),
                                   np.empty((N, 8)), np.empty(2)):
            return None
        points, work = np.empty((N + 2, 26)), np.empty((3, n), dtype=complex)
        dense.lyapunov_points_first(pt.X, qp, scale, SECOND_STEP, THIRD_STEP, points)
        values = self.ev.f_batch(points)[:n]
        points = np.empty((N + 2, 25))
        if not dense.lyapunov_points_second(pt.X, qp, scale, SECOND_STEP, THIRD_STEP, pt.A, omega, values, work,
                                            points):
            return math.nan
        return float(dense.lyapunov_from_points(pt.X, qp, scale, SECOND_STEP, omega, work, self.ev.f_batch(points)[:n]))

    def _first_lyapunov(self, pt: HopfPoint) -> float:
        omega = float(np.sqrt(pt.kappa))
        if self.ev.problem.derivative is not None:
            return hopf_terms(pt.A, omega, StateForms(MultilinearForms(self.ev, pt.X), self.n)).l1
        (_, j), (_, k) = self.entries
        if j == k:
            value = self._column_lyapunov(pt, j, omega) if self._l1_in_plane else self._difference_lyapunov(pt, omega)
            if value is not None:
                return value
            return first_lyapunov(self.ev, pt.X, pt.A, omega)
        vectors = self._vectors(pt) if self._l1_in_plane else None
        if vectors is None:
            return first_lyapunov(self.ev, pt.X, pt.A, omega)
        q, p = vectors
        jet = self._derivatives(pt, self.entries)
        n = self.n
        DE = (jet.D_v[0][:, :n], jet.D_av[0][:, :n])
        c_qqqbar = self.second_derivative_product(pt.X, pt.J, (q.real, q.imag), q)  # (C_aa + C_bb) q
        return first_lyapunov_in_plane(pt.A, omega, q, p, jet.E, DE, c_qqqbar)
