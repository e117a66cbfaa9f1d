format: fisra-scenario/1
name: mix-00041
description: 'generated: crossing, radar vs avoids, conflict'
duration_s: 96.5
aircraft:
- id: uav1
  start:
    north_m: -990.52
    east_m: -24.46
    alt_m: 130.26
    airspeed_mps: 22.88
    heading_deg: 1.414
  target:
    north_m: 1124.58
    east_m: 27.77
    alt_m: 130.26
  sensors:
  - radar
- id: uav2
  start:
    north_m: 78.02
    east_m: 880.02
    alt_m: 116.79
    airspeed_mps: 18.502
    heading_deg: 265.79
  target:
    north_m: -104.08
    east_m: -1593.44
    alt_m: 116.79
  sensors:
  - radar
  - adsb
  adsb_out: false
