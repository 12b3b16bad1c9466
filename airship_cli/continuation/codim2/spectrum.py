"""Eigenvalue test functions of codimension-2 points: the spectrum of the state block without
its critical eigenvalues, and symmetric products of it (real, continuous in the matrix)."""

from __future__ import annotations

import numpy as np


def rest(A: np.ndarray, kappa: float, count: int = 2) -> np.ndarray:
    """The eigenvalues of A without the ``count`` whose μ² + κ is smallest (for κ = ω² > 0 the
    pair ±iω, for κ < 0 the neutral-saddle pair ±√−κ; count = 1, κ = 0: the zero eigenvalue)."""
    return rest_of(np.linalg.eigvals(A), kappa, count)


def rest_of(mu: np.ndarray, kappa: float, count: int = 2) -> np.ndarray:
    """:func:`rest` from the eigenvalues ``mu`` of A (e.g. the engine's, at an analysed point)."""
    values = mu.tolist()   # a few numbers: sorted in Python (stable, as numpy's stable argsort)
    order = sorted(range(len(values)), key=lambda i: abs(values[i] * values[i] + kappa))
    return np.array([values[i] for i in order[count:]], dtype=complex)


def rest_product(mu: np.ndarray) -> float:
    """∏ μ (real part): on a few Python complex numbers, the products in numpy's order."""
    out = 1.0 + 0.0j
    for z in mu.tolist():
        out *= z
    return out.real


def pair_sum_product(mu: np.ndarray) -> float:
    """∏_{i<j} (μi + μj), the determinant of the bialternate product of the rest."""
    if mu.size < 2:
        return 1.0
    values = mu.tolist()
    out = 1.0 + 0.0j
    for i, a in enumerate(values):   # the pairs in the order of numpy's triu_indices
        for b in values[i + 1:]:
            out *= a + b
    return out.real


def has_complex_pair_on_axis(mu: np.ndarray, tol: float) -> tuple[bool, float]:
    """(whether a pair of ``mu`` is ±iω2 with ω2 > tol, ω2): tells a double Hopf from a
    neutral saddle of the rest."""
    upper = mu[mu.imag > tol]
    if upper.size == 0:
        return False, 0.0
    k = int(np.argmin(np.abs(upper.real)))
    return True, float(upper[k].imag)
