"""A Jacobian with NaN entries is a clean LinAlgError, and LAPACK prints nothing to the terminal."""

import numpy as np
import pytest

from airship_cli.continuation import testfunctions as tf


def test_eigenvalues_of_a_nan_jacobian_raise_linalgerror_without_lapack_noise(capfd):
    a = np.eye(8)
    a[3, 5] = np.nan
    with pytest.raises(np.linalg.LinAlgError, match="NaN or inf"):
        tf.eigen_sorted(a)
    out, err = capfd.readouterr()   # the file descriptors: LAPACK's xerbla writes to fd 1/2 directly
    assert "illegal value" not in out + err


def test_eigenvalues_of_a_finite_jacobian_are_unchanged():
    rng = np.random.default_rng(7)
    a = rng.standard_normal((8, 8))
    wr, wi = tf.eigen_sorted(a)
    ref = np.linalg.eigvals(a)
    ref = ref[np.lexsort((-ref.imag, -ref.real))]
    np.testing.assert_allclose(np.sort_complex(wr + 1j * wi), np.sort_complex(ref), rtol=1e-12, atol=1e-12)
    assert np.all(np.diff(wr) <= 0.0)
