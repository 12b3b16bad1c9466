"""model.equations.sine / cosine: compiled, a complex-step argument takes sin x + i·y cos x (cos x − i·y sin x),
the bits of numba's complex sin and cos; larger imaginary parts and real arguments are np.sin / np.cos."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit

from airship_cli.kernels import marks
from airship_cli.model import equations as eq

marks.enable_numba()        # eq.sine's overload, registered with numba (in ahead-of-time mode it is not)


@njit(cache=False)
def _ours(z, out):
    for i in range(z.size):
        out[0, i] = eq.sine(z[i])
        out[1, i] = eq.cosine(z[i])


@njit(cache=False)
def _numbas(z, out):
    for i in range(z.size):
        out[0, i] = np.sin(z[i])
        out[1, i] = np.cos(z[i])


@pytest.mark.parametrize("imag", [0.0, -0.0, 1e-30, -1e-30, 3e-12, 0.5, -2.0])
def test_sine_and_cosine_of_a_complex_argument_are_numbas_complex_sin_and_cos_bit_for_bit(imag):
    x = np.random.default_rng(0).uniform(-20.0, 20.0, 4000)
    z = x + 1j * (imag * np.random.default_rng(1).uniform(0.5, 2.0, x.size) if imag else np.full(x.size, imag))
    a, b = np.empty((2, x.size), complex), np.empty((2, x.size), complex)
    _ours(z, a)
    _numbas(z, b)
    assert np.array_equal(a.view(np.uint64), b.view(np.uint64))   # signed zeros included


def test_sine_and_cosine_in_python_are_numpys():
    z = np.array([0.3 + 1e-30j, -1.2 + 0.5j])
    assert np.array_equal(eq.sine(z), np.sin(z)) and np.array_equal(eq.cosine(z), np.cos(z))
    assert eq.sine(0.7) == np.sin(0.7) and eq.cosine(0.7) == np.cos(0.7)
