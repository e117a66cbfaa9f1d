format: fisra-scenario/1
name: mix-00028
description: 'generated: vertical, radar vs avoids+adsb-out, conflict'
duration_s: 107.2
aircraft:
- id: uav1
  start:
    north_m: 904.61
    east_m: -924.51
    alt_m: 199.73
    airspeed_mps: 24.553
    heading_deg: 134.377
  target:
    north_m: -1363.47
    east_m: 1393.47
    alt_m: 199.73
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 1263.76
    east_m: 27.5
    alt_m: 387.55
    airspeed_mps: 24.599
    heading_deg: 181.797
  target:
    north_m: -1312.58
    east_m: -53.33
    alt_m: 85.1
  climb_max_mps: 2.866
  sensors:
  - radar
