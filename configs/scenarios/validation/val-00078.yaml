format: fisra-scenario/1
name: val-00078
description: 'generated: crossing, radar+adsb vs dark, conflict'
duration_s: 101.6
aircraft:
- id: uav1
  start:
    north_m: 1028.91
    east_m: -184.84
    alt_m: 165.42
    airspeed_mps: 21.101
    heading_deg: 169.816
  target:
    north_m: -1523.22
    east_m: 273.64
    alt_m: 165.42
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -968.34
    east_m: -173.34
    alt_m: 149.76
    airspeed_mps: 19.6
    heading_deg: 11.175
  target:
    north_m: 1065.71
    east_m: 228.48
    alt_m: 149.76
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
