format: fisra-scenario/1
name: train-00001
description: 'generated: crossing, radar+adsb vs avoids, symmetric conflict'
duration_s: 98.5
aircraft:
- id: uav1
  start:
    north_m: -944.71
    east_m: -95.71
    alt_m: 164.3
    airspeed_mps: 19.39
    heading_deg: 5.785
  target:
    north_m: 1615.22
    east_m: 163.63
    alt_m: 164.3
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 165.47
    east_m: 935.02
    alt_m: 164.3
    airspeed_mps: 19.39
    heading_deg: 259.964
  target:
    north_m: -282.91
    east_m: -1598.65
    alt_m: 164.3
  sensors:
  - adsb
  adsb_out: false
