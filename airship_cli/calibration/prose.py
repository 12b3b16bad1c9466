"""The numbers the paper-reproduction prose quotes, measured on the current run (no hand-typed figure).

``reference/paper-reproduction-notes.md`` is a template: every number in it is a ``{name:format}`` field
filled from :func:`prose_values` (rows of the comparison, facts it measured, the vehicle file, the paper's
own data), so a recalibration rewrites the prose with the table. Pure functions.
"""

from __future__ import annotations

import math
import re

import numpy as np

from airship_cli import model
from airship_cli.calibration.alternative import (
    alternative_comparison,
    findings_gained,
    findings_lost,
    met_without_flights,
    paper_turn_radius,
    turn_values,
)

DEG = math.pi / 180.0
_FIELD = re.compile(r"\{([A-Za-z0-9_]+)(?::[^{}]*)?\}")


def slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "_", text).strip("_")


def row_values(rows) -> dict[str, float | str]:
    """``<item>__<quantity slug>__paper|ours|error|tolerance|met`` for every row."""
    out: dict[str, float | str] = {}
    for r in rows:
        base = f"{r.item}__{slug(r.quantity)}"
        out.update({f"{base}__paper": r.paper, f"{base}__ours": r.ours, f"{base}__error": r.error,
                    f"{base}__abs_error": abs(r.error), f"{base}__tolerance": r.tolerance,
                    f"{base}__met": "met" if r.met else "not met"})
    return out


def count_values(cmp) -> dict[str, float]:
    """Row counts by the honest method and by the method before issue 17 (our trim at the paper's
    parameter for a Hopf's state rows, 5 % of the range for its location)."""
    rows, facts = cmp.rows, cmp.facts
    hopf_items = {k[: -len("_paper_parameter_met")] for k in facts if k.endswith("_paper_parameter_met")}
    state = [r for r in rows if r.item in hopf_items and not r.quantity.startswith("Hopf at")]
    location = [r for r in rows if r.item in hopf_items and r.quantity.startswith("Hopf at")]
    old_state = sum(facts[f"{item}_paper_parameter_met"] for item in hopf_items)
    old_location = sum(math.isfinite(r.error) and abs(r.error) <= facts[f"{r.item}_range_tolerance"]
                       for r in location)
    met = sum(r.met for r in rows)
    old = met - sum(r.met for r in state) - sum(r.met for r in location) + old_state + old_location
    return {"rows_total": len(rows), "rows_met": met, "rows_met_paper_parameter": old,
            "hopf_state_rows": len(state), "hopf_state_met": sum(r.met for r in state),
            "hopf_state_met_paper_parameter": old_state, "hopf_location_rows": len(location),
            "hopf_location_met": sum(r.met for r in location), "hopf_location_met_range_only": old_location}


def vehicle_values(vehicle) -> dict[str, float]:
    """Constants of the vehicle file and the directional stability C_nβ of the model at the cruise."""
    aero = vehicle.data["aerodynamics"]
    return {"vehicle_fin_cant_deg": aero["fins"]["cant_deg"], "vehicle_fin_efficiency": aero["fins"]["efficiency"],
            "vehicle_tau_e": aero["elevator_effectiveness"], "vehicle_tau_r": aero["rudder_effectiveness"],
            "vehicle_tau_a": aero["aileron_effectiveness"], "vehicle_hull_yaw_damping": aero["hull_yaw_damping"],
            "vehicle_C_l_beta": aero["roll_due_to_sideslip_per_rad"], "vehicle_C_n_beta": _c_n_beta(vehicle)}


def _c_n_beta(vehicle, speed=14.6671, alpha_deg=-0.481, step=1e-5) -> float:
    """∂C_n/∂β [1/rad] of the model at the paper's cruise state (Eq. 40), by a central difference."""

    def c_n(beta):
        x = np.array([speed, alpha_deg * DEG, beta, 0.0, 0.0, 0.0, 0.0, alpha_deg * DEG])
        out = model.outputs(x[:, None], np.zeros((model.N_CONTROLS, 1)), 0.075, vehicle)
        return float(np.asarray(out)[model.OUTPUT_NAMES.index("C_n"), 0])

    return (c_n(step) - c_n(-step)) / (2 * step)


