format: fisra-scenario/1
name: mix-00100
description: 'generated: head-on, radar vs avoids+adsb-out, conflict'
duration_s: 88.9
aircraft:
- id: uav1
  start:
    north_m: 209.86
    east_m: 805.49
    alt_m: 159.76
    airspeed_mps: 20.105
    heading_deg: 255.397
  target:
    north_m: -493.32
    east_m: -1893.48
    alt_m: 159.76
  sensors:
  - radar
- id: uav2
  start:
    north_m: -302.48
    east_m: -951.87
    alt_m: 143.12
    airspeed_mps: 25.109
    heading_deg: 72.794
  target:
    north_m: 543.91
    east_m: 1781.31
    alt_m: 143.12
  sensors:
  - radar
