"""The hull's 400-point Gauss-Legendre rule comes from a table (model/gauss_legendre_400.py): numpy's
leggauss(400) to the bit, so every vehicle integrates exactly as before; other point counts still ask numpy."""

from __future__ import annotations

import numpy as np
import pytest

from airship_cli.model import gauss_legendre_400, geometry

# To write the table again (should numpy ever round otherwise): the second half of leggauss(400)'s nodes
# and weights, repr of each float, into NODES and WEIGHTS of airship_cli/model/gauss_legendre_400.py.


def test_table_is_numpys_leggauss_400_to_the_bit():
    nodes, weights = geometry._gauss_legendre(400)
    ref_nodes, ref_weights = np.polynomial.legendre.leggauss(400)
    assert np.array_equal(nodes, ref_nodes) and np.array_equal(weights, ref_weights)
    assert len(gauss_legendre_400.NODES) == len(gauss_legendre_400.WEIGHTS) == 200


def test_table_rule_integrates_polynomials_exactly():
    nodes, weights = geometry._gauss_legendre(400)
    assert np.all(np.diff(nodes) > 0) and np.all(weights > 0)
    for k in range(0, 60):   # x^k: 2/(k+1) for even k, 0 for odd k (exact up to degree 799)
        exact = 2.0 / (k + 1) if k % 2 == 0 else 0.0
        assert np.sum(weights * nodes**k) == pytest.approx(exact, rel=1e-12, abs=1e-13), k   # numpy: 5e-14


@pytest.mark.parametrize("n", [3, 64, 401])
def test_other_point_counts_are_numpys(n):
    nodes, weights = geometry._gauss_legendre(n)
    ref_nodes, ref_weights = np.polynomial.legendre.leggauss(n)
    assert np.array_equal(nodes, ref_nodes) and np.array_equal(weights, ref_weights)


def test_arrays_are_read_only_and_cached():
    nodes, weights = geometry._gauss_legendre(400)
    assert geometry._gauss_legendre(400)[0] is nodes
    with pytest.raises(ValueError):
        nodes[0] = 0.0
    with pytest.raises(ValueError):
        weights[0] = 0.0
