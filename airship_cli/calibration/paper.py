"""The paper-reproduction comparison: every number of ``reference/paper.yaml`` against our runs.

:func:`compare` solves the published trims with the shipped scenarios (the same constrained solver as
``airship continue``), continues the paper's branches for the Hopf locations and the findings, and
returns rows (published value, ours, error, tolerance, met) that :mod:`.report` writes out and the
drift test re-checks. Nothing here prints.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from airship_cli.calibration.solve import TargetSolver
from airship_cli.calibration.targets import targets_from_text
from airship_cli.maneuver import designed_points, run_continuation
from airship_cli.maneuver.result import NO_MARGIN
from airship_cli.model import load_vehicle
from airship_cli.model.atmosphere import altitude_from_density
from airship_cli.resources import REPO_DIR, scenarios_dir
from airship_cli.scenario import scenario_from_text
from airship_cli.scenario.names import airship_names
from airship_cli.units import split_key

PAPER_FILE = REPO_DIR / "reference" / "paper.yaml"
DEG = math.pi / 180.0


@dataclass(frozen=True)
class Row:
    item: str           # trim or finding id
    where: str          # equations / section
    role: str           # calibration or held_out
    quantity: str       # unit-suffixed key
    paper: float
    ours: float
    error: float        # ours − paper (user units)
    tolerance: float    # allowed |error| (user units)
    met: bool
    note: str = ""


@dataclass
class Comparison:
    rows: list[Row] = field(default_factory=list)
    branches: dict[str, Any] = field(default_factory=dict)     # scenario name -> TrimBranch
    notes: dict[str, str] = field(default_factory=dict)
    facts: dict[str, float] = field(default_factory=dict)      # measured numbers the report's prose quotes
    vehicle: Any = None                                          # the vehicle compared
    alternative: Any = None      # the alternative vehicle's Comparison (calibration/alternative.py), on demand


def load_paper(path: Path = PAPER_FILE) -> dict:
    return yaml.safe_load(Path(path).read_text(encoding="utf-8"))


def _tolerance(key: str, value: float, tol: dict) -> float:
    if key.endswith("_deg"):
        return float(tol["angle_deg"])
    if key.endswith("_degps"):
        return max(float(tol["relative"]) * abs(value), float(tol["rate_degps"]))
    return float(tol["relative"]) * abs(value)


def _unit(key: str) -> tuple[str, float]:
    names = airship_names()
    parsed = split_key(key, {**names.states, **names.controls, **names.outputs})
    if parsed is None:
        raise KeyError(key)
    return parsed[0], parsed[1].to_si


def _target(name: str, scenario: str, at: dict, vehicle):
    text = yaml.safe_dump({"name": "paper", "targets": [
        {"name": name, "kind": "trim", "scenario": str(scenarios_dir() / f"{scenario}.yaml"), "at": at,
         "stable": True}]})
    return targets_from_text(text, "paper.yaml", REPO_DIR).targets[0]


def _branch(scenario: str, vehicle, cache: dict):
    if scenario in cache:
        return cache[scenario]
    path = scenarios_dir() / f"{scenario}.yaml"
    sc = scenario_from_text(path.read_text(encoding="utf-8"), str(path), path.parent, vehicle=vehicle)
    cache[scenario] = run_continuation(sc).branches["main"]
    cache[scenario + ":scenario"] = sc
    return cache[scenario]


def _add(cmp: Comparison, item, where, role, key, paper, ours, tol, note="", bound=None):
    err = ours - paper if math.isfinite(ours) else math.nan
    if bound == "upper":
        met = math.isfinite(ours) and ours <= paper
    else:
        met = math.isfinite(err) and abs(err) <= tol
    cmp.rows.append(Row(item, where, role, key, float(paper), float(ours), float(err), float(tol), bool(met),
                        note))


def _hopfs(branch):
    return [sp for sp in branch.special_points if sp.kind == "H"]


def compare(vehicle=None, simulate: bool = True, paper: dict | None = None) -> Comparison:
    """All rows of the comparison for ``vehicle`` (default: the shipped default vehicle).

    The open-loop flights (``simulate``) fly the shipped simulation scenarios, which name the shipped
    vehicle: they run only for the default, and a note says so for any other vehicle."""
    paper = paper or load_paper()
    shipped = vehicle is None
    vehicle = vehicle or load_vehicle("stratospheric_gertler")
    tol = paper["tolerances"]
    cmp = Comparison(vehicle=vehicle)
    cache: dict = {}
    solver = TargetSolver()
    for name, t in paper["trims"].items():
        if t.get("hopf"):
            _hopf_rows(cmp, name, t, vehicle, cache, tol)
            _paper_parameter_method(cmp, name, t, solver, vehicle, tol)
        else:
            _trim_rows(cmp, name, t, solver, vehicle, tol)
    _findings(cmp, paper, vehicle, cache)
    if simulate and shipped:
        _simulations(cmp, paper, vehicle)
    elif simulate:
        cmp.notes["simulation"] = "open-loop flights not run: their scenarios fly the shipped vehicle"
    cmp.branches = {k: v for k, v in cache.items() if not k.endswith(":scenario")}
    return cmp


def _trim_rows(cmp: Comparison, name: str, t: dict, solver, vehicle, tol: dict) -> None:
    """A published trim solved at the paper's parameter value: every state and control, and stability."""
    where, role = f"Eqs. {t['equations']}", t["role"]
    sol = solver.trim(_target(name, t["scenario"], t["at"], vehicle), vehicle)
    (at_key, _), = t["at"].items()
    for key, value in _compared(t, at_key).items():
        qname, to_si = _unit(key)
        ours = sol.value(qname) / to_si if sol is not None else math.nan
        _add(cmp, name, where, role, key, value, ours, _tolerance(key, value, tol))
    if t.get("stable") is not None:
        lead = float(np.max(sol.eigenvalues.real)) if sol is not None else math.nan
        _add(cmp, name, where, role, "stable (max Re λ ≤ 0) [1/s]", 0.0, lead, 0.0,
             note="all 8 eigenvalues of ∂f/∂x", bound="upper")


