"""The airship's equations, written once (paper Eqs. 4-22, both aerodynamic models, ISA density).

Every formula of the flight dynamics lives in this file, in a form that runs two ways:

- as plain Python on numpy arrays (broadcasting; complex values for the complex step): the
  *reference* path, reached through :mod:`airship_cli.model.aero` and :mod:`airship_cli.model.dynamics`;
- compiled (the ``jitable`` bodies inlined into the ``kernel`` entry points at the end of the file), one
  point at a time inside batched loops: the path the continuation, the stability analysis, calibration
  and the simulator use; ahead of time or by numba just in time (:mod:`airship_cli.kernels`).

The vehicle enters as one float vector (:func:`pack`, the fields of :class:`~airship_cli.model.params.Params`
in order; flags as 0.0/1.0). The entry points live in this file too, so that numba's on-disk cache
(keyed on this file's time stamp) is rebuilt whenever an equation changes; the ahead-of-time module is
keyed on a hash of this file and the others compiled in.

Air-relative flow (gusts, turbulence) is an input: ``gusted`` and the body-axis air velocity
``(u_g, v_g, w_g)``; the aerodynamic forces are evaluated at the relative flow ``body velocity − gust``
and turned back into coefficients at the state's own α, β and dynamic pressure. A steady wind only
moves the ground track (``wind``, earth axes, added to ẋ_E).

Conventions of the aerodynamic coefficients (paper Eqs. 12-13) and of the surfaces: see
:mod:`airship_cli.model.aero`. Everything is complex-step safe (no ``abs`` of a complex number:
:func:`cabs`), except the gusted flow (``arctan2``), which is for real states only.
"""

from __future__ import annotations

from dataclasses import fields
from functools import lru_cache

import numpy as np

from airship_cli.kernels.loader import kernel
from airship_cli.kernels.marks import jitable, overloads
from airship_cli.model.names import N_CONTROLS, N_INPUTS, N_STATES  # noqa: F401 (eq.N_CONTROLS: the table's)
from airship_cli.model.params import AERO_DERIVATIVES, Params

PARAM_NAMES = tuple(f.name for f in fields(Params))


def _at(name: str) -> int:
    return PARAM_NAMES.index(name)


# indices into the packed vector (module-level ints: compile-time constants for numba)
MX, MY, MZ, JX, JY, JZ, JXZ = (_at(n) for n in ("mx_kg", "my_kg", "mz_kg", "jx", "jy", "jz", "jxz"))
W_HEAVY, BUOYANCY, ARM, S, B, C = (_at(n) for n in ("heaviness_N", "buoyancy_N", "pendulum_arm_m", "S", "b",
                                                    "c"))
POWER_MODE, T_MAX, P_MAX, DZ, KIND = (_at(n) for n in ("power_mode", "max_thrust_N", "max_power_W", "dz_m",
                                                       "aero_kind"))
CD0S, CX2S, HF, HM, CF, CM, FF, FFY, LF = (_at(n) for n in (
    "cd0_S", "cx2_S", "hull_force_m2", "hull_moment_m3", "crossflow_force_m2", "crossflow_moment_m3",
    "fin_force_m2", "fin_force_yaw_m2", "fin_arm_m"))
TAU_E, TAU_R, AIL, FIN_LP, HULL_MQ, HULL_NR, HULL_LP, CLB_M3 = (_at(n) for n in (
    "tau_e", "tau_r", "aileron_moment_m3", "fin_roll_damping_m4", "hull_mq_m3", "hull_nr_m3", "hull_lp_m3",
    "clbeta_m3"))
PER_FIN, FIN_K, FIN_COS, FIN_SIN, FIN_RADIUS = (_at(n) for n in (
    "per_fin", "fin_each_m2", "fin_cos", "fin_sin", "fin_roll_radius_m"))
