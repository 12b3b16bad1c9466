"""Hull and fin geometry: Lamb's added-mass factors, the Gertler (Series 58) hull and its integrals.

Every length is in metres, every area in m², every volume in m³ (kept dimensional throughout, see the
Suvarna et al. 2022 note in docs/vehicle.md).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from airship_cli.model import gauss_legendre_400


def lamb_factors(fineness: float) -> tuple[float, float, float]:
    """Lamb's added-mass factors (k1 axial, k2 transverse, k' rotational) of a prolate spheroid."""
    if not fineness > 1.0:
        raise ValueError("fineness ratio must be > 1")
    e = math.sqrt(1.0 - 1.0 / fineness**2)
    log_term = math.log((1.0 + e) / (1.0 - e))
    alpha0 = 2.0 * (1.0 - e**2) / e**3 * (log_term / 2.0 - e)
    beta0 = 1.0 / e**2 - (1.0 - e**2) / (2.0 * e**3) * log_term
    k1 = alpha0 / (2.0 - alpha0)
    k2 = beta0 / (2.0 - beta0)
    k_rot = e**4 * (beta0 - alpha0) / ((2.0 - e**2) * (2.0 * e**2 - (2.0 - e**2) * (beta0 - alpha0)))
    return k1, k2, k_rot


def gertler_coefficients(nose_radius: float, tail_radius: float, max_station: float,
                         prismatic: float) -> np.ndarray:
    """a1..a6 of (r/d)² = Σ aᵢ ξⁱ (ξ = x/l from the nose) from Gertler's six conditions."""
    m = max_station
    rows = [
        [1.0, 0, 0, 0, 0, 0],                                  # a1 = 2 r0
        [1.0] * 6,                                             # closed tail: Σ aᵢ = 0
        [m**i for i in range(1, 7)],                           # (r/d)² = 1/4 at ξ = m
        [i * m ** (i - 1) for i in range(1, 7)],               # zero slope at ξ = m
        [float(i) for i in range(1, 7)],                       # Σ i aᵢ = −2 r1
        [1.0 / (i + 1) for i in range(1, 7)],                  # Σ aᵢ/(i+1) = C_p / 4
    ]
    rhs = [2.0 * nose_radius, 0.0, 0.25, 0.0, -2.0 * tail_radius, prismatic / 4.0]
    return np.linalg.solve(np.array(rows), np.array(rhs))


@dataclass(frozen=True)
class HullIntegrals:
    """Integrals of the hull used by the Jones & DeLaurier model (x measured aft from the nose)."""

    volume_m3: float
    cv_from_nose_m: float
    area_at_fins_m2: float          # A(x_f): cross-section where the hull potential flow is truncated
    volume_ahead_of_fins_m3: float  # ∫0^xf A dx
    munk_moment_volume_m3: float    # I3 = ∫0^xf A'(x) (x_cv − x) dx = U_f − A_f (x_f − x_cv)
    planform_area_m2: float         # J1 = ∫0^l 2r dx
    planform_moment_m3: float       # J2 = ∫0^l 2r (x_cv − x) dx (nose-up arm positive)
    min_radius_squared: float       # min of (r/d)² over the hull, < 0 means the shape is impossible


@functools.lru_cache(maxsize=8)
def _gauss_legendre(points: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss–Legendre nodes and weights (costly to build: cached; the arrays are read-only). The hull's
    400 points come from a table, numpy's ``leggauss(400)`` to the bit, without its 400×400 eigenvalue
    problem and the numpy.polynomial import (20 ms of each process that loads a vehicle)."""
    if points == gauss_legendre_400.POINTS:
        half_nodes, half_weights = np.array(gauss_legendre_400.NODES), np.array(gauss_legendre_400.WEIGHTS)
        nodes = np.concatenate([-half_nodes[::-1], half_nodes])
        weights = np.concatenate([half_weights[::-1], half_weights])
    else:
        nodes, weights = np.polynomial.legendre.leggauss(points)
    nodes.flags.writeable = False
    weights.flags.writeable = False
    return nodes, weights


def hull_integrals(length_m: float, diameter_m: float, coefficients: np.ndarray,
                   fin_station_m: float, points: int = 400) -> HullIntegrals:
    """Integrate the Gertler hull: volume, centre of volume, Munk and cross-flow integrals."""
    nodes, weights = _gauss_legendre(points)
    powers = np.arange(1, 7)

    def r2(xi):  # (r/d)² at ξ
        return np.sum(coefficients[:, None] * xi[None, :] ** powers[:, None], axis=0)

    def quad(f, a, b):
        x = 0.5 * (b - a) * nodes + 0.5 * (b + a)
        return 0.5 * (b - a) * np.sum(weights * f(x))

    l, d = length_m, diameter_m
    area = lambda xi: math.pi * d**2 * r2(xi)  # noqa: E731
    volume = l * quad(area, 0.0, 1.0)
    cv = l * quad(lambda xi: xi * area(xi), 0.0, 1.0) * l / volume
    xi_f = min(max(fin_station_m / l, 0.0), 1.0)
    area_f = float(area(np.array([xi_f]))[0])
    vol_f = l * quad(area, 0.0, xi_f)
    radius = lambda xi: d * np.sqrt(np.maximum(r2(xi), 0.0))  # noqa: E731
    j1 = l * quad(lambda xi: 2.0 * radius(xi), 0.0, 1.0)
    j2 = l * quad(lambda xi: 2.0 * radius(xi) * (cv - xi * l), 0.0, 1.0)
    grid = np.linspace(0.0, 1.0, 2001)[1:-1]
    return HullIntegrals(volume_m3=volume, cv_from_nose_m=cv, area_at_fins_m2=area_f,
                         volume_ahead_of_fins_m3=vol_f,
                         munk_moment_volume_m3=vol_f - area_f * (xi_f * l - cv),
                         planform_area_m2=j1, planform_moment_m3=j2,
                         min_radius_squared=float(np.min(r2(grid))))


def hull_radius_m(length_m: float, diameter_m: float, coefficients: np.ndarray, station_m: float) -> float:
    """Hull radius at a station measured aft from the nose."""
    xi = station_m / length_m
    r2 = float(sum(a * xi ** (i + 1) for i, a in enumerate(coefficients)))
    return diameter_m * math.sqrt(max(r2, 0.0))


def fin_lift_slope_per_rad(aspect_ratio: float) -> float:
    """Lift-curve slope of a low-aspect-ratio surface, Helmbold's formula 2πA / (2 + √(A² + 4))."""
    return 2.0 * math.pi * aspect_ratio / (2.0 + math.sqrt(aspect_ratio**2 + 4.0))
