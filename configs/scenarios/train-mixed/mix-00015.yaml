format: fisra-scenario/1
name: mix-00015
description: 'generated: head-on, radar+adsb vs dark, conflict'
duration_s: 104.6
aircraft:
- id: uav1
  start:
    north_m: 1051.72
    east_m: 265.53
    alt_m: 232.35
    airspeed_mps: 20.992
    heading_deg: 194.17
  target:
    north_m: -1424.16
    east_m: -359.56
    alt_m: 232.35
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -1003.49
    east_m: -140.75
    alt_m: 243.97
    airspeed_mps: 18.686
    heading_deg: 9.573
  target:
    north_m: 1013.15
    east_m: 199.38
    alt_m: 243.97
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