CD0, KL, KY, CL0, CLA, CLQ, CLDE = (_at(n) for n in ("CD0", "kL", "kY", "CL0", "CLa", "CLq", "CLde"))
CYB, CYP, CYR, CYDR = (_at(n) for n in ("CYb", "CYp", "CYr", "CYdr"))
CLLB, CLLP, CLLR, CLLDA, CLLDR = (_at(n) for n in ("Clb", "Clp", "Clr", "Clda", "Cldr"))
CM0, CMA, CMQ, CMDE = (_at(n) for n in ("Cm0", "Cma", "Cmq", "Cmde"))
CNB, CNP, CNR, CNDR, CNDA = (_at(n) for n in ("Cnb", "Cnp", "Cnr", "Cndr", "Cnda"))
FIN_STALL, STALL, STALL_M, POST_STALL, UPWASH = (_at(n) for n in (
    "fin_stall", "fin_stall_rad", "fin_stall_sharpness", "fin_post_stall_ratio", "fin_upwash"))

# N_STATES, N_CONTROLS, N_INPUTS (a column: states, controls, density) come from the table in model/names.py
COMPLEX_STEP = 1e-30


@lru_cache(maxsize=64)
def pack(P: Params) -> np.ndarray:
    """The vehicle constants as the float vector the equations read (read-only; cached per Params)."""
    out = np.array([float(getattr(P, n)) for n in PARAM_NAMES])
    out.setflags(write=False)
    return out


# --- sin and cos, cheaper under the complex step ---------------------------------------------------
#
# Compiled, a complex argument x + iy whose imaginary part is of complex-step size (|y| < 1e-9, where
# cosh y = 1 and sinh y = y in double precision) takes sin x + i·y cos x and cos x − i·y sin x: the bits of
# numba's complex sin and cos (sin x cosh y + i cos x sinh y), without the sinh and cosh (about a quarter
# of a complex-step Jacobian). Real arguments, and plain Python/numpy (the reference path), are np.sin and
# np.cos as they are.

_TINY_IMAG = 1e-9


def sine(x):
    """np.sin (see above)."""
    return np.sin(x)


def cosine(x):
    """np.cos (see above)."""
    return np.cos(x)


@overloads(sine)
def _sine(x):
    from numba import types  # compile time only

    if isinstance(x, types.Complex):
        def impl(x):
            y = x.imag
            if abs(y) < _TINY_IMAG:
                return complex(np.sin(x.real), np.cos(x.real) * y)
            return np.sin(x)
        return impl
    return lambda x: np.sin(x)


@overloads(cosine)
def _cosine(x):
    from numba import types  # compile time only

    if isinstance(x, types.Complex):
        def impl(x):
            y = x.imag
            if abs(y) < _TINY_IMAG:
                return complex(np.cos(x.real), -(np.sin(x.real) * y))
            return np.cos(x)
        return impl
    return lambda x: np.cos(x)


# --- aerodynamics (paper Eqs. 10-16) -------------------------------------------------------------


@jitable
def cabs(x):
    """|x| for real x that also differentiates correctly under the complex step (x + ih)."""
    return x * np.sign(x.real)


@jitable
def coefficients(pv, V, alpha, beta, p, q, r, elevator, aileron, rudder):
    """(C_D, C_Y, C_L, C_l, C_m, C_n) of the paper for the vehicle's kind of aerodynamic model."""
    if pv[KIND] == AERO_DERIVATIVES:
        return derivative_table(pv, V, alpha, beta, p, q, r, elevator, aileron, rudder)
    return jones_delaurier(pv, V, alpha, beta, p, q, r, elevator, aileron, rudder)


