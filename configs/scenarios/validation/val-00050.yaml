format: fisra-scenario/1
name: val-00050
description: 'generated: vertical, adsb-only, conflict'
duration_s: 93.2
aircraft:
- id: uav1
  start:
    north_m: -665.69
    east_m: 780.09
    alt_m: 248.06
    airspeed_mps: 25.859
    heading_deg: 310.476
  target:
    north_m: 751.9
    east_m: -881.11
    alt_m: 248.06
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 283.44
    east_m: -919.52
    alt_m: 353.57
    airspeed_mps: 22.439
    heading_deg: 111.135
  target:
    north_m: -585.22
    east_m: 1327.57
    alt_m: 153.4
  climb_max_mps: 2.366
  sensors:
  - adsb
