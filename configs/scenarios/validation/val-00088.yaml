format: fisra-scenario/1
name: val-00088
description: 'generated: overtaking, cooperative, conflict'
duration_s: 85.8
aircraft:
- id: uav1
  start:
    north_m: -747.44
    east_m: -267.91
    alt_m: 258.7
    airspeed_mps: 20.888
    heading_deg: 19.719
  target:
    north_m: 1552.53
    east_m: 556.48
    alt_m: 258.7
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1129.91
    east_m: -212.71
    alt_m: 244.7
    airspeed_mps: 33.9
    heading_deg: 11.274
  target:
    north_m: 1336.17
    east_m: 278.9
    alt_m: 244.7
  sensors:
  - radar
  - adsb
