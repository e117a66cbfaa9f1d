format: fisra-scenario/1
name: val-00048
description: 'generated: overtaking, adsb-only, conflict'
duration_s: 93.8
aircraft:
- id: uav1
  start:
    north_m: -672.18
    east_m: 525.6
    alt_m: 179.18
    airspeed_mps: 18.607
    heading_deg: 321.977
  target:
    north_m: 1143.86
    east_m: -894.42
    alt_m: 179.18
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -730.83
    east_m: 842.9
    alt_m: 180.22
    airspeed_mps: 28.059
    heading_deg: 315.275
  target:
    north_m: 1393.05
    east_m: -1260.66
    alt_m: 180.22
  sensors:
  - adsb
