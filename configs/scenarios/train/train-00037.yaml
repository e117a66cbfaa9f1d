format: fisra-scenario/1
name: train-00037
description: 'generated: overtaking, radar+adsb vs avoids, conflict'
duration_s: 93.5
aircraft:
- id: uav1
  start:
    north_m: 833.9
    east_m: 207.98
    alt_m: 268.35
    airspeed_mps: 18.96
    heading_deg: 194.004
  target:
    north_m: -1532.39
    east_m: -382.19
    alt_m: 268.35
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 1198.18
    east_m: 322.05
    alt_m: 258.65
    airspeed_mps: 27.797
    heading_deg: 199.229
  target:
    north_m: -1810.81
    east_m: -727.48
    alt_m: 258.65
  sensors:
  - radar
  - adsb
  adsb_out: false
