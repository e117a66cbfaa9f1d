format: fisra-scenario/1
name: val-00004
description: 'generated: crossing, adsb-only, conflict'
duration_s: 99.4
aircraft:
- id: uav1
  start:
    north_m: 138.37
    east_m: 935.36
    alt_m: 218.76
    airspeed_mps: 18.504
    heading_deg: 261.585
  target:
    north_m: -282.01
    east_m: -1906.42
    alt_m: 218.76
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 944.6
    east_m: -320.8
    alt_m: 242.0
    airspeed_mps: 21.554
    heading_deg: 163.872
  target:
    north_m: -1765.47
    east_m: 462.86
    alt_m: 242.0
  sensors:
  - adsb
