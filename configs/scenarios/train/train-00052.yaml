format: fisra-scenario/1
name: train-00052
description: 'generated: overtaking, radar vs avoids+adsb-out, symmetric conflict'
duration_s: 85.9
aircraft:
- id: uav1
  start:
    north_m: -718.74
    east_m: -303.25
    alt_m: 242.97
    airspeed_mps: 19.93
    heading_deg: 22.876
  target:
    north_m: 1791.01
    east_m: 755.65
    alt_m: 242.97
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1157.27
    east_m: -370.29
    alt_m: 242.97
    airspeed_mps: 33.399
    heading_deg: 17.743
  target:
    north_m: 1851.43
    east_m: 592.4
    alt_m: 242.97
  sensors:
  - radar
  - adsb
