format: fisra-scenario/1
name: train-00009
description: 'generated: converging, adsb vs adsb-out/avoids, conflict'
duration_s: 106.5
aircraft:
- id: uav1
  start:
    north_m: 164.04
    east_m: -1249.14
    alt_m: 251.06
    airspeed_mps: 24.48
    heading_deg: 96.093
  target:
    north_m: -158.26
    east_m: 1770.14
    alt_m: 251.06
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 803.8
    east_m: 741.17
    alt_m: 223.19
    airspeed_mps: 20.242
    heading_deg: 222.464
  target:
    north_m: -1243.32
    east_m: -1132.26
    alt_m: 223.19
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav3
  start:
    north_m: -1013.44
    east_m: 314.14
    alt_m: 250.74
    airspeed_mps: 19.852
    heading_deg: 343.411
  target:
    north_m: 1471.58
    east_m: -426.16
    alt_m: 250.74
  sensors:
  - adsb
  avoidance: false
