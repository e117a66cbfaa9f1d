format: fisra-scenario/1
name: mix-00053
description: 'generated: vertical, radar vs avoids, conflict'
duration_s: 99.0
aircraft:
- id: uav1
  start:
    north_m: 372.51
    east_m: -1024.97
    alt_m: 157.36
    airspeed_mps: 23.706
    heading_deg: 109.973
  target:
    north_m: -534.22
    east_m: 1469.92
    alt_m: 157.36
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 1292.63
    east_m: 381.31
    alt_m: 60.0
    airspeed_mps: 27.857
    heading_deg: 199.303
  target:
    north_m: -1727.39
    east_m: -676.45
    alt_m: 225.75
  climb_max_mps: 1.71
  sensors:
  - radar
  - adsb
  adsb_out: false
