format: fisra-scenario/1
name: val-00026
description: 'generated: overtaking, adsb vs adsb-out, conflict'
duration_s: 100.5
aircraft:
- id: uav1
  start:
    north_m: -935.21
    east_m: -205.48
    alt_m: 271.74
    airspeed_mps: 18.407
    heading_deg: 12.392
  target:
    north_m: 1744.68
    east_m: 383.33
    alt_m: 271.74
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1202.53
    east_m: -377.13
    alt_m: 293.33
    airspeed_mps: 24.34
    heading_deg: 17.646
  target:
    north_m: 1486.3
    east_m: 478.17
    alt_m: 293.33
  sensors:
  - radar
  - adsb
  avoidance: false
