format: fisra-scenario/1
name: train-00016
description: 'generated: converging, radar-only, conflict'
duration_s: 88.3
aircraft:
- id: uav1
  start:
    north_m: -739.1
    east_m: 266.46
    alt_m: 170.38
    airspeed_mps: 19.358
    heading_deg: 340.533
  target:
    north_m: 1384.56
    east_m: -484.21
    alt_m: 170.38
  sensors:
  - radar
- id: uav2
  start:
    north_m: -478.51
    east_m: -598.08
    alt_m: 185.37
    airspeed_mps: 18.385
    heading_deg: 51.402
  target:
    north_m: 1130.17
    east_m: 1417.27
    alt_m: 185.37
  sensors:
  - radar
- id: uav3
  start:
    north_m: 891.23
    east_m: -354.17
    alt_m: 186.99
    airspeed_mps: 26.314
    heading_deg: 157.324
  target:
    north_m: -1065.52
    east_m: 463.4
    alt_m: 186.99
  sensors:
  - radar
- id: uav4
  start:
    north_m: 646.41
    east_m: 760.81
    alt_m: 195.81
    airspeed_mps: 25.749
    heading_deg: 229.839
  target:
    north_m: -1264.26
    east_m: -1503.33
    alt_m: 195.81
  sensors:
  - radar
