# Every number the paper publishes, as data (the paper: /work/shared/reference/paper.md, "Numerical Approach
# to Maneuver Design and Feasibility Evaluation for the Autonomy of Airship").
# Units are in the keys (deg, deg/s, m/s, kg/m^3, m). The paper prints states x = [V, α, β, p, q, r, φ, θ]
# "with velocity in m/s and angles in degrees"; p, q, r are read as deg/s (then r/cos θ of Eq. 42 is
# 0.978 deg/s and V/ψ̇ ≈ 745 m, the paper's ≈ 740 m turn radius).
# role: calibration = used by reference/calibration.yaml to fit the default vehicle; held_out = a check.
# Read by airship_cli.calibration.paper (make paper -> docs/paper-reproduction.md).
source: paper.md (Sects. 4-5, Eqs. 25-43, Figs. 3-14)
tolerances:                       # the goals of issue 6
  relative: 0.05                  # every trim quantity within 5 %
  angle_deg: 0.5                  # angles within 0.5 deg
  rate_degps: 0.01                # rates: 5 % or this, whichever is larger (p of Eq. 29 is 0.032 deg/s)
  hopf_fraction_of_range: 0.05    # Hopf locations within 5 % of the continuation parameter's range
trims:
  level_hopf:
    equations: "26-27"
    role: held_out
    scenario: straight_level      # γ = β = φ = 0; throttle, rudder, aileron freed; δe swept
    constraints: {gamma_deg: 0.0, beta_deg: 0.0, phi_deg: 0.0}
    at: {elevator_deg: 1.0657}
    hopf: true                    # pendulum mode, the high-speed end of the stable level trims
    states: {V_mps: 15.7686, alpha_deg: -0.3912, beta_deg: 0.0, p_degps: 0.0, q_degps: 0.0, r_degps: 0.0,
             phi_deg: 0.0, theta_deg: -0.3912}
    controls: {throttle: 0.2307, elevator_deg: 1.0657, aileron_deg: 0.0, rudder_deg: 0.0}
  turn_hopf:
    equations: "29-30"
    role: held_out
    scenario: level_turn          # γ = 0, β = −25°, φ = 0; throttle, rudder, aileron freed; δe swept
    constraints: {gamma_deg: 0.0, beta_deg: -25.0, phi_deg: 0.0}
    at: {elevator_deg: 5.4214}
    hopf: true                    # pendulum mode; needs η = 1.2253 > 1: not achievable
    states: {V_mps: 16.5822, alpha_deg: -1.6291, beta_deg: -25.0, p_degps: 0.0320, q_degps: 0.0,
             r_degps: 1.1248, phi_deg: 0.0, theta_deg: -1.6291}
    controls: {throttle: 1.2253, elevator_deg: 5.4214, aileron_deg: -3.3578, rudder_deg: -19.5993}
  climb_hopf:
    equations: "34-35"
    role: calibration
    scenario: ascend_min_time     # γ = 10°, β = φ = 0, η = 1, ζ = 45°; δe, δa, δr freed; ρ swept
    constraints: {gamma_deg: 10.0, beta_deg: 0.0, phi_deg: 0.0}
    at: {density_kgpm3: 0.1557}
    hopf: true
    states: {V_mps: 16.6446, alpha_deg: 1.3431, beta_deg: 0.0, p_degps: 0.0, q_degps: 0.0, r_degps: 0.0,
             phi_deg: 0.0, theta_deg: 11.3926}
    controls: {throttle: 1.0, tilt_deg: 45.0, elevator_deg: -12.3505, aileron_deg: 0.0, rudder_deg: 0.0}
  helix_hopf:
    equations: "37-38"
    role: held_out
    scenario: ascend_helical      # γ = 10°, β = 5°, φ = 0, η = 1, ζ = 45°; δe, δa, δr freed; ρ swept
    constraints: {gamma_deg: 10.0, beta_deg: 5.0, phi_deg: 0.0}
    at: {density_kgpm3: 0.1550}
    hopf: true
    states: {V_mps: 16.0369, alpha_deg: 1.4108, beta_deg: 5.0, p_degps: 0.0652, q_degps: 0.0,
             r_degps: -0.3203, phi_deg: 0.0, theta_deg: 11.4991}
    controls: {throttle: 1.0, tilt_deg: 45.0, elevator_deg: -13.7454, aileron_deg: 0.4804, rudder_deg: 7.0004}
  level_cruise:
    equations: "40-41"
    role: calibration
    scenario: straight_level
    constraints: {gamma_deg: 0.0, beta_deg: 0.0, phi_deg: 0.0}
    at: {elevator_deg: 1.3145}
    hopf: false
    stable: true                  # "a feasible state and control trim corresponding to a stable ... condition"
    states: {V_mps: 14.6671, alpha_deg: -0.4810, beta_deg: 0.0, p_degps: 0.0, q_degps: 0.0, r_degps: 0.0,
             phi_deg: 0.0, theta_deg: -0.4810}
    controls: {throttle: 0.1913, elevator_deg: 1.3145, aileron_deg: 0.0, rudder_deg: 0.0}
  turn_tight:
    equations: "42-43"
    role: calibration
    scenario: level_turn
    constraints: {gamma_deg: 0.0, beta_deg: -25.0, phi_deg: 0.0}
    at: {elevator_deg: 18.0558}
    hopf: false
    stable: true                  # "a stable and achievable minimum radius of turn"
    states: {V_mps: 12.7204, alpha_deg: -4.7627, beta_deg: -25.0, p_degps: 0.0812, q_degps: 0.0,
             r_degps: 0.9750, phi_deg: 0.0, theta_deg: -4.7627}
    controls: {throttle: 0.8216, elevator_deg: 18.0558, aileron_deg: -15.9716, rudder_deg: -27.6369}
