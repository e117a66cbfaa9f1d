format: fisra-scenario/1
name: mix-00057
description: 'generated: overtaking, adsb vs avoids, conflict'
duration_s: 102.1
aircraft:
- id: uav1
  start:
    north_m: -878.86
    east_m: 400.36
    alt_m: 132.53
    airspeed_mps: 18.252
    heading_deg: 335.508
  target:
    north_m: 950.44
    east_m: -432.97
    alt_m: 132.53
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1419.65
    east_m: 426.85
    alt_m: 147.52
    airspeed_mps: 31.607
    heading_deg: 343.692
  target:
    north_m: 1690.88
    east_m: -483.19
    alt_m: 147.52
  sensors:
  - radar
  adsb_out: false