def _compared(t: dict, at_key: str) -> dict:
    """The published states and controls of a trim except its parameter (a row of its own)."""
    return {k: v for k, v in {**t["states"], **t["controls"]}.items() if k != at_key}


def _hopf_rows(cmp: Comparison, name: str, t: dict, vehicle, cache: dict, tol: dict) -> None:
    """A published Hopf point: the state at OUR located Hopf against the paper's Hopf state, and the
    location separately, within 5 % of the range or the slope tolerance, whichever is tighter."""
    where, role = f"Eqs. {t['equations']}", t["role"]
    (at_key, at_value), = t["at"].items()
    branch = _branch(t["scenario"], vehicle, cache)
    sc = cache[t["scenario"] + ":scenario"]
    to_user = 1.0 / sc.parameter.quantity.unit.to_si
    hs = _hopfs(branch)
    best = min(hs, key=lambda sp: abs(sp.parameter * to_user - at_value)) if hs else None
    compared = _compared(t, at_key)
    for key, value in compared.items():
        qname, to_si = _unit(key)
        ours = _point_value(branch, best, qname) / to_si if best is not None else math.nan
        _add(cmp, name, where, role, key, value, ours, _tolerance(key, value, tol), note="at our Hopf")
    range_tol = float(tol["hopf_fraction_of_range"]) * (sc.parameter.maximum - sc.parameter.minimum) * to_user
    cmp.facts[f"{name}_range_tolerance"] = range_tol
    if best is None:
        lo, hi = float(np.min(branch.parameter)) * to_user, float(np.max(branch.parameter)) * to_user
        _add(cmp, name, where, role, f"Hopf at {at_key}", at_value, math.nan, range_tol,
             note=f"no Hopf on the branch ({lo:.4g} … {hi:.4g})")
        return
    slope_tol, binding = slope_tolerance(branch, best, compared, tol, to_user)
    cmp.facts[f"{name}_slope_tolerance"] = slope_tol
    location_tol = min(range_tol, slope_tol)
    why = (f"slope: {binding} moves by its tolerance over ±{slope_tol:.3g}" if slope_tol < range_tol
           else f"5 % of the range ({binding} allows ±{slope_tol:.3g})")
    _add(cmp, name, where, role, f"Hopf at {at_key}", at_value, best.parameter * to_user, location_tol,
         note=f"{len(hs)} Hopf point(s) on the branch; tolerance {why}")


def _paper_parameter_method(cmp: Comparison, name: str, t: dict, solver, vehicle, tol: dict) -> None:
    """For the record (not rows): how many of a Hopf's state rows the method before issue 17 met, which
    read our trim at the paper's parameter value instead of our Hopf (facts ``<name>_paper_parameter_*``)."""
    sol = solver.trim(_target(name, t["scenario"], t["at"], vehicle), vehicle)
    (at_key, _), = t["at"].items()
    met = 0
    for key, value in _compared(t, at_key).items():
        qname, to_si = _unit(key)
        ours = sol.value(qname) / to_si if sol is not None else math.nan
        met += int(math.isfinite(ours) and abs(ours - value) <= _tolerance(key, value, tol))
    cmp.facts[f"{name}_paper_parameter_met"] = float(met)
    cmp.facts[f"{name}_paper_parameter_rows"] = float(len(_compared(t, at_key)))


