format: fisra-scenario/1
name: mix-00007
description: 'generated: overtaking, radar vs dark, conflict'
duration_s: 101.3
aircraft:
- id: uav1
  start:
    north_m: -943.5
    east_m: 443.05
    alt_m: 204.21
    airspeed_mps: 21.988
    heading_deg: 334.846
  target:
    north_m: 1010.17
    east_m: -474.35
    alt_m: 204.21
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1405.36
    east_m: 423.06
    alt_m: 213.83
    airspeed_mps: 34.0
    heading_deg: 343.255
  target:
    north_m: 1261.21
    east_m: -379.22
    alt_m: 213.83
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