findings:                         # the paper's other published numbers and qualitative results
  min_energy_level:
    where: Sect. 4.1, Fig. 3
    role: held_out
    scenario: straight_level
    text: minimum-energy straight and level flight (least throttle among the stable trims)
    values: {throttle: 0.128, elevator_deg: 7.5}
  min_time_level:
    where: Sect. 4.1, Fig. 3
    role: held_out
    scenario: straight_level
    text: minimum-time straight and level flight (fastest stable trim, next to the Hopf)
    values: {throttle: 0.23, elevator_deg: 1.05}
  level_stability:
    where: Sect. 4.1, Fig. 3
    role: held_out
    scenario: straight_level
    text: level trims are stable at low speed (above the Hopf elevator) and lose stability through the
      pendulum-mode Hopf at high speed
  turn_performance:
    where: Sect. 4.2, Figs. 4-5
    role: held_out
    scenario: level_turn
    text: fastest and tightest feasible turn near δe ≈ 20°, turn rate ≈ 1 deg/s, radius ≈ 730 m
    values: {turn_rate_degps: 1.0, turn_radius_m: 730.0, elevator_deg: 20.0}
    approximate: true             # "approximately 1 deg/s and 730 m"
  turn_rudder_saturation:
    where: Sect. 4.2
    role: held_out
    scenario: level_turn
    text: the rudder reaches its limit (30 deg) just beyond δe ≈ 20°
    values: {elevator_deg: 20.0}
    approximate: true
  turn_hopf_infeasible:
    where: Sect. 4.2
    role: held_out
    scenario: level_turn
    text: the turn's Hopf needs more than full throttle (η = 1.2253); the achievable turns (η ≤ 1) are stable
  climb_instability:
    where: Sect. 4.3, Figs. 6-8
    role: calibration             # it is the Hopf of Eqs. 34-35
    scenario: [ascend_min_time, ascend_helical]
    text: both η = 1, ζ = 45° climbs become unstable at ρ ≈ 0.15 kg/m^3 (≈ 16 670 m); speed rises to its maximum
    values: {density_kgpm3: 0.15, altitude_m: 16670.0}
    approximate: true
  speed_climb_throttle:
    where: Sect. 4.3, Fig. 9
    role: held_out
    scenario: ascend_speed
    text: V = 13.5 m/s, γ = 3° cannot be held above ρ ≈ 0.45 kg/m^3 (throttle would exceed 1)
    values: {density_kgpm3: 0.45}
    approximate: true
  speed_climb_feasible:
    where: Sect. 5.2, Figs. 9, 12-14
    role: held_out
    scenario: ascend_speed
    text: the V = 13.5 m/s, γ = 3° climb is flown in open loop up to the operational density of about
      0.075 kg/m^3, so its trims are feasible (every control within its limits) down to that density
    values: {density_kgpm3: 0.075}
    approximate: true
  bank_and_skid_authority:
    where: Sect. 4.2
    role: held_out
    text: full aileron gives a bank of only about ±5°, full rudder a skid of about ±30°
    values: {phi_deg: 5.0, beta_deg: 30.0}
    approximate: true
  simulated_turn_radius:
    where: Sect. 5.1, Figs. 10-11
    role: held_out
    text: 500 s at the cruise controls (Eq. 41), then the tight-turn controls (Eq. 43), open loop; the
      trajectory's turn radius is ≈ 740 m (and ≈ 7300 m are flown in the first 500 s at ≈ 14.6 m/s)
    values: {turn_radius_m: 740.0, distance_m: 7300.0}
    approximate: true
  helical_climb_excursion:
    where: Sect. 5.2, Figs. 13-14
    role: held_out
    text: open-loop helical climb (Fig. 7 schedules, η = 1, ζ = 45°) from sea level to ρ ≈ 0.15; lateral
      excursion at most 5000 m
    values: {lateral_excursion_m: 5000.0}
    bound: upper
