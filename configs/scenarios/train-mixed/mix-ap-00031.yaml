format: fisra-scenario/1
name: mix-ap-00031
description: 'generated: crossing, radar vs dark, conflict'
duration_s: 92.3
aircraft:
- id: uav1
  start:
    north_m: 810.63
    east_m: 287.18
    alt_m: 127.24
    airspeed_mps: 19.554
    heading_deg: 199.508
  target:
    north_m: -1599.58
    east_m: -566.68
    alt_m: 127.24
  sensors:
  - radar
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 11.59
    east_m: 925.85
    alt_m: 121.9
    airspeed_mps: 18.69
    heading_deg: 273.076
  target:
    north_m: 158.93
    east_m: -1816.24
    alt_m: 121.9
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
