format: fisra-scenario/1
name: val-00083
description: 'generated: crossing, noncooperative, conflict'
duration_s: 87.8
aircraft:
- id: uav1
  start:
    north_m: -701.38
    east_m: 285.04
    alt_m: 154.99
    airspeed_mps: 18.681
    heading_deg: 337.883
  target:
    north_m: 1111.63
    east_m: -451.77
    alt_m: 154.99
  sensors:
  - radar
- id: uav2
  start:
    north_m: -923.76
    east_m: -580.23
    alt_m: 163.76
    airspeed_mps: 26.982
    heading_deg: 34.364
  target:
    north_m: 1340.76
    east_m: 968.23
    alt_m: 163.76
  sensors:
  - radar
  avoidance: false
  adsb_out: false