def _point_value(branch, point, name: str) -> float:
    for names, data in ((branch.state_names, point.states), (branch.control_names, point.controls),
                        (branch.output_names, point.outputs)):
        if name in names:
            return float(data[names.index(name)])
    raise KeyError(name)


def slope_tolerance(branch, point, compared: dict, tol: dict, to_user: float) -> tuple[float, str]:
    """The largest parameter error (user units) that keeps every compared quantity within its own
    tolerance, from the branch's slopes at the point: min over q of tol_q / |dq/dλ|; and that q."""
    i = int(np.argmin(np.abs(branch.parameter - point.parameter)))
    lo, hi = max(i - 1, 0), min(i + 1, len(branch) - 1)
    d_lam = (branch.parameter[hi] - branch.parameter[lo]) * to_user
    best, binding = math.inf, "no compared quantity"
    if d_lam == 0.0:
        return best, binding
    for key, value in compared.items():
        qname, to_si = _unit(key)
        column = branch.column(qname)[0]
        slope = abs(float(column[hi] - column[lo]) / to_si / d_lam)
        if slope > 0.0 and _tolerance(key, value, tol) / slope < best:
            best, binding = _tolerance(key, value, tol) / slope, key
    return best, binding


def _column(branch, name):
    return branch.column(name)[0]


