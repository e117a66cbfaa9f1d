format: fisra-scenario/1
name: val-00085
description: 'generated: overtaking, adsb vs adsb-out, conflict'
duration_s: 90.7
aircraft:
- id: uav1
  start:
    north_m: -597.45
    east_m: -626.08
    alt_m: 233.64
    airspeed_mps: 20.643
    heading_deg: 46.34
  target:
    north_m: 1162.27
    east_m: 1217.97
    alt_m: 233.64
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -876.26
    east_m: -927.01
    alt_m: 213.09
    airspeed_mps: 34.0
    heading_deg: 49.989
  target:
    north_m: 658.29
    east_m: 901.06
    alt_m: 213.09
  sensors:
  - radar
  - adsb
  avoidance: false
