format: fisra-scenario/1
name: val-00076
description: 'generated: head-on, radar+adsb vs adsb-out, conflict'
duration_s: 85.6
aircraft:
- id: uav1
  start:
    north_m: -282.31
    east_m: -671.15
    alt_m: 178.29
    airspeed_mps: 18.618
    heading_deg: 67.186
  target:
    north_m: 575.0
    east_m: 1366.96
    alt_m: 178.29
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 483.99
    east_m: 705.97
    alt_m: 164.67
    airspeed_mps: 22.213
    heading_deg: 243.285
  target:
    north_m: -732.79
    east_m: -1711.8
    alt_m: 164.67
  sensors:
  - adsb
  avoidance: false
