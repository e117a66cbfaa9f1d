format: fisra-scenario/1
name: val-00037
description: 'generated: converging, adsb vs adsb-out/avoids, conflict'
duration_s: 98.1
aircraft:
- id: uav1
  start:
    north_m: -852.12
    east_m: 656.68
    alt_m: 167.85
    airspeed_mps: 23.941
    heading_deg: 323.618
  target:
    north_m: 1172.99
    east_m: -835.38
    alt_m: 167.85
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 156.5
    east_m: -1005.37
    alt_m: 180.2
    airspeed_mps: 20.661
    heading_deg: 100.037
  target:
    north_m: -356.51
    east_m: 1893.09
    alt_m: 180.2
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 917.61
    east_m: 362.59
    alt_m: 182.6
    airspeed_mps: 20.289
    heading_deg: 200.319
  target:
    north_m: -1308.73
    east_m: -461.82
    alt_m: 182.6
  sensors:
  - adsb
  adsb_out: false
