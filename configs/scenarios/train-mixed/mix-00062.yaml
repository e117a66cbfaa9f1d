format: fisra-scenario/1
name: mix-00062
description: 'generated: overtaking, radar+adsb vs adsb-out, conflict'
duration_s: 87.6
aircraft:
- id: uav1
  start:
    north_m: 303.7
    east_m: 741.89
    alt_m: 237.15
    airspeed_mps: 20.137
    heading_deg: 247.738
  target:
    north_m: -628.73
    east_m: -1535.88
    alt_m: 237.15
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 490.44
    east_m: 1182.73
    alt_m: 246.65
    airspeed_mps: 33.655
    heading_deg: 251.806
  target:
    north_m: -500.54
    east_m: -1832.47
    alt_m: 246.65
  sensors:
  - adsb
  avoidance: false
