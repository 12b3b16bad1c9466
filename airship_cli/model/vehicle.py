"""Vehicle files: load, validate, derive the missing quantities, override by dotted key."""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from airship_cli.errors import VehicleError
from airship_cli.model import geometry
from airship_cli.model.names import CONTROL_NAMES, CONTROLS, Control
from airship_cli.model.params import AERO_DERIVATIVES, AERO_JONES_DELAURIER, Params
from airship_cli.model.schema import Derivatives, VehicleFile
from airship_cli.resources import shipped_vehicles, vehicles_dir
from airship_cli.yamlio import YamlDocument, dotted, dump_yaml, parse_yaml, read_input_text, validate_document

DEG = math.pi / 180.0


@dataclass(frozen=True)
class Limits:
    """Control limits (``controls[name] = (min, max)`` in CONTROL_NAMES units) and state limits."""

    controls: dict[str, tuple[float, float]]
    states: dict[str, tuple[float, float]]
    fin_deflection_rad: float

    def __getitem__(self, name: str) -> tuple[float, float]:
        if name in self.controls:
            return self.controls[name]
        return self.states[name]

    def control_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lower, upper) arrays in CONTROL_NAMES order."""
        lo = np.array([self.controls[n][0] for n in CONTROL_NAMES])
        hi = np.array([self.controls[n][1] for n in CONTROL_NAMES])
        return lo, hi


@dataclass(frozen=True)
class Vehicle:
    """A loaded vehicle: its constants (``params``), limits, derived quantities and the source text."""

    name: str
    source: str
    source_text: str
    params: Params
    limits: Limits
    derived: dict[str, float]                  # every computed quantity (documentation, result files)
    calibration_keys: dict[str, tuple[float, float]]
    data: dict = field(repr=False, default_factory=dict)   # the validated mapping as given
    _doc: YamlDocument | None = field(repr=False, default=None, compare=False)

    def value(self, key: str) -> Any:
        """Value of a dotted key in the file (None when the key is absent: a derived quantity)."""
        node: Any = self.data
        for part in key.split("."):
            if not isinstance(node, dict) or part not in node:
                return None
            node = node[part]
        return node

    def with_values(self, values: dict[str, Any]) -> Vehicle:
        """A new vehicle with dotted keys overridden (``{"propulsion.max_thrust_N": 5000}``), dependents
        re-derived. A key that does not exist in the format or a bad value raises VehicleError.

        The same overrides of the same vehicle give the same (immutable) vehicle again without
        rebuilding it: every task of a sweep that leaves the vehicle alone builds it once."""
        key = (self.source, self.source_text, repr(self.data), repr(list(values.items())))
        built = _WITH_VALUES.get(key)
        if built is None:
            built = self._built_with(values)
            if len(_WITH_VALUES) >= _WITH_VALUES_MAX:
                _WITH_VALUES.pop(next(iter(_WITH_VALUES)))
            _WITH_VALUES[key] = built
        return built

    def _built_with(self, values: dict[str, Any]) -> Vehicle:
        data = copy.deepcopy(self.data)
        for key, value in values.items():
            parts = str(key).split(".")
            if not key or any(not p for p in parts):
                raise VehicleError("not a dotted key", source=self.source, key=str(key))
            node = data
            for part in parts[:-1]:
                child = node.get(part)
                if child is None:
                    child = node[part] = {}
                if not isinstance(child, dict):
                    raise VehicleError("not a section", source=self.source, key=str(key))
                node = child
            node[parts[-1]] = value.item() if isinstance(value, np.generic) else value
        overrides = "\n".join(f"#   {k}: {v!r}" for k, v in values.items())
        text = (f"# {self.source} with overrides:\n{overrides}\n"
                + dump_yaml(data))
        lines = self._doc.lines if self._doc is not None else {}
        doc = YamlDocument(data=data, source=f"{self.source} (with_values)", text=text, lines=lines)
        return build_vehicle(doc)


_WITH_VALUES: dict[tuple, Vehicle] = {}   # vehicles built by with_values, by vehicle and overrides
_LOADED: dict[tuple, Vehicle] = {}         # vehicles loaded from files, by path and exact text
_WITH_VALUES_MAX = 32


def load_vehicle(name_or_path: str | Path) -> Vehicle:
    """Load a shipped vehicle by name (a file in ``vehicles/``) or a vehicle file by path."""
    text = str(name_or_path)
    path = Path(text)
    if not (path.suffix in (".yaml", ".yml") or path.exists() or "/" in text or "\\" in text):
        if text not in shipped_vehicles():
            known = ", ".join(shipped_vehicles()) or "(none)"
            raise VehicleError(f"no shipped vehicle named '{text}'; shipped: {known}", source=text)
        path = vehicles_dir() / f"{text}.yaml"
    source = read_input_text(path, VehicleError)
    key = (str(path), source)            # the same file with the same text: the same (immutable) vehicle
    vehicle = _LOADED.get(key)
    if vehicle is None:
        vehicle = build_vehicle(parse_yaml(source, str(path), VehicleError))
        if len(_LOADED) >= _WITH_VALUES_MAX:
            _LOADED.pop(next(iter(_LOADED)))
        _LOADED[key] = vehicle
    return vehicle


def vehicle_from_text(text: str, source: str = "<text>") -> Vehicle:
    """Build a vehicle from YAML text (tests, result files)."""
    return build_vehicle(parse_yaml(text, source, VehicleError))


def build_vehicle(doc: YamlDocument) -> Vehicle:
    """Validate a parsed vehicle document and derive every constant; errors are VehicleError."""
    spec = validate_document(VehicleFile, doc, VehicleError)
    data = spec.model_dump(exclude_unset=True, mode="python")
    try:
        params, limits, derived = _derive(spec)
    except _DerivationError as exc:
        raise VehicleError(exc.message, source=doc.source, key=exc.key,
                           line=doc.line_of(tuple(exc.key.split(".")))) from None
    except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
        raise VehicleError(f"cannot derive the vehicle constants: {exc}", source=doc.source) from None
    calibration = {}
    for key, bound in spec.calibration.items():
        where = ("calibration", key)
        if not bound.min < bound.max:
            raise VehicleError("min must be below max", source=doc.source, key=dotted(where),
                               line=doc.line_of(where))
        current = _lookup(spec, key)
        if not isinstance(current, int | float) or isinstance(current, bool):
            raise VehicleError("not a numeric key of the vehicle file (give it a value first)",
                               source=doc.source, key=dotted(where), line=doc.line_of(where))
        if not bound.min <= current <= bound.max:   # named by the physical key, where the value is written
            physical = tuple(key.split("."))
            raise VehicleError(f"{current:g} is outside its calibration bounds [{bound.min:g}, {bound.max:g}] "
                               f"(calibration: {key}, line {doc.line_of(where)})", source=doc.source, key=key,
                               line=doc.line_of(physical) or doc.line_of(where))
        calibration[key] = (bound.min, bound.max)
    return Vehicle(name=spec.name, source=doc.source, source_text=doc.text, params=params,
                   limits=limits, derived=derived, calibration_keys=calibration, data=data, _doc=doc)


def _lookup(spec: VehicleFile, key: str) -> Any:
    node: Any = spec
    for part in key.split("."):
        node = getattr(node, part, None) if not isinstance(node, dict) else node.get(part)
        if node is None:
            return None
    return node


class _DerivationError(Exception):
    def __init__(self, message: str, key: str) -> None:
        self.message, self.key = message, key
        super().__init__(message)


def _require(condition: bool, message: str, key: str) -> None:
    if not condition:
        raise _DerivationError(message, key)


def _derive(spec: VehicleFile) -> tuple[Params, Limits, dict[str, float]]:
    hull, ref, mass, prop, aero, lim = (spec.hull, spec.reference, spec.mass, spec.propulsion,
                                        spec.aerodynamics, spec.limits)
    derived: dict[str, float] = {}

    def pick(key: str, given: float | None, default: float) -> float:
        value = default if given is None else float(given)
        if given is None:
            derived[key] = float(value)
        _require(math.isfinite(value), "derived value is not finite", key)
        return value

    U, l, d = hull.volume_m3, hull.length_m, hull.diameter_m
    fineness = l / d
    _require(fineness > 1.0, "length must exceed the diameter (fineness > 1)", "hull.length_m")
    k1d, k2d, kpd = geometry.lamb_factors(fineness)
    k1 = pick("hull.lamb_k1", hull.lamb_k1, k1d)
    k2 = pick("hull.lamb_k2", hull.lamb_k2, k2d)
    pick("hull.lamb_k_rot", hull.lamb_k_rot, kpd)
    derived["hull.fineness"] = fineness
    prismatic = 4.0 * U / (math.pi * l * d**2)
    derived["hull.prismatic_coefficient"] = prismatic
    _require(0.3 < prismatic < 1.0, f"prismatic coefficient 4U/(π l d²) = {prismatic:.3g} is not a "
             "streamlined hull (expected 0.3..1)", "hull.volume_m3")
    S = pick("reference.area_m2", ref.area_m2, U ** (2.0 / 3.0))
    c = pick("reference.chord_m", ref.chord_m, U ** (1.0 / 3.0))
    b = pick("reference.span_m", ref.span_m, U ** (1.0 / 3.0))

    rho_d = mass.design_density_kgpm3
    _require(mass.mass_kg is not None or rho_d is not None,
             "give mass_kg or design_density_kgpm3 (mass = ρ·U)", "mass.mass_kg")
    g = mass.gravity_mps2
    # the design density says B = ρ·U·g (its displaced air): without mass_kg the heaviness is mass over it
    m = pick("mass.mass_kg", mass.mass_kg, (rho_d or 0.0) * U + mass.heaviness_N / g)
    _require(m > 0.0, f"heaviness_N = {mass.heaviness_N:g} N leaves no mass over the buoyancy ρ·U·g of the "
             "design density (mass_kg = ρ·U + heaviness_N/g must be positive)", "mass.heaviness_N")
    rho_am = rho_d if rho_d is not None else m / U
    mx = pick("mass.virtual_mass_x_kg", mass.virtual_mass_x_kg, m + k1 * rho_am * U)
    my = pick("mass.virtual_mass_y_kg", mass.virtual_mass_y_kg, m + k2 * rho_am * U)
    mz = pick("mass.virtual_mass_z_kg", mass.virtual_mass_z_kg, m + k2 * rho_am * U)
    arm = pick("mass.pendulum_arm_m", mass.pendulum_arm_m, mass.cg_below_cv_m - mass.cb_below_cv_m)
    buoyancy = m * g - mass.heaviness_N
    derived["mass.buoyancy_N"] = buoyancy
    _check_buoyancy(mass, U)

    if prop.mode == "power":
        _require(prop.max_power_W is not None, "power mode needs max_power_W", "propulsion.max_power_W")
    for row in CONTROLS:
        if not row.symmetric:
            low, high = (key.rpartition(".")[2] for key in row.limits_keys)
            _require(_lookup(spec, row.lower_key) < _lookup(spec, row.upper_key), f"{low} must be below {high}",
                     row.lower_key)
    _require(lim.airspeed_min_mps < lim.airspeed_max_mps, "airspeed_min must be below airspeed_max",
             "limits.airspeed_min_mps")
    base = dict(mass_kg=m, mx_kg=mx, my_kg=my, mz_kg=mz, jx=mass.inertia_x_kgm2, jy=mass.inertia_y_kgm2,
                jz=mass.inertia_z_kgm2, jxz=mass.inertia_xz_kgm2, gravity_mps2=g,
                heaviness_N=mass.heaviness_N, buoyancy_N=buoyancy, pendulum_arm_m=arm, S=S, b=b, c=c,
                power_mode=prop.mode == "power", max_thrust_N=prop.max_thrust_N,
                max_power_W=(prop.max_power_W or 0.0) * prop.efficiency, dz_m=prop.thruster_below_cv_m)
    if isinstance(aero, Derivatives):
        params = Params(aero_kind=AERO_DERIVATIVES, **base, **_derivative_constants(aero))
    else:
        params = Params(aero_kind=AERO_JONES_DELAURIER, **base,
                        **_jones_delaurier_constants(spec, S, b, c, k1, k2, derived))
    for name, value in vars(params).items():
        _require(math.isfinite(float(value)), f"derived constant {name} is not finite", "aerodynamics")
    fin = lim.fin_deflection_deg * DEG
    controls = {row.name: _control_limits(spec, row) for row in CONTROLS}
    states = {"V": (lim.airspeed_min_mps, lim.airspeed_max_mps),
              "alpha": (-lim.alpha_max_deg * DEG, lim.alpha_max_deg * DEG),
              "beta": (-lim.beta_max_deg * DEG, lim.beta_max_deg * DEG)}
    return params, Limits(controls=controls, states=states, fin_deflection_rad=fin), derived


BUOYANCY_RTOL = 1e-4   # of the weight: a mass rounded to 4-5 digits passes, 200 kg on 25 t do not


def _check_buoyancy(mass, U: float) -> None:
    """With both ``mass_kg`` and ``design_density_kgpm3`` given, the buoyancy the model uses, B = mg − heaviness,
    must be the weight of the air displaced at the design density, ρ·U·g: else the file says two things."""
    if mass.mass_kg is None or mass.design_density_kgpm3 is None:
        return
    m, rho, g = mass.mass_kg, mass.design_density_kgpm3, mass.gravity_mps2
    implied = (m - rho * U) * g            # mg − ρUg: the heaviness these two keys imply
    if abs(mass.heaviness_N - implied) <= BUOYANCY_RTOL * m * g:
        return
    raise _DerivationError(
        f"mass_kg = {m:.6g} kg but design_density_kgpm3 · volume_m3 = {rho:g} · {U:g} = {rho * U:.6g} kg of "
        f"displaced air: with B = ρ·U·g they imply heaviness_N = mg − B = {implied:.5g} N, the file says "
        f"{mass.heaviness_N:g} N (B = mg − heaviness_N enters every trim); give heaviness_N: {implied:.5g}, "
        f"or mass_kg: {rho * U + mass.heaviness_N / g:.6g}, or leave one of mass_kg, design_density_kgpm3 out",
        "mass.mass_kg")


def _control_limits(spec: VehicleFile, row: Control) -> tuple[float, float]:
    """(min, max) of a control in SI from the vehicle-file keys its table row names."""
    upper = float(_lookup(spec, row.upper_key)) * row.key_to_si
    if row.symmetric:
        return -upper, upper
    return float(_lookup(spec, row.lower_key)) * row.key_to_si, upper


def _derivative_constants(a: Derivatives) -> dict[str, float]:
    return dict(CD0=a.C_D0, kL=a.C_D_lift_factor, kY=a.C_D_side_factor, CL0=a.C_L0, CLa=a.C_L_alpha_per_rad,
                CLq=a.C_L_q, CLde=a.C_L_elevator_per_rad, CYb=a.C_Y_beta_per_rad, CYp=a.C_Y_p,
                CYr=a.C_Y_r, CYdr=a.C_Y_rudder_per_rad, Clb=a.C_l_beta_per_rad, Clp=a.C_l_p, Clr=a.C_l_r,
                Clda=a.C_l_aileron_per_rad, Cldr=a.C_l_rudder_per_rad, Cm0=a.C_m0,
                Cma=a.C_m_alpha_per_rad, Cmq=a.C_m_q, Cmde=a.C_m_elevator_per_rad,
                Cnb=a.C_n_beta_per_rad, Cnp=a.C_n_p, Cnr=a.C_n_r, Cndr=a.C_n_rudder_per_rad,
                Cnda=a.C_n_aileron_per_rad)


def _jones_delaurier_constants(spec: VehicleFile, S: float, b: float, c: float, k1: float, k2: float,
                               derived: dict[str, float]) -> dict[str, float]:
    hull, aero = spec.hull, spec.aerodynamics
    fins = aero.fins
    l, d = hull.length_m, hull.diameter_m
    prismatic = 4.0 * hull.volume_m3 / (math.pi * l * d**2)
    shape = hull.shape
    coeffs = geometry.gertler_coefficients(shape.nose_radius, shape.tail_radius,
                                           shape.max_diameter_station, prismatic)
    fin_le = fins.trailing_edge_from_nose_m - fins.root_chord_m
    _require(0.0 < fin_le and fins.trailing_edge_from_nose_m <= l,
             "fin root must lie on the hull (0 < trailing edge − root chord, trailing edge ≤ length)",
             "aerodynamics.fins.trailing_edge_from_nose_m")
    # a tip chord above the root chord is a reverse taper (straight trailing edge, leading edge swept forward):
    # the trapezoid's area, MAC and its station below hold for any taper ratio; only the tip must not reach
    # ahead of the nose
    _require(fins.tip_chord_m < fins.trailing_edge_from_nose_m,
             f"the fin tip's leading edge (trailing edge − tip chord = "
             f"{fins.trailing_edge_from_nose_m - fins.tip_chord_m:g} m) must lie behind the nose: expected "
             f"tip_chord_m < trailing_edge_from_nose_m = {fins.trailing_edge_from_nose_m:g} m",
             "aerodynamics.fins.tip_chord_m")
    integ = geometry.hull_integrals(l, d, coeffs, fin_le)
    _require(integ.min_radius_squared >= 0.0, "the Gertler shape parameters give a negative radius",
             "hull.shape")
    area_fin = 0.5 * (fins.root_chord_m + fins.tip_chord_m) * fins.span_m
    aspect = 2.0 * fins.span_m**2 / area_fin          # the hull acts as a reflection plane
    slope = fins.lift_slope_per_rad if fins.lift_slope_per_rad is not None else \
        geometry.fin_lift_slope_per_rad(aspect)
    if fins.lift_slope_per_rad is None:
        derived["aerodynamics.fins.lift_slope_per_rad"] = slope
    # aerodynamic centre: quarter of the mean aerodynamic chord, at its spanwise station
    taper = fins.tip_chord_m / fins.root_chord_m
    mac = 2.0 / 3.0 * fins.root_chord_m * (1 + taper + taper**2) / (1 + taper)
    y_mac = fins.span_m / 3.0 * (1 + 2 * taper) / (1 + taper)
    le_mac = fin_le + (fins.root_chord_m - fins.tip_chord_m) * y_mac / fins.span_m  # straight TE
    x_ac = le_mac + 0.25 * mac
    arm = x_ac - integ.cv_from_nose_m
    r_ac = geometry.hull_radius_m(l, d, coeffs, x_ac) + y_mac
    per_fin = area_fin * slope * fins.efficiency
    derived.update({"hull.cv_from_nose_m": integ.cv_from_nose_m, "hull.integral_volume_m3": integ.volume_m3,
                    "hull.area_at_fins_m2": integ.area_at_fins_m2,
                    "hull.munk_moment_volume_m3": integ.munk_moment_volume_m3,
                    "hull.planform_area_m2": integ.planform_area_m2,
                    "hull.planform_moment_m3": integ.planform_moment_m3,
                    "aerodynamics.fins.area_each_m2": area_fin, "aerodynamics.fins.aspect_ratio": aspect,
                    "aerodynamics.fins.arm_m": arm, "aerodynamics.fins.roll_radius_m": r_ac})
    derived.update({k: float(v) for k, v in derived.items()})
    _require(arm > 0.0, "fins must sit behind the centre of volume", "aerodynamics.fins")
    eta_k = aero.hull_potential_efficiency
    cant = fins.cant_deg * DEG
    return dict(cd0_S=aero.axial_drag_coefficient * S, cx2_S=aero.incidence_drag_coefficient * S,
                hull_force_m2=eta_k * (k2 - k1) * integ.area_at_fins_m2,
                hull_moment_m3=eta_k * (k2 - k1) * integ.munk_moment_volume_m3,
                crossflow_force_m2=aero.crossflow_drag_coefficient * integ.planform_area_m2,
                crossflow_moment_m3=aero.crossflow_drag_coefficient * integ.planform_moment_m3,
                fin_force_m2=4.0 * per_fin * math.cos(cant) ** 2,
                fin_force_yaw_m2=4.0 * per_fin * math.sin(cant) ** 2, fin_arm_m=arm,
                tau_e=aero.elevator_effectiveness / math.cos(cant),
                tau_r=aero.rudder_effectiveness / math.sin(cant),
                aileron_moment_m3=4.0 * per_fin * aero.aileron_effectiveness * r_ac,
                fin_roll_damping_m4=4.0 * per_fin * r_ac**2,
                hull_mq_m3=aero.hull_pitch_damping * S * c * c / 2.0,
                hull_nr_m3=aero.hull_yaw_damping * S * b * b / 2.0,
                hull_lp_m3=aero.hull_roll_damping * S * b * b / 2.0,
                clbeta_m3=aero.roll_due_to_sideslip_per_rad * S * b,
                per_fin=fins.model == "per_fin", fin_each_m2=per_fin, fin_cos=math.cos(cant),
                fin_sin=math.sin(cant), fin_roll_radius_m=r_ac,
                **_stalling_fin_constants(fins, slope, geometry.hull_radius_m(l, d, coeffs, x_ac), r_ac, derived))


def _stalling_fin_constants(fins, slope: float, hull_radius: float, r_ac: float,
                            derived: dict[str, float]) -> dict[str, float]:
    """Constants of ``fins.model: per_fin_stall``. The interference factor, when not given, is the
    slender-body upwash of the hull's cross flow at the fin's aerodynamic centre, 1 + (R/r_ac)²: a radial
    fin at radius r beside a cylinder of radius R in a cross flow w sees w (1 + R²/r²) normal to itself
    (potential flow about a circle; the basis of K_W(B) in Pitts, Nielsen & Kaattari, NACA Rep. 1307)."""
    if fins.model != "per_fin_stall":
        return {}
    upwash = fins.interference_factor
    if upwash is None:
        upwash = 1.0 + (hull_radius / r_ac) ** 2
        derived["aerodynamics.fins.interference_factor"] = upwash
    return dict(fin_stall=True, fin_stall_rad=fins.stall_deg * DEG,
                fin_stall_sharpness=fins.stall_sharpness_per_rad,
                fin_post_stall_ratio=fins.post_stall_normal_force / slope, fin_upwash=upwash)
