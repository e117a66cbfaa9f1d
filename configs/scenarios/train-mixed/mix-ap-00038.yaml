format: fisra-scenario/1
name: mix-ap-00038
description: 'generated: vertical, radar+adsb vs adsb-out, conflict'
duration_s: 109.2
aircraft:
- id: uav1
  start:
    north_m: 1313.17
    east_m: 746.72
    alt_m: 135.84
    airspeed_mps: 29.481
    heading_deg: 209.624
  target:
    north_m: -1486.36
    east_m: -845.2
    alt_m: 135.84
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -23.61
    east_m: -1058.0
    alt_m: 243.05
    airspeed_mps: 18.172
    heading_deg: 90.779
  target:
    north_m: -59.88
    east_m: 1609.18
    alt_m: 82.84
  climb_max_mps: 1.325
  sensors:
  - radar
  - adsb
  avoidance: false
