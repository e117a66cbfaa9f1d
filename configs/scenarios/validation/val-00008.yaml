format: fisra-scenario/1
name: val-00008
description: 'generated: converging, adsb vs adsb-out, conflict'
duration_s: 86.9
aircraft:
- id: uav1
  start:
    north_m: -176.22
    east_m: 856.35
    alt_m: 231.53
    airspeed_mps: 23.62
    heading_deg: 281.758
  target:
    north_m: 278.08
    east_m: -1326.2
    alt_m: 231.53
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -838.33
    east_m: -585.86
    alt_m: 229.68
    airspeed_mps: 27.588
    heading_deg: 34.951
  target:
    north_m: 1323.45
    east_m: 925.05
    alt_m: 229.68
  sensors:
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 1740.31
    east_m: -734.5
    alt_m: 234.59
    airspeed_mps: 53.425
    heading_deg: 157.076
  target:
    north_m: -1594.0
    east_m: 675.6
    alt_m: 234.59
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
