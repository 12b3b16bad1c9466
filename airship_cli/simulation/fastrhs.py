"""The 12-state equations of motion for one state at a time, in plain ``math`` (the simulator's hot path).

:func:`airship_cli.model.state_derivative_12` is the reference: vectorised numpy, about 40 µs per
call on one state. An ODE solver calls the right-hand side one state at a time, tens of thousands
of times per flight, so this module writes the same equations (Eqs. 4-9, 17-22 and both
aerodynamic models of :mod:`airship_cli.model.aero`, with the lumped or the per-fin X tail) with Python
floats and ``math``, about ten times cheaper. :func:`check_against_model` compares the two; the
simulator runs it before every phase and falls back to the reference model if they disagree (the
model may be recalibrated).

Disturbances enter through the relative wind (see :mod:`airship_cli.simulation.disturbances`): the
aerodynamic forces and moments are evaluated at the air-relative body velocity ``(u - u_g, v - v_g,
w - w_g)`` and turned back into the paper's coefficients at the state's own α, β and dynamic pressure.
"""

from __future__ import annotations

import math
from bisect import bisect_right

import numpy as np

from airship_cli.model import atmosphere as _atm
from airship_cli.model.params import AERO_DERIVATIVES, Params

_G0 = _atm.G0_MPS2
_R = _atm.R_AIR_JPKGK
_RE = _atm.EARTH_RADIUS_M
_HB = [float(v) for v in _atm._H_BASE]
_LB = [float(v) for v in _atm._LAPSE]
_TB = [float(v) for v in _atm._T_BASE]
_PB = [float(v) for v in _atm._P_BASE]
_EXPO = [(-_G0 / (_R * lapse) if lapse != 0.0 else 0.0) for lapse in _LB]


def isa_density(altitude_m: float) -> float:
    """ISA density [kg/m³] at one geometric altitude [m] (same formulas as ``atmosphere.isa``)."""
    h = _RE * altitude_m / (_RE + altitude_m)
    i = bisect_right(_HB, h) - 1
    i = 0 if i < 0 else i
    t_b, lapse, dh = _TB[i], _LB[i], h - _HB[i]
    if lapse == 0.0:
        return _PB[i] * math.exp(-_G0 * dh / (_R * t_b)) / (_R * t_b)
    temperature = t_b + lapse * dh
    return _PB[i] * (temperature / t_b) ** _EXPO[i] / (_R * temperature)


def coefficient_function(P: Params):
    """``f(V, α, β, p, q, r, δe, δa, δr) -> (C_D, C_Y, C_L, C_l, C_m, C_n)`` for floats."""
    if P.aero_kind == AERO_DERIVATIVES:
        return _derivatives(P)
    return _jones_delaurier(P)


def _jones_delaurier(P: Params):
    if P.per_fin:
        return _jones_delaurier_per_fin(P)
    sin, cos = math.sin, math.cos
    cd0, cx2, hf, hm = P.cd0_S, P.cx2_S, P.hull_force_m2, P.hull_moment_m3
    cf, cm, ff, ffy, lf = P.crossflow_force_m2, P.crossflow_moment_m3, P.fin_force_m2, P.fin_force_yaw_m2, P.fin_arm_m
    tau_e, tau_r, amom = P.tau_e, P.tau_r, P.aileron_moment_m3
    lp, mq, nr, clb = P.hull_lp_m3 - P.fin_roll_damping_m4, P.hull_mq_m3, P.hull_nr_m3, P.clbeta_m3
    inv_s, inv_sb, inv_sc = 1.0 / P.S, 1.0 / (P.S * P.b), 1.0 / (P.S * P.c)

    def coefficients(V, alpha, beta, p, q, r, elevator, aileron, rudder):
        sa, ca, sb, cb = sin(alpha), cos(alpha), sin(beta), cos(beta)
        inv_v = 1.0 / V
        s2a, s2b = 2.0 * sa * ca, 2.0 * sb * cb
        munk_a, munk_b = s2a * cos(0.5 * alpha), s2b * cos(0.5 * beta)
        cross_a, cross_b = sa * abs(sa), sb * abs(sb)
        fin_z = ff * (0.5 * sin(2.0 * (alpha + q * lf * inv_v)) + tau_e * elevator)
        fin_y = ffy * (0.5 * sin(2.0 * (beta - r * lf * inv_v)) - tau_r * rudder)
        cacb = ca * cb
        x_force = -cd0 * cacb * cacb - cx2 * (s2a * sin(0.5 * alpha) + s2b * sin(0.5 * beta))
        up_force = hf * munk_a + cf * cross_a + fin_z
        y_force = -(hf * munk_b + cf * cross_b + fin_y)
        m_pitch = hm * munk_a + cm * cross_a - lf * fin_z + mq * q * inv_v
        n_yaw = -hm * munk_b - cm * cross_b + lf * fin_y + nr * r * inv_v
        l_roll = amom * aileron + lp * p * inv_v + clb * beta
        cx, cz = x_force * inv_s, -up_force * inv_s
        return (-(cx * ca + cz * sa), y_force * inv_s, cx * sa - cz * ca,
                l_roll * inv_sb, m_pitch * inv_sc, n_yaw * inv_sb)

    return coefficients


