format: fisra-scenario/1
name: mix-00048
description: 'generated: vertical, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 98.7
aircraft:
- id: uav1
  start:
    north_m: -883.51
    east_m: 844.94
    alt_m: 234.41
    airspeed_mps: 29.915
    heading_deg: 316.279
  target:
    north_m: 737.66
    east_m: -705.45
    alt_m: 234.41
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -156.84
    east_m: -917.93
    alt_m: 386.57
    airspeed_mps: 18.473
    heading_deg: 81.286
  target:
    north_m: 181.76
    east_m: 1291.23
    alt_m: 142.31
  climb_max_mps: 2.303
  sensors:
  - radar
  - adsb
