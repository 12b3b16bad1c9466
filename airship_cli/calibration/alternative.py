"""The alternative vehicle of the paper comparison: the stalling fin-by-fin tail (issue 17 item 3).

``vehicles/stratospheric_gertler_fins.yaml`` is compared row by row like the default (without the open-loop
flights, whose scenarios fly the shipped vehicle); these are the measures the notes quote for it beside the
default's (assembled by :func:`airship_cli.calibration.prose.alternative_values`), every one measured on the
run. Pure functions (one comparison run, cached on the default's
:class:`~airship_cli.calibration.paper.Comparison`).
"""

from __future__ import annotations

import math

import numpy as np

from airship_cli.calibration.paper import compare
from airship_cli.model import load_vehicle

ALTERNATIVE_VEHICLE = "stratospheric_gertler_fins"
FLIGHT_ITEMS = ("simulated_turn_radius", "helical_climb_excursion")     # rows only the default can have
DEG = math.pi / 180.0


def alternative_comparison(cmp):
    """The comparison of the alternative vehicle (run once, kept on ``cmp``)."""
    alt = getattr(cmp, "alternative", None)
    if alt is None:
        alt = compare(vehicle=load_vehicle(ALTERNATIVE_VEHICLE), simulate=False)
        cmp.alternative = alt
    return alt


def turn_radius_at(branch, elevator_deg: float) -> float:
    """|R| [m] on the level-turn branch at an elevator angle (linear between the two nearest trims)."""
    de = branch.column("elevator")[0] / DEG
    radius = np.abs(branch.column("turn_radius")[0])
    order = np.argsort(de)
    if not de[order[0]] <= elevator_deg <= de[order[-1]]:
        return math.nan
    return float(np.interp(elevator_deg, de[order], radius[order]))


def turn_values(branch, paper: dict, prefix: str) -> dict[str, float | str]:
    """R at our turn Hopf and at the paper's tight-turn elevator; rudder and aileron ranges; where the
    rudder saturates."""
    hopfs = [sp for sp in branch.special_points if sp.kind == "H"]
    tight = paper["trims"]["turn_tight"]["at"]["elevator_deg"]
    hopf_de = hopfs[0].parameter / DEG if hopfs else math.nan
    rudder = branch.column("rudder")[0] / DEG
    aileron = branch.column("aileron")[0] / DEG
    sat = [sp for sp in branch.special_points if sp.kind == "SAT" and sp.name.startswith("rudder")]
    saturation = (f"at δe {sat[0].parameter / DEG:.1f}°" if sat
                  else f"nowhere on the branch (δr within ±{np.max(np.abs(rudder)):.1f}°)")
    return {f"{prefix}turn_R_at_hopf": turn_radius_at(branch, hopf_de) if hopfs else math.nan,
            f"{prefix}turn_hopf_elevator": hopf_de, f"{prefix}turn_R_at_tight": turn_radius_at(branch, tight),
            f"{prefix}turn_rudder_min": float(np.min(rudder)), f"{prefix}turn_rudder_max": float(np.max(rudder)),
            f"{prefix}turn_aileron_min": float(np.min(aileron)), f"{prefix}turn_aileron_max": float(np.max(aileron)),
            f"{prefix}rudder_saturation": saturation}


def paper_turn_radius(trim: dict) -> float:
    """The paper's horizontal turn radius V cos γ / ψ̇ of a level-turn trim (γ = φ = 0: ψ̇ = r / cos θ)."""
    states = trim["states"]
    psi_dot = states["r_degps"] * DEG / math.cos(states["theta_deg"] * DEG)
    return states["V_mps"] / abs(psi_dot)


def met_without_flights(cmp) -> tuple[int, int]:
    rows = [r for r in cmp.rows if r.item not in FLIGHT_ITEMS]
    return sum(r.met for r in rows), len(rows)


def findings_lost(cmp, alt, paper: dict) -> str:
    """The qualitative findings' rows the default meets and the alternative does not ("none" if none)."""
    findings = set(paper["findings"]) - set(FLIGHT_ITEMS)
    met_alt = {(r.item, r.quantity) for r in alt.rows if r.met}
    lost = [f"{r.item} ({r.quantity})" for r in cmp.rows
            if r.item in findings and r.met and (r.item, r.quantity) not in met_alt]
    return "; ".join(lost) if lost else "none"


def findings_gained(cmp, alt, paper: dict) -> str:
    """The findings' rows the alternative meets and the default does not: the lost ones, seen from the other side."""
    return findings_lost(alt, cmp, paper)