def _jones_delaurier_per_fin(P: Params):
    """The hull of :func:`_jones_delaurier` with the fin-by-fin X tail (``fins.model: per_fin``,
    ``model.aero._per_fin``): each of the four fins at its own incidence through ½ sin 2a."""
    sin, cos = math.sin, math.cos
    cd0, cx2, hf, hm = P.cd0_S, P.cx2_S, P.hull_force_m2, P.hull_moment_m3
    cf, cm, lf = P.crossflow_force_m2, P.crossflow_moment_m3, P.fin_arm_m
    lp, mq, nr, clb = P.hull_lp_m3, P.hull_mq_m3, P.hull_nr_m3, P.clbeta_m3
    k_fin, cg, sg, rf = P.fin_each_m2, P.fin_cos, P.fin_sin, P.fin_roll_radius_m
    kz, ky, kr = k_fin * cg, k_fin * sg, k_fin * rf
    te, tr = P.tau_e * cg, P.tau_r * sg
    tau_a = P.aileron_moment_m3 / (4.0 * k_fin * rf) if k_fin * rf != 0.0 else 0.0
    inv_s, inv_sb, inv_sc = 1.0 / P.S, 1.0 / (P.S * P.b), 1.0 / (P.S * P.c)

    def coefficients(V, alpha, beta, p, q, r, elevator, aileron, rudder):
        sa, ca, sb, cb = sin(alpha), cos(alpha), sin(beta), cos(beta)
        inv_v = 1.0 / V
        s2a, s2b = 2.0 * sa * ca, 2.0 * sb * cb
        munk_a, munk_b = s2a * cos(0.5 * alpha), s2b * cos(0.5 * beta)
        cross_a, cross_b = sa * abs(sa), sb * abs(sb)
        pitch = cg * (alpha + q * lf * inv_v) + te * elevator
        yaw = sg * (beta - r * lf * inv_v) - tr * rudder
        common = tau_a * aileron - rf * p * inv_v
        h1 = 0.5 * sin(2.0 * (pitch + yaw + common))        # fin signs (s_e, s_r) = (+, +)
        h2 = 0.5 * sin(2.0 * (pitch - yaw + common))        # (+, -)
        h3 = 0.5 * sin(2.0 * (-pitch + yaw + common))       # (-, +)
        h4 = 0.5 * sin(2.0 * (-pitch - yaw + common))       # (-, -)
        fin_z = kz * (h1 + h2 - h3 - h4)
        fin_y = ky * (h1 - h2 + h3 - h4)
        cacb = ca * cb
        x_force = -cd0 * cacb * cacb - cx2 * (s2a * sin(0.5 * alpha) + s2b * sin(0.5 * beta))
        up_force = hf * munk_a + cf * cross_a + fin_z
        y_force = -(hf * munk_b + cf * cross_b + fin_y)
        m_pitch = hm * munk_a + cm * cross_a - lf * fin_z + mq * q * inv_v
        n_yaw = -hm * munk_b - cm * cross_b + lf * fin_y + nr * r * inv_v
        l_roll = kr * (h1 + h2 + h3 + h4) + lp * p * inv_v + clb * beta
        cx, cz = x_force * inv_s, -up_force * inv_s
        return (-(cx * ca + cz * sa), y_force * inv_s, cx * sa - cz * ca,
                l_roll * inv_sb, m_pitch * inv_sc, n_yaw * inv_sb)

    return coefficients


