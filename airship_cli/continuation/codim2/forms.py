"""Multilinear forms of F in u at a point: D^k F[v1, …, vk] for complex vectors, 2 ≤ k ≤ 5.

Analytic when the problem gives ``derivative``; else by finite differences: each complex vector is
split into real and imaginary parts (the form is complex multilinear), each real symmetric form
comes from k-th directional derivatives by polarisation, and each directional derivative from a
central stencil of fourth-order accuracy, all stencil points in one batched call. The step of a
k-th derivative is ε^(1/(k+4)) relative to the scale of each component (rounding and truncation
errors balance near ε^(4/(k+4)): ~1e-9 relative for k = 3, ~1e-7 for k = 5). ``step_factor``
scales every step: a coefficient recomputed with factors ½ and 2 estimates its own difference
error (:func:`.curve.with_error`), which for a model that is not smooth enough (terms only C¹,
such as sin α·|sin α|) can exceed the coefficient itself.
"""

from __future__ import annotations

import itertools
import math
from functools import cache

import numpy as np

from .bordered import _dense
from .problem import TwoParameterEvaluator

_EPS = np.finfo(float).eps
_ACCURACY = 4


@cache
def central_stencil(k: int, accuracy: int = _ACCURACY) -> tuple[np.ndarray, np.ndarray]:
    """Offsets and weights of the central k-th derivative stencil of the given accuracy order."""
    m = (k + 1) // 2 - 1 + accuracy // 2
    offsets = np.arange(-m, m + 1, dtype=float)
    powers = np.vander(offsets, len(offsets), increasing=True).T
    rhs = np.zeros(len(offsets))
    rhs[k] = math.factorial(k)
    return offsets, np.linalg.solve(powers, rhs)


class MultilinearForms:
    """D^k F[v1..vk] with respect to u at X (vectors of length N), analytic or by differences."""

    def __init__(self, ev: TwoParameterEvaluator, X: np.ndarray, step_factor: float = 1.0) -> None:
        if not step_factor > 0.0:
            raise ValueError(f"MultilinearForms: step_factor must be positive, got {step_factor!r}")
        self.ev, self.X, self.step_factor = ev, np.asarray(X, dtype=float), float(step_factor)

    @property
    def exact(self) -> bool:
        """The forms are the problem's analytic derivatives (no difference steps)."""
        return self.ev.problem.derivative is not None

    def __call__(self, *vectors: np.ndarray) -> np.ndarray:
        exact = self.ev.derivative(self.X, vectors)
        if exact is not None:
            return exact
        if len(vectors) == 2 and vectors[0] is vectors[1] and not np.iscomplexobj(vectors[0]):
            # B(v, v) of a real v (the fold's cusp test at every point) is the second directional
            # derivative: the polarisation's other direction is 0 and its scalings are powers of
            # two (the same stencil points; one column instead of two)
            return self.directional(np.asarray(vectors[0], dtype=float)[:, None], 2)[:, 0].astype(complex)
        parts = [(np.real(v).astype(float), np.imag(v).astype(float)) for v in vectors]
        total = np.zeros(self.ev.N, dtype=complex)
        real_sets, factors = [], []
        for choice in itertools.product((0, 1), repeat=len(vectors)):
            args = [parts[i][c] for i, c in enumerate(choice)]
            if all(np.any(a) for a in args):
                real_sets.append(args)
                factors.append(1j ** sum(choice))
        if not real_sets:
            return total
        values = self._real_forms(real_sets)
        for f, value in zip(factors, values, strict=True):
            total += f * value
        return total

    def _real_forms(self, sets: list[list[np.ndarray]]) -> list[np.ndarray]:
        """Real symmetric forms by polarisation: D^k[w1..wk] = Σ_ε (∏ε) D^k[Σ εi wi]^k /(2^(k-1) k!)
        over the signs with ε1 = +1 (the k-th power of −d is (−1)^k that of d)."""
        k = len(sets[0])
        signs = [np.array((1, *s)) for s in itertools.product((1, -1), repeat=k - 1)]
        directions, coeffs = [], []
        for args in sets:
            W = np.column_stack(args)
            for s in signs:
                directions.append(W @ s)
                coeffs.append(float(np.prod(s)))
        derivs = self.directional(np.column_stack(directions), k)
        scale = 1.0 / (2 ** (k - 1) * math.factorial(k))
        out, per = [], len(signs)
        for j in range(len(sets)):
            block = derivs[:, j * per:(j + 1) * per] @ np.array(coeffs[j * per:(j + 1) * per])
            out.append(block * scale)
        return out

    def directional(self, D: np.ndarray, k: int) -> np.ndarray:
        """k-th derivatives of t ↦ F(u + t d) at 0 for the columns d of D, one batched call (its
        columns and the stencil's sum by two compiled calls)."""
        ev = self.ev
        offsets, weights = central_stencil(k)
        D = np.asarray(D, dtype=float)
        m = D.shape[1]
        h, cols = np.empty(m), np.empty((self.X.shape[0], m * offsets.shape[0]))
        dense = _dense()
        dense.directional_points(self.X, D, ev.scale, self.step_factor * _EPS ** (1.0 / (k + _ACCURACY)), offsets,
                                 cols, h)
        out = np.empty((ev.N, m))
        dense.directional_from(ev.f_batch(cols), weights, h, k, D, out)
        return out


def state_vector(v: np.ndarray, N: int) -> np.ndarray:
    """A state-space vector (length n) padded with zeros for the extra unknowns (length N)."""
    out = np.zeros(N, dtype=np.result_type(v, float))
    out[:v.shape[0]] = v
    return out


class StateForms:
    """The forms of the vector field f = F[:n] in the states x only (extra unknowns frozen), as
    B(a, b), C(a, b, c), D(…), E(…) on vectors of length n."""

    def __init__(self, forms: MultilinearForms, n: int) -> None:
        self.forms, self.n, self.N = forms, n, forms.ev.N

    def __call__(self, *vectors: np.ndarray) -> np.ndarray:
        return self.forms(*(state_vector(v, self.N) for v in vectors))[:self.n]
