format: fisra-scenario/1
name: mix-00077
description: 'generated: overtaking, radar vs avoids, conflict'
duration_s: 87.0
aircraft:
- id: uav1
  start:
    north_m: -814.8
    east_m: 8.34
    alt_m: 244.09
    airspeed_mps: 20.528
    heading_deg: 359.413
  target:
    north_m: 1937.92
    east_m: -19.84
    alt_m: 244.09
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1168.0
    east_m: -85.66
    alt_m: 237.24
    airspeed_mps: 32.634
    heading_deg: 6.263
  target:
    north_m: 1284.17
    east_m: 183.44
    alt_m: 237.24
  sensors:
  - radar
  adsb_out: false
