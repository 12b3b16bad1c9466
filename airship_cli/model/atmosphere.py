"""US Standard Atmosphere 1976 (= ISA below 32 km), 0 to 86 km geometric altitude, and its inverse.

All functions are vectorised over numpy arrays and take/return SI units. The formulas of one point are
:func:`isa_point`, compiled on first use (so that importing the constants loads no compiler):
the simulator's :func:`isa_density` and the loop of :func:`isa` over arrays. Altitudes are *geometric*
(height above mean sea level, as in the standard's tables); :func:`geopotential_altitude` converts.
Out-of-range inputs raise ``ValueError``.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from airship_cli.kernels.loader import kernel
from airship_cli.kernels.marks import jitable

G0_MPS2 = 9.80665
R_AIR_JPKGK = 8.31432 / 0.0289644          # US76 R*/M0 = 287.0531 J/(kg K)
EARTH_RADIUS_M = 6_356_766.0
# base geopotential altitude [m], base temperature [K], lapse rate [K/m]
_H_BASE = np.array([0.0, 11_000.0, 20_000.0, 32_000.0, 47_000.0, 51_000.0, 71_000.0])
_LAPSE = np.array([-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3])
_H_TOP = 84_852.0
MIN_ALTITUDE_M = -1_000.0
MAX_ALTITUDE_M = 86_000.0


def _bases() -> tuple[np.ndarray, np.ndarray]:
    t_base = [288.15]
    p_base = [101_325.0]
    for i in range(len(_H_BASE) - 1):
        dh = _H_BASE[i + 1] - _H_BASE[i]
        t, p, lapse = t_base[i], p_base[i], _LAPSE[i]
        if lapse == 0.0:
            p_next = p * np.exp(-G0_MPS2 * dh / (R_AIR_JPKGK * t))
        else:
            p_next = p * ((t + lapse * dh) / t) ** (-G0_MPS2 / (R_AIR_JPKGK * lapse))
        t_base.append(t + lapse * dh)
        p_base.append(p_next)
    return np.array(t_base), np.array(p_base)


_T_BASE, _P_BASE = _bases()
_RHO_BASE = _P_BASE / (R_AIR_JPKGK * _T_BASE)


def geopotential_altitude(altitude_m):
    """Geopotential altitude [m] of a geometric altitude [m]."""
    z = np.asarray(altitude_m, dtype=float)
    return EARTH_RADIUS_M * z / (EARTH_RADIUS_M + z)


def geometric_altitude(geopotential_m):
    """Geometric altitude [m] of a geopotential altitude [m]."""
    h = np.asarray(geopotential_m, dtype=float)
    return EARTH_RADIUS_M * h / (EARTH_RADIUS_M - h)


@jitable
def isa_point(altitude_m):
    """(temperature [K], pressure [Pa], density [kg/m^3]) at one geometric altitude [m] (no range check)."""
    h = EARTH_RADIUS_M * altitude_m / (EARTH_RADIUS_M + altitude_m)
    i = 0
    for k in range(1, _H_BASE.size):
        if h >= _H_BASE[k]:
            i = k
    lapse, t_b, p_b, dh = _LAPSE[i], _T_BASE[i], _P_BASE[i], h - _H_BASE[i]
    temperature = t_b + lapse * dh
    if lapse == 0.0:
        pressure = p_b * np.exp(-G0_MPS2 * dh / (R_AIR_JPKGK * t_b))
    else:
        pressure = p_b * (temperature / t_b) ** (-G0_MPS2 / (R_AIR_JPKGK * lapse))
    return temperature, pressure, pressure / (R_AIR_JPKGK * temperature)


def _isa_points(z, out):
    for j in range(z.size):
        out[0, j], out[1, j], out[2, j] = isa_point(z[j])


def _density_point(altitude_m):
    return isa_point(altitude_m)[2]


@cache
def compiled():
    """(density of one altitude, the (3, n) loop over altitudes), compiled (ahead of time, or by numba
    with its on-disk cache) on first use."""
    return kernel(_density_point), kernel(_isa_points)


def isa_density(altitude_m: float) -> float:
    """Density [kg/m^3] at one geometric altitude [m] (compiled; no range check: the simulator's)."""
    return compiled()[0](altitude_m)


def isa(altitude_m):
    """Temperature [K], pressure [Pa] and density [kg/m^3] at geometric altitude(s) [m]."""
    z = np.asarray(altitude_m, dtype=float)
    if np.any(~np.isfinite(z)) or np.any(z < MIN_ALTITUDE_M) or np.any(z > MAX_ALTITUDE_M):
        raise ValueError(f"altitude outside {MIN_ALTITUDE_M:g} .. {MAX_ALTITUDE_M:g} m")
    out = np.empty((3, z.size))
    compiled()[1](np.ascontiguousarray(z).reshape(-1), out)
    temperature, pressure, density = (row.reshape(z.shape) for row in out)
    return temperature, pressure, density


def density_from_altitude(altitude_m):
    """Density [kg/m^3] at geometric altitude(s) [m]."""
    return isa(altitude_m)[2]


def altitude_from_density(density_kgpm3):
    """Geometric altitude [m] at which the standard atmosphere has the given density (the inverse)."""
    rho = np.asarray(density_kgpm3, dtype=float)
    rho_min = float(isa(MAX_ALTITUDE_M)[2])
    rho_max = float(isa(MIN_ALTITUDE_M)[2])
    if np.any(~np.isfinite(rho)) or np.any(rho < rho_min) or np.any(rho > rho_max):
        raise ValueError(f"density outside {rho_min:.3g} .. {rho_max:.4g} kg/m^3")
    # layer: density decreases with altitude, so search the reversed base densities
    i = len(_RHO_BASE) - np.searchsorted(_RHO_BASE[::-1], rho, side="left")
    i = np.clip(i, 0, len(_RHO_BASE) - 1)
    i = np.where((i > 0) & (rho >= _RHO_BASE[np.clip(i, 0, None)]), i - 1, i)
    lapse, t_b, rho_b, h_b = _LAPSE[i], _T_BASE[i], _RHO_BASE[i], _H_BASE[i]
    iso = lapse == 0.0
    safe_lapse = np.where(iso, 1.0, lapse)
    exponent = -G0_MPS2 / (R_AIR_JPKGK * safe_lapse) - 1.0
    temperature = t_b * (rho / rho_b) ** (1.0 / exponent)
    h_grad = h_b + (temperature - t_b) / safe_lapse
    h_iso = h_b - R_AIR_JPKGK * t_b * np.log(rho / rho_b) / G0_MPS2
    h = np.where(iso, h_iso, h_grad)
    return geometric_altitude(np.minimum(h, _H_TOP))