@jitable
def jones_delaurier(pv, V, alpha, beta, p, q, r, elevator, aileron, rudder):
    """Hull (Munk potential term, viscous cross flow) + X-tail fins, body axes, then paper coefficients.

    Forces/q̄ [m²] and moments/q̄ [m³] about the CV, x forward, z down:
      axial    X = −C_D0·S cos²α cos²β − C_X2·S (sin2α sin(α/2) + sin2β sin(β/2))
      normal  −Z = H_F sin2α cos(α/2) + C_dc J1 sinα|sinα| + F (½ sin 2α_f + τ_e δe)
      side     Y = −[H_F sin2β cos(β/2) + C_dc J1 sinβ|sinβ| + F (½ sin 2β_f − τ_r δr)]
      pitch    M = H_M sin2α cos(α/2) + C_dc J2 sinα|sinα| − l_f F (½ sin 2α_f + τ_e δe) + M_q q/V
      yaw      N = −H_M sin2β cos(β/2) − C_dc J2 sinβ|sinβ| + l_f F (½ sin 2β_f − τ_r δr) + N_r r/V
      roll     L = A δa − D_f p/V + L_p p/V + C_lβ S b β
    with H_F = η_k (k2−k1) A(x_f), H_M = η_k (k2−k1) I3, F = 4 S_fin a_f η_f cos²Γ in pitch and
    4 S_fin a_f η_f sin²Γ in yaw (Γ the fin cant from the horizontal, 45° for a plain X tail; the
    surface terms τ/cos Γ, τ/sin Γ follow from Eqs. 1-3), the fin angles
    α_f = α + q l_f/V and β_f = β − r l_f/V (local flow at the fin's aerodynamic centre).
    """
    sa, ca = sine(alpha), cosine(alpha)
    sb, cb = sine(beta), cosine(beta)
    inv_v = 1.0 / V
    s2a, s2b = 2.0 * sa * ca, 2.0 * sb * cb
    munk_a = s2a * cosine(0.5 * alpha)
    munk_b = s2b * cosine(0.5 * beta)
    cross_a = sa * cabs(sa)
    cross_b = sb * cabs(sb)
    alpha_f = alpha + q * pv[LF] * inv_v
    beta_f = beta - r * pv[LF] * inv_v
    if pv[FIN_STALL] != 0.0:
        fin_z, fin_y, fin_roll = stalling_fins(pv, alpha_f, beta_f, p, inv_v, elevator, aileron, rudder)
        roll_damping = pv[HULL_LP]
    elif pv[PER_FIN] != 0.0:
        fin_z, fin_y, fin_roll = per_fin(pv, alpha_f, beta_f, p, inv_v, elevator, aileron, rudder)
        roll_damping = pv[HULL_LP]
    else:
        fin_z = pv[FF] * (0.5 * sine(2.0 * alpha_f) + pv[TAU_E] * elevator)
        fin_y = pv[FFY] * (0.5 * sine(2.0 * beta_f) - pv[TAU_R] * rudder)
        fin_roll = pv[AIL] * aileron
        roll_damping = pv[HULL_LP] - pv[FIN_LP]
    cacb = ca * cb
    x_force = -pv[CD0S] * cacb * cacb - pv[CX2S] * (s2a * sine(0.5 * alpha) + s2b * sine(0.5 * beta))
    up_force = pv[HF] * munk_a + pv[CF] * cross_a + fin_z
    y_force = -(pv[HF] * munk_b + pv[CF] * cross_b + fin_y)
    m_pitch = pv[HM] * munk_a + pv[CM] * cross_a - pv[LF] * fin_z + pv[HULL_MQ] * q * inv_v
    n_yaw = -pv[HM] * munk_b - pv[CM] * cross_b + pv[LF] * fin_y + pv[HULL_NR] * r * inv_v
    l_roll = fin_roll + roll_damping * p * inv_v + pv[CLB_M3] * beta
    inv_s, inv_sb, inv_sc = 1.0 / pv[S], 1.0 / (pv[S] * pv[B]), 1.0 / (pv[S] * pv[C])
    cx, cz = x_force * inv_s, -up_force * inv_s
    return (-(cx * ca + cz * sa), y_force * inv_s, cx * sa - cz * ca, l_roll * inv_sb, m_pitch * inv_sc,
            n_yaw * inv_sb)


@jitable
def per_fin(pv, alpha_f, beta_f, p, inv_v, elevator, aileron, rudder):
    """Fin-by-fin X tail: (up force, side force in the +β sense, rolling moment) of the four fins.

    Fin k (signs s_e, s_r = ±1, every combination) sees its own incidence
        a_k = s_e (cos Γ α_f + τ_e δe) + s_r (sin Γ β_f − τ_r δr) + τ_a δa − r_f p/V
    (τ the surface effectiveness of the file, r_f the radius of the fins' aerodynamic centre) and
    carries the normal force K ½ sin 2a_k (K = S_fin a_f η_f), whose components are K cos Γ s_e (up),
    K sin Γ s_r (side) and K r_f (roll). Linearised, the sum is exactly the lumped model; at large
    combined incidences (a skid turn with large rudder and elevator) each fin saturates on its own,
    which couples pitch, yaw and roll controls as a real X tail does.
    """
    K, cg, sg, rf = pv[FIN_K], pv[FIN_COS], pv[FIN_SIN], pv[FIN_RADIUS]
    pitch = cg * alpha_f + (pv[TAU_E] * cg) * elevator
    yaw = sg * beta_f - (pv[TAU_R] * sg) * rudder
    tau_a = pv[AIL] / (4.0 * K * rf) if K * rf != 0.0 else 0.0
    common = tau_a * aileron - rf * p * inv_v
    h1 = 0.5 * sine(2.0 * (pitch + yaw + common))        # fin signs (s_e, s_r) = (+, +)
    h2 = 0.5 * sine(2.0 * (pitch - yaw + common))        # (+, −)
    h3 = 0.5 * sine(2.0 * (-pitch + yaw + common))       # (−, +)
    h4 = 0.5 * sine(2.0 * (-pitch - yaw + common))       # (−, −)
    return K * cg * (h1 + h2 - h3 - h4), K * sg * (h1 - h2 + h3 - h4), K * rf * (h1 + h2 + h3 + h4)


