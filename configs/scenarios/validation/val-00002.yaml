format: fisra-scenario/1
name: val-00002
description: 'generated: overtaking, adsb vs dark, conflict'
duration_s: 93.5
aircraft:
- id: uav1
  start:
    north_m: 864.3
    east_m: 213.85
    alt_m: 203.65
    airspeed_mps: 19.826
    heading_deg: 193.897
  target:
    north_m: -1781.46
    east_m: -440.78
    alt_m: 203.65
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 1277.83
    east_m: 385.97
    alt_m: 183.69
    airspeed_mps: 34.0
    heading_deg: 197.832
  target:
    north_m: -1301.57
    east_m: -443.75
    alt_m: 183.69
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
