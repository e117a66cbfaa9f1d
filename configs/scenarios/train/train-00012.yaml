format: fisra-scenario/1
name: train-00012
description: 'generated: converging, noncooperative, conflict'
duration_s: 100.8
aircraft:
- id: uav1
  start:
    north_m: -1084.41
    east_m: 351.59
    alt_m: 169.71
    airspeed_mps: 24.745
    heading_deg: 340.327
  target:
    north_m: 1295.62
    east_m: -499.3
    alt_m: 169.71
  sensors:
  - radar
- id: uav2
  start:
    north_m: 376.47
    east_m: -1172.32
    alt_m: 188.87
    airspeed_mps: 26.788
    heading_deg: 107.537
  target:
    north_m: -479.51
    east_m: 1536.44
    alt_m: 188.87
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: 800.55
    east_m: 599.56
    alt_m: 170.57
    airspeed_mps: 18.903
    heading_deg: 215.985
  target:
    north_m: -1579.82
    east_m: -1128.95
    alt_m: 170.57
  sensors:
  - radar
  avoidance: false
  adsb_out: false
