format: fisra-scenario/1
name: mix-ap-00035
description: 'generated: head-on, adsb vs dark, conflict'
duration_s: 92.1
aircraft:
- id: uav1
  start:
    north_m: 667.82
    east_m: -635.27
    alt_m: 124.77
    airspeed_mps: 21.787
    heading_deg: 136.431
  target:
    north_m: -1198.22
    east_m: 1139.82
    alt_m: 124.77
  sensors:
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -644.9
    east_m: 939.45
    alt_m: 122.62
    airspeed_mps: 29.271
    heading_deg: 309.315
  target:
    north_m: 880.84
    east_m: -923.66
    alt_m: 122.62
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
