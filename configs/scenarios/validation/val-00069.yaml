format: fisra-scenario/1
name: val-00069
description: 'generated: crossing, noncooperative, conflict'
duration_s: 90.6
aircraft:
- id: uav1
  start:
    north_m: -15.78
    east_m: 863.18
    alt_m: 139.13
    airspeed_mps: 21.489
    heading_deg: 271.047
  target:
    north_m: 21.53
    east_m: -1177.68
    alt_m: 139.13
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1077.01
    east_m: 126.81
    alt_m: 114.96
    airspeed_mps: 24.64
    heading_deg: 357.282
  target:
    north_m: 1703.18
    east_m: -5.16
    alt_m: 114.96
  sensors:
  - radar
  avoidance: false
  adsb_out: false
