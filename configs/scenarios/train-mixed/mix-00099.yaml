format: fisra-scenario/1
name: mix-00099
description: 'generated: converging, radar+adsb vs dark, conflict'
duration_s: 106.2
aircraft:
- id: uav1
  start:
    north_m: -59.78
    east_m: 1187.93
    alt_m: 238.68
    airspeed_mps: 23.082
    heading_deg: 272.747
  target:
    north_m: 74.29
    east_m: -1606.92
    alt_m: 238.68
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -1209.87
    east_m: -771.63
    alt_m: 239.31
    airspeed_mps: 28.515
    heading_deg: 32.513
  target:
    north_m: 1556.82
    east_m: 991.81
    alt_m: 239.31
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: 1098.51
    east_m: -545.58
    alt_m: 224.99
    airspeed_mps: 24.083
    heading_deg: 153.482
  target:
    north_m: -1386.11
    east_m: 694.17
    alt_m: 224.99
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
