format: fisra-scenario/1
name: train-00048
description: 'generated: vertical, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 105.6
aircraft:
- id: uav1
  start:
    north_m: 1346.02
    east_m: -379.73
    alt_m: 221.73
    airspeed_mps: 27.705
    heading_deg: 164.245
  target:
    north_m: -1832.52
    east_m: 516.98
    alt_m: 221.73
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -819.87
    east_m: 844.75
    alt_m: 332.61
    airspeed_mps: 23.185
    heading_deg: 317.433
  target:
    north_m: 975.96
    east_m: -804.66
    alt_m: 163.02
  climb_max_mps: 1.468
  sensors:
  - radar
  - adsb
