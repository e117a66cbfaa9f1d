format: fisra-scenario/1
name: val-00097
description: 'generated: converging, adsb-only, conflict'
duration_s: 106.7
aircraft:
- id: uav1
  start:
    north_m: 74.83
    east_m: 1181.66
    alt_m: 142.92
    airspeed_mps: 23.78
    heading_deg: 265.929
  target:
    north_m: -91.43
    east_m: -1154.23
    alt_m: 142.92
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1385.06
    east_m: -128.86
    alt_m: 145.98
    airspeed_mps: 29.199
    heading_deg: 5.395
  target:
    north_m: 1235.29
    east_m: 118.61
    alt_m: 145.98
  sensors:
  - adsb
- id: uav3
  start:
    north_m: -39.75
    east_m: -1255.45
    alt_m: 163.32
    airspeed_mps: 24.179
    heading_deg: 88.718
  target:
    north_m: 29.01
    east_m: 1818.39
    alt_m: 163.32
  sensors:
  - adsb
- id: uav4
  start:
    north_m: 1283.81
    east_m: 11.85
    alt_m: 156.91
    airspeed_mps: 24.853
    heading_deg: 180.543
  target:
    north_m: -1766.52
    east_m: -17.08
    alt_m: 156.91
  sensors:
  - adsb