def paper_values(paper: dict) -> dict[str, float]:
    """The paper's own numbers the prose compares (from reference/paper.yaml)."""
    t = paper["trims"]
    turn_h, tight, helix = t["turn_hopf"], t["turn_tight"], t["helix_hopf"]
    ratio = {name: abs(tr["controls"]["aileron_deg"] / tr["states"]["beta_deg"])
             for name, tr in (("turn_tight", tight), ("turn_hopf", turn_h), ("helix_hopf", helix))}
    return {"paper_ratio_da_beta_turn_tight": ratio["turn_tight"], "paper_ratio_da_beta_turn_hopf": ratio["turn_hopf"],
            "paper_ratio_da_beta_helix": ratio["helix_hopf"],
            "paper_turn_d_aileron": tight["controls"]["aileron_deg"] - turn_h["controls"]["aileron_deg"],
            "paper_turn_d_elevator": tight["controls"]["elevator_deg"] - turn_h["controls"]["elevator_deg"],
            "paper_turn_beta": tight["states"]["beta_deg"], "paper_helix_beta": helix["states"]["beta_deg"],
            "paper_tight_rudder": tight["controls"]["rudder_deg"],
            "paper_helix_rudder": helix["controls"]["rudder_deg"],
            "paper_turn_hopf_rudder": turn_h["controls"]["rudder_deg"],
            "paper_turn_hopf_aileron": turn_h["controls"]["aileron_deg"],
            "paper_tight_aileron": tight["controls"]["aileron_deg"],
            "paper_turn_hopf_elevator": turn_h["controls"]["elevator_deg"],
            "paper_tight_elevator": tight["controls"]["elevator_deg"],
            "tolerance_percent": 100 * paper["tolerances"]["relative"],
            "tolerance_angle_deg": paper["tolerances"]["angle_deg"],
            "hopf_range_percent": 100 * paper["tolerances"]["hopf_fraction_of_range"]}


def branch_values(branches: dict) -> dict[str, float]:
    """Ranges along our turn and level branches, and the trims stable only at fixed density."""
    out: dict[str, float] = {}
    turn = branches.get("level_turn")
    if turn is not None:
        for name in ("aileron", "rudder"):
            values = turn.column(name)[0] / DEG
            out[f"turn_{name}_min"], out[f"turn_{name}_max"] = float(np.min(values)), float(np.max(values))
        lead = np.max(turn.eigenvalues_altitude.real, axis=1)[np.asarray(turn.stable, bool)] \
            if turn.has_altitude_mode and np.any(turn.stable) else np.array([math.nan])
        out["turn_altitude_mode_min"], out["turn_altitude_mode_max"] = float(np.min(lead)), float(np.max(lead))
    level = branches.get("straight_level")
    if level is not None:
        top = int(np.argmax(level.parameter))
        out["level_elevator_max"] = float(level.parameter[top] / DEG)
        out["level_throttle_at_elevator_max"] = float(level.column("throttle")[0][top])
    for name, branch in branches.items():
        out[f"{name}_stable"] = int(np.sum(branch.stable))
        out[f"{name}_fixed_density_only"] = int(np.sum(branch.stable_fixed_density_only))
    return out


def prose_values(cmp, paper: dict, vehicle) -> dict[str, float | str]:
    return {**row_values(cmp.rows), **count_values(cmp), **vehicle_values(vehicle), **paper_values(paper),
            **branch_values(cmp.branches), **cmp.facts, **alternative_values(cmp, paper)}


def alternative_values(cmp, paper: dict) -> dict[str, float | str]:
    """``fins__<row>`` for every row of the alternative, its counts beside the default's (both without the
    flights), the turn-branch measures of both (``fins_turn_…``, ``default_turn_…``) and the findings lost."""
    alt = alternative_comparison(cmp)
    out: dict[str, float | str] = {f"fins__{k}": v for k, v in row_values(alt.rows).items()}
    out["fins_rows_met"], out["fins_rows_total"] = met_without_flights(alt)
    out["default_rows_met_without_flights"], out["default_rows_total_without_flights"] = met_without_flights(cmp)
    for prefix, c in (("fins_", alt), ("default_", cmp)):
        if "level_turn" in c.branches:
            out.update(turn_values(c.branches["level_turn"], paper, prefix))
    out["paper_turn_R_at_hopf"] = paper_turn_radius(paper["trims"]["turn_hopf"])
    out["paper_turn_R_at_tight"] = paper_turn_radius(paper["trims"]["turn_tight"])
    out["fins_findings_lost"] = findings_lost(cmp, alt, paper)
    out["fins_findings_gained"] = findings_gained(cmp, alt, paper)
    fins = alt.vehicle.data["aerodynamics"]["fins"]
    out.update({"fins_stall_deg": fins["stall_deg"], "fins_cant_deg": fins["cant_deg"],
                "fins_efficiency": fins["efficiency"],
                "fins_interference_factor": alt.vehicle.params.fin_upwash,
                "fins_C_n_beta": vehicle_values(alt.vehicle)["vehicle_C_n_beta"]})
    return out


def fields(template: str) -> set[str]:
    return set(_FIELD.findall(template))


def render(template: str, values: dict) -> str:
    """The template with every field filled (KeyError names a field no value exists for)."""
    missing = fields(template) - set(values)
    if missing:
        raise KeyError(f"the notes template names unknown values: {', '.join(sorted(missing))}")
    return template.format_map(values)
