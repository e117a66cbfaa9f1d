format: fisra-scenario/1
name: alone-gen-00002
description: 'generated: converging, radar+adsb vs adsb-out/avoids+adsb-out, conflict'
duration_s: 98.1
aircraft:
- id: uav1
  start:
    north_m: -497.2
    east_m: 816.5
    alt_m: 231.66
    airspeed_mps: 20.416
    heading_deg: 302.316
  target:
    north_m: 652.94
    east_m: -1001.74
    alt_m: 231.66
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1007.12
    east_m: -719.51
    alt_m: 242.44
    airspeed_mps: 27.243
    heading_deg: 35.551
  target:
    north_m: 1600.16
    east_m: 1143.75
    alt_m: 242.44
  sensors:
  - radar
- id: uav3
  start:
    north_m: 960.36
    east_m: -1952.85
    alt_m: 250.04
    airspeed_mps: 47.054
    heading_deg: 117.035
  target:
    north_m: -777.93
    east_m: 1453.59
    alt_m: 250.04
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: 887.48
    east_m: 440.55
    alt_m: 253.7
    airspeed_mps: 23.205
    heading_deg: 206.738
  target:
    north_m: -1031.1
    east_m: -525.99
    alt_m: 253.7
  sensors:
  - radar