@jitable
def logistic(z):
    """1 / (1 + e^−z) (complex-step safe)."""
    return 1.0 / (1.0 + np.exp(-z))


@jitable
def fin_normal_force(pv, a):
    """Normal force of one fin per K = S_fin a_f η_f at its local incidence a [rad]: attached ½ sin 2a
    blended into the flat plate (C_N90/a_f) sin a past the stall angle a_s,
        n(a) = (1 − σ) ½ sin 2a + σ (C_N90/a_f) sin a,  σ = 1 − L(M (a_s − a)) L(M (a_s + a)),
    L the logistic function: σ ≈ 0 for |a| < a_s, ≈ 1 beyond (the blend of Beard & McLain, *Small
    Unmanned Aircraft*, 2012, Eq. 4.9, written as the product of two logistic steps; the flat-plate normal
    force after Hoerner, *Fluid-Dynamic Drag*, 1965, and Viterna & Corrigan's post-stall model)."""
    m, a_s = pv[STALL_M], pv[STALL]
    attached = logistic(m * (a_s - a)) * logistic(m * (a_s + a))
    return attached * (0.5 * sine(2.0 * a)) + (1.0 - attached) * (pv[POST_STALL] * sine(a))


@jitable
def stalling_fins(pv, alpha_f, beta_f, p, inv_v, elevator, aileron, rudder):
    """Fin-by-fin X tail with stall and hull–fin interference (fins.model: per_fin_stall).

    Fin k (signs s_e, s_r = ±1; fins 1..4 of Eqs. 1-3 are (+, +), (+, −), (−, −), (−, +)) sees
        a_k = K_I [s_e cos Γ α_f + s_r sin Γ β_f − r_f p/V] + s_e τ_e cos Γ δe − s_r τ_r sin Γ δr + τ_a δa,
    i.e. its own deflection δ_k of Eqs. 1-3 times the surface effectiveness, plus the flow angle normal to
    the fin amplified by the hull's upwash K_I (the cross flow about the hull at the fin's radius), and
    carries K n(a_k) (:func:`fin_normal_force`), whose components are K cos Γ s_e n (up), K sin Γ s_r n
    (side, +β sense) and K r_f n (roll). With K_I = 1 and no stall this is :func:`per_fin`. In a skid
    with incidence or elevator the four fins sit at different angles (±pitch ± yaw), so when some fins
    stall the side force, roll and yaw moments of the tail depend on α and δe, and yaw authority is lost."""
    K, cg, sg, rf, k_i = pv[FIN_K], pv[FIN_COS], pv[FIN_SIN], pv[FIN_RADIUS], pv[UPWASH]
    pitch = k_i * (cg * alpha_f) + (pv[TAU_E] * cg) * elevator
    yaw = k_i * (sg * beta_f) - (pv[TAU_R] * sg) * rudder
    tau_a = pv[AIL] / (4.0 * K * rf) if K * rf != 0.0 else 0.0
    common = tau_a * aileron - k_i * (rf * p * inv_v)
    n1 = fin_normal_force(pv, pitch + yaw + common)        # fin signs (s_e, s_r) = (+, +)
    n2 = fin_normal_force(pv, pitch - yaw + common)        # (+, −)
    n3 = fin_normal_force(pv, -pitch + yaw + common)       # (−, +)
    n4 = fin_normal_force(pv, -pitch - yaw + common)       # (−, −)
    return K * cg * (n1 + n2 - n3 - n4), K * sg * (n1 - n2 + n3 - n4), K * rf * (n1 + n2 + n3 + n4)


