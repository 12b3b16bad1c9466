# Written by make paper (airship_cli.calibration.report); read by the drift test.
rows:
- item: level_hopf
  quantity: V_mps
  role: held_out
  paper: 15.7686
  ours: 17.346300669
  tolerance: 0.78843
  met: false
- item: level_hopf
  quantity: alpha_deg
  role: held_out
  paper: -0.3912
  ours: -0.315612412
  tolerance: 0.5
  met: true
- item: level_hopf
  quantity: beta_deg
  role: held_out
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: level_hopf
  quantity: p_degps
  role: held_out
  paper: 0.0
  ours: -0.0
  tolerance: 0.01
  met: true
- item: level_hopf
  quantity: q_degps
  role: held_out
  paper: 0.0
  ours: 0.0
  tolerance: 0.01
  met: true
- item: level_hopf
  quantity: r_degps
  role: held_out
  paper: 0.0
  ours: 0.0
  tolerance: 0.01
  met: true
- item: level_hopf
  quantity: phi_deg
  role: held_out
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: level_hopf
  quantity: theta_deg
  role: held_out
  paper: -0.3912
  ours: -0.315612412
  tolerance: 0.5
  met: true
- item: level_hopf
  quantity: throttle
  role: held_out
  paper: 0.2307
  ours: 0.267860474
  tolerance: 0.011535
  met: false
- item: level_hopf
  quantity: aileron_deg
  role: held_out
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: level_hopf
  quantity: rudder_deg
  role: held_out
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: level_hopf
  quantity: Hopf at elevator_deg
  role: held_out
  paper: 1.0657
  ours: 0.783455365
  tolerance: 0.03441785560348086
  met: false
- item: turn_hopf
  quantity: V_mps
  role: held_out
  paper: 16.5822
  ours: 16.995082303
  tolerance: 0.82911
  met: true
- item: turn_hopf
  quantity: alpha_deg
  role: held_out
  paper: -1.6291
  ours: -1.484516172
  tolerance: 0.5
  met: true
- item: turn_hopf
  quantity: beta_deg
  role: held_out
  paper: -25.0
  ours: -25.0
  tolerance: 0.5
  met: true
- item: turn_hopf
  quantity: p_degps
  role: held_out
  paper: 0.032
  ours: 0.035398359
  tolerance: 0.01
  met: true
- item: turn_hopf
  quantity: q_degps
  role: held_out
  paper: 0.0
  ours: 0.0
  tolerance: 0.01
  met: true
- item: turn_hopf
  quantity: r_degps
  role: held_out
  paper: 1.1248
  ours: 1.365914861
  tolerance: 0.056240000000000005
  met: false
- item: turn_hopf
  quantity: phi_deg
  role: held_out
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: turn_hopf
  quantity: theta_deg
  role: held_out
  paper: -1.6291
  ours: -1.484516172
  tolerance: 0.5
  met: true
- item: turn_hopf
  quantity: throttle
  role: held_out
  paper: 1.2253
  ours: 1.439452004
  tolerance: 0.06126500000000001
  met: false
- item: turn_hopf
  quantity: aileron_deg
  role: held_out
  paper: -3.3578
  ours: -16.213458268
  tolerance: 0.5
  met: false
- item: turn_hopf
  quantity: rudder_deg
  role: held_out
  paper: -19.5993
  ours: -27.720225368
  tolerance: 0.5
  met: false
- item: turn_hopf
  quantity: Hopf at elevator_deg
  role: held_out
  paper: 5.4214
  ours: 5.069029477
  tolerance: 0.19478300723327385
  met: false
- item: climb_hopf
  quantity: V_mps
  role: calibration
  paper: 16.6446
  ours: 16.962800216
  tolerance: 0.83223
  met: true
- item: climb_hopf
  quantity: alpha_deg
  role: calibration
  paper: 1.3431
  ours: 1.062452062
  tolerance: 0.5
  met: true
- item: climb_hopf
  quantity: beta_deg
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: climb_hopf
  quantity: p_degps
  role: calibration
  paper: 0.0
  ours: -0.0
  tolerance: 0.01
  met: true
- item: climb_hopf
  quantity: q_degps
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.01
  met: true
- item: climb_hopf
  quantity: r_degps
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.01
  met: true
- item: climb_hopf
  quantity: phi_deg
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: climb_hopf
  quantity: theta_deg
  role: calibration
  paper: 11.3926
  ours: 11.062452062
  tolerance: 0.5
  met: true
- item: climb_hopf
  quantity: throttle
  role: calibration
  paper: 1.0
  ours: 1.0
  tolerance: 0.05
  met: true
- item: climb_hopf
  quantity: tilt_deg
  role: calibration
  paper: 45.0
  ours: 45.0
  tolerance: 0.5
  met: true
- item: climb_hopf
  quantity: elevator_deg
  role: calibration
  paper: -12.3505
  ours: -13.545139814
  tolerance: 0.5
  met: false
