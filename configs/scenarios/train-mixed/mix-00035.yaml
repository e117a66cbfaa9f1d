format: fisra-scenario/1
name: mix-00035
description: 'generated: head-on, adsb vs dark, conflict'
duration_s: 99.3
aircraft:
- id: uav1
  start:
    north_m: -291.48
    east_m: 1037.33
    alt_m: 132.23
    airspeed_mps: 22.683
    heading_deg: 285.695
  target:
    north_m: 487.48
    east_m: -1734.84
    alt_m: 132.23
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 245.7
    east_m: -1045.72
    alt_m: 115.57
    airspeed_mps: 23.373
    heading_deg: 104.609
  target:
    north_m: -384.77
    east_m: 1373.18
    alt_m: 115.57
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
