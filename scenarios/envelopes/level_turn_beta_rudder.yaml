# WHAT-IF, not the paper's vehicle: the level turn of level_turn_beta.yaml (paper Eq. 28, beta = -25 deg,
# rho = 0.075) with the rudder's travel cut from the shipped 30 deg to +-27.6 deg (the paper's tight-turn
# rudder), to answer "how much rudder does this envelope need, and what if the rudder had +-N deg?".
# The shipped vehicle never saturates its rudder here (|rudder| peaks at 29.2 deg near beta = -32 deg; see
# level_turn_beta.yaml): the rudder that holds beta hardly depends on the elevator (the lumped tail's C_n
# at fixed beta does not depend on alpha or elevator), 27.48 to 27.72 deg along the beta = -25 deg branch,
# so any travel in that band puts a rudder_min point on the branch for the curve to start from.
# The rudder saturation curve is then almost a vertical line in (beta, elevator): beta -25.26 deg at
# elevator 30 deg to -24.73 deg at V_max. Trims to its left need more rudder than +-27.6 deg, so the
# envelope ends there; its corners with the throttle saturation and the Hopf curve are recorded on every
# curve (tests/plotting/test_rudder_envelope.py checks them against one-parameter runs at those beta).
# Other configurations of the shipped vehicle were tried first (docs/scenarios.md): another density
# saturates the rudder only in a band ~2% wide (rho 0.082 to 0.083 at beta = -25 deg; rho 0.2 near
# beta = -10 deg), a wider elevator range, another thrust limit, a fixed tilt or other freed controls not
# at all. The travel is cut in the scenario's limits: the vehicle file has one fin travel for all three
# surfaces (limits.fin_deflection_deg), which would cut the elevator sweep too.
name: level_turn_beta_rudder
description: "What-if: the level-turn envelope in (elevator, beta) with the rudder travel cut to +-27.6 deg"
vehicle: stratospheric_gertler
condition:
  density_kgpm3: 0.075
  controls: {tilt_deg: 0.0}
  vehicle: {propulsion.mode: thrust, propulsion.max_thrust_N: 6000.0}
continuation:
  parameter: elevator_deg
  start: 18.0
  range: [-2.0, 30.0]
  direction: both
  step: {initial: 0.01, min: 1.0e-7, max: 0.1}   # pseudo-arclength in SI units (m/s, rad)
  max_points: 400
  stop_at: [V_max]   # the aerodynamic model is not meant for airspeeds beyond V_max
constraints: {gamma_deg: 0.0, beta_deg: -25.0, phi_deg: 0.0}
free: [throttle, rudder, aileron]
limits: {rudder_deg: [-27.6, 27.6]}   # the what-if: the shipped vehicle's fins travel 30 deg
curves:
  - {from: H, parameter: beta_deg, range: [-35.0, -5.0], name: hopf_beta}
  - {from: SAT throttle_max, parameter: beta_deg, range: [-35.0, -5.0], name: throttle_max_beta}
  - {from: SAT V_max, parameter: beta_deg, range: [-35.0, -5.0], name: vmax_beta}
  - {from: SAT rudder_min, parameter: beta_deg, range: [-35.0, -5.0], name: rudder_min_beta}
