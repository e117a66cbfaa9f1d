format: fisra-scenario/1
name: val-00078
description: 'generated: head-on, cooperative, conflict'
duration_s: 101.9
aircraft:
- id: uav1
  start:
    north_m: -12.2
    east_m: -1276.34
    alt_m: 190.17
    airspeed_mps: 26.581
    heading_deg: 89.452
  target:
    north_m: 17.42
    east_m: 1822.67
    alt_m: 190.17
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 181.98
    east_m: 1343.71
    alt_m: 168.01
    airspeed_mps: 29.299
    heading_deg: 263.607
  target:
    north_m: -146.07
    east_m: -1584.13
    alt_m: 168.01
  sensors:
  - radar
  - adsb
