"""Scenario values checked against the model's domains at validation (exit 2 at the key, in the key's
unit), not after a run that finds no trim: altitudes and densities of the standard atmosphere
(:mod:`airship_cli.model.atmosphere`), controls within their ``domain`` (surfaces ±90°, the tilt ±180°:
:mod:`airship_cli.model.domain`)."""

from __future__ import annotations

import math

from airship_cli.model.atmosphere import MAX_ALTITUDE_M, MIN_ALTITUDE_M, density_from_altitude
from airship_cli.model.names import control
from airship_cli.yamlio import KeyPath


def _given(key: str, values) -> str:
    if len(values) == 1:
        return f"{key} = {values[0]:g} lies outside"
    return f"the range [{', '.join(f'{v:g}' for v in values)}] of {key} leaves"


def check_altitudes(path: KeyPath, key: str, values, factor: float, check) -> None:
    """Altitudes (in the unit of ``key``, ``factor`` to m) must lie in the atmosphere model's range."""
    if all(MIN_ALTITUDE_M <= v * factor <= MAX_ALTITUDE_M for v in values):
        return
    unit = key.rpartition("_")[2]
    raise check.fail(path, f"{_given(key, values)} the standard atmosphere: expected {MIN_ALTITUDE_M / factor:g} "
                     f"to {MAX_ALTITUDE_M / factor:g} {unit}")


def density_range() -> tuple[float, float]:
    """(least, largest) density of the standard atmosphere model (kg/m³): at its top and bottom altitude."""
    return float(density_from_altitude(MAX_ALTITUDE_M)), float(density_from_altitude(MIN_ALTITUDE_M))


def check_densities(path: KeyPath, key: str, values, factor: float, unit: str, check) -> None:
    """Densities (in the unit of ``key``: ``factor`` to kg/m³, ``unit`` its label) must be ones of the
    standard atmosphere (the same model whose altitudes are -1 to 86 km)."""
    low, high = density_range()
    if all(low <= v * factor <= high for v in values):
        return
    raise check.fail(path, f"{_given(key, values)} the densities of the standard atmosphere: expected "
                     f"{low / factor:.4g} to {high / factor:.4g} {unit} (altitudes {MIN_ALTITUDE_M / 1000:g} to "
                     f"{MAX_ALTITUDE_M / 1000:g} km)")


def check_control_domain(path: KeyPath, key: str, name: str, values, factor: float, unit: str, check) -> None:
    """Values of control ``name`` (in the unit of ``key``) within its domain, the bound included (surfaces
    ±90°, the tilt ±180°); a control without a domain (the throttle) takes any value here."""
    domain = control(name).domain
    if domain is None or all(abs(v * factor) <= domain for v in values):
        return
    what = "a surface deflection" if domain < math.pi else "the thrust tilt"
    raise check.fail(path, f"{_given(key, values)} the model's domain: expected {-domain / factor:g} to "
                     f"{domain / factor:g} {unit} ({what} within ±{math.degrees(domain):g}°: "
                     "airship_cli/model/domain.py)")