@jitable
def derivative_table(pv, V, alpha, beta, p, q, r, elevator, aileron, rudder):
    """Linear stability and control derivatives with C_D = C_D0 + k_L C_L² + k_Y C_Y²."""
    half_inv_v = 0.5 / V
    ph, qh, rh = p * pv[B] * half_inv_v, q * pv[C] * half_inv_v, r * pv[B] * half_inv_v
    c_lift = pv[CL0] + pv[CLA] * alpha + pv[CLQ] * qh + pv[CLDE] * elevator
    c_side = pv[CYB] * beta + pv[CYP] * ph + pv[CYR] * rh + pv[CYDR] * rudder
    c_drag = pv[CD0] + pv[KL] * (c_lift * c_lift) + pv[KY] * (c_side * c_side)
    c_roll = pv[CLLB] * beta + pv[CLLP] * ph + pv[CLLR] * rh + pv[CLLDA] * aileron + pv[CLLDR] * rudder
    c_pitch = pv[CM0] + pv[CMA] * alpha + pv[CMQ] * qh + pv[CMDE] * elevator
    c_yaw = pv[CNB] * beta + pv[CNP] * ph + pv[CNR] * rh + pv[CNDR] * rudder + pv[CNDA] * aileron
    return c_drag, c_side, c_lift, c_roll, c_pitch, c_yaw


@jitable
def gusted_coefficients(pv, V, alpha, beta, p, q, r, elevator, aileron, rudder, ug, vg, wg):
    """Coefficients (state's α, β, q̄) of the forces that the air-relative flow ``body velocity − gust``
    makes, and the relative airspeed (real states only)."""
    sa, ca, sb, cb = sine(alpha), cosine(alpha), sine(beta), cosine(beta)
    ur, vr, wr = V * ca * cb - ug, V * sb - vg, V * sa * cb - wg
    vrel = np.sqrt(ur * ur + vr * vr + wr * wr)
    a_r, b_r = np.arctan2(wr, ur), np.arcsin(vr / vrel)
    c_d, c_y, c_l, c_roll, c_pitch, c_yaw = coefficients(pv, vrel, a_r, b_r, p, q, r, elevator, aileron, rudder)
    sr, cr = sine(a_r), cosine(a_r)
    cx, cz = -c_d * cr + c_l * sr, -c_d * sr - c_l * cr     # body-axis force coefficients
    k = (vrel / V) ** 2
    return (-(cx * ca + cz * sa) * k, c_y * k, (cx * sa - cz * ca) * k, c_roll * k, c_pitch * k,
            c_yaw * k), vrel


# --- equations of motion (paper Eqs. 4-9, 17-22) -------------------------------------------------


@jitable
def thrust(pv, throttle, airspeed):
    """T = η·T_max, or in power mode T = η·P_m/V (Eq. 32, efficiency included in P_m)."""
    if pv[POWER_MODE] != 0.0:
        return throttle * pv[P_MAX] / airspeed
    return throttle * pv[T_MAX]


@jitable
def wind_angles(alpha, beta, phi, theta):
    """(sin γ, cos γ sin μ, cos γ cos μ) from body attitude and flow angles (zero wind)."""
    sa, ca, sb, cb = sine(alpha), cosine(alpha), sine(beta), cosine(beta)
    sp, cp, st, ct = sine(phi), cosine(phi), sine(theta), cosine(theta)
    sin_gamma = ca * cb * st - (sb * sp + sa * cb * cp) * ct
    cg_smu = st * ca * sb + sp * ct * cb - sa * sb * cp * ct
    cg_cmu = st * sa + ca * cp * ct
    return sin_gamma, cg_smu, cg_cmu


@jitable
def rates(pv, V, alpha, beta, p, q, r, phi, theta, throttle, elevator, aileron, rudder, tilt, density):
    """ẋ of the 8 states (V, α, β, p, q, r, φ, θ) in still air, Eqs. 7-8 and 17-22."""
    coeffs = coefficients(pv, V, alpha, beta, p, q, r, elevator, aileron, rudder)
    return motion(pv, coeffs, thrust(pv, throttle, V), V, alpha, beta, p, q, r, phi, theta, tilt, density)


