format: fisra-aircraft/1
name: arduplane
description: fitted by fisra fit-aircraft to arduplane-steps.tlog
source: arduplane-steps.tlog
limits:
  v_min_mps: 15.0
  v_max_mps: 35.0
  bank_max_deg: 50.0514
  gamma_max_deg: 15.0
  climb_max_mps: 4.9709
  accel_max_mps2: 0.5425
  decel_max_mps2: 0.6612
gains:
  k_h: 0.1844
  k_gamma: 0.4764
  k_psi: 0.311
  k_va: 1.8395
  kp_phi: 3.154
  kd_phi: 0.9923
  energy_share: 0.9942
  heading_speed_ref_mps: 21.9815
  turn_efficiency: 0.692
fit:
  steps:
  - step: 1
    t_s: 72.6
    channels:
    - heading
    heading_t90_s:
      recorded: 7.7
      model: 7.4
      err: -0.039
    heading_lag_s:
      recorded: 1.0
      model: 1.0
    peak_roll_deg:
      recorded: 49.79
      model: 49.99
      err: 0.004
  - step: 2
    t_s: 92.7
    channels:
    - heading
    heading_t90_s:
      recorded: 7.6
      model: 7.4
      err: -0.026
    heading_lag_s:
      recorded: 1.0
      model: 1.0
    peak_roll_deg:
      recorded: 49.88
      model: 49.99
      err: 0.002
  - step: 3
    t_s: 112.7
    channels:
    - heading
    heading_t90_s:
      recorded: 8.1
      model: 7.6
      err: -0.062
    heading_lag_s:
      recorded: 1.0
      model: 1.1
    peak_roll_deg:
      recorded: 49.72
      model: 50.05
      err: 0.007
  - step: 4
    t_s: 132.7
    channels:
    - heading
    heading_t90_s:
      recorded: 8.1
      model: 7.6
      err: -0.062
    heading_lag_s:
      recorded: 1.1
      model: 1.1
    peak_roll_deg:
      recorded: 49.84
      model: 50.05
      err: 0.004
  - step: 5
    t_s: 152.7
    channels:
    - height
    height_t90_s:
      recorded: 13.2
      model: 12.7
    height_lag_s:
      recorded: 3.2
      model: 2.5
    climb_mps:
      recorded: 4.49
      model: 4.35
      err: -0.031
  - step: 6
    t_s: 172.7
    channels:
    - height
    height_t90_s:
      recorded: 13.4
      model: 12.8
    height_lag_s:
      recorded: 3.4
      model: 2.5
    sink_mps:
      recorded: 4.44
      model: 4.33
      err: -0.026
  - step: 7
    t_s: 192.8
    channels:
    - height
    height_t90_s:
      recorded: 13.1
      model: 12.6
    height_lag_s:
      recorded: 3.1
      model: 2.4
    sink_mps:
      recorded: 4.45
      model: 4.31
      err: -0.033
  - step: 8
    t_s: 212.8
    channels:
    - height
    - airspeed
    height_t90_s:
      recorded: 14.6
      model: 15.2
    height_lag_s:
      recorded: 2.6
      model: 2.9
    climb_mps:
      recorded: 3.69
      model: 3.56
      err: -0.034
    airspeed_t90_s:
      recorded: 8.4
      model: 8.3
    airspeed_lag_s:
      recorded: 0.8
      model: 1.0
    speed_tau_s:
      recorded: 5.4
      model: 5.9
      err: 0.093
  - step: 9
    t_s: 232.8
    channels:
    - airspeed
    airspeed_t90_s:
      recorded: 15.0
      model: 13.7
    airspeed_lag_s:
      recorded: 1.2
      model: 1.6
    speed_tau_s:
      recorded: 9.0
      model: 9.6
      err: 0.067
  - step: 10
    t_s: 252.8
    channels:
    - heading
    - height
    - airspeed
    heading_t90_s:
      recorded: 5.6
      model: 6.0
      err: 0.071
    heading_lag_s:
      recorded: 0.8
      model: 0.9
    peak_roll_deg:
      recorded: 50.05
      model: 50.05
      err: 0.0
    height_t90_s:
      recorded: 14.5
      model: 14.3
    height_lag_s:
      recorded: 2.5
      model: 2.8
    climb_mps:
      recorded: 3.62
      model: 3.8
      err: 0.049
    airspeed_t90_s:
      recorded: 7.9
      model: 8.3
    airspeed_lag_s:
      recorded: 0.9
      model: 1.0
    speed_tau_s:
      recorded: 6.7
      model: 5.9
      err: -0.119
  - step: 11
    t_s: 272.8
    channels:
    - heading
    - height
    heading_t90_s:
      recorded: 8.6
      model: 7.4
      err: -0.14
    heading_lag_s:
      recorded: 1.0
      model: 1.0
    peak_roll_deg:
      recorded: 49.66
      model: 49.99
      err: 0.007
    height_t90_s:
      recorded: 13.3
      model: 12.8
    height_lag_s:
      recorded: 3.5
      model: 2.6
    sink_mps:
      recorded: 4.47
      model: 4.36
      err: -0.026
  worst_judged_error: 0.14
  max_residual:
    heading_deg: 16.57
    height_m: 5.46
    airspeed_mps: 1.28
