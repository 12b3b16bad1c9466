"""The vehicle file format: pydantic models of every section (units in the key names).

Optional keys are derived quantities: when absent they are computed from the others (see
:mod:`airship_cli.model.vehicle`). Angles in the file are in degrees (``_deg``); inside the model
everything is SI with angles in radians.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

Finite = Annotated[float, Field(allow_inf_nan=False)]
Positive = Annotated[float, Field(gt=0.0, allow_inf_nan=False)]
NonNegative = Annotated[float, Field(ge=0.0, allow_inf_nan=False)]
Fraction = Annotated[float, Field(gt=0.0, lt=1.0, allow_inf_nan=False)]


class _Section(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=False)


class HullShape(_Section):
    """Gertler Series 58 parameters (Gertler 1950); the prismatic coefficient follows from U, l, d."""

    nose_radius: Positive = 0.5          # r0 = R_nose·l/d²
    tail_radius: NonNegative = 0.1       # r1 = R_tail·l/d²
    max_diameter_station: Fraction = 0.4  # m = x/l of the maximum diameter


class Hull(_Section):
    volume_m3: Positive
    length_m: Positive
    diameter_m: Positive
    shape: HullShape = HullShape()
    lamb_k1: Positive | None = None       # derived from the fineness ratio l/d when absent
    lamb_k2: Positive | None = None
    lamb_k_rot: Positive | None = None


class Reference(_Section):
    area_m2: Positive | None = None       # S, default U^(2/3)
    chord_m: Positive | None = None       # c in Eq. 13, default U^(1/3) (so that S·c = U)
    span_m: Positive | None = None        # b in Eq. 13, default U^(1/3)


class Mass(_Section):
    design_density_kgpm3: Positive | None = None   # B = ρ·U·g: mass = ρ·U + heaviness/g if absent, virtual masses
    mass_kg: Positive | None = None
    virtual_mass_x_kg: Positive | None = None      # default m + k1·ρ·U
    virtual_mass_y_kg: Positive | None = None      # default m + k2·ρ·U
    virtual_mass_z_kg: Positive | None = None      # default m + k2·ρ·U
    inertia_x_kgm2: Positive
    inertia_y_kgm2: Positive
    inertia_z_kgm2: Positive
    inertia_xz_kgm2: Finite = 0.0
    gravity_mps2: Positive = 9.81
    cg_below_cv_m: Finite = 0.0
    cb_below_cv_m: Finite = 0.0
    pendulum_arm_m: Finite | None = None  # the paper's b_z in Eqs. 17-18; default cg_below − cb_below
    heaviness_N: Finite = 0.0             # mg − B; 0 is neutral buoyancy (paper assumption 5)


class Propulsion(_Section):
    mode: Literal["thrust", "power"] = "thrust"   # T = η·T_max, or T = η·efficiency·P_max/V (Eq. 32)
    max_thrust_N: Positive = 6000.0
    max_power_W: Positive | None = None
    efficiency: Annotated[float, Field(gt=0.0, le=1.0)] = 1.0
    thruster_below_cv_m: Finite = 0.0             # d_z (positive below the CV; d_x = 0, assumption 3)
    throttle_min: Finite = 0.0
    throttle_max: Positive = 1.0
    tilt_min_deg: Annotated[float, Field(ge=-180.0, le=180.0)] = -90.0
    tilt_max_deg: Annotated[float, Field(ge=-180.0, le=180.0)] = 90.0


class Fins(_Section):
    """Four identical fins in an X layout (paper Fig. 1), each with a movable surface."""

    span_m: Positive                       # exposed span of one fin, root (hull) to tip
    root_chord_m: Positive
    tip_chord_m: NonNegative               # may exceed root_chord_m: a reverse taper (straight trailing edge)
    trailing_edge_from_nose_m: Positive    # station of the root trailing edge
    lift_slope_per_rad: Positive | None = None   # default Helmbold's formula at aspect ratio 2·span²/area
    # η_f: the loss of fin lift to the hull's boundary layer, in (0, 1] (literature 0.3..1); the hull's upwash,
    # which raises it, is interference_factor
    efficiency: Annotated[float, Field(gt=0.0, le=1.0, allow_inf_nan=False)] = 1.0
    cant_deg: Annotated[float, Field(gt=0.0, lt=90.0)] = 45.0   # fin angle from the horizontal (45: X)
    # lumped: ½ sin 2α_f and ½ sin 2β_f of the whole tail plus linear surface terms; per_fin: each fin's
    # own incidence (flow angles, rates and its surface deflection) through ½ sin 2a (see model/aero.py)
    model: Literal["lumped", "per_fin", "per_fin_stall"] = "lumped"
    # per_fin_stall only (see model/equations.py, stalling_fins): each fin's local angle (hull upwash on
    # the flow part) through a lift curve that stalls at stall_deg and blends into a flat plate
    stall_deg: Annotated[float, Field(gt=0.0, lt=90.0)] = 18.0        # the fin's stall angle (local)
    stall_sharpness_per_rad: Annotated[float, Field(ge=5.0, le=100.0)] = 30.0   # M of the stall blend
    post_stall_normal_force: NonNegative = 1.2   # flat-plate C_N at 90° (Hoerner), per fin area
    interference_factor: Positive | None = None  # hull upwash on the fin's flow; default 1 + (R/r_ac)²


class JonesDeLaurier(_Section):
    """Hull-plus-fins model after Jones & DeLaurier (1983) and Li & Nahon (2007), in body axes."""

    model: Literal["jones_delaurier"]
    axial_drag_coefficient: NonNegative          # C_D0 on the reference area
    incidence_drag_coefficient: NonNegative = 0.0   # axial force growth with α, β (J&D's C_X2)
    hull_potential_efficiency: NonNegative = 1.0    # η_k on the Munk terms
    crossflow_drag_coefficient: NonNegative = 0.5   # C_dc of the viscous cross flow
    fins: Fins
    elevator_effectiveness: NonNegative = 0.5    # τ: fin-angle change per surface deflection
    rudder_effectiveness: NonNegative = 0.5
    aileron_effectiveness: NonNegative = 0.5
    hull_pitch_damping: Finite = 0.0   # C_mq of the hull alone, per q·c/(2V)
    hull_yaw_damping: Finite = 0.0     # C_nr of the hull alone, per r·b/(2V)
    hull_roll_damping: Finite = 0.0    # C_lp of the hull alone, per p·b/(2V)
    roll_due_to_sideslip_per_rad: Finite = 0.0   # C_lβ not explained by the symmetric hull and fins


class Derivatives(_Section):
    """Stability and control derivatives with a quadratic drag polar (rates: p·b/2V, q·c/2V, r·b/2V)."""

    model: Literal["derivatives"]
    C_D0: NonNegative
    C_D_lift_factor: NonNegative = 0.0     # C_D = C_D0 + k_L·C_L² + k_Y·C_Y²
    C_D_side_factor: NonNegative = 0.0
    C_L0: Finite = 0.0
    C_L_alpha_per_rad: Finite = 0.0
    C_L_q: Finite = 0.0
    C_L_elevator_per_rad: Finite = 0.0
    C_Y_beta_per_rad: Finite = 0.0
    C_Y_p: Finite = 0.0
    C_Y_r: Finite = 0.0
    C_Y_rudder_per_rad: Finite = 0.0
    C_l_beta_per_rad: Finite = 0.0
    C_l_p: Finite = 0.0
    C_l_r: Finite = 0.0
    C_l_aileron_per_rad: Finite = 0.0
    C_l_rudder_per_rad: Finite = 0.0
    C_m0: Finite = 0.0
    C_m_alpha_per_rad: Finite = 0.0
    C_m_q: Finite = 0.0
    C_m_elevator_per_rad: Finite = 0.0
    C_n_beta_per_rad: Finite = 0.0
    C_n_p: Finite = 0.0
    C_n_r: Finite = 0.0
    C_n_rudder_per_rad: Finite = 0.0
    C_n_aileron_per_rad: Finite = 0.0


class Limits(_Section):
    fin_deflection_deg: Annotated[float, Field(gt=0.0, le=90.0)] = 30.0
    airspeed_min_mps: NonNegative = 0.0
    airspeed_max_mps: Positive = 25.0
    alpha_max_deg: Annotated[float, Field(gt=0.0, le=90.0)] = 20.0    # validity of the aerodynamics
    beta_max_deg: Annotated[float, Field(gt=0.0, le=90.0)] = 30.0


class CalibrationBound(_Section):
    min: Finite
    max: Finite


class VehicleFile(_Section):
    name: str
    description: str = ""
    hull: Hull
    reference: Reference = Reference()
    mass: Mass
    propulsion: Propulsion = Propulsion()
    aerodynamics: Annotated[JonesDeLaurier | Derivatives, Field(discriminator="model")]
    limits: Limits = Limits()
    calibration: dict[str, CalibrationBound] = {}
