format: fisra-scenario/1
name: mix-00083
description: 'generated: vertical, adsb vs dark, conflict'
duration_s: 86.8
aircraft:
- id: uav1
  start:
    north_m: -505.82
    east_m: -673.57
    alt_m: 184.55
    airspeed_mps: 23.062
    heading_deg: 53.095
  target:
    north_m: 699.62
    east_m: 931.64
    alt_m: 184.55
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 228.03
    east_m: 792.5
    alt_m: 92.68
    airspeed_mps: 21.618
    heading_deg: 260.971
  target:
    north_m: -193.93
    east_m: -1862.98
    alt_m: 268.99
  climb_max_mps: 2.111
  sensors:
  - radar
  avoidance: false
  adsb_out: false