@jitable
def gusted_rates(pv, V, alpha, beta, p, q, r, phi, theta, throttle, elevator, aileron, rudder, tilt, density,
                 ug, vg, wg):
    """:func:`rates` with the aerodynamic forces (and the power-mode thrust) of the air-relative flow
    ``body velocity − (u_g, v_g, w_g)`` (real states only)."""
    coeffs, v_air = gusted_coefficients(pv, V, alpha, beta, p, q, r, elevator, aileron, rudder, ug, vg, wg)
    return motion(pv, coeffs, thrust(pv, throttle, v_air), V, alpha, beta, p, q, r, phi, theta, tilt, density)


@jitable
def motion(pv, coeffs, T, V, alpha, beta, p, q, r, phi, theta, tilt, density):
    """Eqs. 7-8 and 17-22 given the aerodynamic coefficients and the thrust T. The paper's b_z is the
    CB's height above the CG, so that −B·b_z·sin θ and −B·b_z·sin φ cos θ restore (a pendulum)."""
    c_drag, c_side, c_lift, c_roll, c_pitch, c_yaw = coeffs
    sa, ca, sb, cb = sine(alpha), cosine(alpha), sine(beta), cosine(beta)
    sphi, cphi, sth, cth = sine(phi), cosine(phi), sine(theta), cosine(theta)
    sz, cz = sine(tilt), cosine(tilt)
    qS = 0.5 * density * V * V * pv[S]
    pend = pv[BUOYANCY] * pv[ARM]
    jx, jy, jz, jxz = pv[JX], pv[JY], pv[JZ], pv[JXZ]
    p_dot = ((jy - jz) * q * r + jxz * p * q - pend * sphi * cth + qS * pv[B] * c_roll) / jx
    q_dot = ((jz - jx) * p * r + jxz * (r * r - p * p) - pend * sth + T * pv[DZ] * cz
             + qS * pv[C] * c_pitch) / jy
    r_dot = ((jx - jy) * p * q - jxz * q * r + qS * pv[B] * c_yaw) / jz
    t_axial = T * (cz * ca - sz * sa)
    W = pv[W_HEAVY]
    sin_gamma, cg_smu, cg_cmu = wind_angles(alpha, beta, phi, theta)
    v_dot = (t_axial * cb - qS * (c_drag * cb - c_side * sb) - W * sin_gamma) / pv[MX]
    alpha_dot = q - ((p * ca + r * sa) * sb
                     + (T * (cz * sa + sz * ca) + qS * c_lift - W * cg_cmu) / (V * pv[MZ])) / cb
    beta_dot = (p * sa - r * ca) + (-t_axial * sb + qS * (c_side * cb + c_drag * sb)
                                    + W * cg_smu) / (V * pv[MY])
    phi_dot = p + (q * sphi + r * cphi) * sth / cth
    theta_dot = q * cphi - r * sphi
    return v_dot, alpha_dot, beta_dot, p_dot, q_dot, r_dot, phi_dot, theta_dot


@jitable
def turn_rate(q, r, phi, theta):
    """ψ̇ of Eq. 9."""
    return (q * sine(phi) + r * cosine(phi)) / cosine(theta)


@jitable
def kinematics(V, alpha, beta, q, r, phi, theta, psi):
    """(ψ̇, ẋ_E, ẏ_E, ż_E) of the 12-state model: Eq. 9 and Eqs. 4-6 (earth axes, z down, still air)."""
    sa, ca, sb, cb = sine(alpha), cosine(alpha), sine(beta), cosine(beta)
    sphi, cphi, sth, cth = sine(phi), cosine(phi), sine(theta), cosine(theta)
    spsi, cpsi = sine(psi), cosine(psi)
    u, v, w = V * ca * cb, V * sb, V * sa * cb          # body-axis velocity
    psi_dot = turn_rate(q, r, phi, theta)
    x_dot = u * cpsi * cth + v * (cpsi * sth * sphi - spsi * cphi) + w * (cpsi * sth * cphi + spsi * sphi)
    y_dot = u * spsi * cth + v * (spsi * sth * sphi + cpsi * cphi) + w * (spsi * sth * cphi - cpsi * sphi)
    z_dot = -u * sth + v * cth * sphi + w * cth * cphi
    return psi_dot, x_dot, y_dot, z_dot


