name: turn18
description: Level turn at 18 km, beta = -15 deg, swept in tilt (new-user trial; the branch runs down to V = 0, where the model divides by zero)
vehicle: stratospheric_gertler
condition:
  altitude_km: 18
  controls: {elevator_deg: 10.0}
  vehicle: {propulsion.mode: thrust, propulsion.max_thrust_N: 6000.0}
continuation:
  parameter: tilt_deg
  start: 0.0
  range: [-30.0, 30.0]
  direction: both
  step: {initial: 0.01, min: 1.0e-7, max: 0.1}
  max_points: 300
  stop_at: [V_max]
constraints: {gamma_deg: 0.0, beta_deg: -15.0, phi_deg: 0.0}
free: [throttle, rudder, aileron]
