format: fisra-scenario/1
name: train-00037
description: 'generated: head-on, cooperative, conflict'
duration_s: 95.8
aircraft:
- id: uav1
  start:
    north_m: 532.68
    east_m: 821.22
    alt_m: 120.6
    airspeed_mps: 21.426
    heading_deg: 237.03
  target:
    north_m: -999.36
    east_m: -1540.67
    alt_m: 120.6
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -684.48
    east_m: -810.06
    alt_m: 133.6
    airspeed_mps: 25.311
    heading_deg: 51.178
  target:
    north_m: 743.49
    east_m: 964.58
    alt_m: 133.6
  sensors:
  - radar
  - adsb
