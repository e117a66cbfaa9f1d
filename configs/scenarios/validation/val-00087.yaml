format: fisra-scenario/1
name: val-00087
description: 'generated: vertical, radar+adsb vs adsb-out, conflict'
duration_s: 89.7
aircraft:
- id: uav1
  start:
    north_m: 932.81
    east_m: -434.85
    alt_m: 134.7
    airspeed_mps: 26.963
    heading_deg: 155.006
  target:
    north_m: -1259.12
    east_m: 586.97
    alt_m: 134.7
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1810.11
    east_m: -197.43
    alt_m: 60.0
    airspeed_mps: 44.641
    heading_deg: 7.493
  target:
    north_m: 1613.96
    east_m: 252.91
    alt_m: 191.94
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 1.431
  sensors:
  - radar
  avoidance: false
