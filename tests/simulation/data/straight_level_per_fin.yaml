# The straight and level branch of straight_level.yaml with the fin-by-fin X tail (fins.model: per_fin),
# around the stable trim at elevator 1.3145 deg (tests only).
name: straight_level_per_fin
description: Straight and level flight with the per-fin tail, gamma = beta = phi = 0, swept in elevator
vehicle: stratospheric_gertler
condition:
  density_kgpm3: 0.075
  controls: {tilt_deg: 0.0}
  vehicle: {propulsion.mode: thrust, propulsion.max_thrust_N: 6000.0, aerodynamics.fins.model: per_fin}
continuation:
  parameter: elevator_deg
  start: 1.3145
  range: [1.0, 2.0]
  direction: both
  step: {initial: 0.01, min: 1.0e-7, max: 0.1}
  max_points: 40
constraints: {gamma_deg: 0.0, beta_deg: 0.0, phi_deg: 0.0}
free: [throttle, rudder, aileron]