def _findings(cmp: Comparison, paper: dict, vehicle, cache: dict) -> None:
    f = paper["findings"]
    tol = paper["tolerances"]
    level = _branch("straight_level", vehicle, cache)
    picks = {d.label: d for d in designed_points(level, margin=NO_MARGIN)}   # the paper's: stable, no margin
    for item, label in (("min_energy_level", "minimum energy"), ("min_time_level", "minimum time")):
        spec = f[item]
        d = picks.get(label)
        for key, value in spec["values"].items():
            qname, to_si = _unit(key)
            ours = float(_column(level, qname)[d.index]) / to_si if d is not None else math.nan
            _add(cmp, item, spec["where"], spec["role"], key, value, ours, _tolerance(key, value, tol),
                 note=f"{label} among the stable feasible trims (the paper's criterion: no damping margin)")
    spec = f["level_stability"]
    stable = np.asarray(level.stable, bool)
    de = _column(level, "elevator") / DEG
    hs = _hopfs(level)
    slow_stable = bool(np.all(stable[de > (hs[0].parameter / DEG + 0.05)])) if hs else bool(np.all(stable))
    _add(cmp, "level_stability", spec["where"], spec["role"], "stable above the Hopf elevator (1 = yes)", 1.0,
         float(slow_stable and bool(hs)), 0.0, note=f"{len(hs)} Hopf point(s)")
    # the turn
    turn = _branch("level_turn", vehicle, cache)
    ok = np.asarray(turn.stable, bool) & np.asarray(turn.feasible, bool)
    rate = np.abs(_column(turn, "turn_rate")) / DEG
    radius = np.abs(_column(turn, "turn_radius"))
    de_t = _column(turn, "elevator") / DEG
    spec = f["turn_performance"]
    pool = ok if ok.any() else np.asarray(turn.feasible, bool)
    note = "stable feasible trims" if ok.any() else "NO stable feasible trim: feasible trims used"
    i_rate = int(np.nanargmax(np.where(pool, rate, np.nan))) if pool.any() else None
    i_rad = int(np.nanargmin(np.where(pool, radius, np.nan))) if pool.any() else None
    approx = 0.10   # "approximately": 10 % (the goal's 5 % on a number the paper rounds)
    want = spec["values"]
    _add(cmp, "turn_performance", spec["where"], spec["role"], "turn_rate_degps", want["turn_rate_degps"],
         rate[i_rate] if i_rate is not None else math.nan, approx * want["turn_rate_degps"], note=note)
    _add(cmp, "turn_performance", spec["where"], spec["role"], "turn_radius_m", want["turn_radius_m"],
         radius[i_rad] if i_rad is not None else math.nan, approx * want["turn_radius_m"], note=note)
    _add(cmp, "turn_performance", spec["where"], spec["role"], "elevator_deg (tightest turn)", want["elevator_deg"],
         de_t[i_rad] if i_rad is not None else math.nan, 2.0, note=note)
    spec = f["turn_rudder_saturation"]
    sat = [sp for sp in turn.special_points if sp.kind == "SAT" and sp.name.startswith("rudder")]
    _add(cmp, "turn_rudder_saturation", spec["where"], spec["role"], "elevator_deg at |δr| = 30°",
         spec["values"]["elevator_deg"],
         sat[0].parameter / DEG if sat else math.nan, 2.0,
         note="" if sat else f"|δr| ≤ {np.max(np.abs(_column(turn, 'rudder'))) / DEG:.1f}° on the branch")
    spec = f["turn_hopf_infeasible"]
    th = _hopfs(turn)
    eta_h = float(th[0].controls[0]) if th else math.nan
    eta_paper = paper["trims"]["turn_hopf"]["controls"]["throttle"]
    _add(cmp, "turn_hopf_infeasible", spec["where"], spec["role"], "throttle at the turn Hopf > 1", eta_paper,
         eta_h, tol["relative"] * eta_paper, note=f"the paper: η = {eta_paper:g}, more than full throttle")
    feasible_stable = bool(np.all(np.asarray(turn.stable)[np.asarray(turn.feasible, bool)])) \
        if np.any(turn.feasible) else False
    _add(cmp, "turn_hopf_infeasible", spec["where"], spec["role"], "every feasible turn trim stable (1 = yes)",
         1.0, float(feasible_stable), 0.0)
    # the climbs
    spec = f["climb_instability"]
    for scen in ("ascend_min_time", "ascend_helical"):
        br = _branch(scen, vehicle, cache)
        hs = _hopfs(br)
        want = spec["values"]
        rho = min((sp.parameter for sp in hs), key=lambda r: abs(r - want["density_kgpm3"])) if hs else math.nan
        p = cache[scen + ":scenario"].parameter
        _add(cmp, "climb_instability", spec["where"], spec["role"], f"{scen}: Hopf density_kgpm3",
             want["density_kgpm3"], rho, float(tol["hopf_fraction_of_range"]) * (p.maximum - p.minimum))
        alt = float(altitude_from_density(rho)) if math.isfinite(rho) else math.nan
        _add(cmp, "climb_instability", spec["where"], spec["role"], f"{scen}: Hopf altitude_m", want["altitude_m"],
             alt, tol["relative"] * want["altitude_m"], note="ISA altitude of the density")
    spec = f["speed_climb_throttle"]
    br = _branch("ascend_speed", vehicle, cache)
    sat = [sp for sp in br.special_points if sp.kind == "SAT" and sp.name == "throttle_max"]
    rho_sat = spec["values"]["density_kgpm3"]
    _add(cmp, "speed_climb_throttle", spec["where"], spec["role"], "density_kgpm3 where η = 1", rho_sat,
         sat[0].parameter if sat else math.nan, tol["relative"] * rho_sat, note=f"the paper: 'above {rho_sat:g}'")
    spec = f["speed_climb_feasible"]
    feasible = np.asarray(br.feasible, bool)
    lowest = float(np.min(br.parameter[feasible])) if feasible.any() else math.nan
    rho_low = spec["values"]["density_kgpm3"]
    _add(cmp, "speed_climb_feasible", spec["where"], spec["role"], "lowest feasible density_kgpm3", rho_low,
         lowest, tol["relative"] * rho_low, note="every control within its limits on the V = 13.5 m/s, γ = 3° branch")
    spec = f["bank_and_skid_authority"]
    bank, skid = _authority(vehicle)
    note = "largest on the stable trims, {} continued to ±30° with the other controls at the cruise trim"
    want = spec["values"]
    _add(cmp, "bank_and_skid_authority", spec["where"], spec["role"], "phi_deg at full aileron", want["phi_deg"],
         bank, 1.0,
         note=note.format("δa"))
    _add(cmp, "bank_and_skid_authority", spec["where"], spec["role"], "beta_deg at full rudder", want["beta_deg"],
         skid, 3.0,
         note=note.format("δr"))


def _authority(vehicle) -> tuple[float, float]:
    """Largest |φ| (aileron) and |β| (rudder) of the paper's "standard bifurcation analysis": the one
    surface continued over ±30° with every other control at the cruise trim (Eqs. 40-41), no
    constraint; the largest value on the stable segment of trims through zero deflection."""
    return (_largest_on_stable_segment(vehicle, "aileron", "phi"),
            _largest_on_stable_segment(vehicle, "rudder", "beta"))


