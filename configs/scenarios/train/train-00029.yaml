format: fisra-scenario/1
name: train-00029
description: 'generated: converging, radar vs adsb-out/avoids, conflict'
duration_s: 104.8
aircraft:
- id: uav1
  start:
    north_m: -1230.1
    east_m: -615.76
    alt_m: 280.5
    airspeed_mps: 27.59
    heading_deg: 25.682
  target:
    north_m: 1714.78
    east_m: 800.38
    alt_m: 280.5
  sensors:
  - radar
- id: uav2
  start:
    north_m: 977.28
    east_m: -369.14
    alt_m: 272.32
    airspeed_mps: 19.33
    heading_deg: 159.579
  target:
    north_m: -1342.35
    east_m: 494.5
    alt_m: 272.32
  sensors:
  - radar
  adsb_out: false
- id: uav3
  start:
    north_m: -115.64
    east_m: 1227.19
    alt_m: 290.26
    airspeed_mps: 26.541
    heading_deg: 275.658
  target:
    north_m: 125.65
    east_m: -1208.39
    alt_m: 290.26
  sensors:
  - radar
  - adsb
  avoidance: false