def _derivatives(P: Params):
    def coefficients(V, alpha, beta, p, q, r, elevator, aileron, rudder):
        half_inv_v = 0.5 / V
        ph, qh, rh = p * P.b * half_inv_v, q * P.c * half_inv_v, r * P.b * half_inv_v
        c_lift = P.CL0 + P.CLa * alpha + P.CLq * qh + P.CLde * elevator
        c_side = P.CYb * beta + P.CYp * ph + P.CYr * rh + P.CYdr * rudder
        c_drag = P.CD0 + P.kL * c_lift**2 + P.kY * c_side**2
        c_roll = P.Clb * beta + P.Clp * ph + P.Clr * rh + P.Clda * aileron + P.Cldr * rudder
        c_pitch = P.Cm0 + P.Cma * alpha + P.Cmq * qh + P.Cmde * elevator
        c_yaw = P.Cnb * beta + P.Cnp * ph + P.Cnr * rh + P.Cndr * rudder + P.Cnda * aileron
        return c_drag, c_side, c_lift, c_roll, c_pitch, c_yaw

    return coefficients


def gusted_coefficients(coefficients, V, alpha, beta, p, q, r, de, da, dr, ug, vg, wg):
    """Coefficients (state's α, β, q̄) of the forces the air-relative flow ``body velocity − gust`` makes.

    Returns the six coefficients and the relative airspeed."""
    sa, ca, sb, cb = math.sin(alpha), math.cos(alpha), math.sin(beta), math.cos(beta)
    ur, vr, wr = V * ca * cb - ug, V * sb - vg, V * sa * cb - wg
    vrel = math.sqrt(ur * ur + vr * vr + wr * wr)
    a_r, b_r = math.atan2(wr, ur), math.asin(vr / vrel)
    c_d, c_y, c_l, c_roll, c_pitch, c_yaw = coefficients(vrel, a_r, b_r, p, q, r, de, da, dr)
    sr, cr = math.sin(a_r), math.cos(a_r)
    cx, cz = -c_d * cr + c_l * sr, -c_d * sr - c_l * cr     # body-axis force coefficients
    k = (vrel / V) ** 2
    return ((-(cx * ca + cz * sa) * k, c_y * k, (cx * sa - cz * ca) * k, c_roll * k, c_pitch * k,
             c_yaw * k), vrel)


def earth_to_body(n, e, d, phi, theta, psi):
    """Body components of an earth-axis (north, east, down) vector."""
    sp, cp, st, ct, ss, cs = (math.sin(phi), math.cos(phi), math.sin(theta), math.cos(theta),
                              math.sin(psi), math.cos(psi))
    return (ct * cs * n + ct * ss * e - st * d,
            (sp * st * cs - cp * ss) * n + (sp * st * ss + cp * cs) * e + sp * ct * d,
            (cp * st * cs + sp * ss) * n + (cp * st * ss - sp * cs) * e + cp * ct * d)