@jitable
def earth_to_body(n, e, d, phi, theta, psi):
    """Body components of an earth-axis (north, east, down) vector."""
    sp, cp, st, ct, ss, cs = sine(phi), cosine(phi), sine(theta), cosine(theta), sine(psi), cosine(psi)
    return (ct * cs * n + ct * ss * e - st * d,
            (sp * st * cs - cp * ss) * n + (sp * st * ss + cp * cs) * e + sp * ct * d,
            (cp * st * cs + sp * ss) * n + (cp * st * ss - sp * cs) * e + cp * ct * d)


# --- compiled entry points (batched over columns; few signatures: float64 and complex128) -----------


@jitable
def _column_rates(pv, X, j):
    return rates(pv, X[0, j], X[1, j], X[2, j], X[3, j], X[4, j], X[5, j], X[6, j], X[7, j], X[8, j],
                 X[9, j], X[10, j], X[11, j], X[12, j], X[13, j])


@kernel
def derivative_columns(pv, X, out):
    """out[:, j] = ẋ (8 states) of column j of X = [8 states, 5 controls, density] (14, K); float or complex."""
    for j in range(X.shape[1]):
        f = _column_rates(pv, X, j)
        for i in range(N_STATES):
            out[i, j] = f[i]


@kernel
def jacobian_columns(pv, X, out):
    """out[:, :, j] = ∂ẋ/∂[x, controls, ρ] (8, 14) at column j of the real X (14, K): complex step, exact
    to rounding (one complex evaluation per input)."""
    _complex_step_columns(pv, X, N_INPUTS, out)


@kernel
def first_jacobian_columns(pv, X, n_dirs, out):
    """out[:, :n_dirs, j]: the first ``n_dirs`` columns of :func:`jacobian_columns` (the same numbers), e.g.
    ∂ẋ/∂x alone with n_dirs = 8."""
    _complex_step_columns(pv, X, n_dirs, out)


@jitable
def _complex_step_columns(pv, X, n_dirs, out):
    Z = np.empty((N_INPUTS, 1), dtype=np.complex128)
    for j in range(X.shape[1]):
        for k in range(N_INPUTS):
            Z[k, 0] = X[k, j]
        for k in range(n_dirs):
            Z[k, 0] = X[k, j] + 1j * COMPLEX_STEP
            f = _column_rates(pv, Z, 0)
            for i in range(N_STATES):
                out[i, k, j] = f[i].imag / COMPLEX_STEP
            Z[k, 0] = X[k, j]


@kernel
def derivative_12(pv, y, throttle, elevator, aileron, rudder, tilt, density, gusted, ug, vg, wg, wn, we, wd):
    """ẏ (12,) of the 12-state model at one real state; gusts in body axes, steady wind in earth axes."""
    out = np.empty(12)
    if gusted:
        f = gusted_rates(pv, y[0], y[1], y[2], y[3], y[4], y[5], y[6], y[7], throttle, elevator, aileron, rudder,
                         tilt, density, ug, vg, wg)
    else:
        f = rates(pv, y[0], y[1], y[2], y[3], y[4], y[5], y[6], y[7], throttle, elevator, aileron, rudder, tilt,
                  density)
    for i in range(N_STATES):
        out[i] = f[i]
    psi_dot, x_dot, y_dot, z_dot = kinematics(y[0], y[1], y[2], y[4], y[5], y[6], y[7], y[8])
    out[8], out[9], out[10], out[11] = psi_dot, x_dot + wn, y_dot + we, z_dot + wd
    return out


@kernel
def body_gust(n, e, d, phi, theta, psi):
    """:func:`earth_to_body` for one real vector (the simulator's gusts)."""
    return earth_to_body(n, e, d, phi, theta, psi)


@kernel
def wind_angle_columns(alpha, beta, phi, theta, out):
    """out[:, j] = :func:`wind_angles` of the j-th entries of four 1-D arrays (float or complex): the
    constraint rows of the constrained problems."""
    for j in range(alpha.size):
        out[0, j], out[1, j], out[2, j] = wind_angles(alpha[j], beta[j], phi[j], theta[j])
