"""Validation models as `f(x, params)` callables (batched), for `model.function` in scenario files.

The same equations as the engine's reference problems in :mod:`airship_cli.continuation.examples`
(those are :class:`~airship_cli.continuation.problem.Problem` factories with hand-written Jacobians for
the engine's own tests and benchmarks); ``tests/test_architecture.py`` checks that both give the same
right-hand sides. Known answers (Hopf and fold locations) are asserted in ``tests/continuation``.
"""

from __future__ import annotations

import functools

import numpy as np


def lorenz(x, params):
    """x' = σ(y − x), y' = x(ρ − z) − y, z' = xy − βz.

    ``np.array`` of the three expressions: shape (3,) for x of shape (3,), (3, k) for (3, k) (the
    expressions are then arrays of k), about 4 µs a call less than ``np.stack`` on one point."""
    sigma, rho, beta = params["sigma"], params["rho"], params["beta"]
    return np.array([sigma * (x[1] - x[0]), x[0] * (rho - x[2]) - x[1], x[0] * x[1] - beta * x[2]])


def lorenz_jacobian(x, params):
    """[∂f/∂x | ∂f/∂ρ] of :func:`lorenz` (for ``model.jacobian``)."""
    sigma, rho, beta = params["sigma"], params["rho"], params["beta"]
    return np.array([[-sigma, sigma, 0.0, 0.0],
                     [rho - x[2], -1.0, -x[0], x[0]],
                     [x[1], x[0], -beta, 0.0]])


def fold(x, params):
    """x' = r·eˣ − x (a fold at r = 1/e, x = 1)."""
    return np.asarray(params["r"] * np.exp(x) - x)


def brusselator(x, params):
    """Single cell: x' = A − (B + 1)x + x²y, y' = Bx − x²y."""
    a, b = params["A"], params["B"]
    u, v = x[0], x[1]
    return np.stack([a - (b + 1.0) * u + u * u * v, b * u - u * u * v])


def brusselator_chain(x, params):
    """Chain of N = len(x)/2 cells on [0, 1] with zero-flux ends (N ≥ 2).

    Written for numpy's cost per call (issue 14; the numbers of the plain form to the bit): the cells'
    A_i computed once per N, x²y once, the Laplacian from one difference of neighbours."""
    b, dx, dy = params["B"], params.get("Dx", 0.008), params.get("Dy", 0.016)
    n = x.shape[0] // 2
    u, v = x[:n], x[n:]
    a = _chain_a(n, x.ndim)
    scale = (n - 1) ** 2
    uuv = u * u * v
    return np.concatenate([a - (b + 1.0) * u + uuv + dx * scale * _path_laplacian(u),
                           b * u - uuv + dy * scale * _path_laplacian(v)])


@functools.cache
def _chain_a(n: int, ndim: int) -> np.ndarray:
    """A_i = 1 + 0.2 cos(π i/(N − 1)) shaped (N, 1, ...) to broadcast over x of ``ndim`` axes (read-only:
    shared by every call)."""
    a = (1.0 + 0.2 * np.cos(np.pi * np.arange(n) / (n - 1))).reshape((n,) + (1,) * (ndim - 1))
    a.setflags(write=False)
    return a


def _path_laplacian(w):
    """(w_{i−1} − w_i) + (w_{i+1} − w_i) along axis 0, a missing neighbour's term 0 (zero flux)."""
    out = np.empty_like(w)
    d = w[1:] - w[:-1]
    out[0] = d[0]
    out[-1] = -d[-1]
    np.subtract(d[1:], d[:-1], out=out[1:-1])
    return out


def cusp(x, params):
    """x' = a + b x − x³: fold curves 27a² = 4b³, cusp at (a, b) = (0, 0)."""
    return np.asarray(params["a"] + params["b"] * x - x ** 3)


def bogdanov_takens(x, params):
    """x' = y, y' = β1 + β2 x + x² + s x y: fold β1 = β2²/4, Hopf β1 = 0 (β2 < 0), BT at 0."""
    b1, b2, s = params["beta1"], params["beta2"], params.get("s", -1.0)
    return np.stack([x[1], b1 + b2 * x[0] + x[0] * x[0] + s * x[0] * x[1]])


def bautin(x, params):
    """z' = (β1 + i) z + β2 z|z|² − z|z|⁴ in z = x + iy: Hopf β1 = 0, GH at (β1, β2) = (0, 0)."""
    b1, b2 = params["beta1"], params["beta2"]
    r2 = x[0] * x[0] + x[1] * x[1]
    radial = b1 + b2 * r2 - r2 * r2
    return np.stack([radial * x[0] - x[1], x[0] + radial * x[1]])


def hopf_normal_form(x, params):
    """z' = (μ + iω) z + l z|z|² in Cartesian form: for l < 0 and μ > 0 the stable
    circle of radius √(−μ/l), period 2π/ω."""
    mu, omega, ell = params["mu"], params["omega"], params["l"]
    r2 = x[0] * x[0] + x[1] * x[1]
    return np.stack([mu * x[0] - omega * x[1] + ell * x[0] * r2, omega * x[0] + mu * x[1] + ell * x[1] * r2])
