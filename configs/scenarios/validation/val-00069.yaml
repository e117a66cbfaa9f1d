format: fisra-scenario/1
name: val-00069
description: 'generated: crossing, radar+adsb vs adsb-out, conflict'
duration_s: 93.5
aircraft:
- id: uav1
  start:
    north_m: 204.49
    east_m: 1145.84
    alt_m: 272.83
    airspeed_mps: 27.351
    heading_deg: 259.882
  target:
    north_m: -334.03
    east_m: -1871.76
    alt_m: 272.83
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1010.23
    east_m: -40.26
    alt_m: 250.24
    airspeed_mps: 26.235
    heading_deg: 179.003
  target:
    north_m: -1187.8
    east_m: -2.0
    alt_m: 250.24
  sensors:
  - adsb
  avoidance: false