- item: climb_hopf
  quantity: aileron_deg
  role: calibration
  paper: 0.0
  ours: -0.0
  tolerance: 0.5
  met: true
- item: climb_hopf
  quantity: rudder_deg
  role: calibration
  paper: 0.0
  ours: -0.0
  tolerance: 0.5
  met: true
- item: climb_hopf
  quantity: Hopf at density_kgpm3
  role: calibration
  paper: 0.1557
  ours: 0.149038307
  tolerance: 0.02184248922887685
  met: true
- item: helix_hopf
  quantity: V_mps
  role: held_out
  paper: 16.0369
  ours: 16.546374501
  tolerance: 0.801845
  met: true
- item: helix_hopf
  quantity: alpha_deg
  role: held_out
  paper: 1.4108
  ours: 1.138954966
  tolerance: 0.5
  met: true
- item: helix_hopf
  quantity: beta_deg
  role: held_out
  paper: 5.0
  ours: 5.0
  tolerance: 0.5
  met: true
- item: helix_hopf
  quantity: p_degps
  role: held_out
  paper: 0.0652
  ours: 0.082032438
  tolerance: 0.01
  met: false
- item: helix_hopf
  quantity: q_degps
  role: held_out
  paper: 0.0
  ours: 0.0
  tolerance: 0.01
  met: true
- item: helix_hopf
  quantity: r_degps
  role: held_out
  paper: -0.3203
  ours: -0.415147815
  tolerance: 0.016014999999999998
  met: false
- item: helix_hopf
  quantity: phi_deg
  role: held_out
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: helix_hopf
  quantity: theta_deg
  role: held_out
  paper: 11.4991
  ours: 11.177548285
  tolerance: 0.5
  met: true
- item: helix_hopf
  quantity: throttle
  role: held_out
  paper: 1.0
  ours: 1.0
  tolerance: 0.05
  met: true
- item: helix_hopf
  quantity: tilt_deg
  role: held_out
  paper: 45.0
  ours: 45.0
  tolerance: 0.5
  met: true
- item: helix_hopf
  quantity: elevator_deg
  role: held_out
  paper: -13.7454
  ours: -15.826858607
  tolerance: 0.5
  met: false
- item: helix_hopf
  quantity: aileron_deg
  role: held_out
  paper: 0.4804
  ours: 3.492825737
  tolerance: 0.5
  met: false
- item: helix_hopf
  quantity: rudder_deg
  role: held_out
  paper: 7.0004
  ours: 11.737255565
  tolerance: 0.5
  met: false
- item: helix_hopf
  quantity: Hopf at density_kgpm3
  role: held_out
  paper: 0.155
  ours: 0.138561243
  tolerance: 0.008073075818682487
  met: false
- item: level_cruise
  quantity: V_mps
  role: calibration
  paper: 14.6671
  ours: 14.713839508
  tolerance: 0.733355
  met: true
- item: level_cruise
  quantity: alpha_deg
  role: calibration
  paper: -0.481
  ours: -0.528601467
  tolerance: 0.5
  met: true
- item: level_cruise
  quantity: beta_deg
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: level_cruise
  quantity: p_degps
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.01
  met: true
- item: level_cruise
  quantity: q_degps
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.01
  met: true
- item: level_cruise
  quantity: r_degps
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.01
  met: true
- item: level_cruise
  quantity: phi_deg
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: level_cruise
  quantity: theta_deg
  role: calibration
  paper: -0.481
  ours: -0.528601467
  tolerance: 0.5
  met: true
- item: level_cruise
  quantity: throttle
  role: calibration
  paper: 0.1913
  ours: 0.192718379
  tolerance: 0.009565
  met: true
- item: level_cruise
  quantity: aileron_deg
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: level_cruise
  quantity: rudder_deg
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: level_cruise
  quantity: stable (max Re λ ≤ 0) [1/s]
  role: calibration
  paper: 0.0
  ours: -0.005692377
  tolerance: 0.0
  met: true
- item: turn_tight
  quantity: V_mps
  role: calibration
  paper: 12.7204
  ours: 12.624973033
  tolerance: 0.63602
  met: true
- item: turn_tight
  quantity: alpha_deg
  role: calibration
  paper: -4.7627
  ours: -5.189950148
  tolerance: 0.5
  met: true
- item: turn_tight
  quantity: beta_deg
  role: calibration
  paper: -25.0
  ours: -25.0
  tolerance: 0.5
  met: true
- item: turn_tight
  quantity: p_degps
  role: calibration
  paper: 0.0812
  ours: 0.091900195
  tolerance: 0.01
  met: false
- item: turn_tight
  quantity: q_degps
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.01
  met: true
- item: turn_tight
  quantity: r_degps
  role: calibration
  paper: 0.975
  ours: 1.011779318
  tolerance: 0.04875
  met: true
- item: turn_tight
  quantity: phi_deg
  role: calibration
  paper: 0.0
  ours: 0.0
  tolerance: 0.5
  met: true