def _largest_on_stable_segment(vehicle, surface: str, state: str) -> float:
    controls = {"tilt_deg": 0.0, "throttle": 0.1913, "elevator_deg": 1.3145, "aileron_deg": 0.0,
                "rudder_deg": 0.0}
    controls.pop(f"{surface}_deg")
    text = yaml.safe_dump({
        "name": f"{surface}_authority", "vehicle": "stratospheric_gertler",
        "condition": {"density_kgpm3": 0.075, "controls": controls},
        "continuation": {"parameter": f"{surface}_deg", "start": 0.0, "range": [-30.0, 30.0],
                         "direction": "both", "step": {"initial": 0.01, "min": 1.0e-7, "max": 0.05},
                         "max_points": 800}}, sort_keys=False)
    sc = scenario_from_text(text, f"{surface}_authority", REPO_DIR, vehicle=vehicle)
    branch = run_continuation(sc).branches["main"]
    deflection, values = np.abs(branch.parameter), np.abs(_column(branch, state))
    stable = np.asarray(branch.stable, bool)
    i = int(np.argmin(deflection + 10.0 * values))          # the trim at zero deflection
    if not stable[i]:
        return math.nan
    lo, hi = i, i
    while lo > 0 and stable[lo - 1]:
        lo -= 1
    while hi + 1 < stable.size and stable[hi + 1]:
        hi += 1
    return float(np.max(values[lo:hi + 1])) / DEG


def _simulations(cmp: Comparison, paper: dict, vehicle) -> None:
    """Paper Sect. 5 with the shipped simulation scenarios (level_to_turn, ascend)."""
    f = paper["findings"]
    try:
        from airship_cli.simulation.loader import load_simulation
        from airship_cli.simulation.run import run_simulation
    except ImportError as exc:      # pragma: no cover - the simulator is optional here
        cmp.notes["simulation"] = f"simulation not available: {exc}"
        return
    spec = f["simulated_turn_radius"]
    try:
        run = _first_run(run_simulation(load_simulation(scenarios_dir() / "level_to_turn.yaml")))
        t, y = run.time, run.states
        turn = t >= 500.0 + 600.0
        radius = _circle_radius(y[turn, 9], y[turn, 10]) if turn.sum() > 10 else math.nan
        level = t <= 500.0
        dist = float(np.hypot(y[level, 9][-1] - y[0, 9], y[level, 10][-1] - y[0, 10]))
    except Exception as exc:  # noqa: BLE001 - report, do not crash the comparison
        radius = dist = math.nan
        cmp.notes["level_to_turn"] = f"simulation failed: {exc}"
    want = spec["values"]
    _add(cmp, "simulated_turn_radius", spec["where"], spec["role"], "turn_radius_m", want["turn_radius_m"], radius,
         0.05 * want["turn_radius_m"],
         note="circle fit of the last 900 s of the open-loop turn")
    _add(cmp, "simulated_turn_radius", spec["where"], spec["role"], "distance_m in the first 500 s",
         want["distance_m"], dist, 0.05 * want["distance_m"])
    spec = f["helical_climb_excursion"]
    try:
        run = _first_run(run_simulation(load_simulation(scenarios_dir() / "ascend.yaml")))
        y = run.states
        helix = -y[:, 11] <= 16500.0
        dx, dy = y[helix, 9] - y[0, 9], y[helix, 10] - y[0, 10]
        excursion = float(np.max(np.hypot(dx, dy)))
    except Exception as exc:  # noqa: BLE001
        excursion = math.nan
        cmp.notes["ascend"] = f"simulation failed: {exc}"
    _add(cmp, "helical_climb_excursion", spec["where"], spec["role"], "lateral_excursion_m (max)",
         spec["values"]["lateral_excursion_m"],
         excursion, 0.0, note="largest horizontal distance from the start during the helical phase",
         bound="upper")


def _first_run(result):
    runs = getattr(result, "runs", None)
    if isinstance(runs, dict):
        return next(iter(runs.values()))
    return runs[0] if runs else result


def _circle_radius(x: np.ndarray, y: np.ndarray) -> float:
    """Least-squares circle through the points (Kåsa fit)."""
    A = np.column_stack([2 * x, 2 * y, np.ones_like(x)])
    b = x**2 + y**2
    (cx, cy, c), *_ = np.linalg.lstsq(A, b, rcond=None)
    return float(math.sqrt(c + cx**2 + cy**2))
