format: fisra-scenario/1
name: train-00033
description: 'generated: converging, adsb-only, conflict'
duration_s: 86.1
aircraft:
- id: uav1
  start:
    north_m: -172.35
    east_m: -975.63
    alt_m: 254.49
    airspeed_mps: 27.461
    heading_deg: 81.404
  target:
    north_m: 200.44
    east_m: 1490.44
    alt_m: 254.49
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 935.95
    east_m: -315.22
    alt_m: 264.49
    airspeed_mps: 27.059
    heading_deg: 161.098
  target:
    north_m: -1069.33
    east_m: 371.42
    alt_m: 264.49
  sensors:
  - adsb
- id: uav3
  start:
    north_m: 96.01
    east_m: 804.94
    alt_m: 256.31
    airspeed_mps: 22.274
    heading_deg: 264.769
  target:
    north_m: -88.83
    east_m: -1214.0
    alt_m: 256.31
  sensors:
  - adsb
- id: uav4
  start:
    north_m: -640.11
    east_m: 240.32
    alt_m: 239.47
    airspeed_mps: 18.829
    heading_deg: 339.944
  target:
    north_m: 1070.82
    east_m: -384.29
    alt_m: 239.47
  sensors:
  - adsb
