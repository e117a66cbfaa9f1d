format: fisra-scenario/1
name: val-00013
description: 'generated: crossing, noncooperative, conflict'
duration_s: 86.9
aircraft:
- id: uav1
  start:
    north_m: -166.82
    east_m: 781.72
    alt_m: 239.23
    airspeed_mps: 20.921
    heading_deg: 282.046
  target:
    north_m: 282.81
    east_m: -1325.21
    alt_m: 239.23
  sensors:
  - radar
- id: uav2
  start:
    north_m: 627.39
    east_m: -586.9
    alt_m: 249.21
    airspeed_mps: 23.62
    heading_deg: 137.232
  target:
    north_m: -878.27
    east_m: 805.8
    alt_m: 249.21
  sensors:
  - radar
  avoidance: false
  adsb_out: false
