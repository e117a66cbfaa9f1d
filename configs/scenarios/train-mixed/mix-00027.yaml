format: fisra-scenario/1
name: mix-00027
description: 'generated: overtaking, radar+adsb vs dark, conflict'
duration_s: 100.9
aircraft:
- id: uav1
  start:
    north_m: 762.08
    east_m: -612.44
    alt_m: 143.05
    airspeed_mps: 18.994
    heading_deg: 141.213
  target:
    north_m: -1359.8
    east_m: 1092.8
    alt_m: 143.05
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 1112.84
    east_m: -747.73
    alt_m: 120.26
    airspeed_mps: 28.664
    heading_deg: 146.732
  target:
    north_m: -1255.99
    east_m: 806.41
    alt_m: 120.26
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
