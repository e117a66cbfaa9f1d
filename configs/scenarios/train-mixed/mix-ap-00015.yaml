format: fisra-scenario/1
name: mix-ap-00015
description: 'generated: head-on, radar+adsb vs dark, conflict'
duration_s: 95.1
aircraft:
- id: uav1
  start:
    north_m: -588.02
    east_m: 1008.33
    alt_m: 212.64
    airspeed_mps: 28.008
    heading_deg: 300.249
  target:
    north_m: 733.95
    east_m: -1258.57
    alt_m: 212.64
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 444.36
    east_m: -1096.52
    alt_m: 205.35
    airspeed_mps: 27.899
    heading_deg: 115.618
  target:
    north_m: -743.95
    east_m: 1381.61
    alt_m: 205.35
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
