format: fisra-scenario/1
name: mix-ap-00008
description: 'generated: vertical, adsb vs avoids+adsb-out, conflict'
duration_s: 87.9
aircraft:
- id: uav1
  start:
    north_m: 155.81
    east_m: -814.82
    alt_m: 245.67
    airspeed_mps: 20.649
    heading_deg: 100.825
  target:
    north_m: -350.74
    east_m: 1834.26
    alt_m: 245.67
  sensors:
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -8.6
    east_m: 764.45
    alt_m: 182.7
    airspeed_mps: 18.077
    heading_deg: 277.264
  target:
    north_m: 309.63
    east_m: -1732.2
    alt_m: 300.87
  climb_max_mps: 1.38
  sensors:
  - adsb
  aircraft_profile: arduplane
