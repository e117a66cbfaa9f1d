format: fisra-scenario/1
name: train-00020
description: 'generated: head-on, adsb vs avoids+adsb-out, conflict'
duration_s: 88.4
aircraft:
- id: uav1
  start:
    north_m: -194.75
    east_m: -899.21
    alt_m: 208.96
    airspeed_mps: 23.078
    heading_deg: 77.779
  target:
    north_m: 392.85
    east_m: 1813.86
    alt_m: 208.96
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 269.39
    east_m: 1013.74
    alt_m: 190.54
    airspeed_mps: 29.01
    heading_deg: 258.881
  target:
    north_m: -168.05
    east_m: -1211.97
    alt_m: 190.54
  sensors:
  - radar
  - adsb
