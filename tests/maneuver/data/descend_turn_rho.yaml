# The user trial's descending turn (issue 15): gamma = -5 deg at 0.8 deg/s, no bank, at rho = 0.1 kg/m^3,
# swept in elevator; its Hopf point followed in density. The rudder saturates (-30 deg) from rho ~0.139 on,
# never on this branch: only a probe branch at another density finds it.
name: descend_turn_rho
description: Descending turn, gamma = -5 deg, turn rate 0.8 deg/s, phi = 0, swept in elevator
vehicle: stratospheric_gertler
condition:
  density_kgpm3: 0.1
  controls: {tilt_deg: 0.0}
  vehicle: {propulsion.mode: thrust, propulsion.max_thrust_N: 6000.0}
continuation:
  parameter: elevator_deg
  start: 15.0
  range: [-5.0, 30.0]
  direction: both
  step: {initial: 0.01, min: 1.0e-7, max: 0.1}
  max_points: 400
  stop_at: [V_max]
constraints: {gamma_deg: -5.0, turn_rate_degps: 0.8, phi_deg: 0.0}
free: [throttle, rudder, aileron]
curves:
  - {from: H, parameter: density_kgpm3, range: [0.06, 0.2], name: hopf_rho}
