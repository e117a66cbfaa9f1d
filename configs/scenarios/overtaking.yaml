format: fisra-scenario/1
name: overtaking
description: 'A fast UAV overtakes a slow one on the same track. Cooperative: radar and ADS-B.'
duration_s: 150
aircraft:
- id: slow
  start:
    north_m: 0
    east_m: 0
    alt_m: 300
    airspeed_mps: 16
    heading_deg: 0
  target:
    north_m: 4000
    east_m: 0
    alt_m: 300
  v_opt_mps: 16
  v_max_mps: 18
  sensors:
  - radar
  - adsb
- id: fast
  start:
    north_m: -900
    east_m: 0
    alt_m: 300
    airspeed_mps: 30
    heading_deg: 0
  target:
    north_m: 4000
    east_m: 0
    alt_m: 300
  v_opt_mps: 30
  v_min_mps: 26
  sensors:
  - radar
  - adsb