- item: turn_tight
  quantity: theta_deg
  role: calibration
  paper: -4.7627
  ours: -5.189950148
  tolerance: 0.5
  met: true
- item: turn_tight
  quantity: throttle
  role: calibration
  paper: 0.8216
  ours: 0.79153338
  tolerance: 0.041080000000000005
  met: true
- item: turn_tight
  quantity: aileron_deg
  role: calibration
  paper: -15.9716
  ours: -15.971605078
  tolerance: 0.5
  met: true
- item: turn_tight
  quantity: rudder_deg
  role: calibration
  paper: -27.6369
  ours: -27.636335723
  tolerance: 0.5
  met: true
- item: turn_tight
  quantity: stable (max Re λ ≤ 0) [1/s]
  role: calibration
  paper: 0.0
  ours: -0.011766823
  tolerance: 0.0
  met: true
- item: min_energy_level
  quantity: throttle
  role: held_out
  paper: 0.128
  ours: 0.1331144
  tolerance: 0.0064
  met: true
- item: min_energy_level
  quantity: elevator_deg
  role: held_out
  paper: 7.5
  ours: 25.0
  tolerance: 0.5
  met: false
- item: min_time_level
  quantity: throttle
  role: held_out
  paper: 0.23
  ours: 0.267446601
  tolerance: 0.011500000000000002
  met: false
- item: min_time_level
  quantity: elevator_deg
  role: held_out
  paper: 1.05
  ours: 0.784715416
  tolerance: 0.5
  met: true
- item: level_stability
  quantity: stable above the Hopf elevator (1 = yes)
  role: held_out
  paper: 1.0
  ours: 1.0
  tolerance: 0.0
  met: true
- item: turn_performance
  quantity: turn_rate_degps
  role: held_out
  paper: 1.0
  ours: 1.139316854
  tolerance: 0.1
  met: false
- item: turn_performance
  quantity: turn_radius_m
  role: held_out
  paper: 730.0
  ours: 710.818397849
  tolerance: 73.0
  met: true
- item: turn_performance
  quantity: elevator_deg (tightest turn)
  role: held_out
  paper: 20.0
  ours: 30.0
  tolerance: 2.0
  met: false
- item: turn_rudder_saturation
  quantity: elevator_deg at |δr| = 30°
  role: held_out
  paper: 20.0
  ours: null
  tolerance: 2.0
  met: false
- item: turn_hopf_infeasible
  quantity: throttle at the turn Hopf > 1
  role: held_out
  paper: 1.2253
  ours: 1.439452004
  tolerance: 0.06126500000000001
  met: false
- item: turn_hopf_infeasible
  quantity: every feasible turn trim stable (1 = yes)
  role: held_out
  paper: 1.0
  ours: 1.0
  tolerance: 0.0
  met: true
- item: climb_instability
  quantity: 'ascend_min_time: Hopf density_kgpm3'
  role: calibration
  paper: 0.15
  ours: 0.149038307
  tolerance: 0.057530000000000005
  met: true
- item: climb_instability
  quantity: 'ascend_min_time: Hopf altitude_m'
  role: calibration
  paper: 16670.0
  ours: 16705.104792469
  tolerance: 833.5
  met: true
- item: climb_instability
  quantity: 'ascend_helical: Hopf density_kgpm3'
  role: calibration
  paper: 0.15
  ours: 0.138561243
  tolerance: 0.057530000000000005
  met: true
- item: climb_instability
  quantity: 'ascend_helical: Hopf altitude_m'
  role: calibration
  paper: 16670.0
  ours: 17169.818089686
  tolerance: 833.5
  met: true
- item: speed_climb_throttle
  quantity: density_kgpm3 where η = 1
  role: held_out
  paper: 0.45
  ours: 0.462271472
  tolerance: 0.022500000000000003
  met: true
- item: speed_climb_feasible
  quantity: lowest feasible density_kgpm3
  role: held_out
  paper: 0.075
  ours: 0.07751471
  tolerance: 0.00375
  met: true
- item: bank_and_skid_authority
  quantity: phi_deg at full aileron
  role: held_out
  paper: 5.0
  ours: 4.218800493
  tolerance: 1.0
  met: true
- item: bank_and_skid_authority
  quantity: beta_deg at full rudder
  role: held_out
  paper: 30.0
  ours: 31.699118405
  tolerance: 3.0
  met: true
- item: simulated_turn_radius
  quantity: turn_radius_m
  role: held_out
  paper: 740.0
  ours: 728.642266467
  tolerance: 37.0
  met: true
- item: simulated_turn_radius
  quantity: distance_m in the first 500 s
  role: held_out
  paper: 7300.0
  ours: 7356.919754185
  tolerance: 365.0
  met: true
- item: helical_climb_excursion
  quantity: lateral_excursion_m (max)
  role: held_out
  paper: 5000.0
  ours: 2988.952887013
  tolerance: 0.0
  met: true
