format: fisra-scenario/1
name: mix-ap-00000
description: 'generated: head-on, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 96.7
aircraft:
- id: uav1
  start:
    north_m: -602.45
    east_m: -795.88
    alt_m: 211.59
    airspeed_mps: 22.785
    heading_deg: 52.875
  target:
    north_m: 741.6
    east_m: 979.69
    alt_m: 211.59
  sensors:
  - radar
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 651.22
    east_m: 854.76
    alt_m: 189.77
    airspeed_mps: 24.086
    heading_deg: 237.474
  target:
    north_m: -813.76
    east_m: -1442.5
    alt_m: 189.77
  sensors:
  - adsb
  aircraft_profile: arduplane
