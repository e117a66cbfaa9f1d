format: fisra-scenario/1
name: mix-00089
description: 'generated: converging, radar vs adsb-out/avoids, conflict'
duration_s: 101.5
aircraft:
- id: uav1
  start:
    north_m: 890.85
    east_m: 675.66
    alt_m: 264.0
    airspeed_mps: 23.184
    heading_deg: 215.495
  target:
    north_m: -1270.25
    east_m: -865.56
    alt_m: 264.0
  sensors:
  - radar
- id: uav2
  start:
    north_m: -988.53
    east_m: 529.84
    alt_m: 281.36
    airspeed_mps: 23.627
    heading_deg: 331.836
  target:
    north_m: 1292.5
    east_m: -691.42
    alt_m: 281.36
  sensors:
  - radar
  adsb_out: false
- id: uav3
  start:
    north_m: 124.81
    east_m: -1177.04
    alt_m: 265.99
    airspeed_mps: 23.997
    heading_deg: 95.607
  target:
    north_m: -158.38
    east_m: 1707.54
    alt_m: 265.99
  sensors:
  - radar
  avoidance: false