def make_rhs(P: Params, controls_of, wind=(0.0, 0.0, 0.0), gust_of=None):
    """``rhs(t, y) -> list`` of the 12-state model with ISA density at −z_E.

    ``controls_of(t, h, rho) -> (η, δe, δa, δr, ζ)`` (h = −z_E); ``wind`` a steady earth-axis wind [m/s] added to the
    ground velocity; ``gust_of(t, phi, theta, psi) -> (u_g, v_g, w_g)`` body-axis gust velocity or None.
    """
    sin, cos = math.sin, math.cos
    coefficients = coefficient_function(P)
    jx, jy, jz, jxz = P.jx, P.jy, P.jz, P.jxz
    pend, S, b, c, dz = P.buoyancy_N * P.pendulum_arm_m, P.S, P.b, P.c, P.dz_m
    mx, my, mz, W = P.mx_kg, P.my_kg, P.mz_kg, P.heaviness_N
    power_mode, t_max, p_max = P.power_mode, P.max_thrust_N, P.max_power_W
    wn, we, wd = (float(w) for w in wind)

    def rhs(t, y):
        V, alpha, beta, p, q, r, phi, theta, psi, _x, _y, z = y.tolist()
        rho = isa_density(-z)
        throttle, de, da, dr, tilt = controls_of(t, -z, rho)
        if gust_of is None:
            cd, cy, cl, c_roll, c_pitch, c_yaw = coefficients(V, alpha, beta, p, q, r, de, da, dr)
            v_air = V
        else:
            ug, vg, wg = gust_of(t, phi, theta, psi)
            (cd, cy, cl, c_roll, c_pitch, c_yaw), v_air = gusted_coefficients(
                coefficients, V, alpha, beta, p, q, r, de, da, dr, ug, vg, wg)
        sa, ca, sb, cb = sin(alpha), cos(alpha), sin(beta), cos(beta)
        sphi, cphi, sth, cth = sin(phi), cos(phi), sin(theta), cos(theta)
        sz, cz = sin(tilt), cos(tilt)
        thrust = throttle * p_max / v_air if power_mode else throttle * t_max
        qS = 0.5 * rho * V * V * S
        p_dot = ((jy - jz) * q * r + jxz * p * q - pend * sphi * cth + qS * b * c_roll) / jx
        q_dot = ((jz - jx) * p * r + jxz * (r * r - p * p) - pend * sth + thrust * dz * cz
                 + qS * c * c_pitch) / jy
        r_dot = ((jx - jy) * p * q - jxz * q * r + qS * b * c_yaw) / jz
        t_axial = thrust * (cz * ca - sz * sa)
        if W != 0.0:
            sin_g = ca * cb * sth - (sb * sphi + sa * cb * cphi) * cth
            cg_smu = sth * ca * sb + sphi * cth * cb - sa * sb * cphi * cth
            cg_cmu = sth * sa + ca * cphi * cth
        else:
            sin_g = cg_smu = cg_cmu = 0.0
        v_dot = (t_axial * cb - qS * (cd * cb - cy * sb) - W * sin_g) / mx
        alpha_dot = q - ((p * ca + r * sa) * sb + (thrust * (cz * sa + sz * ca) + qS * cl - W * cg_cmu)
                         / (V * mz)) / cb
        beta_dot = (p * sa - r * ca) + (-t_axial * sb + qS * (cy * cb + cd * sb) + W * cg_smu) / (V * my)
        turn = q * sphi + r * cphi
        spsi, cpsi = sin(psi), cos(psi)
        u, v, w = V * ca * cb, V * sb, V * sa * cb
        return [v_dot, alpha_dot, beta_dot, p_dot, q_dot, r_dot, p + turn * sth / cth, q * cphi - r * sphi,
                turn / cth,
                u * cpsi * cth + v * (cpsi * sth * sphi - spsi * cphi) + w * (cpsi * sth * cphi + spsi * sphi) + wn,
                u * spsi * cth + v * (spsi * sth * sphi + cpsi * cphi) + w * (spsi * sth * cphi - cpsi * sphi) + we,
                -u * sth + v * cth * sphi + w * cth * cphi + wd]

    return rhs


def check_against_model(vehicle, y, controls) -> float:
    """Largest relative difference between :func:`make_rhs` and ``model.state_derivative_12`` at ``y``."""
    from airship_cli.model import state_derivative_12

    y = np.asarray(y, dtype=float)
    fixed = tuple(float(v) for v in controls)
    fast = np.array(make_rhs(vehicle.params, lambda t, h, rho: fixed)(0.0, y))
    ref = np.asarray(state_derivative_12(y, np.array(fixed), None, vehicle), dtype=float)
    scale = np.abs(ref) + np.max(np.abs(ref)) * 1e-3 + 1e-12
    return float(np.max(np.abs(fast - ref) / scale))
