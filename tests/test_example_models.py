"""The shipped example models (``airship_cli/examples/models.py``) written for numpy's cost per call
(issue 14) give the numbers of their formulas to the bit, on one point and on columns."""

from __future__ import annotations

import numpy as np
import pytest

from airship_cli.examples import models


def _chain_by_cells(x: list[float], a: list[float], b: float, dx: float, dy: float) -> list[float]:
    """The Brusselator chain one cell at a time in Python floats, in the formula's order of operations:
    A_i − (B + 1)u_i + u_i²v_i + Dx(N − 1)²L(u)_i and B u_i − u_i²v_i + Dy(N − 1)²L(v)_i, with
    L(w)_i = (w_{i−1} − w_i) + (w_{i+1} − w_i), a missing neighbour's term left out."""
    n = len(x) // 2
    u, v = x[:n], x[n:]
    scale = (n - 1) ** 2

    def lap(w, i):
        terms = ([w[i - 1] - w[i]] if i > 0 else []) + ([w[i + 1] - w[i]] if i < n - 1 else [])
        return terms[0] + terms[1] if len(terms) == 2 else terms[0]

    first = [a[i] - (b + 1.0) * u[i] + u[i] * u[i] * v[i] + dx * scale * lap(u, i) for i in range(n)]
    second = [b * u[i] - u[i] * u[i] * v[i] + dy * scale * lap(v, i) for i in range(n)]
    return first + second


@pytest.mark.parametrize("n", [2, 3, 8, 64])
def test_brusselator_chain_gives_the_formulas_numbers_cell_by_cell_on_one_point_and_on_columns(n):
    rng = np.random.default_rng(n)
    columns = rng.uniform(0.1, 3.0, (2 * n, 5))
    b = rng.uniform(1.0, 3.0, 5)
    # A_i = 1 + 0.2 cos(π i/(N − 1)) by numpy's cos (math.cos may differ from it by an ulp)
    a = (1.0 + 0.2 * np.cos(np.pi * np.arange(n) / (n - 1))).tolist()
    got = models.brusselator_chain(columns, {"B": b, "Dx": 0.01, "Dy": 0.02})
    assert got.shape == (2 * n, 5)
    for j in range(5):
        one = models.brusselator_chain(columns[:, j], {"B": b[j], "Dx": 0.01, "Dy": 0.02})
        assert one.shape == (2 * n,)
        np.testing.assert_array_equal(got[:, j], one)
        np.testing.assert_array_equal(one, _chain_by_cells(columns[:, j].tolist(), a, float(b[j]), 0.01, 0.02))


def test_brusselator_chain_broadcasts_its_cells_constants_over_any_trailing_axes_and_keeps_complex_values():
    rng = np.random.default_rng(3)
    x = rng.uniform(0.1, 3.0, (16, 3, 2))
    b = rng.uniform(1.0, 3.0, (3, 2))
    got = models.brusselator_chain(x, {"B": b})
    for i in range(3):
        for k in range(2):
            np.testing.assert_array_equal(got[:, i, k], models.brusselator_chain(x[:, i, k], {"B": b[i, k]}))
    z = x[:, 0, 0] + 1e-30j
    assert models.brusselator_chain(z, {"B": 2.0}).dtype == np.complex128
    h = 1e-30                         # a complex step through the model: ∂f/∂B = [−x, x]
    dB = np.imag(models.brusselator_chain(x[:, 0, 0], {"B": 2.0 + 1j * h})) / h
    np.testing.assert_allclose(dB, np.concatenate([-x[:8, 0, 0], x[:8, 0, 0]]), rtol=1e-15)
